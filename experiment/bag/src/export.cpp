#include "dcabot/bag/export.hpp"

#include <opencv2/core/mat.hpp>

#include "dcabot/analysis/outcome_colours.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/stream_sensors.hpp"
#include "ros1_writer.hpp"

namespace dcabot::bag {
namespace {

namespace fs = std::filesystem;

/// map -> odom is the identity: dead reckoning integrates in the pen frame from the start pose.
std::vector<Transform> cycle_transforms(const experiment::StreamRecord& r, bool ground_truth) {
  std::vector<Transform> tfs{
      {"map", "odom", {}, 0, 0},
      {"odom", "base_link", {r.dr_x_m, r.dr_y_m, deg_to_rad(r.dr_heading_deg)}, 0, 0}};
  if (ground_truth)
    tfs.push_back(
        {"map", "base_link_true", {r.true_x_m, r.true_y_m, deg_to_rad(r.true_heading_deg)}, 0, 0});
  return tfs;
}

/// Where the sensors sit on the robot (config sensors.*), for /tf_static.
std::vector<Transform> mount_transforms(const config::SensorsSpec& s) {
  std::vector<Transform> tfs{{"base_link", "laser", {s.laser.mount_x_m, 0, 0}, s.laser.height_m, 0},
                             {"base_link",
                              "camera",
                              {s.camera.mount_x_m, 0, 0},
                              s.camera.mount_z_m,
                              -deg_to_rad(s.camera.tilt_deg)}};
  for (std::size_t i = 0; i < s.sonar.transducers.size(); ++i) {
    const config::SonarTransducer& t = s.sonar.transducers[i];
    tfs.push_back({"base_link",
                   "sonar_" + std::to_string(i),
                   {t.x_m, t.y_m, deg_to_rad(t.heading_deg)},
                   s.sonar.height_m,
                   0});
  }
  return tfs;
}

struct StreamPass {
  std::uint64_t records{0};
  double first_s{0}, last_s{0};
  std::string sensors_hash;
  bool complete{false};
};

/// /odom, /ground_truth, /tf and /dca/signals, one message each per control cycle.
StreamPass write_stream(const fs::path& run_dir, Ros1Writer& bag) {
  experiment::CycleStreamReader reader(run_dir / experiment::kStreamFile, true);
  const bool truth = reader.header().ground_truth;
  StreamPass pass;
  pass.sensors_hash = reader.header().sensors_hash;
  experiment::StreamRecord r;
  while (reader.next(r)) {
    if (pass.records++ == 0) pass.first_s = r.t_s;
    pass.last_s = r.t_s;
    bag.odometry(
        "/odom", "odom", "base_link",
        {r.t_s, {r.dr_x_m, r.dr_y_m, deg_to_rad(r.dr_heading_deg)}, r.v_mps, r.omega_radps});
    if (truth)
      bag.odometry("/ground_truth", "map", "base_link_true",
                   {r.t_s,
                    {r.true_x_m, r.true_y_m, deg_to_rad(r.true_heading_deg)},
                    r.v_mps,
                    r.omega_radps});
    bag.transforms("/tf", r.t_s, cycle_transforms(r, truth));
    bag.values("/dca/signals", r.t_s, "pamp,danger,safe", {r.pamp, r.danger, r.safe});
  }
  pass.complete = reader.complete();
  return pass;
}

/// The camera's RGB8 image as JPEG (OpenCV wants BGR).
std::vector<std::uint8_t> jpeg(const robot::CameraImage& image) {
  cv::Mat bgr(image.height_px, image.width_px, CV_8UC3);
  const std::uint8_t* in = image.rgb.data();
  for (std::size_t i = 0; i < bgr.total(); ++i, in += 3) {
    std::uint8_t* out = bgr.data + 3 * i;
    out[0] = in[2], out[1] = in[1], out[2] = in[0];
  }
  return media::encode_image(".jpg", bgr);
}

/// /scan, /sonar and (unless `images` is false) /camera/image/compressed from
/// sensors.bin and camera.avi.
void write_sensors(const fs::path& run_dir, const config::Config& c, const std::string& hash,
                   bool images, Ros1Writer& bag) {
  experiment::RecordedDevice device(run_dir, hash);
  const config::SonarSpec& sonar = c.sensors.sonar;
  for (std::uint64_t i = 0; i < device.frames(); ++i) {
    const robot::SensorFrame f = device.read();
    if (f.laser)
      bag.scan("/scan", {f.laser->stamp_s, f.laser->angle_min_rad, f.laser->angle_increment_rad,
                         f.laser->range_max_m, 1.0 / c.sensors.laser.rate_hz, f.laser->range_m});
    for (const robot::SonarEcho& e : f.sonar)
      bag.sonar("/sonar", {e.stamp_s, e.index, e.range_m, sonar.range_min_m, sonar.range_max_m,
                           deg_to_rad(sonar.cone_deg)});
    if (images && f.camera)
      bag.image("/camera/image/compressed", f.camera->stamp_s, "jpeg", jpeg(*f.camera));
  }
}

/// /camera/image/compressed from run --record-camera's JPEGs, their bytes as recorded.
void write_jpegs(const fs::path& run_dir, Ros1Writer& bag) {
  const experiment::JpegFrames frames(run_dir);
  for (std::size_t i = 0; i < frames.index().size(); ++i)
    bag.image("/camera/image/compressed", frames.index()[i].t_s, "jpeg", frames.bytes(i));
}

/// Each antigen type of the theoretical model coloured by the run's final class
/// against the theoretical class (the colours of the map figure, plot_map).
std::vector<Wedge> antigen_wedges(const fs::path& run_dir, const config::Config& c) {
  analysis::TheoreticalModel theory =
      analysis::compute_theory(c.scenario, c.robot.antigen, c.analysis);
  dca::McavTable table;
  analysis::for_each_presentation(
      run_dir / "presentations.csv",
      [&](const analysis::PresentationRecord& p) { table.add(p.antigen, p.context); });
  const double square_m = c.robot.antigen.square_mm / 1000.0;
  const double segment_rad = deg_to_rad(360.0 / robot::segment_count(c.robot.antigen));
  std::vector<Wedge> wedges;
  for (analysis::TheoreticalEntry& e : theory.entries) {
    e.anomalous = e.mcav > c.analysis.mcav_threshold ? 1 : 0;
    const auto rgb =
        static_cast<std::uint32_t>(analysis::outcome_colour(table, e, c.analysis.mcav_threshold));
    wedges.push_back({(e.square_x + 0.5) * square_m, (e.square_y + 0.5) * square_m, 0.46 * square_m,
                      e.segment * segment_rad, (e.segment + 1) * segment_rad, rgb});
  }
  return wedges;
}

}  // namespace

ExportResult export_rosbag(const fs::path& run_dir, const fs::path& bag_file) {
  for (const char* name : {"config.yaml", experiment::kStreamFile})
    if (!fs::is_regular_file(run_dir / name))
      throw InputError(run_dir.string() + ": not a run folder (no " + name + ")");
  const config::Config c = config::load_config(run_dir / "config.yaml");
  const fs::path tmp = bag_file.string() + ".tmp";
  ExportResult result;
  try {
    Ros1Writer bag(tmp.string());
    const StreamPass pass = write_stream(run_dir, bag);
    if (pass.records == 0)
      throw InputError((run_dir / experiment::kStreamFile).string() + ": no cycles");
    result.first_s = pass.first_s, result.last_s = pass.last_s;
    if (!pass.complete)
      result.missing.push_back(
          "stream.bin has no end block (an interrupted run): its whole "
          "blocks are exported");
    bag.transforms("/tf_static", pass.first_s, mount_transforms(c.sensors));
    const bool sensors =
        !pass.sensors_hash.empty() && fs::is_regular_file(run_dir / experiment::kSensorsFile);
    // The recorded JPEGs when there are some (the camera's own bytes, not encoded again).
    const bool jpegs = experiment::JpegFrames::present(run_dir);
    if (jpegs) write_jpegs(run_dir, bag);
    if (sensors) {
      write_sensors(run_dir, c, pass.sensors_hash, !jpegs, bag);
      if (bag.counts().count("/camera/image/compressed") == 0)
        result.missing.push_back("the run recorded no camera images: no /camera/image/compressed");
    } else if (jpegs) {
      result.missing.push_back(
          "no raw sensors (sensors.bin: record with dcabot run --record-sensors): no /scan or "
          "/sonar");
    } else {
      result.missing.push_back(
          "no raw sensors (sensors.bin: record with dcabot run --record-sensors): no /scan, "
          "/sonar or /camera/image/compressed");
    }
    if (fs::is_regular_file(run_dir / "presentations.csv"))
      bag.wedges("/dca/antigen_map", pass.last_s, "map", "antigen_classes",
                 antigen_wedges(run_dir, c));
    else
      result.missing.push_back("no presentations.csv: no /dca/antigen_map");
    bag.close();
    result.messages = bag.counts();
  } catch (...) {
    fs::remove(tmp);  // an interrupted export leaves no bag
    throw;
  }
  fs::rename(tmp, bag_file);
  return result;
}

}  // namespace dcabot::bag
