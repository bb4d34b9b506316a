// media reads every image exactly as cv::imread does (libpng for plain PNGs,
// OpenCV in the plugin for the rest) and reaches imgcodecs and videoio
// through the plugin.
#include "dcabot/media/media.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dcabot::media {
namespace {
namespace fs = std::filesystem;

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

/// A test image with every channel varying: a gradient plus noise from a fixed seed.
cv::Mat pattern(int depth, int channels, int rows = 37, int cols = 53) {
  cv::Mat m(rows, cols, CV_MAKETYPE(depth, channels));
  cv::RNG rng(7);
  rng.fill(m, cv::RNG::UNIFORM, 0, depth == CV_16U ? 65536 : 256);
  return m;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("dcabot_media_" + std::to_string(::getpid()) + "_" + name);
}

TEST(Media, TheShippedTrainingImageReadsAsImreadReadsIt) {
  const fs::path file = fs::path(DCABOT_SOURCE_DIR) / "scenarios/pink_training.png";
  const cv::Mat ours = read_image_bgr(file);
  ASSERT_FALSE(ours.empty());
  EXPECT_TRUE(same_pixels(ours, cv::imread(file.string(), cv::IMREAD_COLOR)));
}

TEST(Media, EveryKindOfPngReadsAsImreadReadsIt) {
  // RGB and grey take the libpng path; 16-bit, alpha and JPEG go to the plugin.
  const std::pair<const char*, cv::Mat> cases[] = {
      {"rgb8.png", pattern(CV_8U, 3)},    {"grey8.png", pattern(CV_8U, 1)},
      {"rgba8.png", pattern(CV_8U, 4)},   {"rgb16.png", pattern(CV_16U, 3)},
      {"grey16.png", pattern(CV_16U, 1)}, {"rgb8.jpg", pattern(CV_8U, 3)}};
  for (const auto& [name, image] : cases) {
    const fs::path file = temp_file(name);
    ASSERT_TRUE(cv::imwrite(file.string(), image)) << name;
    const cv::Mat ours = read_image_bgr(file);
    EXPECT_EQ(ours.type(), CV_8UC3) << name;
    EXPECT_TRUE(same_pixels(ours, cv::imread(file.string(), cv::IMREAD_COLOR))) << name;
    fs::remove(file);
  }
}

TEST(Media, AMissingOrBrokenFileReadsAsEmpty) {
  EXPECT_TRUE(read_image_bgr(temp_file("absent.png")).empty());
  const fs::path file = temp_file("truncated.png");
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(cv::imencode(".png", pattern(CV_8U, 3), png));
  png.resize(png.size() / 2);
  FILE* f = std::fopen(file.c_str(), "wb");
  std::fwrite(png.data(), 1, png.size(), f);
  std::fclose(f);
  EXPECT_TRUE(read_image_bgr(file).empty());
  fs::remove(file);
}

TEST(Media, EncodedPngDecodesToTheSamePixels) {
  const cv::Mat image = pattern(CV_8U, 3);
  const std::vector<std::uint8_t> png = encode_image(".png", image);
  EXPECT_TRUE(same_pixels(cv::imdecode(png, cv::IMREAD_COLOR), image));
  EXPECT_THROW(encode_image(".no-such-format", image), std::exception);
}

// decode_image gives imdecode's pixels (through the plugin), an empty Mat for
// bytes that are no image; a lower JPEG quality (the params) gives fewer bytes.
TEST(Media, DecodeImageIsImdecodeAndJpegQualityIsPassedOn) {
  const cv::Mat image = pattern(CV_8U, 3);
  const std::vector<std::uint8_t> png = encode_image(".png", image);
  EXPECT_TRUE(same_pixels(decode_image(png), image));
  const std::vector<std::uint8_t> jpeg = encode_image(".jpg", image);
  EXPECT_TRUE(same_pixels(decode_image(jpeg), cv::imdecode(jpeg, cv::IMREAD_COLOR)));
  EXPECT_EQ(encode_image(".jpg", image, {cv::IMWRITE_JPEG_QUALITY, 95}), jpeg);  // the default
  EXPECT_LT(encode_image(".jpg", image, {cv::IMWRITE_JPEG_QUALITY, 20}).size(), jpeg.size());
  EXPECT_TRUE(decode_image({1, 2, 3, 4}).empty());
  EXPECT_TRUE(decode_image({}).empty());
}

TEST(Media, AnFfv1VideoGivesBackTheFramesItWasGiven) {
  const fs::path file = temp_file("frames.avi");
  std::vector<cv::Mat> frames;
  {
    auto sink = open_ffv1_sink(file, 10.0, 64, 48);
    ASSERT_TRUE(sink);
    for (int i = 0; i < 3; ++i) {
      frames.push_back(pattern(CV_8U, 3, 48, 64) + cv::Scalar(i * 40, 0, 0));
      sink->write(frames.back());
    }
    sink->release();
  }
  auto source = open_frame_source(file.string(), true);
  ASSERT_TRUE(source);
  cv::Mat frame;
  for (const cv::Mat& want : frames) {
    ASSERT_TRUE(source->read(frame));
    EXPECT_TRUE(same_pixels(frame, want));  // FFV1 is lossless (at even sizes: no chroma halving)
  }
  EXPECT_FALSE(source->read(frame));
  EXPECT_FALSE(open_frame_source(temp_file("absent.avi").string(), true));
  fs::remove(file);
}

/// CRC-32 of PNG chunks (ISO 3309, as the PNG specification gives it).
std::uint32_t png_crc(const std::vector<std::uint8_t>& bytes, std::size_t from) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = from; i < bytes.size(); ++i) {
    crc ^= bytes[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

/// A PNG of `width` x `height` RGB pixels as far as its header goes: the
/// signature, IHDR and the start of an empty IDAT (no pixels follow).
fs::path header_only_png(const std::string& name, std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  put32(png, 13);
  const std::size_t type_at = png.size();
  for (char c : std::string("IHDR")) png.push_back(static_cast<std::uint8_t>(c));
  put32(png, width);
  put32(png, height);
  for (std::uint8_t b : {8, 2, 0, 0, 0}) png.push_back(b);  // 8-bit RGB, no interlace
  std::vector<std::uint8_t> chunk(png.begin() + static_cast<std::ptrdiff_t>(type_at), png.end());
  put32(png, png_crc(chunk, 0));
  put32(png, 0);
  for (char c : std::string("IDAT")) png.push_back(static_cast<std::uint8_t>(c));
  const fs::path file = temp_file(name);
  FILE* f = std::fopen(file.c_str(), "wb");
  std::fwrite(png.data(), 1, png.size(), f);
  std::fclose(f);
  return file;
}

TEST(Media, APngTooLargeIsRefusedByItsHeaderBeforeDecoding) {
  const fs::path huge = header_only_png("huge.png", 20000, 20000);
  EXPECT_EQ(image_size_problem(huge),
            "the PNG is 20000 x 20000 pixels: at most 16384 a side and 16777216 pixels are "
            "decoded");
  EXPECT_TRUE(read_image_bgr(huge).empty());
  // Of our own: one side too long, and each side within but the area not.
  EXPECT_NE(image_size_problem(header_only_png("wide.png", 16385, 1)), "");
  EXPECT_NE(image_size_problem(header_only_png("square.png", 4097, 4097)), "");
  // At the bounds: nothing to say (the file is then decoded, and this one has no pixels).
  EXPECT_EQ(image_size_problem(header_only_png("edge.png", 16384, 1024)), "");
  EXPECT_EQ(image_size_problem(fs::path(DCABOT_SOURCE_DIR) / "scenarios/pink_training.png"), "");
  EXPECT_EQ(image_size_problem(temp_file("absent.png")), "");  // not a PNG: the decoder says
  for (const char* name : {"huge.png", "wide.png", "square.png", "edge.png"})
    fs::remove(temp_file(name));
}

}  // namespace
}  // namespace dcabot::media
