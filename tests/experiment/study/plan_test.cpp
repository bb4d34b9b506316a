// The planner: one simulation per world and run index, every other cell
// replayed on its stream, must give the very folders that separate run_one
// calls give; for the medians (pairing paired) and for a stream-level factor
// (dca.cells) under auto. independent simulates every run.
#include "plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/study/design.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) { return testing::temp_dir("plan", name); }

using testing::tree;

config::Config base(std::vector<std::string> extra) {
  std::vector<std::string> sets{"experiment.medians=[15, 60]", "experiment.runs_per_median=2",
                                "experiment.duration_s=15"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return config::load_config(kRoot / "experiments.yaml", sets);
}

PlanResult plan(const Design& design, const std::vector<Job>& todo, const fs::path& dir, int jobs,
                Workers workers = Workers::processes) {
  return run_plan(design, todo, dir, jobs, workers);
}

/// Every job of the design as a separate run_one into `dir`.
void run_separately(const Design& design, const fs::path& dir) {
  for (const Job& job : job_list(design)) {
    const Cell& cell = design.cells[job.cell];
    run_one(*design.models[cell.model], cell.config, job_key(design, job),
            dir / job_folder(design, job));
  }
}

void expect_same_trees(const fs::path& a, const fs::path& b, std::size_t files) {
  const auto ta = tree(a), tb = tree(b);
  EXPECT_EQ(ta.size(), files);
  ASSERT_EQ(ta.size(), tb.size());
  for (const auto& [name, bytes] : tb) EXPECT_EQ(ta.at(name), bytes) << name;
}

TEST(Plan, PairedMediansEqualSeparateRunsByteForByte) {
  const Design design = make_design(base({"sweep.pairing=paired"}));
  const fs::path planned = temp_dir("paired"), separate = temp_dir("paired_separate");
  const PlanResult result = plan(design, job_list(design), planned, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 2);
  EXPECT_EQ(result.replayed, 2);
  run_separately(design, separate);
  expect_same_trees(planned, separate, 4u * 9u);  // config, 6 CSVs, stream.bin, run.done per run
  const auto p = tree(planned);
  EXPECT_EQ(p.at("M015/run0/signals.csv"), p.at("M060/run0/signals.csv"));  // one path per run
  EXPECT_NE(p.at("M015/run0/signals.csv"), p.at("M015/run1/signals.csv"));
  EXPECT_NE(p.at("M015/run0/presentations.csv"), p.at("M060/run0/presentations.csv"));
  fs::remove_all(planned), fs::remove_all(separate);
}

TEST(Plan, AutoReplaysAStreamFactorAndEqualsSeparateRuns) {
  const Design design = make_design(
      base({"experiment.medians=[30]", "sweep.pairing=auto", "study.factors.dca.cells=[40, 100]"}));
  ASSERT_EQ(design.cells.size(), 2u);
  EXPECT_EQ(design.cells[0].folder.generic_string(), "M030/dca.cells=40");
  EXPECT_EQ(design.cells[0].world, design.cells[1].world);
  EXPECT_EQ(design.cells[0].config.experiment.seed, 2007u);  // one world: the base seed
  const fs::path planned = temp_dir("auto"), separate = temp_dir("auto_separate");
  const PlanResult result = plan(design, job_list(design), planned, 2, Workers::threads);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 2);
  EXPECT_EQ(result.replayed, 2);
  run_separately(design, separate);
  expect_same_trees(planned, separate, 4u * 9u);
  const auto p = tree(planned);
  EXPECT_EQ(p.at("M030/dca.cells=40/run1/signals.csv"),
            p.at("M030/dca.cells=100/run1/signals.csv"));
  EXPECT_NE(p.at("M030/dca.cells=40/run1/presentations.csv"),
            p.at("M030/dca.cells=100/run1/presentations.csv"));
  fs::remove_all(planned), fs::remove_all(separate);
}

