#pragma once
// The robot's camera (Canon VC-C4 on the top plate) rendered by dcabot_render
// from a render::Scene built out of the scenario.
#include "dcabot/config/scenario.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/render/renderer.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::sim {

/// Walls and boxes as boxes, cylinders, the floor (padded past the arena) and the light;
/// objects not present are left out.
render::Scene scene_from_scenario(const config::ScenarioSpec& scenario);

/// Where the camera is when the robot stands at `pose` (pen frame).
render::CameraPose camera_pose(const config::CameraSpec& spec, const config::Pose2& pose);
render::CameraModel camera_model(const config::CameraSpec& spec);

class SimCamera {
 public:
  /// llvmpipe's threads are the process's (LP_NUM_THREADS: dcabot's main sets
  /// it from sim.render_threads).
  SimCamera(const config::ScenarioSpec& scenario, const config::CameraSpec& spec);
  /// The same over a scene built already.
  SimCamera(const render::Scene& scene, const config::CameraSpec& spec);
  robot::CameraImage capture(const config::Pose2& pose, double stamp_s);
  /// The scene drawn from the next capture on (a scenario's objects moved).
  void set_scene(const render::Scene& scene) { renderer_.set_scene(scene); }
  /// Boxes drawn beside the scene from the next capture on (the other robots).
  void set_moving_boxes(const std::vector<render::Box>& boxes) {
    renderer_.set_moving_boxes(boxes);
  }
  const config::CameraSpec& spec() const { return spec_; }

 private:
  config::CameraSpec spec_;
  render::Renderer renderer_;
};

}  // namespace dcabot::sim
