// run.done as one schema struct (run_done_file.hpp): a run.done written by
// today's dcabot, copied here as text, reads to hand-checked values and is
// written back byte for byte; the reader reads back what the writer writes;
// and each kind of damage is refused naming run.done:line:column and the key.
#include "dcabot/record/run_done_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "dcabot/common/error.hpp"

namespace dcabot::experiment {
namespace {

// build/cli/dcabot run experiments.yaml --median 30 --run 0 --set experiment.duration_s=60
const std::string kComment =
    "# a complete run: every other file in this folder was written before this one, and is\n"
    "# listed under files: with its size and FNV-1a 64 (dcabot checks them before trusting it)\n";
const std::string kBody =
    "cycles: 600\n"
    "presentations: 14115\n"
    "antigen_types: 74\n"
    "collisions: 0\n"
    "ground_truth: true\n"
    "final_fp_rate: 0.171429\n"
    "final_fn_rate: 0.000000\n"
    "seeds: {world: 6424521521763162507, behaviour: 9435049544169420723, dca: "
    "16102154336498495911}\n"
    "coverage_area: {visited_cells: 4574, free_cells: 9936, cell_m: 0.03, fraction: 0.460346}\n"
    "coverage_types: {presented: 74, outside: 0, model: 1200, anomalous_presented: 4, anomalous: "
    "84}\n"
    "files:\n"
    "  config.yaml: {bytes: 4833, fnv1a64: 64043b6615dc4bd2}\n"
    "  signals.csv: {bytes: 46477, fnv1a64: 36e307a1afdf5862}\n"
    "  trajectory.csv: {bytes: 71429, fnv1a64: f91f031acdb1dd68}\n"
    "  presentations.csv: {bytes: 507813, fnv1a64: fe71a053e7ab2699}\n"
    "  mcav.csv: {bytes: 5462, fnv1a64: 43c079ed4b21b7e3}\n"
    "  stream.bin: {bytes: 78845, fnv1a64: dd29d11f688d0955}\n"
    "  fpfn.csv: {bytes: 2578, fnv1a64: 4df647253dd1ed52}\n"
    "  fpfn_truepose.csv: {bytes: 2579, fnv1a64: 9a53fb81991b5f7a}\n";

// A real robot's partial replay with MCL, in today's layout (the lines
// mark_run writes for such a run, as the p3dx e2e tests see them).
const std::string kRobotPartial =
    "partial: true\n"
    "planned_cycles: 1200\n"
    "recorded_s: 0.700\n"
    "cycles: 7\n"
    "presentations: 0\n"
    "antigen_types: 0\n"
    "collisions: 0\n"
    "ground_truth: false\n"
    "final_fp_rate: undefined\n"
    "final_fn_rate: undefined\n"
    "seeds: {world: 0, behaviour: 18446744073709551615, dca: 1}\n"
    "coverage_area: none  # no true pose (a real robot): its path is only dead-reckoned, so the "
    "floor it covered is not known\n"
    "coverage_types: {presented: 0, outside: 0, model: 1200, anomalous_presented: 0, anomalous: "
    "84}\n"
    "seed_localisation: 345124367526670605\n"
    "localisation_method: mcl\n"
    "localisation: {position_rmse_m: 0.00889, position_max_m: 0.01408, heading_rmse_deg: 0.165, "
    "final_position_error_m: 0.00821, final_heading_error_deg: -0.281}\n"
    "dead_reckoning: {position_rmse_m: 0.01152, position_max_m: 0.01596, heading_rmse_deg: 0.601, "
    "final_position_error_m: 0.01554, final_heading_error_deg: -0.475}\n"
    "robot_model: p3dx-sh\n"
    "robot_model_from: SYNC2\n"
    "files:\n"
    "  config.yaml: {bytes: 0, fnv1a64: cbf29ce484222325}\n";

std::string refusal(const std::string& text) {
  try {
    parse_run_done(text, "r/run.done");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

/// kComment + kBody with the first `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kComment + kBody;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(RunDoneFile, TodaysRunDoneReadsToItsValues) {
  const RunDone d = parse_run_done(kComment + kBody, "run.done");
  EXPECT_FALSE(d.partial);
  EXPECT_EQ(d.cycles, 600U);
  EXPECT_EQ(d.presentations, 14115U);
  EXPECT_EQ(d.antigen_types, 74U);
  EXPECT_EQ(d.collisions, 0);
  EXPECT_TRUE(d.ground_truth);
  EXPECT_EQ(d.final_fp_rate, 0.171429);
  EXPECT_EQ(d.final_fn_rate, 0.0);
  EXPECT_EQ(d.seeds.world, 6424521521763162507ULL);
  EXPECT_EQ(d.seeds.behaviour, 9435049544169420723ULL);
  EXPECT_EQ(d.seeds.dca, 16102154336498495911ULL);
  ASSERT_TRUE(d.coverage && d.coverage->area);
  EXPECT_EQ(*d.coverage->area, (DoneArea{4574, 9936, 0.03, 0.460346}));
  EXPECT_EQ(d.coverage->types, (DoneTypes{74, 0, 1200, 4, 84}));
  EXPECT_FALSE(d.localisation);
  EXPECT_FALSE(d.device);
  ASSERT_EQ(d.files.size(), 8U);
  EXPECT_EQ(d.files[0].first, "config.yaml");
  EXPECT_EQ(d.files[0].second, (FileDigest{4833, 0x64043b6615dc4bd2ULL}));
  EXPECT_EQ(d.files[3].first, "presentations.csv");
  EXPECT_EQ(d.files[3].second.bytes, 507813U);
  EXPECT_EQ(d.files[7].first, "fpfn_truepose.csv");
  EXPECT_EQ(d.files[7].second, (FileDigest{2579, 0x9a53fb81991b5f7aULL}));
  // Written again: the same bytes (the comment is mark_run's, not the struct's).
  EXPECT_EQ(run_done_text(d), kBody);
}

TEST(RunDoneFile, ARealRobotsPartialMclRunReadsToItsValues) {
  const RunDone d = parse_run_done("# a PARTIAL run\n" + kRobotPartial, "run.partial");
  ASSERT_TRUE(d.partial);
  EXPECT_EQ(d.partial->planned_cycles, 1200U);
  EXPECT_EQ(d.partial->recorded_s, 0.7);
  EXPECT_FALSE(d.ground_truth);
  EXPECT_FALSE(d.final_fp_rate);
  EXPECT_FALSE(d.final_fn_rate);
  EXPECT_EQ(d.seeds.behaviour, 18446744073709551615ULL);
  ASSERT_TRUE(d.coverage);
  EXPECT_FALSE(d.coverage->area);
  EXPECT_EQ(d.coverage->types.model, 1200U);
  ASSERT_TRUE(d.localisation);
  EXPECT_EQ(d.localisation->seed, 345124367526670605ULL);
  EXPECT_EQ(d.localisation->errors.method, "mcl");
  EXPECT_EQ(d.localisation->errors.estimate,
            (DonePoseErrors{0.00889, 0.01408, 0.165, 0.00821, -0.281}));
  EXPECT_EQ(d.localisation->errors.dead_reckoning.final_heading_error_deg, -0.475);
  ASSERT_TRUE(d.device);
  EXPECT_EQ(*d.device, (DoneDevice{"p3dx-sh", "SYNC2"}));
  ASSERT_EQ(d.files.size(), 1U);
  EXPECT_EQ(d.files[0].second.fnv1a64, 0xcbf29ce484222325ULL);  // FNV-1a 64 of no bytes
  EXPECT_EQ(run_done_text(d), kRobotPartial);
}

// A fleet run's (fleet_run.hpp): the fleet and radio lines, robot folders in the manifest.
const std::string kFleet =
    "cycles: 100\n"
    "presentations: 812\n"
    "antigen_types: 40\n"
    "collisions: 1\n"
    "ground_truth: true\n"
    "final_fp_rate: 0.125000\n"
    "final_fn_rate: undefined\n"
    "seeds: {world: 1, behaviour: 2, dca: 3}\n"
    "fleet: {robots: 2, sharing: mcav, route: wander}\n"
    "radio: {sent: 20, lost: 3, out_of_range: 4, delivered: 12, bytes: 4321}\n"
    "anomalous_90_s: 7.000\n"
    "files:\n"
    "  config.yaml: {bytes: 0, fnv1a64: cbf29ce484222325}\n"
    "  robot1/fpfn.csv: {bytes: 0, fnv1a64: cbf29ce484222325}\n";

TEST(RunDoneFile, AFleetRunReadsToItsValues) {
  const RunDone d = parse_run_done(kFleet, "run.done");
  ASSERT_TRUE(d.fleet);
  EXPECT_EQ(d.fleet->head, (DoneFleetHead{2, "mcav", "wander"}));
  EXPECT_EQ(d.fleet->radio, (DoneRadio{20, 3, 4, 12, 4321}));
  EXPECT_EQ(d.fleet->anomalous_90_s, 7.0);
  EXPECT_FALSE(d.coverage);
  ASSERT_EQ(d.files.size(), 2U);
  EXPECT_EQ(d.files[1].first, "robot1/fpfn.csv");
  EXPECT_EQ(run_done_text(d), kFleet);
  std::string more = kFleet;
  more.replace(more.find("delivered: 12"), 13, "delivered: 14");
  EXPECT_EQ(refusal(more), "r/run.done:10:8: radio: more messages ended than sent");
  std::string deep = kFleet;
  deep.replace(deep.find("robot1/fpfn"), 11, "robotx/fpfn");
  EXPECT_EQ(refusal(deep),
            "r/run.done:14:3: files: 'robotx/fpfn.csv': not a file of this folder (a plain name: "
            "no '/', not . or ..; or robotN/NAME)");
}

TEST(RunDoneFile, ReadsBackWhatItWrites) {
  RunDone d;
  d.partial = DonePartial{true, 18446744073709551615ULL, 12345.125};
  d.cycles = 1;
  d.presentations = 2;
  d.antigen_types = 3;
  d.collisions = 2147483647;
  d.final_fp_rate = 1.0;
  d.final_fn_rate = 0.333333;
  d.seeds = {1, 2, 18446744073709551615ULL};
  d.coverage = DoneCoverage{DoneArea{1, 3, 0.025, 0.333333}, {5, 1, 7, 2, 3}};
  d.localisation = DoneLocalisation{7, {"mcl", {1, 2, 3, 4, 180}, {0, 0, 0, 0, -179.5}}};
  d.device = DoneDevice{"p3dx", "p3dx.model"};
  d.files = {{"a.csv", {0, 0}}, {"b.bin", {1, 0xffffffffffffffffULL}}};
  const std::string text = run_done_text(d);
  EXPECT_NE(text.find("  a.csv: {bytes: 0, fnv1a64: 0000000000000000}\n"), std::string::npos);
  EXPECT_EQ(parse_run_done(text, "x"), d);
  d.partial.reset();
  d.coverage.reset();  // an older dcabot's run.done: no coverage lines
  d.localisation.reset();
  d.device.reset();
  d.final_fp_rate.reset();
  EXPECT_EQ(parse_run_done(run_done_text(d), "x"), d);
  EXPECT_EQ(run_done_text(d).find("coverage"), std::string::npos);
}

TEST(RunDoneFile, EachDamageIsRefusedAtItsLineAndColumn) {
  EXPECT_EQ(refusal(kComment + kBody), "(accepted)");
  EXPECT_EQ(refusal(""), "r/run.done: no manifest (empty, or written by an older dcabot)");
  EXPECT_EQ(refusal(edited("files:\n", "nothing:\n")),
            "r/run.done: no manifest (empty, or written by an older dcabot)");
  EXPECT_EQ(refusal(edited("collisions: 0", "collisions 0")),
            "r/run.done:6:1: expected 'key: value', got 'collisions 0'");
  EXPECT_EQ(refusal(edited("antigen_types: 74\n", "")), "r/run.done:12:1: antigen_types: missing");
  EXPECT_EQ(refusal(edited("cycles: 600", "cycles: 6x0")),
            "r/run.done:3:9: cycles: expected an integer, got '6x0'");
  EXPECT_EQ(refusal(edited("collisions: 0", "collisions: -1")),
            "r/run.done:6:13: collisions: expected an integer in 0..2147483647, got -1");
  EXPECT_EQ(refusal(edited("final_fp_rate: 0.171429", "final_fp_rate: 1.5")),
            "r/run.done:8:16: final_fp_rate: expected a number in 0..1, got 1.5");
  EXPECT_EQ(refusal(edited("ground_truth: true", "ground_truth: yes")),
            "r/run.done:7:15: ground_truth: expected true or false, got 'yes'");
  EXPECT_EQ(refusal(edited("cycles: 600\n", "cycles: 600\ncolour: red\n")),
            "r/run.done:4:1: colour: unknown key");
  EXPECT_EQ(refusal(edited("cycles: 600\n", "cycles: 600\ncycles: 600\n")),
            "r/run.done:4:1: cycles: given twice");
  EXPECT_EQ(refusal(edited("dca: 16102154336498495911}", "dca: 16102154336498495911, x: 1}")),
            "r/run.done:10:96: seeds.x: unknown key");
  EXPECT_EQ(refusal(edited("dca: 16102154336498495911", "dca: 18446744073709551616")),
            "r/run.done:10:74: seeds.dca: expected an integer, got '18446744073709551616'");
  EXPECT_EQ(refusal(edited("coverage_area: {visited_cells: 4574, free_cells: 9936, cell_m: "
                           "0.03, fraction: 0.460346}",
                           "coverage_area: lots")),
            "r/run.done:11:16: coverage_area: expected {key: value, ...} or none");
  EXPECT_EQ(refusal(edited("cell_m: 0.03", "cell_m: 0")),
            "r/run.done:11:64: coverage_area.cell_m: expected a number above 0 m, got 0");
  EXPECT_EQ(refusal(edited("  config.yaml:", "  a/b:")),
            "r/run.done:14:3: files: 'a/b': not a file of this folder (a plain name: no '/', not "
            ". or ..; or robotN/NAME)");
  EXPECT_EQ(refusal(edited("  config.yaml:", "  ..:")),
            "r/run.done:14:3: files: '..': not a file of this folder (a plain name: no '/', not "
            ". or ..; or robotN/NAME)");
  EXPECT_EQ(refusal(edited("fnv1a64: 64043b6615dc4bd2", "fnv1a64: 64043b6615dc4bdz")),
            "r/run.done:14:39: files: config.yaml: fnv1a64: expected a hexadecimal integer, got "
            "'64043b6615dc4bdz'");
  EXPECT_EQ(refusal(edited("  config.yaml: {bytes: 4833, ", "  config.yaml: {")),
            "r/run.done:14:16: files: config.yaml: bytes: missing");
  EXPECT_EQ(refusal(edited("  stream.bin:", "  config.yaml:")),
            "r/run.done:19:3: config.yaml: given twice");
  EXPECT_EQ(refusal(edited("  config.yaml: {bytes: 4833, fnv1a64: 64043b6615dc4bd2}",
                           "  config.yaml 4833")),
            "r/run.done:14:3: expected 'key: value', got 'config.yaml 4833'");
  EXPECT_EQ(refusal(edited("cycles: 600\n", "  cycles: 600\n")),
            "r/run.done:3:1: an indented line, but no 'key:' line above it opens a mapping");
  EXPECT_EQ(refusal(edited("cycles: 600\n",
                           "partial: false\nplanned_cycles: 1\nrecorded_s: 0\n"
                           "cycles: 600\n")),
            "r/run.done:3:10: partial: is never false: a complete run has no partial key");
  EXPECT_EQ(refusal(edited("cycles: 600\n", "planned_cycles: 1\ncycles: 600\n")),
            "r/run.done:14:1: partial: missing (it has planned_cycles)");
}

}  // namespace
}  // namespace dcabot::experiment
