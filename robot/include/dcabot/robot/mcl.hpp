#pragma once
// Monte Carlo localisation on the laser (Thrun, Burgard and Fox, Probabilistic
// Robotics, chapters 4-8): the odometry motion model (table 5.6), the
// likelihood-field sensor model (table 6.3) on a LaserMap, low-variance
// resampling (table 4.4) and, optionally, augmented MCL's random particles
// (table 8.3). Parameter names follow ROS nav2's AMCL where one exists, so a
// user can carry tuning over. All draws come from the generator passed in.
#include <cstdint>
#include <span>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/config/scenario.hpp"
#include "dcabot/robot/laser_map.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

struct MclParams {
  int particles{300};             ///< particle count (fixed; AMCL's min = max)
  double alpha1{0.005};           ///< rotation noise from rotation (rad^2 / rad^2)
  double alpha2{0.005};           ///< rotation noise from translation (rad^2 / m^2)
  double alpha3{0.005};           ///< translation noise from translation (m^2 / m^2)
  double alpha4{0.005};           ///< translation noise from rotation (m^2 / rad^2)
  double z_hit{0.9};              ///< weight of the Gaussian hit term
  double z_rand{0.1};             ///< weight of the uniform random term (over laser range_max)
  double sigma_hit{0.05};         ///< m, the hit term's standard deviation
  int laser_max_beams{30};        ///< beams used per update, evenly spread over the scan
  double update_min_d{0.05};      ///< m of travel before an update
  double update_min_a{0.1};       ///< rad of turn before an update
  double initial_sigma_xy{0.02};  ///< m, spread of the first particles about the start
  double initial_sigma_heading{0.035};  ///< rad, likewise
  double recovery_alpha_slow{0.0};      ///< augmented MCL; 0 and 0: no random particles
  double recovery_alpha_fast{0.0};
};

/// A planar pose, heading in radians (unwrapped).
struct PoseRad {
  double x_m{0}, y_m{0}, heading_rad{0};
};

/// A pose hypothesis in the pen frame.
struct Particle {
  PoseRad pose{};
  double weight{0};
};

/// The laser's geometry on the robot, as the sensor model needs it.
struct LaserMount {
  double x_m{0};          ///< ahead of the robot centre
  double range_max_m{8};  ///< a reading at (or beyond) this is "no echo" and skipped
};

/// The likelihood-field sensor model tabulated per map cell: the log of
/// z_hit * N(d; 0, sigma_hit) (unnormalised) + z_rand / range_max for the
/// cell's distance d to the nearest surface, so a beam costs one lookup.
/// Built once per map and parameter set; shared read-only.
class LikelihoodField {
 public:
  LikelihoodField(const LaserMap& map, const MclParams& params, const LaserMount& laser);
  /// log p(beam endpoint at x, y); off the grid: the value at the field's clamp distance.
  float log_p(double x_m, double y_m) const {
    const long i = map_.cell(x_m, y_m);
    return i < 0 ? log_p_far_ : log_p_[static_cast<std::size_t>(i)];
  }
  const LaserMap& map() const { return map_; }

 private:
  const LaserMap& map_;
  std::vector<float> log_p_;
  float log_p_far_;
};

/// The low-variance sampler (Probabilistic Robotics table 4.4): out.size()
/// indices into `particles` (weights summing to 1) from one offset r in
/// (0, 1 / out.size()]: a particle of weight w is chosen floor or ceil of
/// w * out.size() times.
void low_variance_select(std::span<const Particle> particles, double r, std::span<std::size_t> out);

class Mcl {
 public:
  /// Particles drawn about `start` (pen frame). `field` (built with the same
  /// params and laser) must outlive the filter.
  Mcl(const LikelihoodField& field, const MclParams& params, const LaserMount& laser,
      const config::Pose2& start, Rng rng);

  /// One cycle: the odometry pose (any fixed frame: the filter uses only its
  /// increments) and the latest laser scan, if one arrived. Particles move and
  /// are weighted only once the odometry has moved update_min_d or turned
  /// update_min_a since the last update; in between, the estimate follows the odometry.
  void update(double odom_x_m, double odom_y_m, double odom_heading_rad, const LaserScan* scan);

  /// The weighted mean of the particles at the last update, carried forward by
  /// the odometry since then (pen frame, heading unwrapped).
  PoseRad estimate() const;
  const std::vector<Particle>& particles() const { return particles_; }
  std::uint64_t updates() const { return updates_; }

  // The steps, exposed for tests.
  /// Moves every particle by the odometry increment (from, to) with noise.
  void predict(const PoseRad& from, const PoseRad& to);
  /// Weights the particles by the scan (likelihood field), normalised to sum 1;
  /// returns the mean raw likelihood (for augmented MCL).
  double weigh(const LaserScan& scan);
  /// Low-variance resampling (plus random particles when recovery is on).
  void resample();

 private:
  void set_estimate();
  double log_likelihood(const PoseRad& p, const LaserScan& scan) const;
  PoseRad random_free_pose();

  const LikelihoodField& field_;
  MclParams params_;
  LaserMount laser_;
  Rng rng_;
  std::vector<Particle> particles_, scratch_;
  std::vector<std::size_t> chosen_;
  std::vector<int> beams_;                   ///< indices of the beams used in the last scan
  std::vector<double> beam_cos_, beam_sin_;  ///< their directions in the laser frame
  std::vector<double> log_weights_;
  bool have_odom_{false};
  PoseRad last_update_odom_{};    ///< odometry at the last update
  PoseRad odom_{};                ///< latest odometry
  PoseRad estimate_at_update_{};  ///< pen frame
  double w_slow_{0}, w_fast_{0};
  std::uint64_t updates_{0};
};

}  // namespace dcabot::robot
