// The exported bag read back through ROS 1's own C++ reader (rosbag::View),
// compiled as C++17 like the writer. The scan is checked against sensors.bin
// decoded here by hand from experiment/stream/STREAM-FORMAT.md, not through
// dcabot's reader.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Float64MultiArray.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_fixture.hpp"

namespace dcabot::bag {
namespace {

using testing::exported_run;
using testing::ExportedRun;

std::map<std::string, std::vector<double>> stamps_by_topic(const std::string& file) {
  rosbag::Bag bag(file, rosbag::bagmode::Read);
  std::map<std::string, std::vector<double>> out;
  for (const rosbag::MessageInstance& m : rosbag::View(bag))
    out[m.getTopic()].push_back(m.getTime().toSec());
  return out;
}

/// The first frame of sensors.bin with a laser scan, and the counts of every frame's parts.
struct HandDecoded {
  double stamp_s{0}, angle_min_rad{0}, angle_increment_rad{0}, range_max_m{0};
  std::vector<float> range_m;
  std::uint64_t scans{0}, echoes{0}, images{0};
};

template <class T>
T take(const std::string& bytes, std::size_t& at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof v);  // little-endian host, as the file
  at += sizeof v;
  return v;
}

HandDecoded decode_sensors(const std::string& dir) {
  std::ifstream in(dir + "/sensors.bin", std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(b.substr(0, 8), "DCASENS\n");
  std::size_t at = 8;
  EXPECT_EQ(take<std::uint32_t>(b, at), 2u);
  at += take<std::uint32_t>(b, at) + 8;  // header text, its checksum
  HandDecoded d;
  for (;;) {
    const auto n = take<std::uint32_t>(b, at);
    at += 8;  // index of the first record
    const auto payload = take<std::uint32_t>(b, at);
    if (n == 0) break;  // the end block
    const std::size_t end = at + payload;
    for (std::uint32_t k = 0; k < n; ++k) {
      const auto length = take<std::uint32_t>(b, at);
      const std::size_t next = at + length;
      at += 8;  // frame stamp
      const auto flags = take<std::uint32_t>(b, at);
      if (flags & 1) at += 24;  // encoders
      if (flags & 2) at += 48;  // firmware odometry
      if (flags & 4) {
        const bool first = d.scans++ == 0;
        HandDecoded s;
        s.stamp_s = take<double>(b, at);
        s.angle_min_rad = take<double>(b, at);
        s.angle_increment_rad = take<double>(b, at);
        s.range_max_m = take<double>(b, at);
        s.range_m.resize(take<std::uint32_t>(b, at));
        for (float& r : s.range_m) r = take<float>(b, at);
        if (first)
          d.stamp_s = s.stamp_s, d.angle_min_rad = s.angle_min_rad,
          d.angle_increment_rad = s.angle_increment_rad, d.range_max_m = s.range_max_m,
          d.range_m = s.range_m;
      }
      d.echoes += take<std::uint32_t>(b, at);
      if (flags & 8) ++d.images;
      at = next;
    }
    EXPECT_EQ(at, end);
    at = end + 8;  // the block's checksum
  }
  return d;
}

TEST(RosbagExport, EveryTopicHasItsMessagesInSimulatedTime) {
  const ExportedRun& run = exported_run(3.0, true);
  ASSERT_EQ(run.cycles, 30u);
  const auto stamps = stamps_by_topic(run.bag);
  for (const char* topic : {"/odom", "/ground_truth", "/tf", "/dca/signals"}) {
    ASSERT_EQ(stamps.count(topic), 1u) << topic;
    const std::vector<double>& t = stamps.at(topic);
    EXPECT_EQ(t.size(), 30u) << topic;
    EXPECT_NEAR(t.front(), 0.1, 1e-9) << topic;  // the first control cycle
    EXPECT_NEAR(t.back(), 3.0, 1e-9) << topic;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], 0.1, 1e-6) << topic;
  }
  EXPECT_EQ(stamps.at("/tf_static").size(), 1u);
  ASSERT_EQ(stamps.at("/dca/antigen_map").size(), 1u);
  EXPECT_NEAR(stamps.at("/dca/antigen_map")[0], 3.0, 1e-9);
  const HandDecoded d = decode_sensors(run.dir);
  EXPECT_EQ(stamps.at("/scan").size(), d.scans);
  EXPECT_EQ(d.scans, 30u);  // 10 Hz laser, 10 Hz control
  EXPECT_EQ(stamps.at("/sonar").size(), d.echoes);
  EXPECT_GT(d.echoes, 0u);
  EXPECT_EQ(
      stamps.count("/camera/image/compressed") ? stamps.at("/camera/image/compressed").size() : 0u,
      d.images);
  for (const auto& [topic, t] : stamps) {
    EXPECT_EQ(t.size(), run.messages.at(topic)) << topic;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_LE(t[i - 1], t[i]) << topic;
    EXPECT_GE(t.front(), 0.0) << topic;
    EXPECT_LE(t.back(), 3.0 + 1e-9) << topic;
  }
  EXPECT_TRUE(run.missing.empty());
}

