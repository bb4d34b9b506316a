#include "dcabot/robot/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "dcabot/common/units.hpp"
#include "dcabot/config/timeline.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::robot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A heading difference wrapped into [-180, 180).
double wrap_180(double deg) { return wrap_deg_360(deg + 180.0) - 180.0; }

/// What the view holds of one type: presentations and how far its MCAV is from the threshold.
struct Seen {
  std::uint64_t presentations{0};
  double sureness{kInf};  ///< |MCAV - threshold|; infinity when never presented
};

Seen seen(const dca::McavTable& view, const AntigenCell& cell, double threshold) {
  const dca::McavEntry* e = view.find(encode_antigen(cell));
  if (!e || e->presentations == 0) return {};
  return {e->presentations, std::abs(e->mcav() - threshold)};
}

/// A square's candidate point: its reached cell nearest its centre.
struct SquarePoint {
  int cell{-1};
  double to_centre_m{0};
  double clearance_m{0};
};

}  // namespace

double swept_radius_m(const config::BodySpec& body) {
  const double reach_m = std::max(body.front_m, body.length_m - body.front_m);
  return std::max(body.radius_m, std::hypot(reach_m, body.width_m / 2));
}

std::optional<CoverageGoal> choose_goal(const OccupancyGrid& grid, const Wavefront& w,
                                        const config::AntigenSpec& antigen,
                                        const dca::McavTable& view, double mcav_threshold,
                                        double heading_deg,
                                        const std::vector<std::pair<int, int>>& skip) {
  const double square_m = antigen.square_mm / 1000.0;
  std::map<std::pair<int, int>, SquarePoint> squares;  // ordered by (square_x, square_y)
  for (int cell = 0; cell < grid.cell_count(); ++cell) {
    if (!w.reached(cell)) continue;
    const Point2 p = grid.centre(cell);
    const AntigenCell a = antigen_cell(antigen, p.x_m, p.y_m, 0.0);
    const double to_centre_m =
        std::hypot(p.x_m - (a.square_x + 0.5) * square_m, p.y_m - (a.square_y + 0.5) * square_m);
    auto [it, inserted] = squares.try_emplace({a.square_x, a.square_y});
    SquarePoint& best = it->second;
    if (inserted || to_centre_m < best.to_centre_m ||
        (to_centre_m == best.to_centre_m && grid.clearance_m(cell) > best.clearance_m))
      best = {cell, to_centre_m, grid.clearance_m(cell)};
  }
  const int segments = segment_count(antigen);
  std::optional<CoverageGoal> goal;
  std::tuple<bool, std::uint64_t, double, double> goal_key{};  // smaller is better
  for (const auto& [square, point] : squares) {
    const bool skipped = std::find(skip.begin(), skip.end(), square) != skip.end();
    // The heading it arrives with: the bearing from the source (its own when there).
    const Point2 from = grid.centre(w.source), to = grid.centre(point.cell);
    const double arrival_deg = point.cell == w.source
                                   ? heading_deg
                                   : rad_to_deg(std::atan2(to.y_m - from.y_m, to.x_m - from.x_m));
    std::uint64_t total = 0;
    double least_sure = kInf;
    int segment = 0;
    std::tuple<std::uint64_t, double, double> segment_key{std::numeric_limits<std::uint64_t>::max(),
                                                          kInf, kInf};
    for (int k = 0; k < segments; ++k) {
      const Seen s = seen(view, {square.first, square.second, k}, mcav_threshold);
      total += s.presentations;
      least_sure = std::min(least_sure, s.sureness);
      const double turn_deg = std::abs(wrap_180((k + 0.5) * antigen.segment_deg - arrival_deg));
      if (std::tuple{s.presentations, s.sureness, turn_deg} < segment_key)
        segment = k, segment_key = {s.presentations, s.sureness, turn_deg};
    }
    const double path_m = w.distance_m[static_cast<std::size_t>(point.cell)];
    const std::tuple key{skipped, total, least_sure, path_m};
    if (goal && !(key < goal_key)) continue;  // equal keys: the lower square, met first, stays
    goal_key = key;
    goal = CoverageGoal{
        square.first, square.second,           segment, (segment + 0.5) * antigen.segment_deg,
        point.cell,   grid.centre(point.cell), path_m};
  }
  return goal;
}

