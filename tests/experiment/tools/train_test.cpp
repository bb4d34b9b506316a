// dcabot train's pieces: training seeds never meet an evaluation run's, each
// cycle is labelled by the theoretical class of its TRUE pose's antigen, and
// a network is refused on a run whose world it was trained on.
#include "dcabot/tools/train.hpp"

#include <gtest/gtest.h>

#include <set>

#include "../folders.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "dcabot/stream/cycle_stream.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

TEST(TrainingSeeds, DisjointFromEveryEvaluationSeed) {
  config::Config c = config::load_config(kRoot / "experiments.yaml");
  for (const std::uint64_t base : {std::uint64_t{2007}, std::uint64_t{0}, std::uint64_t{12345}}) {
    c.experiment.seed = base;
    std::set<std::uint64_t> training;
    for (int i = 0; i < 200; ++i) {
      const RunSeeds s = training_seeds(c, i);
      training.insert({s.world, s.behaviour, s.dca});
    }
    ASSERT_EQ(training.size(), 600U);  // no two training seeds alike either
    // Every run a sweep, a paired sweep, a replay or a comparison can make:
    // any integer median up to 1000 with run indices up to 200, both pairings.
    for (const config::Pairing pairing : {config::Pairing::independent, config::Pairing::paired}) {
      c.sweep.pairing = pairing;
      for (int median = 1; median <= 1000; median += (median < 300 ? 1 : 7))
        for (int run = 0; run < 200; run += (median % 15 == 0 ? 1 : 13)) {
          const RunSeeds e = run_seeds(c, {median, run});
          for (const std::uint64_t seed : {e.world, e.behaviour, e.dca})
            ASSERT_FALSE(training.contains(seed)) << "median " << median << " run " << run;
        }
    }
  }
}

TEST(TrainingSet, CyclesAreLabelledByTheTruePosesAntigen) {
  const config::Config c =
      config::load_config(kRoot / "experiments.yaml", {"robot.vision.pamp_scale=0.02"});
  const auto anomalous_id = robot::antigen_id(c.robot.antigen, 0.75, 1.95, 10);
  const auto normal_id = robot::antigen_id(c.robot.antigen, 2.25, 0.45, 100);
  analysis::TheoreticalModel theory;
  theory.entries = {{.antigen = std::min(anomalous_id, normal_id), .anomalous = 0},
                    {.antigen = std::max(anomalous_id, normal_id), .anomalous = 0}};
  for (auto& e : theory.entries) e.anomalous = e.antigen == anomalous_id ? 1 : 0;
  CycleStream s;
  s.header.source = "sim";
  s.header.scenario = "test";
  s.header.ground_truth = true;
  // The dead-reckoned pose is always in the anomalous square; only the true pose labels.
  for (int k = 0; k < 6; ++k) {
    StreamRecord r{.t_s = 0.1 * (k + 1), .danger = 10, .safe = 20, .area_px = 1000.0 * k};
    r.dr_x_m = 0.75, r.dr_y_m = 1.95, r.dr_heading_deg = 10;
    const bool in_anomalous = k % 2 == 0;
    r.true_x_m = in_anomalous ? 0.75 : 2.25;
    r.true_y_m = in_anomalous ? 1.95 : 0.45;
    r.true_heading_deg = in_anomalous ? 10 : 100;
    r.true_x_m += k == 4 ? 3.0 : 0.0;  // a type the model lacks: normal
    r.antigen = anomalous_id;
    r.copies = 2;
    s.records.push_back(r);
  }
  const fs::path file = testing::temp_dir("train", "stream.bin");
  write_cycle_stream(file, s);
  classify::TrainingSet set;
  set.history = 1;
  add_training_stream(file, c, theory, set);
  EXPECT_EQ(set.labels, (std::vector<int>{1, 0, 1, 0, 0, 0}));
  ASSERT_EQ(set.rows.size(), 6U * 6U);
  // Row 2: PAMP = 2000 px x 0.02 = 40 -> 0.4, then the previous cycle's (20 -> 0.2).
  EXPECT_FLOAT_EQ(set.rows[12], 0.4F);
  EXPECT_FLOAT_EQ(set.rows[13], 0.1F);
  EXPECT_FLOAT_EQ(set.rows[14], 0.2F);
  EXPECT_FLOAT_EQ(set.rows[15], 0.2F);
  // A real robot's stream has no true pose to label from.
  s.header.ground_truth = false;
  write_cycle_stream(file, s);
  EXPECT_THROW(add_training_stream(file, c, theory, set), InputError);
  fs::remove(file);
}

TEST(TrainingSet, ANetworkIsRefusedOnTheWorldItWasTrainedOn) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  classify::TrainingSet set;
  for (int i = 0; i < 40; ++i) {
    set.rows.insert(set.rows.end(), {i % 2 ? 0.9F : 0.0F, 0.5F, 0.0F});
    set.labels.push_back(i % 2);
  }
  set.run_seeds = {training_seeds(c, 0).world, training_seeds(c, 1).world};
  const classify::MlpModel model = classify::MlpModel::train(set, {});
  EXPECT_NO_THROW(check_not_trained_on(c, &model, run_seeds(c, {30, 0})));
  EXPECT_THROW(check_not_trained_on(c, &model, training_seeds(c, 1)), InputError);
  EXPECT_NO_THROW(check_not_trained_on(c, nullptr, training_seeds(c, 1)));
}

}  // namespace
}  // namespace dcabot::experiment
