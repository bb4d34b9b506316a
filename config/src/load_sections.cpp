// Sensor, simulation, DCA, analysis and real-robot sections of the experiment file.
#include <fmt/format.h>

#include <cmath>

#include "readers.hpp"

namespace dcabot::config::detail {
namespace {

void read_laser(MapReader r, LaserSpec& l) {
  r.number("rate_hz", l.rate_hz, within(0.1, 1000, "a rate of 0.1..1000 Hz"));
  r.integer("beams", l.beams, 1, 100000, "a positive integer");
  r.number("fov_deg", l.fov_deg, within(0.1, 360, "an angle of 0.1..360 degrees"));
  r.number("range_max_m", l.range_max_m, positive());
  r.number("height_m", l.height_m, non_negative());
  r.number("mount_x_m", l.mount_x_m);
  r.number("noise_sigma_m", l.noise_sigma_m, non_negative());
  r.finish();
}

void read_transducer(MapReader& r, SonarTransducer& t) {
  r.number("x_m", t.x_m);
  r.number("y_m", t.y_m);
  r.number("heading_deg", t.heading_deg, within(-360, 360, "an angle in -360..360 degrees"));
}

void read_sonar(MapReader r, SonarSpec& s) {
  r.number("height_m", s.height_m, non_negative());
  r.number("cone_deg", s.cone_deg, within(0.1, 179, "a cone of 0.1..179 degrees"));
  r.integer("cone_rings", s.cone_rings, 0, 20, "an integer 0..20");
  r.integer("rays_per_ring", s.rays_per_ring, 1, 360, "an integer 1..360");
  r.number("range_min_m", s.range_min_m, non_negative());
  r.number("range_max_m", s.range_max_m, positive());
  r.number("fire_period_s", s.fire_period_s, positive());
  r.number("noise_sigma_m", s.noise_sigma_m, non_negative());
  if (r.has("transducers")) {
    s.transducers.clear();
    r.list("transducers",
           [&](MapReader& e, std::size_t) { read_transducer(e, s.transducers.emplace_back()); });
    if (s.transducers.empty()) r.fail_here("transducers: expected at least one transducer");
  } else {
    r.raw("transducers");
  }
  r.finish();
  if (s.range_min_m >= s.range_max_m) r.fail_here("range_min_m must be less than range_max_m");
}

void read_camera(MapReader r, CameraSpec& c) {
  r.integer("width_px", c.width_px, 16, 8192, "an integer 16..8192");
  r.integer("height_px", c.height_px, 16, 8192, "an integer 16..8192");
  r.number("hfov_deg", c.hfov_deg, within(1, 170, "an angle of 1..170 degrees"));
  r.number("rate_hz", c.rate_hz, within(0.1, 1000, "a rate of 0.1..1000 Hz"));
  r.number("mount_x_m", c.mount_x_m);
  r.number("mount_z_m", c.mount_z_m, positive());
  r.number("tilt_deg", c.tilt_deg, within(-89, 89, "an angle of -89..89 degrees"));
  r.finish();
}

void read_weights(MapReader r, dca::Weights& w) {
  auto row = [&](const char* key, dca::WeightRow& out) {
    std::vector<double> v(out.begin(), out.end());
    r.numbers(key, v, Range{-1e6, 1e6, false, false, "a weight"}, 3, 3);
    if (std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]) == 0)
      r.fail(r.raw(key), key, "a weight row must not be all zero");
    out = {v[0], v[1], v[2]};
  };
  row("csm", w.csm);
  row("semi", w.semi);
  row("mature", w.mature);
  r.finish();
}

}  // namespace

void read_sensors(MapReader r, SensorsSpec& s) {
  r.boolean("noise", s.noise);
  read_laser(r.map("laser"), s.laser);
  read_sonar(r.map("sonar"), s.sonar);
  read_camera(r.map("camera"), s.camera);
  MapReader e = r.map("encoders");
  e.number("scale_error_sigma", s.encoders.scale_error_sigma, within(0, 0.5, "a fraction 0..0.5"));
  e.number("slip_sigma", s.encoders.slip_sigma, within(0, 1, "a fraction 0..1"));
  e.finish();
  r.finish();
}

