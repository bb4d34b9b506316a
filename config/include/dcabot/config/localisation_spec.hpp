#pragma once
// robot.localisation: where the controller believes it is (the antigen's
// pose). Dead reckoning is the paper's; Monte Carlo localisation on the laser
// and the scenario's map is the alternative (robot/localiser.hpp). The MCL
// keys carry ROS nav2 AMCL's names where AMCL has one.
#include "dcabot/common/schema.hpp"

namespace dcabot::config {

enum class LocalisationMethod { dead_reckoning, mcl };

inline constexpr schema::Choice<LocalisationMethod> kLocalisationMethods[] = {
    {"dead_reckoning", LocalisationMethod::dead_reckoning}, {"mcl", LocalisationMethod::mcl}};

/// The method's name as the YAML writes it.
inline const char* method_name(LocalisationMethod m) {
  for (const auto& c : kLocalisationMethods)
    if (c.value == m) return c.name;
  return "?";
}

struct LocalisationSpec {
  LocalisationMethod method{LocalisationMethod::dead_reckoning};
  double map_resolution_m{0.01};          ///< cell side of the laser map
  double laser_likelihood_max_dist{2.0};  ///< m, the distance field's clamp
  int particles{300};                     ///< fixed particle count
  double alpha1{0.005};                   ///< rotation noise from rotation, rad^2/rad^2
  double alpha2{0.005};                   ///< rotation noise from translation, rad^2/m^2
  double alpha3{0.005};                   ///< translation noise from translation, m^2/m^2
  double alpha4{0.005};                   ///< translation noise from rotation, m^2/rad^2
  double z_hit{0.9};                      ///< weight of the Gaussian hit term
  double z_rand{0.1};                     ///< weight of the uniform random term
  double sigma_hit{0.05};                 ///< m, the hit term's standard deviation
  int laser_max_beams{30};                ///< beams used per update
  double update_min_d{0.05};              ///< m of travel before an update
  double update_min_a{0.1};               ///< rad of turn before an update
  double initial_sigma_xy{0.02};          ///< m, first particles' spread about the start
  double initial_sigma_heading{0.035};    ///< rad, likewise
  double recovery_alpha_slow{0.0};        ///< augmented MCL; 0 and 0: off
  double recovery_alpha_fast{0.0};        ///< augmented MCL
};

template <class Archive>
void visit(Archive& a, LocalisationSpec& l) {
  a.choice(l.method, "method", kLocalisationMethods,
           {.help = "dead_reckoning (the paper's: encoders only) or mcl (particle filter on the "
                    "laser and the scenario's map); the antigen comes from its pose"});
  a(l.map_resolution_m, "map_resolution_m",
    {.unit = "m", .range = {0.001, 0.5}, .help = "mcl: cell side of the map the laser sees"});
  a(l.laser_likelihood_max_dist, "laser_likelihood_max_dist",
    {.unit = "m", .range = {0.05, 20}, .help = "mcl: the distance field is clamped here"});
  a(l.particles, "particles", {.range = {1, 100000}, .help = "mcl: particle count (fixed)"});
  a(l.alpha1, "alpha1",
    {.unit = "rad^2/rad^2", .range = {0, 10}, .help = "mcl: rotation noise from rotation"});
  a(l.alpha2, "alpha2",
    {.unit = "rad^2/m^2", .range = {0, 10}, .help = "mcl: rotation noise from translation"});
  a(l.alpha3, "alpha3",
    {.unit = "m^2/m^2", .range = {0, 10}, .help = "mcl: translation noise from translation"});
  a(l.alpha4, "alpha4",
    {.unit = "m^2/rad^2", .range = {0, 10}, .help = "mcl: translation noise from rotation"});
  a(l.z_hit, "z_hit", {.range = {0, 1}, .help = "mcl: weight of the laser's Gaussian hit term"});
  a(l.z_rand, "z_rand",
    {.range = {.min = 0, .max = 1, .min_open = true},
     .help = "mcl: weight of the uniform random term"});
  a(l.sigma_hit, "sigma_hit",
    {.unit = "m", .range = {0.001, 5}, .help = "mcl: standard deviation of the hit term"});
  a(l.laser_max_beams, "laser_max_beams",
    {.range = {1, 3600}, .help = "mcl: beams used per update, evenly spread over the scan"});
  a(l.update_min_d, "update_min_d",
    {.unit = "m", .range = {0, 10}, .help = "mcl: travel before a filter update"});
  a(l.update_min_a, "update_min_a",
    {.unit = "rad", .range = {0, 6.3}, .help = "mcl: turn before a filter update"});
  a(l.initial_sigma_xy, "initial_sigma_xy",
    {.unit = "m", .range = {0, 10}, .help = "mcl: spread of the first particles about the start"});
  a(l.initial_sigma_heading, "initial_sigma_heading",
    {.unit = "rad", .range = {0, 6.3}, .help = "mcl: heading spread of the first particles"});
  a(l.recovery_alpha_slow, "recovery_alpha_slow",
    {.range = {0, 1}, .help = "mcl: augmented MCL's slow average rate (0 and 0: no recovery)"});
  a(l.recovery_alpha_fast, "recovery_alpha_fast",
    {.range = {0, 1}, .help = "mcl: augmented MCL's fast average rate"});
  a.check(l.z_hit + l.z_rand <= 1 + 1e-9, "z_rand", "z_hit + z_rand must not exceed 1");
  // With a slow rate only, 1 - w_fast / w_slow is 1: every particle would be random.
  a.check(l.recovery_alpha_slow == 0 || l.recovery_alpha_slow < l.recovery_alpha_fast,
          "recovery_alpha_slow", "must be 0 or less than recovery_alpha_fast (augmented MCL)");
}

}  // namespace dcabot::config
