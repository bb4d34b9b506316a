#include "dcabot/robot/mcl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMinTranslationForRot1_m = 0.01;  // below: a turn in place (AMCL's rule)

/// a - b wrapped into (-pi, pi].
double angle_diff(double a, double b) {
  double d = std::remainder(a - b, 2 * kPi);
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

}  // namespace

LikelihoodField::LikelihoodField(const LaserMap& map, const MclParams& params,
                                 const LaserMount& laser)
    : map_(map), log_p_(map.cell_count()) {
  if (!(params.sigma_hit > 0) || !(params.z_hit >= 0) || !(params.z_rand > 0))
    throw std::invalid_argument("LikelihoodField: sigma_hit and z_rand must be > 0, z_hit >= 0");
  const double inv_two_var = 1.0 / (2.0 * params.sigma_hit * params.sigma_hit);
  const double random_term = params.z_rand / laser.range_max_m;
  auto log_p = [&](double d) {
    return static_cast<float>(
        std::log(params.z_hit * std::exp(-d * d * inv_two_var) + random_term));
  };
  for (std::size_t i = 0; i < log_p_.size(); ++i) log_p_[i] = log_p(map.cell_distance_m(i));
  log_p_far_ = log_p(map.max_distance_m());
}

Mcl::Mcl(const LikelihoodField& field, const MclParams& params, const LaserMount& laser,
         const config::Pose2& start, Rng rng)
    : field_(field), params_(params), laser_(laser), rng_(rng) {
  if (params.particles < 1) throw std::invalid_argument("Mcl: at least one particle");
  particles_.resize(static_cast<std::size_t>(params.particles));
  scratch_.resize(particles_.size());
  chosen_.resize(particles_.size());
  log_weights_.resize(particles_.size());
  const double start_rad = deg_to_rad(start.heading_deg);
  const double uniform = 1.0 / static_cast<double>(particles_.size());
  for (Particle& p : particles_) {
    p.pose = {rng_.normal(start.x_m, params.initial_sigma_xy),
              rng_.normal(start.y_m, params.initial_sigma_xy),
              rng_.normal(start_rad, params.initial_sigma_heading)};
    p.weight = uniform;
  }
  estimate_at_update_ = {start.x_m, start.y_m, start_rad};
}

void Mcl::update(double odom_x_m, double odom_y_m, double odom_heading_rad, const LaserScan* scan) {
  odom_ = {odom_x_m, odom_y_m, odom_heading_rad};
  if (!have_odom_) {
    have_odom_ = true;
    last_update_odom_ = odom_;
    return;
  }
  const double moved_m =
      std::hypot(odom_.x_m - last_update_odom_.x_m, odom_.y_m - last_update_odom_.y_m);
  const double turned_rad = std::abs(angle_diff(odom_.heading_rad, last_update_odom_.heading_rad));
  if (scan == nullptr || (moved_m < params_.update_min_d && turned_rad < params_.update_min_a))
    return;
  predict(last_update_odom_, odom_);
  const double mean_likelihood = weigh(*scan);
  set_estimate();
  if (params_.recovery_alpha_slow > 0 || params_.recovery_alpha_fast > 0) {
    w_slow_ += params_.recovery_alpha_slow * (mean_likelihood - w_slow_);
    w_fast_ += params_.recovery_alpha_fast * (mean_likelihood - w_fast_);
  }
  resample();
  last_update_odom_ = odom_;
  ++updates_;
}

void Mcl::predict(const PoseRad& from, const PoseRad& to) {
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  double trans = std::hypot(dx, dy);
  double rot1 =
      trans < kMinTranslationForRot1_m ? 0.0 : angle_diff(std::atan2(dy, dx), from.heading_rad);
  if (std::abs(rot1) > kPi / 2) {  // driving backwards: a small turn and a negative translation
    rot1 = angle_diff(rot1, kPi);
    trans = -trans;
  }
  const double rot2 = angle_diff(angle_diff(to.heading_rad, from.heading_rad), rot1);
  const double a1 = params_.alpha1, a2 = params_.alpha2, a3 = params_.alpha3, a4 = params_.alpha4;
  // Probabilistic Robotics table 5.6: each term's variance grows with the motion.
  const double sd_rot1 = std::sqrt(a1 * rot1 * rot1 + a2 * trans * trans);
  const double sd_trans = std::sqrt(a3 * trans * trans + a4 * (rot1 * rot1 + rot2 * rot2));
  const double sd_rot2 = std::sqrt(a1 * rot2 * rot2 + a2 * trans * trans);
  for (Particle& p : particles_) {
    const double r1 = rot1 - (sd_rot1 > 0 ? rng_.normal(0.0, sd_rot1) : 0.0);
    const double t = trans - (sd_trans > 0 ? rng_.normal(0.0, sd_trans) : 0.0);
    const double r2 = rot2 - (sd_rot2 > 0 ? rng_.normal(0.0, sd_rot2) : 0.0);
    p.pose.x_m += t * std::cos(p.pose.heading_rad + r1);
    p.pose.y_m += t * std::sin(p.pose.heading_rad + r1);
    p.pose.heading_rad += r1 + r2;
  }
}