void read_sim(MapReader r, SimSpec& s) {
  r.number("physics_rate_hz", s.physics_rate_hz, within(1, 100000, "a rate of 1..100000 Hz"));
  r.integer("render_threads", s.render_threads, 0, 64, "an integer 0..64");
  r.finish();
}

void read_dca(MapReader r, dca::Params& p) {
  r.choice("variant", p.variant,
           {{"classic", dca::Variant::classic}, {"deterministic", dca::Variant::deterministic}});
  r.integer("cells", p.cells, 1, 10000000, "a positive integer");
  read_weights(r.map("weights"), p.weights);
  MapReader d = r.map("ddca");
  d.number("safe_weight", p.ddca.safe_weight, non_negative());
  d.finish();
  MapReader m = r.map("migration");
  m.number("median", p.migration_median, positive("a positive migration median"));
  m.number("spread", p.migration_spread, Range{0, 1, false, true, "a fraction 0 <= spread < 1"});
  m.finish();
  r.numbers("thresholds", p.thresholds, positive("a positive threshold"), 0);
  r.choice("assignment", p.assignment,
           {{"random", dca::Assignment::random}, {"round_robin", dca::Assignment::round_robin}});
  r.boolean("flush_at_end", p.flush_at_end);
  r.finish();
  if (!p.thresholds.empty() && p.thresholds.size() != static_cast<std::size_t>(p.cells))
    r.fail(
        r.raw("thresholds"), "thresholds",
        fmt::format("expected one threshold per cell ({}), got {}", p.cells, p.thresholds.size()));
}

void read_analysis(MapReader r, AnalysisSpec& a) {
  r.number("mcav_threshold", a.mcav_threshold, within(0, 1, "a fraction 0..1"));
  r.number("report_period_s", a.report_period_s, positive());
  r.number("truth_fov_half_deg", a.truth_fov_half_deg,
           within(0.1, 180, "a half-angle of 0.1..180 degrees"));
  r.number("truth_range_mm", a.truth_range_mm, positive());
  r.number("truth_grid_mm", a.truth_grid_mm, positive());
  r.number("truth_heading_step_deg", a.truth_heading_step_deg,
           within(0.01, 30, "an angle of 0.01..30 degrees"));
  r.finish();
}

void read_p3dx(MapReader r, P3dxSpec& p) {
  const char* baud_what = "one of 9600, 19200, 38400, 57600, 115200";
  auto baud = [&](const char* key, int& out) {
    r.integer(key, out, 1, 10000000, baud_what);
    if (out != 9600 && out != 19200 && out != 38400 && out != 57600 && out != 115200)
      r.fail(r.raw(key), key, fmt::format("expected {}, got {}", baud_what, out));
  };
  r.string("port", p.port);
  baud("baud", p.baud);
  baud("max_baud", p.max_baud);
  r.string("laser_port", p.laser_port, true);
  baud("laser_baud", p.laser_baud);
  r.string("camera", p.camera, true);
  r.string("model", p.model);
  r.number("sensor_timeout_s", p.sensor_timeout_s, within(0.1, 3600, "a time of 0.1..3600 s"));
  r.finish();
}

void check_consistency(MapReader& root, const Config& c) {
  const double steps = c.sim.physics_rate_hz / c.robot.controller.rate_hz;
  if (std::abs(steps - std::round(steps)) > 1e-9)
    root.fail_here(
        fmt::format("sim.physics_rate_hz ({}) must be a whole multiple of "
                    "robot.controller.rate_hz ({})",
                    c.sim.physics_rate_hz, c.robot.controller.rate_hz));
  for (std::size_t i = 0; i < c.robot.signals.danger_sonars.size(); ++i)
    if (c.robot.signals.danger_sonars[i] >= static_cast<int>(c.sensors.sonar.transducers.size()))
      root.fail_here(
          fmt::format("robot.signals.danger_sonars[{}]: transducer {} does not exist ({} "
                      "transducers)",
                      i, c.robot.signals.danger_sonars[i], c.sensors.sonar.transducers.size()));
}

}  // namespace dcabot::config::detail
