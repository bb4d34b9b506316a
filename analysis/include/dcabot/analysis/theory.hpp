#pragma once
// The theoretical model (the paper's 4.3 "simple program ... theoretical
// MCAVs"): for every antigen type (grid square x heading segment) of the arena,
// the fraction of poses sampled in it from which an anomalous object is the
// nearest thing inside the field ahead, within range, in line of sight.
//
// Assumptions (2D): heights are ignored and the sensor origin is the robot
// centre. Positions are sampled at cell centres of a truth_grid_mm grid in the
// square, headings at the centres of truth_heading_step_deg steps in the
// segment. A position outside the arena bounds or inside an obstacle (within
// clearance_m of it) is not a pose the robot can take and is skipped; a square
// with no valid position has no row, and so counts as normal in FP/FN.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dcabot/analysis/geometry.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::analysis {

struct TheoryOptions {
  double ray_step_deg{0.5};  ///< angular step of the rays across the field (at most)
  double clearance_m{0.0};   ///< skip positions this close to a shape (0: only inside it)
};

struct TheoreticalEntry {
  std::uint64_t antigen{0};  ///< robot::encode_antigen id
  int square_x{0};
  int square_y{0};
  int segment{0};
  double mcav{0};    ///< theoretical MCAV: anomalous poses / poses, 0..1
  int anomalous{0};  ///< 1 when mcav > mcav_threshold
  int poses{0};      ///< poses sampled (valid positions x headings)
};

/// Sorted by antigen id.
struct TheoreticalModel {
  std::vector<TheoreticalEntry> entries;
  /// The entry of an antigen type, or nullptr when it is not in the model.
  const TheoreticalEntry* find(std::uint64_t antigen) const;
};

/// The 12 (360 / segment_deg) entries of one square; empty when it has no valid position.
std::vector<TheoreticalEntry> theory_for_square(const World2d& world, int square_x, int square_y,
                                                const config::AntigenSpec& antigen,
                                                const config::AnalysisSpec& analysis,
                                                const TheoryOptions& options = {});

/// Every square overlapping the arena bounds.
TheoreticalModel compute_theory(const config::ScenarioSpec& scenario,
                                const config::AntigenSpec& antigen,
                                const config::AnalysisSpec& analysis,
                                const TheoryOptions& options = {});

/// `antigen,square_x,square_y,segment,mcav,class`, one row per entry, sorted.
std::string theory_csv(const TheoreticalModel& table);
TheoreticalModel parse_theory_csv(std::string_view text, const std::string& name);
TheoreticalModel read_theory_csv(const std::filesystem::path& file);

}  // namespace dcabot::analysis
