// dcabot train --normal end to end on short runs: the model of normal,
// trained on the unchanged pen, gives a low PAMP there and a higher one with
// a box added ahead of the robot; its runs leave the scenario's events out;
// a run on a training world is refused; robot.pamp at its defaults changes
// no hash, and is sensors-level.
#include "dcabot/tools/train_normal.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "../folders.hpp"
#include "dcabot/classify/make.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/run/device.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/run/run_loop.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/tools/train.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

/// The mean PAMP of the first `seconds` of an evaluation run (median 30, run 0).
double mean_pamp(const config::Config& c, const classify::ClassifierModels& models,
                 double seconds) {
  const RunSeeds seeds = run_seeds(c, {30, 0});
  DeviceHandle handle = make_device(c, seeds.world);
  robot::Controller controller(c, robot::Vision::from_config(c), seeds.behaviour, seeds.dca,
                               &models);
  double sum = 0;
  const auto cycles = static_cast<std::uint64_t>(seconds * c.robot.controller.rate_hz);
  run_loop(*handle.device, controller_step(controller), cycles,
           [&](const robot::SensorFrame&, const robot::CycleRecord& r) { sum += r.pamp; });
  return sum / static_cast<double>(cycles);
}

TEST(TrainNormal, LowPampInTheUnchangedPenHigherWithABoxAdded) {
  config::Config c = config::load_config(kRoot / "experiments.yaml");
  c.experiment.duration_s = 30;
  const fs::path dir = testing::temp_dir("train_normal", "runs");
  NormalTrainOptions options;
  options.runs = 8;
  options.jobs = 1;
  options.runs_dir = dir;
  options.out = dir / "normal.yml";
  std::ostringstream log;
  options.log = &log;
  const NormalTrainResult r = train_normal(c, options);
  EXPECT_EQ(r.recorded, 8);
  EXPECT_EQ(r.samples, 2400U);  // every cycle of 8 x 30 s at 10 Hz (the first has its scan)
  ASSERT_EQ(r.seeds.size(), 8U);
  EXPECT_EQ(r.seeds[1], training_seeds(c, 1).world);
  // Complete samples files are reused.
  EXPECT_EQ(train_normal(c, options).reused, 8);

  config::Config with_model = c;
  with_model.robot.pamp.source = config::PampSource::normal_model;
  with_model.robot.pamp.model = options.out.string();
  const classify::ClassifierModels models = classify::ClassifierModels::load(with_model);
  ASSERT_TRUE(models.normal);
  const double unchanged = mean_pamp(with_model, models, 8);
  // A grey box 0.4 m square, above the laser's plane, 0.8 m ahead of the start.
  config::Config with_box = with_model;
  config::BoxSpec box;
  box.name = "new";
  box.x_m = 1.5, box.y_m = 1.2, box.size_x_m = 0.4, box.size_y_m = 0.4, box.height_m = 0.5;
  with_box.scenario.boxes.push_back(box);
  const double changed = mean_pamp(with_box, models, 8);
  EXPECT_LT(unchanged, 10) << "the unchanged pen";
  EXPECT_GT(changed, unchanged + 10) << "unchanged " << unchanged;
  fs::remove_all(dir);
}

TEST(TrainNormal, TrainingRunsLeaveTheEventsOutAndTheirWorldsAreRefused) {
  const config::Config c = config::load_config(
      kRoot / "experiments.yaml", {"scenario=" + (kRoot / "scenarios/intruder.yaml").string()});
  ASSERT_FALSE(c.scenario.events.empty());
  const config::Config t = normal_training_config(c);
  EXPECT_TRUE(t.scenario.events.empty());
  EXPECT_EQ(t.robot.pamp.source, config::PampSource::vision);
  // A model of normal that names training world 1 refuses a run on it.
  classify::NormalSet set;
  set.features.beams = 1;
  set.samples = {{0, 0, 0, {0.5, 0}}};
  set.run_seeds = {training_seeds(c, 1).world};
  classify::ClassifierModels models;
  models.normal.emplace(classify::NormalModel::train(set, {.neighbours = 1}));
  EXPECT_NO_THROW(check_not_trained_on(c, models, run_seeds(c, {30, 0})));
  EXPECT_THROW(check_not_trained_on(c, models, training_seeds(c, 1)), InputError);
}

TEST(TrainNormal, PampKeysAtTheirDefaultsChangeNoHashAndAreSensorsLevel) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  for (const auto level : {schema::Replay::world, schema::Replay::stream, schema::Replay::sensors})
    EXPECT_EQ(config::replay_text(c, level).find("\n  pamp:"), std::string::npos);
  EXPECT_EQ(config::to_yaml(c, config::EmitKeys::stable).find("\n  pamp:"), std::string::npos);
  config::Config model = c;
  model.robot.pamp.source = config::PampSource::normal_model;
  model.robot.pamp.model = "/somewhere/normal.yml";
  // A stream replay cannot vary it (stream.bin holds no laser ranges); a sensors replay can.
  EXPECT_NE(stream_config_hash(model, ReplayLevel::stream),
            stream_config_hash(c, ReplayLevel::stream));
  EXPECT_EQ(stream_config_hash(model, ReplayLevel::sensors),
            stream_config_hash(c, ReplayLevel::sensors));
  const schema::KeyInfo* key = config::find_config_key("robot.pamp.error_scale");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->level, schema::Replay::sensors);
}

}  // namespace
}  // namespace dcabot::experiment
