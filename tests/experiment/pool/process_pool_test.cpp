// The worker processes of a sweep: each index runs once, in a child, with its
// reports relayed; a task that throws or a worker that dies fails only its task.
#include "dcabot/pool/process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "../folders.hpp"

namespace dcabot::experiment {
namespace {
namespace fs = std::filesystem;

/// A fresh folder, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(testing::temp_dir("pool", name)) {
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

struct Recorded final : TaskReport {
  double sim_s = 0;
  std::multiset<std::string> lines;
  void add_sim_seconds(double s) override { sim_s += s; }
  void run_finished(const std::string& line) override { lines.insert(line); }
};

/// Each task leaves a file named by its index holding its process id.
PoolTask marking_task(const fs::path& dir) {
  return [dir](std::size_t i, TaskReport& report) {
    std::ofstream(dir / std::to_string(i)) << ::getpid();
    report.add_sim_seconds(1.5);
    report.run_finished("task " + std::to_string(i));
    ::usleep(2000);  // both workers get work before either finishes
  };
}

pid_t pid_in(const fs::path& file) {
  pid_t pid = 0;
  std::ifstream(file) >> pid;
  return pid;
}

TEST(ProcessPool, RunsEveryIndexOnceInChildProcessesAndRelaysTheirReports) {
  const TempDir dir("relay");
  ProcessPool pool(2, marking_task(dir.path));
  Recorded report;
  EXPECT_TRUE(pool.run(9, report).empty());
  std::set<pid_t> pids;
  for (int i = 0; i < 9; ++i) {
    ASSERT_TRUE(fs::exists(dir.path / std::to_string(i))) << i;
    pids.insert(pid_in(dir.path / std::to_string(i)));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 9);
  EXPECT_EQ(pids.size(), 2u);
  EXPECT_EQ(pids.count(::getpid()), 0u);
  EXPECT_DOUBLE_EQ(report.sim_s, 9 * 1.5);
  std::multiset<std::string> want;
  for (int i = 0; i < 9; ++i) want.insert("task " + std::to_string(i));
  EXPECT_EQ(report.lines, want);
}

TEST(ProcessPool, AThrowingTaskFailsWithItsMessageAndTheOthersRun) {
  const TempDir dir("throw");
  const PoolTask mark = marking_task(dir.path);
  ProcessPool pool(2, [&](std::size_t i, TaskReport& report) {
    if (i == 3) throw std::runtime_error("run 3 could not start");
    mark(i, report);
  });
  Recorded report;
  const auto failures = pool.run(6, report);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].index, 3u);
  EXPECT_EQ(failures[0].what, "run 3 could not start");
  for (int i : {0, 1, 2, 4, 5}) EXPECT_TRUE(fs::exists(dir.path / std::to_string(i))) << i;
}

TEST(ProcessPool, AWorkerThatDiesFailsItsTaskAndTheOtherWorkerFinishesTheRest) {
  const TempDir dir("kill");
  const PoolTask mark = marking_task(dir.path);
  ProcessPool pool(2, [&](std::size_t i, TaskReport& report) {
    if (i == 1) ::raise(SIGKILL);
    mark(i, report);
  });
  Recorded report;
  const auto failures = pool.run(7, report);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].index, 1u);
  EXPECT_NE(failures[0].what.find("killed by signal 9"), std::string::npos) << failures[0].what;
  for (int i : {0, 2, 3, 4, 5, 6}) EXPECT_TRUE(fs::exists(dir.path / std::to_string(i))) << i;
}

TEST(ProcessPool, WhenEveryWorkerHasDiedTheTasksLeftFailNamingWhy) {
  ProcessPool pool(1, [](std::size_t, TaskReport&) { ::_exit(3); });
  Recorded report;
  const auto failures = pool.run(3, report);
  ASSERT_EQ(failures.size(), 3u);
  EXPECT_NE(failures[0].what.find("exited with status 3"), std::string::npos) << failures[0].what;
  EXPECT_EQ(failures[1].what, "no worker process was left to run it");
  EXPECT_EQ(failures[2].index, 2u);
}

}  // namespace
}  // namespace dcabot::experiment
