#pragma once
// patrol.route coverage: the layer in wander's place. It picks a goal, the
// antigen square (robot.antigen) that the robot's view (its own MCAV table,
// or the fleet's merged one) has seen least, plans a path there on the
// scenario's map (route_grid.hpp), follows it by pure pursuit from the
// believed pose, turns to the heading of the square's least-seen segment and
// stays there a moment. A new goal on arrival, when the goal cannot be
// reached, or after patrol.replan_s (or, turning to the heading, after a half
// turn's time at full rate: the avoid layer may not let it). The stop and
// avoid layers stay above it.
#include <optional>
#include <utility>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot/route_grid.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// Coverage tuning (not in the YAML spec).
struct CoverageTuning {
  double cell_m{0.1};            ///< the planner's grid
  double margin_m{0.075};        ///< inflation past the body radius: >= half a cell's diagonal, so
                                 ///< a path through free cells keeps the radius everywhere
  double arrive_m{0.15};         ///< this near the goal point: turn to the goal heading
  double lookahead_m{0.3};       ///< pure pursuit's carrot distance
  double turn_in_place_deg{45};  ///< the carrot farther off the heading than this: turn on the spot
  double heading_tol_deg{5};     ///< at the goal, this near the goal heading: stay
  double dwell_s{1.0};           ///< still at the goal heading before the next goal
  double off_path_m{0.3};        ///< pushed farther than this off the path: plan it again
  int recent_goals{3};           ///< squares just reached are not chosen again meanwhile
  double escape_s{1.0};          ///< straight on this long after a layer above won, driving
};

/// One antigen square as a goal.
struct CoverageGoal {
  int square_x{0};
  int square_y{0};
  int segment{0};         ///< the least-seen heading segment
  double heading_deg{0};  ///< that segment's middle
  int cell{-1};           ///< the grid cell driven to
  Point2 point{};         ///< its centre
  double path_m{0};       ///< by the wavefront, from the robot's cell
};

/// The goal among the antigen squares overlapping the arena that hold a
/// reached cell (the square's point: its reached cell nearest the square's
/// centre; ties: the most clearance, then the lowest index): fewest presentations
/// of its types in `view`; ties: the least sure (a presented type's MCAV
/// nearest mcav_threshold), then nearest by path, then the lowest (square_x,
/// square_y). Its heading: the segment with fewest presentations, with the same
/// ties, then the one nearest the heading it arrives with (the bearing from the
/// wavefront's source to the point; heading_deg when they are one cell), then
/// the lowest. Squares in `skip` only when no other is reachable.
std::optional<CoverageGoal> choose_goal(const OccupancyGrid& grid, const Wavefront& w,
                                        const config::AntigenSpec& antigen,
                                        const dca::McavTable& view, double mcav_threshold,
                                        double heading_deg,
                                        const std::vector<std::pair<int, int>>& skip = {});

/// The radius the body sweeps turning in place: its farthest corner from the
/// axle centre, or BodySpec.radius_m if larger (a P3-DX: 0.368 m, its rear corners).
double swept_radius_m(const config::BodySpec& body);

class Coverage {
 public:
  /// Refers to config's scenario (config must outlive it); the map is the
  /// scenario at t = 0, taken again at each new goal when the scenario has
  /// events, inflated by swept_radius_m(robot.body) + margin_m.
  explicit Coverage(const config::Config& config, const CoverageTuning& tuning = {});

  /// This cycle's command at the believed pose, with `view` (presentations per
  /// type); `overruled`: a layer above it (stop, avoid, recovery) won the last cycle.
  DriveCommand propose(double t_s, const config::Pose2& believed, const dca::McavTable& view,
                       bool overruled = false);

  const std::optional<CoverageGoal>& goal() const { return goal_; }
  const std::vector<Point2>& path() const { return path_; }
  const OccupancyGrid& grid() const { return grid_; }
  int goals_reached() const { return reached_; }

 private:
  enum class Phase { drive, turn, dwell };
  bool new_goal(double t_s, const config::Pose2& believed, const dca::McavTable& view);
  bool plan_to_goal(const config::Pose2& believed);
  /// Pure pursuit along path_; nothing when farther than off_path_m from it (unless `fresh`).
  std::optional<DriveCommand> follow(const config::Pose2& believed, bool fresh);
  DriveCommand turn_to(double heading_deg, const config::Pose2& believed) const;

  const config::ScenarioSpec& scenario_;
  config::AntigenSpec antigen_;
  config::ControllerSpec controller_;
  double mcav_threshold_, replan_s_, clearance_m_;
  CoverageTuning tuning_;
  OccupancyGrid grid_;
  std::optional<CoverageGoal> goal_;
  std::vector<Point2> path_;
  std::size_t progress_{0};  ///< the path segment the robot was last nearest
  Phase phase_{Phase::drive};
  double chosen_s_{0}, turn_since_s_{0}, dwell_until_s_{0};
  double escape_until_s_{-1};
  std::vector<std::pair<int, int>> recent_;
  int reached_{0};
};

}  // namespace dcabot::robot