Coverage::Coverage(const config::Config& config, const CoverageTuning& tuning)
    : scenario_(config.scenario),
      antigen_(config.robot.antigen),
      controller_(config.robot.controller),
      mcav_threshold_(config.analysis.mcav_threshold),
      replan_s_(config.patrol.replan_s),
      clearance_m_(swept_radius_m(config.robot.body) + tuning.margin_m),
      tuning_(tuning),
      grid_(config::scenario_at(config.scenario, 0.0), tuning.cell_m, clearance_m_) {}

bool Coverage::new_goal(double t_s, const config::Pose2& believed, const dca::McavTable& view) {
  if (!scenario_.events.empty())  // the map as it stands now
    grid_ = OccupancyGrid(config::scenario_at(scenario_, t_s), tuning_.cell_m, clearance_m_);
  const Wavefront w = wavefront(grid_, grid_.nearest_free(believed.x_m, believed.y_m));
  goal_ = choose_goal(grid_, w, antigen_, view, mcav_threshold_, believed.heading_deg, recent_);
  chosen_s_ = t_s;
  phase_ = Phase::drive;
  progress_ = 0;
  path_.clear();
  if (!goal_) return false;
  path_ = shorten(grid_, cell_path(grid_, w, goal_->cell));
  return true;
}

bool Coverage::plan_to_goal(const config::Pose2& believed) {
  const Wavefront w = wavefront(grid_, grid_.nearest_free(believed.x_m, believed.y_m));
  progress_ = 0;
  path_ = shorten(grid_, cell_path(grid_, w, goal_->cell));
  return !path_.empty();
}

DriveCommand Coverage::turn_to(double heading_deg, const config::Pose2& believed) const {
  const double error_deg = wrap_180(heading_deg - believed.heading_deg);
  // Proportional near the heading (0.1 s of the error per cycle at 10 Hz), else full rate.
  const double omega_dps =
      std::clamp(2.0 * error_deg, -controller_.omega_max_dps, controller_.omega_max_dps);
  return {0.0, deg_to_rad(omega_dps)};
}

std::optional<DriveCommand> Coverage::follow(const config::Pose2& believed, bool fresh) {
  const Point2 at{believed.x_m, believed.y_m};
  // The nearest point of the path from the segment last nearest on.
  double nearest_m = kInf, along_m = 0;
  std::size_t nearest_segment = progress_;
  for (std::size_t i = progress_; i + 1 < path_.size(); ++i) {
    const Point2 &a = path_[i], &b = path_[i + 1];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, len2 = dx * dx + dy * dy;
    const double u =
        len2 > 0 ? std::clamp(((at.x_m - a.x_m) * dx + (at.y_m - a.y_m) * dy) / len2, 0.0, 1.0)
                 : 0.0;
    const double d = std::hypot(a.x_m + u * dx - at.x_m, a.y_m + u * dy - at.y_m);
    if (d < nearest_m) nearest_m = d, nearest_segment = i, along_m = u * std::sqrt(len2);
  }
  if (path_.size() == 1) nearest_m = std::hypot(path_[0].x_m - at.x_m, path_[0].y_m - at.y_m);
  if (!fresh && nearest_m > tuning_.off_path_m) return std::nullopt;
  progress_ = nearest_segment;
  // The carrot: lookahead_m along the path past the nearest point (the end at most).
  Point2 carrot = path_.back();
  double left_m = tuning_.lookahead_m + along_m;
  for (std::size_t i = progress_; i + 1 < path_.size(); ++i) {
    const Point2 &a = path_[i], &b = path_[i + 1];
    const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    if (left_m <= len) {
      const double u = len > 0 ? left_m / len : 0.0;
      carrot = {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m)};
      break;
    }
    left_m -= len;
  }
  const double dx = carrot.x_m - at.x_m, dy = carrot.y_m - at.y_m;
  const double distance_m = std::hypot(dx, dy);
  const double alpha_deg = wrap_180(rad_to_deg(std::atan2(dy, dx)) - believed.heading_deg);
  const double omega_max = deg_to_rad(controller_.omega_max_dps);
  if (std::abs(alpha_deg) > tuning_.turn_in_place_deg)
    return DriveCommand{0.0, alpha_deg > 0 ? omega_max : -omega_max};
  // Pure pursuit: the arc through the carrot, curvature 2 sin(alpha) / distance.
  const double curvature = 2.0 * std::sin(deg_to_rad(alpha_deg)) / std::max(distance_m, 0.05);
  double v = controller_.cruise_speed_mps, omega = v * curvature;
  if (std::abs(omega) > omega_max)
    v *= omega_max / std::abs(omega), omega = std::copysign(omega_max, omega);
  return DriveCommand{v, omega};
}