/// The last row of trajectory.csv: t_s, true x, y, heading, dead-reckoned x, y, heading.
std::vector<double> last_trajectory_row(const std::string& dir) {
  std::ifstream in(dir + "/trajectory.csv");
  std::string line, last;
  while (std::getline(in, line)) last = line;
  std::vector<double> row;
  std::istringstream fields(last);
  for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
  return row;
}

double yaw_deg(const geometry_msgs::Quaternion& q) {
  double deg =
      std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)) * 180 / M_PI;
  return deg;
}

double wrap_deg(double deg) { return deg - 360 * std::floor(deg / 360); }

TEST(RosbagExport, OdometryIsTheDeadReckonedPoseAndGroundTruthTheTrueOne) {
  const ExportedRun& run = exported_run(3.0, true);
  const std::vector<double> row = last_trajectory_row(run.dir);
  ASSERT_EQ(row.size(), 7u);
  ASSERT_EQ(row[0], 3.0);
  rosbag::Bag bag(run.bag, rosbag::bagmode::Read);
  std::map<std::string, nav_msgs::Odometry> last;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{"/odom", "/ground_truth"})))
    last[m.getTopic()] = *m.instantiate<nav_msgs::Odometry>();
  const nav_msgs::Odometry& odom = last.at("/odom");
  EXPECT_EQ(odom.header.frame_id, "odom");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  EXPECT_NEAR(odom.pose.pose.position.x, row[4], 1e-12);
  EXPECT_NEAR(odom.pose.pose.position.y, row[5], 1e-12);
  EXPECT_NEAR(wrap_deg(yaw_deg(odom.pose.pose.orientation)), wrap_deg(row[6]), 1e-9);
  const nav_msgs::Odometry& truth = last.at("/ground_truth");
  EXPECT_EQ(truth.header.frame_id, "map");
  EXPECT_NEAR(truth.pose.pose.position.x, row[1], 1e-12);
  EXPECT_NEAR(truth.pose.pose.position.y, row[2], 1e-12);
  EXPECT_NEAR(wrap_deg(yaw_deg(truth.pose.pose.orientation)), wrap_deg(row[3]), 1e-9);
  // Dead reckoning drifts: the two differ after 3 s.
  EXPECT_NE(odom.pose.pose.position.x, truth.pose.pose.position.x);
}

TEST(RosbagExport, TheFirstScanIsSensorsBinsFirstScan) {
  const ExportedRun& run = exported_run(3.0, true);
  const HandDecoded d = decode_sensors(run.dir);
  ASSERT_EQ(d.range_m.size(), 181u);               // sensors.laser.beams
  EXPECT_NEAR(d.angle_min_rad, -M_PI / 2, 1e-12);  // fov 180 deg
  EXPECT_NEAR(d.angle_increment_rad, M_PI / 180, 1e-12);
  EXPECT_EQ(d.range_max_m, 8.0);
  rosbag::Bag bag(run.bag, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("/scan"));
  const auto scan = view.begin()->instantiate<sensor_msgs::LaserScan>();
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->header.frame_id, "laser");
  EXPECT_NEAR(scan->header.stamp.toSec(), d.stamp_s, 1e-9);
  EXPECT_FLOAT_EQ(scan->angle_min, static_cast<float>(-M_PI / 2));
  EXPECT_FLOAT_EQ(scan->angle_max, static_cast<float>(M_PI / 2));
  EXPECT_FLOAT_EQ(scan->angle_increment, static_cast<float>(M_PI / 180));
  EXPECT_EQ(scan->range_max, 8.0f);
  EXPECT_EQ(scan->ranges, d.range_m);  // the very floats of sensors.bin
  for (float r : scan->ranges) EXPECT_TRUE(r > 0.0f && r <= 8.0f);
}

