#pragma once
// The whole experiment's description as typed structs. Every default here is
// documented in the README; YAML overrides any of them. Built once, never
// mutated by a run (runs keep their own state).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dcabot/config/scenario.hpp"
#include "dcabot/dca/params.hpp"

namespace dcabot::config {

struct ExperimentSpec {
  std::string name{"oates2007"};
  std::vector<double> medians{15, 30, 60, 120, 240};  ///< migration medians swept
  int runs_per_median{3};
  double duration_s{600.0};                 ///< simulated (or wall) seconds per run
  std::uint64_t seed{2007};                 ///< base of every derived seed
  std::string output{"results/oates2007"};  ///< sweep folder, relative to cwd
};

enum class Pairing { independent, paired };

struct SweepSpec {
  Pairing pairing{Pairing::independent};
};

enum class DeviceKind { sim, p3dx };

/// P3-DX body and drive geometry (figures from the P3-DX parameter files).
struct BodySpec {
  double length_m{0.511};
  double width_m{0.425};
  double front_m{0.210};   ///< body extent ahead of the wheel axle centre
  double height_m{0.237};  ///< top plate above the floor
  double radius_m{0.25};   ///< swept radius when turning in place
  double mass_kg{9.0};
  double wheel_base_m{0.357};  ///< effective distance between wheels
  double wheel_diameter_m{0.195};
  double ticks_per_rev{19150.0};  ///< 500-line encoder x 38.3:1 gearing
};

/// Subsumption controller: stop > avoid > wander (tele-operation optional on top).
struct ControllerSpec {
  double rate_hz{10.0};           ///< control (and DCA) cycle rate
  double cruise_speed_mps{0.3};   ///< wander's forward speed
  double v_max_mps{0.3};          ///< equation 2's full speed
  double omega_max_dps{45.0};     ///< equation 2's full turn rate; avoid's turn rate
  double stop_distance_m{0.12};   ///< obstacle this close (from the body): stop and turn
  double avoid_distance_m{0.45};  ///< obstacle this close (from the body): steer away
  double wander_turn_dps{15.0};   ///< magnitude of wander's random heading changes
  double wander_change_s{3.0};    ///< mean time between wander's turn changes
  bool teleop{false};             ///< accept tele-operation commands on top
};

/// PAMP from the camera: HSV back-projection of one training image.
struct VisionSpec {
  std::string training_image{"scenarios/pink_training.png"};  ///< absolute once resolved
  int hue_bins{30};
  int saturation_bins{32};
  int threshold{40};           ///< back-projection cut-off, 0..255
  double min_region_px{12.0};  ///< smaller regions are noise
  double pamp_scale{0.02};     ///< PAMP = area_px * scale (from `dcabot calibrate`)
};

struct LutPoint {
  double distance_mm{0};
  double strength{0};
};

/// Table 1 of the paper, shared by the safe (laser) and danger (sonar) signals.
struct SignalSpec {
  double fov_half_deg{22.0};  ///< field -fov..+fov ahead of the robot
  std::vector<LutPoint> lut{{0, 100}, {300, 90}, {600, 50}, {900, 20}, {1200, 0}};
  std::vector<int> danger_sonars{3, 4};  ///< transducers facing into the field
};

struct AntigenSpec {
  double square_mm{300.0};   ///< grid square side
  double segment_deg{30.0};  ///< heading segment width (360 / segment_deg segments)
};

struct RobotSpec {
  BodySpec body{};
  ControllerSpec controller{};
  VisionSpec vision{};
  SignalSpec signals{};
  AntigenSpec antigen{};
};

struct LaserSpec {
  double rate_hz{10.0};
  int beams{181};
  double fov_deg{180.0};  ///< beams spread evenly over -fov/2..+fov/2
  double range_max_m{8.0};
  double height_m{0.33};   ///< scan plane above the floor
  double mount_x_m{0.02};  ///< ahead of the robot centre
  double noise_sigma_m{0.005};
};

struct SonarTransducer {
  double x_m{0}, y_m{0};  ///< robot frame: x forward, y left
  double heading_deg{0};
};

std::vector<SonarTransducer> p3dx_sonar_ring();

struct SonarSpec {
  double height_m{0.2};
  double cone_deg{30.0};  ///< full cone width
  int cone_rings{2};      ///< rings of rays around the centre ray
  int rays_per_ring{8};
  double range_min_m{0.1};
  double range_max_m{5.0};
  double fire_period_s{0.04};  ///< one transducer per array per period
  double noise_sigma_m{0.01};
  std::vector<SonarTransducer> transducers{p3dx_sonar_ring()};
};

struct CameraSpec {
  int width_px{320};
  int height_px{240};
  double hfov_deg{48.0};
  double rate_hz{10.0};
  double mount_x_m{0.10};  ///< ahead of the robot centre
  double mount_z_m{0.32};  ///< lens above the floor (top plate + VC-C4)
  double tilt_deg{-8.0};   ///< negative looks down
};

struct EncoderSpec {
  double scale_error_sigma{0.001};  ///< per-wheel systematic scale error, drawn per run
  double slip_sigma{0.05};          ///< per-step relative random slip
};

struct SensorsSpec {
  bool noise{true};  ///< false switches every noise model off
  LaserSpec laser{};
  SonarSpec sonar{};
  CameraSpec camera{};
  EncoderSpec encoders{};
};

struct SimSpec {
  double physics_rate_hz{100.0};
  int render_threads{0};  ///< LP_NUM_THREADS for llvmpipe (0: calling thread)
};

struct AnalysisSpec {
  double mcav_threshold{0.6};   ///< MCAV above this: anomalous
  double report_period_s{1.0};  ///< MCAV snapshots and FP/FN samples
  double truth_fov_half_deg{22.0};
  double truth_range_mm{1200.0};
  double truth_grid_mm{30.0};  ///< sampling step of positions in a square
  double truth_heading_step_deg{3.0};
};

/// The real robot (device: p3dx). Ports are device paths or tcp://host:port.
struct P3dxSpec {
  std::string port{"/dev/ttyS0"};
  int baud{9600};
  int max_baud{38400};
  std::string laser_port{"/dev/ttyS1"};  ///< "" or "arcos": take the laser over the ARCOS link
  int laser_baud{38400};
  std::string camera{"/dev/video0"};  ///< any OpenCV VideoCapture source
  std::string model{"auto"};  ///< "auto": from the robot's SYNC2 subclass; or a Pioneer model name
  double sensor_timeout_s{2.0};  ///< a configured sensor silent this long fails the run
};

struct Config {
  std::string source_file;  ///< absolute path it was read from (not saved)
  ExperimentSpec experiment{};
  SweepSpec sweep{};
  std::string scenario_file{"scenarios/oates2007.yaml"};  ///< absolute once resolved
  ScenarioSpec scenario{};                                ///< loaded from scenario_file
  DeviceKind device{DeviceKind::sim};
  RobotSpec robot{};
  SensorsSpec sensors{};
  SimSpec sim{};
  dca::Params dca{};
  AnalysisSpec analysis{};
  P3dxSpec p3dx{};
};

}  // namespace dcabot::config