double Mcl::log_likelihood(const PoseRad& p, const LaserScan& scan) const {
  const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
  const double origin_x = p.x_m + c * laser_.x_m, origin_y = p.y_m + s * laser_.x_m;
  double sum = 0;
  for (std::size_t j = 0; j < beams_.size(); ++j) {
    const double range = scan.range_m[static_cast<std::size_t>(beams_[j])];
    if (!(range < laser_.range_max_m) || !(range >= 0)) continue;  // max-range rule: no echo
    // The beam direction in the pen frame: the particle's heading turns the laser-frame one.
    const double dx = c * beam_cos_[j] - s * beam_sin_[j], dy = s * beam_cos_[j] + c * beam_sin_[j];
    sum += field_.log_p(origin_x + range * dx, origin_y + range * dy);
  }
  return sum;
}

double Mcl::weigh(const LaserScan& scan) {
  const int n = static_cast<int>(scan.range_m.size());
  const int k = std::min(params_.laser_max_beams, n);
  beams_.resize(static_cast<std::size_t>(std::max(k, 0)));
  beam_cos_.resize(beams_.size());
  beam_sin_.resize(beams_.size());
  for (int j = 0; j < k; ++j) {
    const int i =
        k == 1 ? n / 2 : static_cast<int>(std::lround(static_cast<double>(j) * (n - 1) / (k - 1)));
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    beams_[static_cast<std::size_t>(j)] = i;
    beam_cos_[static_cast<std::size_t>(j)] = std::cos(a);
    beam_sin_[static_cast<std::size_t>(j)] = std::sin(a);
  }
  double max_log = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    log_weights_[i] = log_likelihood(particles_[i].pose, scan);
    max_log = std::max(max_log, log_weights_[i]);
  }
  double sum = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight = std::exp(log_weights_[i] - max_log);  // scaled to avoid underflow
    sum += particles_[i].weight;
  }
  for (Particle& p : particles_) p.weight /= sum;
  return std::exp(max_log) * sum / static_cast<double>(particles_.size());
}

void Mcl::set_estimate() {
  double x = 0, y = 0, c = 0, s = 0;
  for (const Particle& p : particles_) {
    x += p.weight * p.pose.x_m;
    y += p.weight * p.pose.y_m;
    c += p.weight * std::cos(p.pose.heading_rad);
    s += p.weight * std::sin(p.pose.heading_rad);
  }
  // Keep the heading continuous with the previous estimate (unwrapped, like odometry).
  const double mean = std::atan2(s, c);
  const double heading =
      estimate_at_update_.heading_rad + angle_diff(mean, estimate_at_update_.heading_rad);
  estimate_at_update_ = {x, y, heading};
}

PoseRad Mcl::random_free_pose() {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const LaserMap& map = field_.map();
    const double x = rng_.uniform(map.min_x_m(), map.max_x_m());
    const double y = rng_.uniform(map.min_y_m(), map.max_y_m());
    if (map.free(x, y, 0.0)) return {x, y, rng_.uniform(-kPi, kPi)};
  }
  return estimate_at_update_;  // a map with (almost) no free space: keep the estimate
}

void low_variance_select(std::span<const Particle> particles, double r,
                         std::span<std::size_t> out) {
  const double step = 1.0 / static_cast<double>(out.size());
  double cumulative = particles[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < out.size(); ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > cumulative && i + 1 < particles.size()) cumulative += particles[++i].weight;
    out[m] = i;
  }
}

void Mcl::resample() {
  const std::size_t n = particles_.size();
  // Augmented MCL (table 8.3): random particles while the fit gets worse than its long-run average.
  const double p_random =
      params_.recovery_alpha_slow > 0 && w_slow_ > 0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  const double step = 1.0 / static_cast<double>(n);
  low_variance_select(particles_, step - rng_.uniform(0.0, step), chosen_);  // r in (0, step]
  for (std::size_t m = 0; m < n; ++m) {
    scratch_[m] = {particles_[chosen_[m]].pose, step};
    if (p_random > 0 && rng_.uniform01() < p_random) scratch_[m].pose = random_free_pose();
  }
  particles_.swap(scratch_);
}

PoseRad Mcl::estimate() const {
  // The motion since the last update, in the odometry frame at that update,
  // applied at the estimate's heading.
  const double dx = odom_.x_m - last_update_odom_.x_m, dy = odom_.y_m - last_update_odom_.y_m;
  const double c0 = std::cos(-last_update_odom_.heading_rad),
               s0 = std::sin(-last_update_odom_.heading_rad);
  const double fwd = c0 * dx - s0 * dy, left = s0 * dx + c0 * dy;
  const double h = estimate_at_update_.heading_rad;
  return {estimate_at_update_.x_m + std::cos(h) * fwd - std::sin(h) * left,
          estimate_at_update_.y_m + std::sin(h) * fwd + std::cos(h) * left,
          h + (odom_.heading_rad - last_update_odom_.heading_rad)};
}

}  // namespace dcabot::robot
