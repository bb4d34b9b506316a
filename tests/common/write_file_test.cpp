// Issue 24, class 10: a write that fails leaves no NAME.tmp and says why;
// the UTF-8 check the loader runs before yaml-cpp.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "dcabot/common/files.hpp"
#include "dcabot/common/utf8.hpp"

namespace dcabot {
namespace {
namespace fs = std::filesystem;

// A full disk, as far as this process can see one: files may not grow past 4 KiB.
class SmallFileLimit {
 public:
  SmallFileLimit() {
    previous_signal_ = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
    getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit small = previous_;
    small.rlim_cur = 4096;
    setrlimit(RLIMIT_FSIZE, &small);
  }
  ~SmallFileLimit() {
    setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_signal_);
  }

 private:
  rlimit previous_{};
  void (*previous_signal_)(int){};
};

TEST(WriteFileAtomic, AFailedWriteRemovesItsTempFileAndSaysWhy) {
  const fs::path dir = fs::temp_directory_path() / ("dcabot_write_" + std::to_string(getpid()));
  fs::create_directories(dir);
  write_file_atomic(dir / "summary.csv", "the old one");
  std::string message;
  {
    SmallFileLimit limit;
    try {
      write_file_atomic(dir / "summary.csv", std::string(1 << 20, 'x'));
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, "write failed: " + (dir / "summary.csv.tmp").string() + ": File too large");
  EXPECT_FALSE(fs::exists(dir / "summary.csv.tmp"));
  EXPECT_EQ(read_file(dir / "summary.csv"), "the old one");  // the previous file is whole
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, APlantedTempLinkIsNotWrittenThrough) {
  const fs::path dir = fs::temp_directory_path() / ("dcabot_planted_" + std::to_string(getpid()));
  fs::create_directories(dir);
  write_file_atomic(dir / "precious.txt", "mine");
  fs::create_symlink(dir / "precious.txt", dir / "summary.csv.tmp");  // in a received folder
  write_file_atomic(dir / "summary.csv", "dcabot's");
  EXPECT_EQ(read_file(dir / "precious.txt"), "mine");
  EXPECT_EQ(read_file(dir / "summary.csv"), "dcabot's");
  EXPECT_FALSE(fs::is_symlink(dir / "summary.csv"));
  fs::remove_all(dir);
}

TEST(Utf8, FirstInvalidByte) {
  EXPECT_EQ(invalid_utf8_at("plain ascii"), std::nullopt);
  EXPECT_EQ(invalid_utf8_at("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82"), std::nullopt);
  EXPECT_EQ(invalid_utf8_at("caf\xe9"), 3u);                         // Latin-1
  EXPECT_EQ(invalid_utf8_at("ab\xc3"), 2u);                          // cut short
  EXPECT_EQ(invalid_utf8_at("\xc0\xaf"), 0u);                        // overlong '/'
  EXPECT_EQ(invalid_utf8_at("\xe0\x80\xaf"), 0u);                    // overlong, three bytes
  EXPECT_EQ(invalid_utf8_at("x\xed\xa0\x80"), 1u);                   // a surrogate
  EXPECT_EQ(invalid_utf8_at("\xf4\x90\x80\x80"), 0u);                // beyond U+10FFFF
  EXPECT_EQ(invalid_utf8_at("\xe2\x82"), 0u);                        // cut short
  EXPECT_EQ(invalid_utf8_at("ok\xe2\x28\xa1"), 2u);                  // a bad continuation
  EXPECT_EQ(invalid_utf8_at(std::string("a\0b", 3)), std::nullopt);  // NUL is ASCII
}

}  // namespace
}  // namespace dcabot
