#pragma once
// run.done (and run.partial) as one schema struct: its visit() is the file's
// layout, written and read by the mapping archives (common/schema_mapping.hpp):
//   # a complete run: ...                     (comment lines, not read)
//   cycles: 600
//   presentations: 14115
//   antigen_types: 74
//   collisions: 0
//   ground_truth: true
//   final_fp_rate: 0.171429                   (or undefined)
//   final_fn_rate: 0.000000
//   seeds: {world: 6424521521763162507, behaviour: 9435049544169420723, dca: 16102154336498495911}
//   coverage_area: {visited_cells: 4574, free_cells: 9936, cell_m: 0.03, fraction: 0.460346}
//   coverage_types: {presented: 74, outside: 0, model: 1200, anomalous_presented: 4, anomalous: 84}
//   files:
//     config.yaml: {bytes: 4833, fnv1a64: 64043b6615dc4bd2}
//     ...
// run.partial begins with `partial: true`, planned_cycles and recorded_s; an
// MCL run adds seed_localisation, localisation_method and both pose errors
// after the coverage, a real robot robot_model and robot_model_from. A
// run.done of an older dcabot has no coverage lines.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "dcabot/common/schema_mapping.hpp"

namespace dcabot::experiment {

/// Why `name` cannot be a file of the run's folder (a plain name), or "".
std::string manifest_name_problem(const std::string& name);
/// visited_cells / free_cells, none when nothing is free.
std::optional<double> area_fraction(std::uint64_t visited_cells, std::uint64_t free_cells);

/// `partial: true` and how much of the run was recorded (run.partial only).
struct DonePartial {
  bool partial{true};
  std::uint64_t planned_cycles{0};
  double recorded_s{0};
  bool operator==(const DonePartial&) const = default;
};

template <class A>
void visit(A& a, DonePartial& p) {
  a(p.partial, "partial", {});
  a(p.planned_cycles, "planned_cycles", {});
  a(p.recorded_s, "recorded_s", {.unit = "s", .range = {0, schema::kUnbounded}, .decimals = 3});
  a.check(p.partial, "partial", "is never false: a complete run has no partial key");
}

struct DoneSeeds {
  std::uint64_t world{0};
  std::uint64_t behaviour{0};
  std::uint64_t dca{0};
  bool operator==(const DoneSeeds&) const = default;
};

template <class A>
void visit(A& a, DoneSeeds& s) {
  a(s.world, "world", {});
  a(s.behaviour, "behaviour", {});
  a(s.dca, "dca", {});
}

struct DoneArea {
  std::uint64_t visited_cells{0};
  std::uint64_t free_cells{0};
  double cell_m{0};
  std::optional<double> fraction;  ///< visited_cells / free_cells
  bool operator==(const DoneArea&) const = default;
};

template <class A>
void visit(A& a, DoneArea& c) {
  a(c.visited_cells, "visited_cells", {});
  a(c.free_cells, "free_cells", {});
  a(c.cell_m, "cell_m", {.unit = "m", .range = {0, schema::kUnbounded, true}});
  a(c.fraction, "fraction", {.range = {0, schema::kUnbounded}, .decimals = 6});
  a.check(c.visited_cells <= c.free_cells, "", "more cells visited than free");
  const std::optional<double> f = area_fraction(c.visited_cells, c.free_cells);
  const auto text = [](const std::optional<double>& v) {
    return v ? format_fixed(*v, 6) : std::string("undefined");
  };
  const bool same = text(c.fraction) == text(f);
  a.check(same, "fraction",
          same ? "" : text(c.fraction) + " is not visited_cells / free_cells (" + text(f) + ")");
}

struct DoneTypes {
  std::uint64_t presented{0};
  std::uint64_t outside{0};
  std::uint64_t model{0};
  std::uint64_t anomalous_presented{0};
  std::uint64_t anomalous{0};
  bool operator==(const DoneTypes&) const = default;
};

template <class A>
void visit(A& a, DoneTypes& t) {
  a(t.presented, "presented", {});
  a(t.outside, "outside", {});
  a(t.model, "model", {});
  a(t.anomalous_presented, "anomalous_presented", {});
  a(t.anomalous, "anomalous", {});
  a.check(t.presented <= t.model && t.anomalous <= t.model &&
              t.anomalous_presented <= t.anomalous && t.anomalous_presented <= t.presented,
          "", "a count exceeds the one it is part of");
}

/// The two coverage lines (run_coverage.hpp); the area only with a true pose.
struct DoneCoverage {
  std::optional<DoneArea> area;
  DoneTypes types;
  bool operator==(const DoneCoverage&) const = default;
};

template <class A>
void visit(A& a, DoneCoverage& c) {
  a(c.area, "coverage_area",
    {.flow = true,
     .note = "no true pose (a real robot): its path is only dead-reckoned, so the floor it "
             "covered is not known"});
  a(c.types, "coverage_types", {.flow = true});
}

struct DonePoseErrors {
  double position_rmse_m{0};
  double position_max_m{0};
  double heading_rmse_deg{0};
  double final_position_error_m{0};
  double final_heading_error_deg{0};
  bool operator==(const DonePoseErrors&) const = default;
};

template <class A>
void visit(A& a, DonePoseErrors& e) {
  const schema::Range positive{0, schema::kUnbounded};
  a(e.position_rmse_m, "position_rmse_m", {.unit = "m", .range = positive, .decimals = 5});
  a(e.position_max_m, "position_max_m", {.unit = "m", .range = positive, .decimals = 5});
  a(e.heading_rmse_deg, "heading_rmse_deg", {.unit = "deg", .range = positive, .decimals = 3});
  a(e.final_position_error_m, "final_position_error_m",
    {.unit = "m", .range = positive, .decimals = 5});
  a(e.final_heading_error_deg, "final_heading_error_deg",
    {.unit = "deg", .range = {-180, 180}, .decimals = 3});
}

/// A localisation run's method and errors (localisation_log.hpp).
struct DoneLocalisationErrors {
  std::string method;
  DonePoseErrors estimate;
  DonePoseErrors dead_reckoning;
  bool operator==(const DoneLocalisationErrors&) const = default;
};

template <class A>
void visit(A& a, DoneLocalisationErrors& l) {
  a(l.method, "localisation_method", {});
  a(l.estimate, "localisation", {.flow = true});
  a(l.dead_reckoning, "dead_reckoning", {.flow = true});
}

struct DoneLocalisation {
  std::uint64_t seed{0};
  DoneLocalisationErrors errors;
  bool operator==(const DoneLocalisation&) const = default;
};

template <class A>
void visit(A& a, DoneLocalisation& l) {
  a(l.seed, "seed_localisation", {});
  a(l.errors, "errors", {});  // flattened: its keys are run.done's
}

/// A real robot's model, and where it came from (SYNC2 or p3dx.model).
struct DoneDevice {
  std::string robot_model;
  std::string robot_model_from;
  bool operator==(const DoneDevice&) const = default;
};

template <class A>
void visit(A& a, DoneDevice& d) {
  a(d.robot_model, "robot_model", {});
  a(d.robot_model_from, "robot_model_from", {});
  a.check(d.robot_model_from == "SYNC2" || d.robot_model_from == "p3dx.model", "robot_model_from",
          "expected SYNC2 or p3dx.model");
}

/// The radio's messages (patrol.sharing), per recipient: sent = lost +
/// out_of_range + delivered (+ in flight when the run ended).
struct DoneRadio {
  std::uint64_t sent{0};
  std::uint64_t lost{0};
  std::uint64_t out_of_range{0};
  std::uint64_t delivered{0};
  std::uint64_t bytes{0};
  bool operator==(const DoneRadio&) const = default;
};

template <class A>
void visit(A& a, DoneRadio& r) {
  a(r.sent, "sent", {});
  a(r.lost, "lost", {});
  a(r.out_of_range, "out_of_range", {});
  a(r.delivered, "delivered", {});
  a(r.bytes, "bytes", {});
  a.check(r.lost + r.out_of_range + r.delivered <= r.sent, "", "more messages ended than sent");
}

/// The fleet line: how many robots, how they shared and chose their way.
struct DoneFleetHead {
  std::uint64_t robots{0};
  std::string sharing;
  std::string route;
  bool operator==(const DoneFleetHead&) const = default;
};

template <class A>
void visit(A& a, DoneFleetHead& f) {
  a(f.robots, "robots", {});
  a(f.sharing, "sharing", {});
  a(f.route, "route", {});
  a.check(f.robots >= 1 && f.robots <= 64, "robots", "expected 1 to 64 robots");
}

/// A fleet run's (run/fleet_run.hpp): its robots' folders robot0/ ... are in the manifest.
struct DoneFleet {
  DoneFleetHead head;
  DoneRadio radio;
  /// When 90% of the model's anomalous types had been presented by some robot.
  std::optional<double> anomalous_90_s;
  bool operator==(const DoneFleet&) const = default;
};

template <class A>
void visit(A& a, DoneFleet& f) {
  a(f.head, "fleet", {.flow = true});
  a(f.radio, "radio", {.flow = true});
  a(f.anomalous_90_s, "anomalous_90_s",
    {.unit = "s", .range = {0, schema::kUnbounded}, .decimals = 3});
}

struct FileDigest {
  std::uint64_t bytes{0};
  std::uint64_t fnv1a64{0};
  bool operator==(const FileDigest&) const = default;
};

template <class A>
void visit(A& a, FileDigest& d) {
  a(d.bytes, "bytes", {});
  a(d.fnv1a64, "fnv1a64", {.hex = true});
}

/// The whole file but its comment lines.
struct RunDone {
  std::optional<DonePartial> partial;  ///< run.partial's first lines
  std::uint64_t cycles{0};
  std::uint64_t presentations{0};
  std::uint64_t antigen_types{0};
  int collisions{0};
  bool ground_truth{false};
  std::optional<double> final_fp_rate;  ///< undefined when FP + TN = 0
  std::optional<double> final_fn_rate;  ///< undefined when FN + TP = 0
  DoneSeeds seeds;
  std::optional<DoneCoverage> coverage;  ///< none: an older dcabot's run.done
  std::optional<DoneLocalisation>
      localisation;                   ///< robot.localisation.method other than dead reckoning
  std::optional<DoneDevice> device;   ///< a real robot
  std::optional<DoneFleet> fleet;     ///< several robots
  schema::Entries<FileDigest> files;  ///< every other file of the run, in writing order
  bool operator==(const RunDone&) const = default;
};

template <class A>
void visit(A& a, RunDone& d) {
  a(d.partial, "partial", {.if_set = true});
  a(d.cycles, "cycles", {});
  a(d.presentations, "presentations", {});
  a(d.antigen_types, "antigen_types", {});
  a(d.collisions, "collisions", {.range = {0, 2147483647}});
  a(d.ground_truth, "ground_truth", {});
  a(d.final_fp_rate, "final_fp_rate", {.range = {0, 1}, .decimals = 6});
  a(d.final_fn_rate, "final_fn_rate", {.range = {0, 1}, .decimals = 6});
  a(d.seeds, "seeds", {.flow = true});
  a(d.coverage, "coverage", {.if_set = true});
  a(d.localisation, "localisation", {.if_set = true});
  a(d.device, "device", {.if_set = true});
  a(d.fleet, "fleet", {.if_set = true});
  a.entries(d.files, "files", {}, manifest_name_problem);
}

/// A run.done without `files:` (empty, or an older dcabot's): a damaged run, not a malformed file.
class NoManifest : public InputError {
 public:
  using InputError::InputError;
};

/// The file's text after its comment lines.
std::string run_done_text(const RunDone& done);
/// Reads run.done's (or run.partial's) text; InputError `name:line:column: key: reason`
/// for anything else, NoManifest `name: no manifest ...` for a text without files.
RunDone parse_run_done(std::string_view text, const std::string& name);
/// parse_run_done of `file`, named by its path.
RunDone read_run_done(const std::filesystem::path& file);

}  // namespace dcabot::experiment
