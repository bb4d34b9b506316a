// run --record-camera: every camera image of a short simulated run as a JPEG in
// camera.mjpeg, indexed by camera_frames.csv, listed and checked by run.done.
// The index is read here by hand (t_s,offset,bytes), not through JpegFrames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/record/run_done.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;

// JPEG's allowances: see EachJpegDecodesToTheCameraImageWithinJpegLoss.
constexpr double kMinPsnrDb = 30, kTolerancePx = 20, kClearPinkPx = 1000;

struct Row {
  double t_s{0};
  unsigned long long offset{0}, bytes{0};
};

std::vector<Row> read_index(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,offset,bytes");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r;
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%llu,%llu", &r.t_s, &r.offset, &r.bytes), 3) << line;
    rows.push_back(r);
  }
  return rows;
}

class RecordCameraRun : public ::testing::Test {
 protected:
  static constexpr int kDurationS = 4;
  static void SetUpTestSuite() {
    model_ =
        new RunModel(config::load_config(fs::path(DCABOT_SOURCE_DIR) / "experiments.yaml",
                                         {"experiment.duration_s=" + std::to_string(kDurationS)}));
    dir_ = new fs::path(testing::temp_dir("camera", "run"));
    RunOptions options;
    options.record_camera = true;
    options.record_sensors = true;  // the two combined: camera.avi is the exact image
    run_one(*model_, {30, 0}, *dir_, options);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete model_;
  }
  static RunModel* model_;
  static fs::path* dir_;
};
RunModel* RecordCameraRun::model_ = nullptr;
fs::path* RecordCameraRun::dir_ = nullptr;

// The camera fires at 10 Hz from 0.1 s: 40 images in 4 s, one at each cycle's
// time, stored end to end from offset 0, each a whole JPEG (FFD8 ... FFD9).
TEST_F(RecordCameraRun, OneIndexRowPerImageWithContiguousOffsets) {
  const auto rows = read_index(*dir_ / kJpegIndexFile);
  ASSERT_EQ(rows.size(), 10u * kDurationS);
  const std::string data = read_file(*dir_ / kJpegFile);
  const auto stream = read_cycle_stream(*dir_ / kStreamFile);
  ASSERT_EQ(stream.records.size(), rows.size());
  unsigned long long next = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].t_s, stream.records[i].t_s) << "row " << i;
    EXPECT_NEAR(rows[i].t_s, 0.1 * double(i + 1), 1e-9);
    EXPECT_EQ(rows[i].offset, next) << "row " << i;
    ASSERT_GT(rows[i].bytes, 4u);
    const std::string jpeg = data.substr(rows[i].offset, rows[i].bytes);
    EXPECT_EQ(jpeg.substr(0, 2), "\xFF\xD8") << "row " << i;
    EXPECT_EQ(jpeg.substr(jpeg.size() - 2), "\xFF\xD9") << "row " << i;
    next += rows[i].bytes;
  }
  EXPECT_EQ(next, data.size());
}

// Each JPEG decodes to the camera's 320 x 240 and is the image the run saw
// (camera.avi, lossless, recorded alongside) within JPEG's loss: PSNR at least
// kMinPsnrDb. Vision's pink area on it is NOT the recorded area_px: the colour
// table is trained on exact colours, and at quality 95 a decoded JPEG keeps
// only part of the pink (measured: 39% of the area summed over a 10 s run,
// 59% even at quality 100 with 4:4:4 chroma). What holds: a frame whose
// recorded area is at least kClearPinkPx still shows pink, no frame shows more
// than recorded plus kTolerancePx, and none shows pink where none was recorded.
TEST_F(RecordCameraRun, EachJpegDecodesToTheCameraImageWithinJpegLoss) {
  const config::Config c = config::load_config(*dir_ / "config.yaml");
  robot::Vision vision = robot::Vision::from_config(c);
  const auto rows = read_index(*dir_ / kJpegIndexFile);
  const std::string data = read_file(*dir_ / kJpegFile);
  const auto stream = read_cycle_stream(*dir_ / kStreamFile);
  RecordedDevice exact(*dir_, stream.header.sensors_hash);
  long clear_pink = 0;
  double recorded_sum = 0, jpeg_sum = 0, min_psnr_db = 1e9;
  std::size_t i = 0;
  for (const auto& r : stream.records) {
    const robot::SensorFrame frame = exact.read();
    if (!frame.camera) continue;
    ASSERT_LT(i, rows.size());
    const std::string jpeg = data.substr(rows[i].offset, rows[i].bytes);
    const cv::Mat bgr = media::decode_image(std::vector<std::uint8_t>(jpeg.begin(), jpeg.end()));
    ASSERT_EQ(bgr.cols, c.sensors.camera.width_px) << "row " << i;
    ASSERT_EQ(bgr.rows, c.sensors.camera.height_px) << "row " << i;
    robot::CameraImage image;
    image.width_px = bgr.cols;
    image.height_px = bgr.rows;
    image.rgb.resize(bgr.total() * 3);
    double squared = 0;
    for (std::size_t p = 0; p < bgr.total(); ++p)
      for (std::size_t ch = 0; ch < 3; ++ch) {
        image.rgb[3 * p + ch] = bgr.data[3 * p + 2 - ch];  // BGR -> RGB
        const double d = double(image.rgb[3 * p + ch]) - double(frame.camera->rgb[3 * p + ch]);
        squared += d * d;
      }
    const double psnr_db = 10 * std::log10(255.0 * 255.0 / (squared / double(image.rgb.size())));
    EXPECT_GE(psnr_db, kMinPsnrDb) << "row " << i;
    min_psnr_db = std::min(min_psnr_db, psnr_db);
    const double area = vision.analyse(image).area_px;
    EXPECT_LE(area, r.area_px + kTolerancePx) << "row " << i;
    if (r.area_px == 0) {
      EXPECT_EQ(area, 0) << "row " << i;
    }
    if (r.area_px >= kClearPinkPx) {
      ++clear_pink;
      EXPECT_GT(area, 0) << "row " << i << ": recorded " << r.area_px;
    }
    recorded_sum += r.area_px;
    jpeg_sum += area;
    ++i;
  }
  EXPECT_EQ(i, rows.size());
  EXPECT_GT(clear_pink, 5) << "the run must see the pink cylinders for the check to mean anything";
  std::printf("JPEG: PSNR >= %.1f dB; pink area %.0f of %.0f px recorded (%.0f%%), %zu frames\n",
              min_psnr_db, jpeg_sum, recorded_sum, 100 * jpeg_sum / recorded_sum, i);
}