TEST(RosbagExport, SignalsAndTheAntigenMapAreStandardMessages) {
  const ExportedRun& run = exported_run(3.0, true);
  rosbag::Bag bag(run.bag, rosbag::bagmode::Read);
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery("/dca/signals"))) {
    const auto s = m.instantiate<std_msgs::Float64MultiArray>();
    ASSERT_TRUE(s);
    ASSERT_EQ(s->data.size(), 3u);
    EXPECT_EQ(s->layout.dim.at(0).label, "pamp,danger,safe");
    for (double v : s->data) EXPECT_TRUE(v >= 0 && v <= 100);
  }
  rosbag::View map(bag, rosbag::TopicQuery("/dca/antigen_map"));
  const auto a = map.begin()->instantiate<visualization_msgs::MarkerArray>();
  ASSERT_TRUE(a);
  ASSERT_EQ(a->markers.size(), 1u);
  const visualization_msgs::Marker& m = a->markers[0];
  EXPECT_EQ(m.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_EQ(m.header.frame_id, "map");
  ASSERT_EQ(m.points.size(), m.colors.size());
  EXPECT_EQ(m.points.size() % 12, 0u);  // 4 triangles a wedge
  // Every colour is one of the map figure's five (TP, FP, TN, FN, not presented).
  const std::vector<std::uint32_t> allowed{0x2ca02c, 0xff7f0e, 0x9ecae1, 0xd62728, 0xe8e8e8};
  for (const std_msgs::ColorRGBA& c : m.colors) {
    const auto rgb = (static_cast<std::uint32_t>(c.r * 255 + 0.5f) << 16) |
                     (static_cast<std::uint32_t>(c.g * 255 + 0.5f) << 8) |
                     static_cast<std::uint32_t>(c.b * 255 + 0.5f);
    EXPECT_NE(std::find(allowed.begin(), allowed.end(), rgb), allowed.end()) << std::hex << rgb;
  }
}

TEST(RosbagExport, ARunWithoutRawSensorsExportsWhatItHasAndSaysWhatIsMissing) {
  const ExportedRun& run = exported_run(2.0, false);
  const auto stamps = stamps_by_topic(run.bag);
  EXPECT_EQ(stamps.count("/scan"), 0u);
  EXPECT_EQ(stamps.count("/sonar"), 0u);
  EXPECT_EQ(stamps.count("/camera/image/compressed"), 0u);
  EXPECT_EQ(stamps.at("/odom").size(), 20u);
  ASSERT_EQ(run.missing.size(), 1u);
  EXPECT_NE(run.missing[0].find("--record-sensors"), std::string::npos);
}

}  // namespace
}  // namespace dcabot::bag

namespace dcabot::bag {
namespace {

// A run with --record-camera and no raw sensors: /camera/image/compressed has
// one message per row of camera_frames.csv (read here by hand), stamped with
// its t_s, format "jpeg", its data the recorded bytes exactly; /scan and
// /sonar are named missing.
TEST(RosbagExport, RecordedJpegsAreTheCompressedImagesAsRecorded) {
  const ExportedRun& run = exported_run(3.0, false, true);
  std::ifstream index(run.dir + "/camera_frames.csv");
  std::ifstream data_file(run.dir + "/camera.mjpeg", std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(data_file)),
                         std::istreambuf_iterator<char>());
  std::string line;
  std::getline(index, line);
  ASSERT_EQ(line, "t_s,offset,bytes");
  struct Row {
    double t_s;
    std::size_t offset, bytes;
  };
  std::vector<Row> rows;
  while (std::getline(index, line)) {
    Row r{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%zu,%zu", &r.t_s, &r.offset, &r.bytes), 3);
    rows.push_back(r);
  }
  ASSERT_EQ(rows.size(), 30u);  // 10 Hz for 3 s
  rosbag::Bag bag(run.bag, rosbag::bagmode::Read);
  std::size_t i = 0;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery("/camera/image/compressed"))) {
    const auto image = m.instantiate<sensor_msgs::CompressedImage>();
    ASSERT_TRUE(image);
    ASSERT_LT(i, rows.size());
    EXPECT_EQ(image->format, "jpeg");
    EXPECT_EQ(image->header.frame_id, "camera");
    EXPECT_NEAR(image->header.stamp.toSec(), rows[i].t_s, 1e-9);
    const std::string expected = data.substr(rows[i].offset, rows[i].bytes);
    ASSERT_EQ(image->data.size(), expected.size()) << "message " << i;
    EXPECT_TRUE(std::equal(image->data.begin(), image->data.end(), expected.begin(),
                           [](std::uint8_t a, char b) { return a == std::uint8_t(b); }))
        << "message " << i;
    ++i;
  }
  EXPECT_EQ(i, rows.size());
  EXPECT_EQ(run.messages.at("/camera/image/compressed"), rows.size());
  ASSERT_EQ(run.missing.size(), 1u);
  EXPECT_NE(run.missing[0].find("no /scan or /sonar"), std::string::npos) << run.missing[0];
}

}  // namespace
}  // namespace dcabot::bag