// A fleet's sharing modes replay one simulation when the robots wander, and
// are simulated each when a coverage route steers by what was shared.
TEST(Plan, FleetSharingReplaysUnlessTheRouteFollowsIt) {
  const Design design = make_design(config::load_config(
      kRoot / "patrol.yaml",
      {"experiment.duration_s=2", "experiment.medians=[30]", "sweep.pairing=auto", "study.runs=1",
       "study.factors.patrol.sharing=[none, mcav]",
       "study.factors.patrol.route=[wander, coverage]"}));
  ASSERT_EQ(design.cells.size(), 4u);
  const fs::path planned = temp_dir("fleet_sharing");
  const PlanResult result = plan(design, job_list(design), planned, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 3);  // wander once; coverage with none and with mcav
  EXPECT_EQ(result.replayed, 1);   // wander with mcav
  const auto p = tree(planned);
  EXPECT_EQ(p.at("M030/patrol.sharing=none/patrol.route=wander/run0/robot1/signals.csv"),
            p.at("M030/patrol.sharing=mcav/patrol.route=wander/run0/robot1/signals.csv"));
  fs::remove_all(planned);
}

TEST(Plan, AWorldFactorGivesEachWorldItsOwnSeedAndSimulation) {
  const Design design =
      make_design(base({"experiment.medians=[30]", "experiment.runs_per_median=1",
                        "study.factors.sensors.encoders.scale_error_sigma=[0.001, 0.01]"}));
  ASSERT_EQ(design.cells.size(), 2u);
  EXPECT_NE(design.cells[0].world, design.cells[1].world);
  EXPECT_NE(design.cells[0].config.experiment.seed, design.cells[1].config.experiment.seed);
  const fs::path dir = temp_dir("world");
  const PlanResult result = plan(design, job_list(design), dir, 2);
  EXPECT_EQ(result.simulated, 2);
  EXPECT_EQ(result.replayed, 0);
  fs::remove_all(dir);
}

TEST(Plan, ASensorLevelFactorKeepsTheSeedsSoTheMethodsDriveTheSamePaths) {
  // The localisation never steers: dead reckoning and MCL run on the same
  // world and path (common random numbers), each simulated, and differ only
  // in the believed pose.
  const Design design = make_design(
      base({"experiment.medians=[30]", "experiment.runs_per_median=1", "sweep.pairing=auto",
            "study.factors.robot.localisation.method=[dead_reckoning, mcl]"}));
  ASSERT_EQ(design.cells.size(), 2u);
  EXPECT_NE(design.cells[0].world, design.cells[1].world);  // a stream replay cannot relocalise
  EXPECT_EQ(design.cells[0].config.experiment.seed, 2007u);
  EXPECT_EQ(design.cells[1].config.experiment.seed, 2007u);
  ASSERT_EQ(design.models.size(), 2u);  // the MCL cell's model holds the map
  EXPECT_EQ(design.models[design.cells[0].model]->localisation_map(), nullptr);
  EXPECT_NE(design.models[design.cells[1].model]->localisation_map(), nullptr);
  const fs::path dir = temp_dir("sensor_factor");
  const PlanResult result = plan(design, job_list(design), dir, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 2);
  const auto p = tree(dir);
  const std::string dr = "M030/robot.localisation.method=dead_reckoning/run0/";
  const std::string mcl = "M030/robot.localisation.method=mcl/run0/";
  auto true_pose = [](const std::string& trajectory) {  // t_s and the true x, y, heading
    std::string out;
    std::istringstream in(trajectory);
    for (std::string line; std::getline(in, line);) {
      std::size_t cut = 0;
      for (int comma = 0; comma < 4 && cut != std::string::npos; ++comma)
        cut = line.find(',', cut + (comma > 0));
      out += line.substr(0, cut) + "\n";
    }
    return out;
  };
  EXPECT_EQ(true_pose(p.at(dr + "trajectory.csv")), true_pose(p.at(mcl + "trajectory.csv")));
  EXPECT_NE(p.at(dr + "trajectory.csv"), p.at(mcl + "trajectory.csv"));  // the estimates differ
  fs::remove_all(dir);
}