// run.done lists both files with their sizes and hashes; a byte changed in
// either makes verify_run fail naming it.
TEST_F(RecordCameraRun, RunDoneListsAndChecksBothFiles) {
  const std::string done = read_file(*dir_ / kRunDoneFile);
  EXPECT_NE(done.find(kJpegFile), std::string::npos) << done;
  EXPECT_NE(done.find(kJpegIndexFile), std::string::npos) << done;
  EXPECT_TRUE(verify_run(*dir_)) << verify_run(*dir_).problem;
  const fs::path copy = testing::temp_dir("camera", "verify");
  for (const char* name : {kJpegFile, kJpegIndexFile}) {
    fs::remove_all(copy);
    fs::copy(*dir_, copy);
    std::string bytes = read_file(copy / name);
    bytes[bytes.size() / 2] ^= 1;  // same size, other bytes
    write_file_atomic(copy / name, bytes);
    EXPECT_NE(verify_run(copy).problem.find(std::string(name) + ": its contents differ"),
              std::string::npos)
        << verify_run(copy).problem;
  }
  fs::remove_all(copy);
}

// A run stopped mid-way keeps the images recorded so far under their final
// names; a later run without the flag in the same folder removes them.
TEST_F(RecordCameraRun, AStoppedRunKeepsItsImagesAndARunWithoutTheFlagRemovesThem) {
  const fs::path dir = testing::temp_dir("camera", "stopped");
  RunHooks hooks;
  int polls = 0;
  hooks.stop_requested = [&] { return ++polls > 25; };  // stops before cycle 25
  RunOptions options;
  options.record_camera = true;
  EXPECT_THROW(run_one(*model_, {30, 0}, dir, options, hooks), RunStopped);
  EXPECT_FALSE(fs::exists(dir / (std::string(kJpegFile) + ".part")));
  const auto rows = read_index(dir / kJpegIndexFile);
  ASSERT_EQ(rows.size(), 25u);
  EXPECT_EQ(rows.back().offset + rows.back().bytes, fs::file_size(dir / kJpegFile));
  // The same JPEGs as the whole run's first 25.
  EXPECT_EQ(read_file(dir / kJpegFile),
            read_file(*dir_ / kJpegFile).substr(0, fs::file_size(dir / kJpegFile)));
  run_one(*model_, {30, 0}, dir, {});
  EXPECT_FALSE(fs::exists(dir / kJpegFile));
  EXPECT_FALSE(fs::exists(dir / kJpegIndexFile));
  EXPECT_EQ(read_file(dir / kRunDoneFile).find(kJpegFile), std::string::npos);
  EXPECT_TRUE(verify_run(dir)) << verify_run(dir).problem;
  fs::remove_all(dir);
}

// The reader refuses an index whose offsets leave a gap, naming file, line and key.
TEST_F(RecordCameraRun, JpegFramesRefusesAGapInTheIndex) {
  const fs::path copy = testing::temp_dir("camera", "gap");
  fs::copy(*dir_, copy);
  EXPECT_EQ(JpegFrames(copy).index().size(), 10u * kDurationS);
  std::string index = read_file(copy / kJpegIndexFile);
  const std::size_t line3 = index.find('\n', index.find('\n') + 1) + 1;  // the 2nd frame's row
  const std::size_t comma = index.find(',', line3);
  index.insert(comma + 1, "1");  // its offset is now 1 followed by the true digits
  write_file_atomic(copy / kJpegIndexFile, index);
  try {
    JpegFrames frames(copy);
    ADD_FAILURE() << "accepted a gap";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_frames.csv:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("offset: expected"), std::string::npos) << e.what();
  }
  fs::remove_all(copy);
}

}  // namespace
}  // namespace dcabot::experiment
