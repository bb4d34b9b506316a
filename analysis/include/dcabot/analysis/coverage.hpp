#pragma once
// What a run covered, so that its rates can be read: the share of the free
// pen floor the robot passed over, the share of the theoretical model's
// antigen types it presented, and the share of the theoretically anomalous
// types among them (the FN rate's denominator: a FN rate over 5 anomalous
// types says little).
//
// Area: the arena bounds are rasterised into square cells from (min_x, min_y);
// a cell is free when its centre is not `blocked` (outside the bounds or
// inside an obstacle), and visited when its centre lay under the footprint at
// some pose of the true trajectory. Consecutive poses are interpolated
// (position linearly, heading along the shorter arc) so that no point of the
// footprint moves more than half a cell between samples.
//
// The default footprint is the robot's true body (the BodySpec rectangle), not
// its centre: the centre never comes nearer a wall than the body's half
// extent, so a centre fraction cannot reach 1 in a walled pen and mixes "never
// went there" with "cannot go there". The body's footprint reads as "how much
// of the floor the robot has been over", up to 1. The centre footprint is
// offered for comparison with the antigen grid (whose squares are the centre's).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/geometry.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::analysis {

enum class Footprint {
  body,    ///< the body rectangle: length_m x width_m, front edge front_m ahead of the pose
  centre,  ///< the recorded pose point only (the wheel axle centre)
};

struct AreaCoverageOptions {
  double cell_m{0.03};  ///< raster cell side (the truth grid: analysis.truth_grid_mm / 1000)
  Footprint footprint{Footprint::body};
};

struct AreaCoverage {
  std::size_t free_cells{0};     ///< cells whose centre is not blocked
  std::size_t visited_cells{0};  ///< free cells the footprint passed over
  double cell_m{0};              ///< raster cell side
  /// visited / free; undefined when no cell is free.
  std::optional<double> fraction() const;
};

/// The cells of `world` the footprint passed over, fed one true pose at a
/// time (a run's recorder, as it goes): after the same poses, result() equals
/// area_coverage of the trajectory they make. Memory: two bytes per cell.
class AreaTracker {
 public:
  /// std::invalid_argument when cell_m is not positive or the raster would exceed 10^8 cells.
  AreaTracker(const World2d& world, const config::BodySpec& body,
              const AreaCoverageOptions& options = {});
  ~AreaTracker();
  AreaTracker(AreaTracker&&) noexcept;
  AreaTracker& operator=(AreaTracker&&) noexcept;
  /// The next pose of the path (m, m, degrees); one with a non-finite coordinate is skipped.
  void add(double x_m, double y_m, double heading_deg);
  /// The next pose of path `path` (several robots' paths over one floor: the
  /// cells any of them passed over); add() is path 0's.
  void add_path(std::size_t path, double x_m, double y_m, double heading_deg);
  AreaCoverage result() const;

 private:
  class Raster;
  std::unique_ptr<Raster> raster_;
  double rear_m_, front_m_, half_w_m_, reach_m_;
  bool whole_body_;
  std::vector<std::optional<TrajectoryRecord>> paths_;  ///< each path's last finite pose
};

/// The cells of `world` the true trajectory's footprint passed over. Poses
/// with a non-finite coordinate are skipped. std::invalid_argument when
/// cell_m is not positive or the raster would exceed 10^8 cells.
AreaCoverage area_coverage(const World2d& world, const config::BodySpec& body,
                           std::span<const TrajectoryRecord> trajectory,
                           const AreaCoverageOptions& options = {});

struct AntigenCoverage {
  std::size_t model_types{0};          ///< entries of the theoretical model
  std::size_t presented_types{0};      ///< of those, presented at least once
  std::size_t outside_types{0};        ///< distinct presented types absent from the table
  std::size_t anomalous_types{0};      ///< table entries of class 1
  std::size_t presented_anomalous{0};  ///< of those, presented at least once
  /// presented_types / model_types; undefined when the table is empty.
  std::optional<double> fraction_presented() const;
  /// presented_anomalous / anomalous_types; undefined when no type is anomalous.
  std::optional<double> fraction_anomalous_presented() const;
};

/// Which types of `theory` the presentations reached, by the robot's
/// (dead-reckoned) antigen or by the antigen of the true pose. Types outside
/// the table (drift beyond the pen) count in outside_types only, as FP/FN
/// counts them theoretically normal.
AntigenCoverage antigen_coverage(std::span<const PresentationRecord> presentations,
                                 AntigenSource source, const TheoreticalModel& theory);
/// The same from the distinct types presented (a run's MCAV table: its keys).
AntigenCoverage antigen_coverage(std::span<const std::uint64_t> presented_types,
                                 const TheoreticalModel& theory);

}  // namespace dcabot::analysis
