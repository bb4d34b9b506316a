#include "dcabot/cluster/submit.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "dcabot/common/files.hpp"

namespace dcabot::cluster {
namespace {
namespace fs = std::filesystem;

// A fresh folder per test (with a space, as users' paths have), removed after.
class SubmitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("dcabot cluster " + std::to_string(getpid()) + " " + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // An executable shell script at dir_/name.
  fs::path write_program(const std::string& name, const std::string& body) {
    const fs::path path = dir_ / name;
    write_file_atomic(path, "#!/bin/sh\n" + body);
    fs::permissions(path, fs::perms::owner_all);
    return path;
  }

  SlurmJobSpec spec() const {
    SlurmJobSpec s;
    s.config_file = dir_ / "exp one.yaml";
    s.out_dir = dir_ / "out dir";
    s.dcabot_exe = dir_ / "fake dcabot";
    s.tasks = 3;
    s.cpus_per_task = 2;
    return s;
  }

  fs::path dir_;
};

TEST_F(SubmitTest, RunProcessCapturesOutputAndExitCode) {
  const auto result = run_process({"sh", "-c", "printf 'out\\n'; printf 'err\\n' >&2; exit 3"});
  EXPECT_EQ(result.output, "out\n");
  EXPECT_EQ(result.exit_code, 3);
}

TEST_F(SubmitTest, RunProcessReportsASignalAs128Plus) {
  EXPECT_EQ(run_process({"sh", "-c", "kill -TERM $$"}).exit_code, 128 + 15);
}

TEST_F(SubmitTest, RunProcessThrowsForAMissingProgram) {
  EXPECT_THROW(run_process({(dir_ / "no such program").string()}), std::runtime_error);
  EXPECT_THROW(run_process({}), std::runtime_error);
}

TEST_F(SubmitTest, ShellQuoteSurvivesARealShell) {
  for (const std::string text : {"a b", "it's", "$HOME `x` \"q\" \\n", "", "'''", "100%"}) {
    const auto result = run_process({"sh", "-c", "printf %s " + shell_quote(text)});
    EXPECT_EQ(result.output, text);
  }
}

TEST_F(SubmitTest, SweepScriptRunsTheTasksShardWithPathsIntact) {
  SlurmJobSpec s = spec();
  s.overrides = {"experiment.name=it's mine"};
  write_program("fake dcabot", "for a in \"$@\"; do printf '%s\\n' \"$a\"; done\n");
  write_file_atomic(sweep_script_path(s), sweep_script(s));
  const auto result =
      run_process({"env", "SLURM_ARRAY_TASK_ID=1", "bash", sweep_script_path(s).string()});
  ASSERT_EQ(result.exit_code, 0);
  const std::string expected = "sweep\n" + s.config_file.string() + "\n--shard\n1/3\n--out\n" +
                               s.out_dir.string() + "\n-j\n2\n--set\nexperiment.name=it's mine\n";
  EXPECT_EQ(result.output, expected);
}

TEST_F(SubmitTest, MergeScriptRunsMergeOnTheFolder) {
  const SlurmJobSpec s = spec();
  write_program("fake dcabot", "for a in \"$@\"; do printf '%s\\n' \"$a\"; done\n");
  write_file_atomic(merge_script_path(s), merge_script(s));
  const auto result = run_process({"bash", merge_script_path(s).string()});
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.output, "merge\n" + s.out_dir.string() + "\n");
}

// A stand-in sbatch: logs its arguments, answers 4242;testcluster then 4243.
constexpr const char* kFakeSbatch = R"(log="$(dirname "$0")/calls.log"
for a in "$@"; do printf '[%s]' "$a" >>"$log"; done
echo >>"$log"
n=$(wc -l <"$log")
if [ "$n" -eq 1 ]; then echo '4242;testcluster'; else echo 4243; fi
)";

TEST_F(SubmitTest, SubmitsTheArrayThenTheMergeAfteranyIt) {
  const fs::path sbatch = write_program("fake sbatch", kFakeSbatch);
  const SlurmJobSpec s = spec();
  const SubmittedJobs jobs = submit(s, sbatch.string());
  EXPECT_EQ(jobs.array_job_id, 4242u);
  EXPECT_EQ(jobs.merge_job_id, 4243u);
  const std::string expected = "[--parsable][" + sweep_script_path(s).string() + "]\n" +
                               "[--parsable][--dependency=afterany:4242][" +
                               merge_script_path(s).string() + "]\n";
  EXPECT_EQ(read_file(dir_ / "calls.log"), expected);
}

TEST_F(SubmitTest, AFailedArraySubmissionThrows) {
  const fs::path sbatch = write_program("fake sbatch", "echo 'sbatch: error: nope' >&2; exit 1\n");
  EXPECT_THROW(submit(spec(), sbatch.string()), std::runtime_error);
}

TEST_F(SubmitTest, AFailedMergeSubmissionNamesTheQueuedArray) {
  const fs::path sbatch = write_program(
      "fake sbatch", "if [ \"$2\" = --dependency=afterany:77 ]; then exit 1; fi\necho 77\n");
  try {
    submit(spec(), sbatch.string());
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scancel 77"), std::string::npos) << e.what();
  }
}

TEST_F(SubmitTest, UnparsableSbatchOutputThrows) {
  const fs::path sbatch = write_program("fake sbatch", "echo 'Submitted batch job 5'\n");
  EXPECT_THROW(submit(spec(), sbatch.string()), std::runtime_error);
}

}  // namespace
}  // namespace dcabot::cluster
