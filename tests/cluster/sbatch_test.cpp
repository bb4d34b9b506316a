#include "dcabot/cluster/sbatch.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "dcabot/common/error.hpp"

namespace dcabot::cluster {
namespace {

SlurmJobSpec spaced_spec() {
  SlurmJobSpec spec;
  spec.config_file = "/data/exp one.yaml";
  spec.out_dir = "/scratch/it's 100%";
  spec.dcabot_exe = "/opt/my build/dcabot";
  spec.tasks = 3;
  spec.cpus_per_task = 4;
  spec.time_limit = "0-02:30";
  return spec;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool has_line(const std::string& text, const std::string& line) {
  const auto lines = lines_of(text);
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

TEST(ShellQuote, WrapsInSingleQuotesAndEscapesThem) {
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("$HOME \"x\""), "'$HOME \"x\"'");
}

TEST(ArrayOption, CoversZeroToTasksMinusOne) {
  EXPECT_EQ(array_option(1), "--array=0-0");
  EXPECT_EQ(array_option(3), "--array=0-2");
  EXPECT_EQ(array_option(250), "--array=0-249");
}

TEST(DependencyOption, IsAfteranyOnTheArrayJob) {
  EXPECT_EQ(dependency_option(12345), "--dependency=afterany:12345");
}

TEST(SweepScript, RunsOneShardPerArrayTask) {
  const std::string script = sweep_script(spaced_spec());
  const auto lines = lines_of(script);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "#!/bin/bash");
  EXPECT_TRUE(has_line(script, "#SBATCH --array=0-2"));
  EXPECT_TRUE(has_line(script, "#SBATCH --cpus-per-task=4"));
  EXPECT_TRUE(has_line(script, "#SBATCH --time=0-02:30"));
  EXPECT_TRUE(has_line(script, "#SBATCH --job-name=dcabot-sweep"));
  // '%' doubled for Slurm's file name patterns, the quote escaped for the shell.
  EXPECT_TRUE(has_line(script, "#SBATCH --output='/scratch/it'\\''s 100%%/slurm/sweep-%A_%a.out'"));
  EXPECT_TRUE(has_line(script,
                       "exec '/opt/my build/dcabot' sweep '/data/exp one.yaml' --shard "
                       "\"${SLURM_ARRAY_TASK_ID}/3\" --out '/scratch/it'\\''s 100%' -j 4"));
  EXPECT_EQ(script.find("--partition"), std::string::npos);
  EXPECT_EQ(script.find("#SBATCH --dependency"), std::string::npos);  // given at submit time
}

TEST(SweepScript, CarriesPartitionAndOverrides) {
  SlurmJobSpec spec = spaced_spec();
  spec.partition = "short";
  spec.overrides = {"experiment.duration_s=20", "dca.cells=200"};
  const std::string script = sweep_script(spec);
  EXPECT_TRUE(has_line(script, "#SBATCH --partition=short"));
  EXPECT_NE(script.find("-j 4 --set 'experiment.duration_s=20' --set 'dca.cells=200'\n"),
            std::string::npos);
}

TEST(MergeScript, MergesTheSharedFolderWithoutAnArray) {
  SlurmJobSpec spec = spaced_spec();
  spec.partition = "short";
  const std::string script = merge_script(spec);
  EXPECT_TRUE(has_line(script, "#SBATCH --job-name=dcabot-merge"));
  EXPECT_TRUE(has_line(script, "#SBATCH --partition=short"));
  EXPECT_TRUE(has_line(script, "#SBATCH --cpus-per-task=1"));
  EXPECT_TRUE(has_line(script, "#SBATCH --output='/scratch/it'\\''s 100%%/slurm/merge-%j.out'"));
  EXPECT_TRUE(has_line(script, "exec '/opt/my build/dcabot' merge '/scratch/it'\\''s 100%'"));
  EXPECT_EQ(script.find("--array"), std::string::npos);
}

TEST(ScriptPaths, LiveInTheSlurmFolderOfTheSweep) {
  const SlurmJobSpec spec = spaced_spec();
  EXPECT_EQ(sweep_script_path(spec), "/scratch/it's 100%/slurm/sweep.sbatch");
  EXPECT_EQ(merge_script_path(spec), "/scratch/it's 100%/slurm/merge.sbatch");
}

TEST(ParseJobId, ReadsPlainAndClusterForms) {
  EXPECT_EQ(parse_job_id("12345\n"), 12345u);
  EXPECT_EQ(parse_job_id("12345;cluster\n"), 12345u);
  EXPECT_EQ(parse_job_id("  7;dcabot  \n"), 7u);
  EXPECT_EQ(parse_job_id("18446744073709551615"), 18446744073709551615u);
}

TEST(ParseJobId, RejectsAnythingElse) {
  for (const char* bad : {"", "\n", "abc", "12a", "12;", ";cluster", "1 2", "-5", "+5", "0",
                          "Submitted batch job 5", "12;a b", "18446744073709551616"}) {
    EXPECT_THROW(parse_job_id(bad), std::runtime_error) << "'" << bad << "'";
  }
}

TEST(TimeLimit, AcceptsSlurmFormats) {
  for (const char* good : {"30", "0", "90:00", "1:00:00", "100:59:59", "2-12", "2-0:30",
                           "2-12:30:15", "UNLIMITED", "INFINITE"}) {
    EXPECT_TRUE(is_valid_time_limit(good)) << good;
  }
}

TEST(TimeLimit, RejectsMalformed) {
  for (const char* bad : {"", "1h", "-1", ":30", "30:", "1:60", "1:00:60", "1:2:3:4", "2-24", "2-",
                          "-2", "2-1:2:3:4", "1-2-3", "unlimited", " 30", "1:123"}) {
    EXPECT_FALSE(is_valid_time_limit(bad)) << "'" << bad << "'";
  }
}

TEST(Validate, AcceptsAGoodSpec) { EXPECT_NO_THROW(validate(spaced_spec())); }

TEST(Validate, RejectsBadFieldsAsInputErrors) {
  const auto rejects = [](auto change) {
    SlurmJobSpec spec = spaced_spec();
    change(spec);
    EXPECT_THROW(validate(spec), InputError);
  };
  rejects([](SlurmJobSpec& s) { s.tasks = 0; });
  rejects([](SlurmJobSpec& s) { s.cpus_per_task = 0; });
  rejects([](SlurmJobSpec& s) { s.time_limit = "1 hour"; });
  rejects([](SlurmJobSpec& s) { s.partition = "a b"; });
  rejects([](SlurmJobSpec& s) { s.partition = "x\n#SBATCH --mem=1"; });
  rejects([](SlurmJobSpec& s) { s.out_dir = "relative/out"; });
  rejects([](SlurmJobSpec& s) { s.config_file = "/a\\b.yaml"; });
  rejects([](SlurmJobSpec& s) { s.dcabot_exe = ""; });
  rejects([](SlurmJobSpec& s) { s.job_name = ""; });
}

TEST(SweepRunCount, IsMediansTimesRuns) {
  config::Config config;  // the paper's 5 medians x 3 runs
  EXPECT_EQ(sweep_run_count(config), 15);
  config.experiment.medians = {30, 60};
  config.experiment.runs_per_median = 2;
  EXPECT_EQ(sweep_run_count(config), 4);
}

}  // namespace
}  // namespace dcabot::cluster