DriveCommand Coverage::propose(double t_s, const config::Pose2& believed,
                               const dca::McavTable& view, bool overruled) {
  const auto remember = [&] {
    recent_.push_back({goal_->square_x, goal_->square_y});
    if (static_cast<int>(recent_.size()) > tuning_.recent_goals) recent_.erase(recent_.begin());
  };
  // A half turn at full rate (and a second) is the most a reachable heading takes.
  const double turn_limit_s = 180.0 / controller_.omega_max_dps + 1.0;
  const bool timed_out = goal_ && ((phase_ != Phase::dwell && t_s - chosen_s_ >= replan_s_) ||
                                   (phase_ == Phase::turn && t_s - turn_since_s_ >= turn_limit_s));
  if (timed_out) remember();  // not reached in time: let the others go first
  if ((!goal_ || timed_out) && !new_goal(t_s, believed, view)) return {};
  // Driving, after stop, avoid or recovery turned it away: on straight ahead a
  // while (as wander would) rather than turn straight back into what it avoided.
  if (overruled && phase_ == Phase::drive) escape_until_s_ = t_s + tuning_.escape_s;
  if (phase_ == Phase::drive && t_s < escape_until_s_) return {controller_.cruise_speed_mps, 0.0};
  for (int attempt = 0; attempt < 2; ++attempt) {
    const Point2 at{believed.x_m, believed.y_m};
    if (phase_ == Phase::drive) {
      const AntigenCell here = antigen_cell(antigen_, at.x_m, at.y_m, believed.heading_deg);
      const bool in_square = here.square_x == goal_->square_x && here.square_y == goal_->square_y;
      if (!in_square ||
          std::hypot(goal_->point.x_m - at.x_m, goal_->point.y_m - at.y_m) > tuning_.arrive_m) {
        std::optional<DriveCommand> c;
        if (!path_.empty()) c = follow(believed, false);
        if (!c && plan_to_goal(believed)) c = follow(believed, true);  // pushed off: plan again
        if (c) return *c;
        remember();  // unreachable from here
        if (!new_goal(t_s, believed, view)) return {};
        continue;
      }
      phase_ = Phase::turn;
      turn_since_s_ = t_s;
    }
    if (phase_ == Phase::turn) {
      if (std::abs(wrap_180(goal_->heading_deg - believed.heading_deg)) > tuning_.heading_tol_deg)
        return turn_to(goal_->heading_deg, believed);
      phase_ = Phase::dwell;
      dwell_until_s_ = t_s + tuning_.dwell_s;
    }
    if (t_s < dwell_until_s_) return {};
    ++reached_;
    remember();
    if (!new_goal(t_s, believed, view)) return {};
  }
  return {};
}

}  // namespace dcabot::robot