TEST(Plan, AClassifierFactorLoadsEachKindsFilesAndEqualsSeparateRuns) {
  // The kinds share one model, which loads each kind's files (the fuzzy rule
  // base) once, and the replayed kinds equal runs of their own.
  const Design design =
      make_design(base({"experiment.medians=[30]", "experiment.runs_per_median=1",
                        "sweep.pairing=auto", "study.factors.classifier.kind=[dca, fuzzy]"}));
  ASSERT_EQ(design.cells.size(), 2u);
  EXPECT_EQ(design.cells[0].world, design.cells[1].world);
  EXPECT_EQ(design.cells[0].model, design.cells[1].model);
  ASSERT_EQ(design.models.size(), 1u);
  const classify::ClassifierModels* fuzzy =
      design.models[0]->classifier_models(design.cells[1].config);
  ASSERT_NE(fuzzy, nullptr);
  EXPECT_TRUE(fuzzy->fuzzy.has_value());
  EXPECT_FALSE(design.models[0]->classifier_models(design.cells[0].config)->fuzzy.has_value());
  const fs::path planned = temp_dir("kinds"), separate = temp_dir("kinds_separate");
  const PlanResult result = plan(design, job_list(design), planned, 2, Workers::threads);
  EXPECT_TRUE(result.failures.empty()) << result.failures.front().error;
  EXPECT_EQ(result.simulated, 1);
  EXPECT_EQ(result.replayed, 1);
  run_separately(design, separate);
  expect_same_trees(planned, separate, 2u * 9u);
  fs::remove_all(planned), fs::remove_all(separate);
}

TEST(Plan, IndependentSimulatesEveryRunWithItsOwnSeeds) {
  const Design design =
      make_design(base({"experiment.medians=[30]", "experiment.runs_per_median=1",
                        "sweep.pairing=independent", "study.factors.dca.cells=[40, 100]"}));
  EXPECT_NE(design.cells[0].config.experiment.seed, design.cells[1].config.experiment.seed);
  const fs::path dir = temp_dir("independent");
  const PlanResult result = plan(design, job_list(design), dir, 2);
  EXPECT_EQ(result.simulated, 2);
  EXPECT_EQ(result.replayed, 0);
  EXPECT_NE(read_file(dir / "M030/dca.cells=40/run0/signals.csv"),
            read_file(dir / "M030/dca.cells=100/run0/signals.csv"));
  fs::remove_all(dir);
}

TEST(Plan, ResumeReplaysACompleteFolderStreamWithoutSimulating) {
  const Design design = make_design(base({"sweep.pairing=paired"}));
  const fs::path dir = temp_dir("resume");
  plan(design, job_list(design), dir, 1);
  const auto before = tree(dir);
  fs::remove_all(dir / "M060/run1");
  fs::remove(dir / "M060/run0/run.done");  // interrupted before its last file
  const PlanResult result = plan(design, {{1, 0}, {1, 1}}, dir, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 0);
  EXPECT_EQ(result.replayed, 2);
  EXPECT_EQ(tree(dir), before);
  fs::remove_all(dir);
}

TEST(Plan, AFailedSimulationFailsItsReplaysAndSaysWhy) {
  const Design design = make_design(base({"sweep.pairing=paired"}));
  const fs::path dir = temp_dir("failed");
  fs::create_directories(dir);
  write_file_atomic(dir / "M015", "a file where run 0's simulation should go");
  const PlanResult result = plan(design, job_list(design), dir, 2, Workers::threads);
  ASSERT_EQ(result.failures.size(), 4u);
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomic(dir / "M015", "a file where run 0's simulation should go");
  EXPECT_EQ(plan(design, job_list(design), dir, 2).failures.size(), 4u);  // processes alike
  // M015/run0 and M015/run1 simulate (and fail); M060/run0 and run1 cannot replay.
  ASSERT_EQ(result.failures.size(), 4u);
  for (const auto& f : result.failures)
    if (f.key.median == 60) {
      EXPECT_TRUE(fs::is_regular_file(dir / f.folder / "error.txt"));
      EXPECT_NE(f.error.find("was not simulated"), std::string::npos) << f.error;
    }
  fs::remove_all(dir);
}

TEST(PlanModel, ABadTrainingImageFailsBeforeAnyFolder) {
  auto c = config::load_config(kRoot / "experiments.yaml");
  c.robot.vision.training_image = "/nonexistent/training.png";
  EXPECT_THROW(make_design(c), InputError);
}

}  // namespace
}  // namespace dcabot::experiment
