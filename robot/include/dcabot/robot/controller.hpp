#pragma once
// The controller that would run on the real robot: one SensorFrame in, one
// CycleRecord out (the command and everything sensed and classified on the
// way). Time comes from the frame; the frame's ground truth is never read.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dcabot/classify/make.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot/aria_wander.hpp"
#include "dcabot/robot/behaviours.hpp"
#include "dcabot/robot/coverage.hpp"
#include "dcabot/robot/cycle_record.hpp"
#include "dcabot/robot/localiser.hpp"
#include "dcabot/robot/odometry.hpp"
#include "dcabot/robot/signals.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

class Controller {
 public:
  /// Loads the training image named by config.robot.vision.training_image
  /// (InputError if unreadable). Seeds: derive_seed(run seed, "behaviour"/"dca").
  /// The controller refers to config's robot and sensors parts (never copies
  /// them), so `config` must outlive it. With robot.localisation.method mcl it
  /// builds its own map (seed 0); runs share the RunModel's (below).
  Controller(const config::Config& config, std::uint64_t behaviour_seed, std::uint64_t dca_seed);
  /// The same with a ready vision pipeline (tests, or a caller that shares one
  /// image) and the classifier's loaded files (null: loaded here; else they
  /// must outlive the controller). With method mcl, `map` is the scenario's
  /// (shared; null: built here) and `localisation_seed` derive_seed(run seed, "localisation").
  Controller(const config::Config& config, Vision vision, std::uint64_t behaviour_seed,
             std::uint64_t dca_seed, const classify::ClassifierModels* models = nullptr,
             const LocalisationMap* map = nullptr, std::uint64_t localisation_seed = 0);
  Controller(config::Config&&, std::uint64_t, std::uint64_t) = delete;  // would dangle
  Controller(config::Config&&, Vision, std::uint64_t, std::uint64_t,
             const classify::ClassifierModels* = nullptr, const LocalisationMap* = nullptr,
             std::uint64_t = 0) = delete;

  /// One control cycle on the device's latest frame.
  CycleRecord step(const SensorFrame& frame);

  /// End of the run: the classifier's final presentations (the DCA's with flush_at_end).
  std::vector<dca::Presentation> finish(double t_s);

  /// Tele-operation (ControllerSpec.teleop): drive `command` until until_s.
  void set_teleop(const DriveCommand& command, double until_s) {
    behaviours_.set_teleop(command, until_s);
  }

  /// The localiser (its filter, with method mcl).
  const Localiser& localiser() const { return localiser_; }

  /// patrol.route coverage chooses its goals by `merged` (e.g. the fleet's
  /// table: its own presentations and what others sent), which must outlive
  /// its use; null: by own_view(). Without route coverage nothing reads it.
  void set_view(const dca::McavTable* merged) { view_ = merged; }
  /// Every presentation this controller's classifier made so far, per type.
  const dca::McavTable& own_view() const { return own_; }
  /// patrol.route coverage's layer (its goal, path and map), or null.
  const Coverage* coverage() const { return coverage_ ? &*coverage_ : nullptr; }

 private:
  Perception perception(const SensorFrame& frame) const;
  Decision decide(const SensorFrame& frame, const config::Pose2& believed);

  const config::RobotSpec& robot_;
  const config::SensorsSpec& sensors_;
  Vision vision_;
  SignalProcessor signals_;
  DeadReckoning odometry_;
  Localiser localiser_;
  Behaviours behaviours_;
  std::optional<AriaWander> aria_;       ///< robot.controller.behaviour aria_wander
  std::optional<Coverage> coverage_;     ///< patrol.route coverage: in wander's place
  dca::McavTable own_;                   ///< this controller's presentations
  const dca::McavTable* view_{nullptr};  ///< set_view(); null: own_
  std::shared_ptr<const classify::ClassifierModels> own_models_;  ///< when loaded here
  std::unique_ptr<classify::Classifier> classifier_;              ///< config.classifier.kind
  const classify::NormalModel* normal_{
      nullptr};              ///< robot.pamp.source normal_model (in the models)
  VisionResult seen_{};      ///< the latest image's, held between camera frames
  DriveCommand previous_{};  ///< last cycle's command (recovery compares with it)
  BehaviourId previous_winner_{BehaviourId::none};  ///< last cycle's layer (coverage yields)
  std::uint64_t cycle_{0};
};

}  // namespace dcabot::robot
