#pragma once
// The simulated sensors and the simulation, each with its schema
// (common/schema.hpp).
#include <string>
#include <vector>

#include "dcabot/common/schema.hpp"

namespace dcabot::config {

struct LaserSpec {
  double rate_hz{10.0};
  int beams{181};
  double fov_deg{180.0};  ///< beams spread evenly over -fov/2..+fov/2
  double range_max_m{8.0};
  double height_m{0.33};   ///< scan plane above the floor
  double mount_x_m{0.02};  ///< ahead of the robot centre
  double noise_sigma_m{0.005};
};

template <class Archive>
void visit(Archive& a, LaserSpec& l) {
  a(l.rate_hz, "rate_hz", {.unit = "Hz", .range = {1, 100}, .help = "scan rate"});
  a(l.beams, "beams", {.range = {1, 3600}, .help = "beams per scan"});
  a(l.fov_deg, "fov_deg", {.unit = "deg", .range = {1, 360}, .help = "-fov/2..+fov/2"});
  a(l.range_max_m, "range_max_m", {.unit = "m", .range = {0.1, 100}, .help = "range"});
  a(l.height_m, "height_m", {.unit = "m", .range = {0, 2}, .help = "scan plane above the floor"});
  a(l.mount_x_m, "mount_x_m", {.unit = "m", .range = {-1, 1}, .help = "ahead of the centre"});
  a(l.noise_sigma_m, "noise_sigma_m",
    {.unit = "m", .range = {0, 1}, .help = "Gaussian range noise"});
}

struct SonarTransducer {
  double x_m{0}, y_m{0};  ///< robot frame: x forward, y left
  double heading_deg{0};
};

template <class Archive>
void visit(Archive& a, SonarTransducer& t) {
  a(t.x_m, "x_m", {.unit = "m", .range = {-2, 2}, .required = true, .help = "forward"});
  a(t.y_m, "y_m", {.unit = "m", .range = {-2, 2}, .required = true, .help = "left"});
  a(t.heading_deg, "heading_deg",
    {.unit = "deg", .range = {-360, 360}, .required = true, .help = "CCW from forward"});
}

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

template <class Archive>
void visit(Archive& a, SonarSpec& s) {
  a(s.height_m, "height_m", {.unit = "m", .range = {0, 2}, .help = "transducer height"});
  a(s.cone_deg, "cone_deg", {.unit = "deg", .range = {1, 90}, .help = "cone width"});
  a(s.cone_rings, "cone_rings", {.range = {0, 10}, .help = "rings of rays around the centre ray"});
  a(s.rays_per_ring, "rays_per_ring", {.range = {1, 64}, .help = "rays per ring"});
  a(s.range_min_m, "range_min_m", {.unit = "m", .range = {0, 1}, .help = "closest echo"});
  a(s.range_max_m, "range_max_m", {.unit = "m", .range = {0.1, 20}, .help = "farthest echo"});
  a(s.fire_period_s, "fire_period_s",
    {.unit = "s", .range = {0.001, 1}, .help = "each array fires one transducer per period"});
  a(s.noise_sigma_m, "noise_sigma_m", {.unit = "m", .range = {0, 1}, .help = "range noise"});
  a(s.transducers, "transducers",
    {.size = {1, 32}, .flow = true, .help = "the ring, robot frame (default: the P3-DX's 16)"});
  a.check(s.range_min_m < s.range_max_m, "range_min_m", "must be less than range_max_m");
}

struct CameraSpec {
  int width_px{320};
  int height_px{240};
  double hfov_deg{48.0};
  double rate_hz{10.0};
  double mount_x_m{0.10};  ///< ahead of the robot centre
  double mount_z_m{0.32};  ///< lens above the floor (top plate + VC-C4)
  double tilt_deg{-8.0};   ///< negative looks down
};

template <class Archive>
void visit(Archive& a, CameraSpec& c) {
  a(c.width_px, "width_px", {.unit = "px", .range = {16, 2048}, .help = "image width"});
  a(c.height_px, "height_px", {.unit = "px", .range = {16, 2048}, .help = "image height"});
  a(c.hfov_deg, "hfov_deg", {.unit = "deg", .range = {1, 170}, .help = "horizontal field"});
  a(c.rate_hz, "rate_hz", {.unit = "Hz", .range = {1, 100}, .help = "frame rate"});
  a(c.mount_x_m, "mount_x_m", {.unit = "m", .range = {-1, 1}, .help = "ahead of the centre"});
  a(c.mount_z_m, "mount_z_m", {.unit = "m", .range = {0.01, 3}, .help = "lens above the floor"});
  a(c.tilt_deg, "tilt_deg", {.unit = "deg", .range = {-89, 89}, .help = "negative looks down"});
}

struct EncoderSpec {
  double scale_error_sigma{0.001};  ///< per-wheel systematic scale error, drawn per run
  double slip_sigma{0.05};          ///< per-step relative random slip
};

template <class Archive>
void visit(Archive& a, EncoderSpec& e) {
  a(e.scale_error_sigma, "scale_error_sigma",
    {.range = {0, 0.5}, .help = "per-wheel systematic scale error, drawn once per run"});
  a(e.slip_sigma, "slip_sigma",
    {.range = {0, 1}, .help = "per-step random slip of each wheel's increment"});
}

struct SensorsSpec {
  bool noise{true};  ///< false switches every noise model off
  LaserSpec laser{};
  SonarSpec sonar{};
  CameraSpec camera{};
  EncoderSpec encoders{};
};

template <class Archive>
void visit(Archive& a, SensorsSpec& s) {
  a(s.noise, "noise", {.help = "false switches every noise model off"});
  a(s.laser, "laser", {.help = "SICK LMS200"});
  a(s.sonar, "sonar", {.help = "the sonar ring"});
  a(s.camera, "camera", {.help = "Canon VC-C4"});
  a(s.encoders, "encoders", {.help = "wheel encoders"});
}

struct SimSpec {
  double physics_rate_hz{100.0};
  int render_threads{0};  ///< LP_NUM_THREADS for llvmpipe (0: calling thread)
};

template <class Archive>
void visit(Archive& a, SimSpec& s) {
  a(s.physics_rate_hz, "physics_rate_hz",
    {.unit = "Hz",
     .range = {10, 10000},
     .help = "fixed Bullet step (a whole multiple of the control rate)"});
  a(s.render_threads, "render_threads",
    {.range = {0, 64}, .help = "llvmpipe's LP_NUM_THREADS (0: render in the calling thread)"});
}

}  // namespace dcabot::config
