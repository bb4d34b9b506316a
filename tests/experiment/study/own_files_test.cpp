// Issue 24, class 2: dcabot deletes only what it recorded writing, follows no
// symbolic link below --out, replaces no top-level file of the user's, and two
// writers of one folder are one too many.
#include "dcabot/record/own_files.hpp"
#include "dcabot/study/top_files.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <vector>

#include "../folders.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/study/sweep.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = testing::temp_dir("own", name);
  fs::create_directories(dir);
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(OwnFiles, TheFilesARunWrites) {
  for (const char* name :
       {"config.yaml", "stream.bin.part", "signals.csv.tmp", "run.done", "run.partial", "error.txt",
        "fpfn_truepose.csv", "camera.part.avi", "sensors.bin.part", "localisation.csv"})
    EXPECT_TRUE(own_run_file(name)) << name;
  for (const char* name :
       {"precious.txt", "config.yaml.bak", "run.done.old", ".tmp", "notes.part", "stream.bin~"})
    EXPECT_FALSE(own_run_file(name)) << name;
}

TEST(OwnFiles, ARunFolderHoldingAnythingElseIsRefusedUnlessForced) {
  const fs::path root = temp_dir("run_folder");
  const fs::path run = root / "M030/run0";
  write_file_atomic(run / "config.yaml", "x");  // an interrupted run's own files
  write_file_atomic(run / "stream.bin.part", "x");
  write_file_atomic(run / "precious.txt", "mine");  // no run.done: still refused
  std::ostringstream log;
  const std::string refused =
      error_of([&] { check_run_folder(root, "M030/run0", false, log, "sweep"); });
  EXPECT_NE(refused.find((run / "precious.txt").string() + ": not a file dcabot writes"),
            std::string::npos)
      << refused;
  EXPECT_EQ(read_file(run / "precious.txt"), "mine");
  fs::create_directories(run / "photos");  // a folder is never a run's
  EXPECT_NE(error_of([&] {
              check_run_folder(root, "M030/run0", false, log, "sweep");
            }).find("(and 1 more entries)"),
            std::string::npos);
  check_run_folder(root, "M030/run0", true, log, "sweep");
  EXPECT_FALSE(fs::exists(run / "precious.txt"));
  EXPECT_FALSE(fs::exists(run / "photos"));
  EXPECT_TRUE(fs::exists(run / "config.yaml"));  // its own files: clear_run_folder's
  EXPECT_NE(log.str().find((run / "precious.txt").string() + ": removed (--force)"),
            std::string::npos)
      << log.str();
  check_run_folder(root, "M030/run0", false, log, "sweep");  // own files only: accepted
  check_run_folder(root, "M045/run0", false, log, "sweep");  // nothing there yet
  fs::remove_all(root);
}

TEST(OwnFiles, ANameListedInRunDoneIsTheRuns) {
  const fs::path root = temp_dir("listed");
  write_file_atomic(root / "run0/run.done",
                    "files:\n  extra.csv: {bytes: 1, fnv1a64: 0000000000000000}\n");
  write_file_atomic(root / "run0/extra.csv", "x");
  std::ostringstream log;
  check_run_folder(root, "run0", false, log, "train");
  EXPECT_TRUE(log.str().empty());
  fs::remove_all(root);
}

TEST(OwnFiles, NoSymbolicLinkBelowOutIsFollowedEvenWhenForced) {
  const fs::path root = temp_dir("links");
  const fs::path outside = temp_dir("links_outside");
  write_file_atomic(outside / "run0/config.yaml", "the user's data");
  write_file_atomic(outside / "run0/precious.txt", "the user's data");
  fs::create_directory_symlink(outside, root / "M030");  // a level that is a link
  for (bool force : {false, true}) {
    std::ostringstream log;
    const std::string e =
        error_of([&] { check_run_folder(root, "M030/run0", force, log, "sweep"); });
    EXPECT_NE(e.find((root / "M030").string() + ": a symbolic link inside the output folder"),
              std::string::npos)
        << e;
  }
  EXPECT_TRUE(fs::exists(outside / "run0/precious.txt"));
  // A link inside a run folder is not the run's file either: --force removes the link only.
  fs::remove(root / "M030");
  write_file_atomic(outside / "target.txt", "kept");
  fs::create_directories(root / "M030/run0");
  fs::create_symlink(outside / "target.txt", root / "M030/run0/signals.csv");
  std::ostringstream log;
  EXPECT_NE(error_of([&] {
              check_run_folder(root, "M030/run0", false, log, "sweep");
            }).find("signals.csv: a symbolic link"),
            std::string::npos);
  check_run_folder(root, "M030/run0", true, log, "sweep");
  EXPECT_FALSE(fs::exists(fs::symlink_status(root / "M030/run0/signals.csv")));
  EXPECT_EQ(read_file(outside / "target.txt"), "kept");
  fs::remove_all(root), fs::remove_all(outside);
}

TEST(OwnFiles, OutMustBeAFolderOfThisRunsFiles) {
  const fs::path root = temp_dir("out");
  write_file_atomic(root / "a_file", "x");
  std::ostringstream log;
  EXPECT_NE(error_of([&] {
              check_out_folder(root / "a_file", "", false, log, "run");
            }).find("--out names a file, not a folder"),
            std::string::npos);
  // A sweep folder is not a run folder: its config.yaml is not replaced.
  write_file_atomic(root / "sweep/config.yaml", "the sweep's");
  fs::create_directories(root / "sweep/M030");
  EXPECT_NE(error_of([&] {
              check_out_folder(root / "sweep", "", false, log, "run");
            }).find("sweep/M030: a folder"),
            std::string::npos);
  EXPECT_EQ(read_file(root / "sweep/config.yaml"), "the sweep's");
  fs::remove_all(root);
}

TEST(OwnFiles, TopLevelFilesAreDcabotsOnlyWhenSweepFilesListsThem) {
  const Design design =
      make_design(config::load_config(kRoot / "experiments.yaml",
                                      {"experiment.medians=[30]", "experiment.runs_per_median=1"}),
                  false);
  const fs::path dir = temp_dir("top");
  write_file_atomic(dir / "config.yaml", "sweep");
  write_file_atomic(dir / "summary.csv", "old");
  write_file_atomic(dir / "report.md.tmp", "a cut write");
  write_file_atomic(dir / "M045", "a file named like no level of this design");
  write_file_atomic(dir / "M030", "a file where a level belongs: its runs fail, merge skips it");
  // summary.csv and M045: no sweep.files yet
  std::vector<std::string> names;
  for (const auto& [name, inode] : foreign_top_files(dir, design)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"M045", "summary.csv"}));
  fs::remove(dir / "M045");
  record_top_files(dir, {}, design);
  EXPECT_EQ(read_file(dir / kSweepFilesFile).substr(read_file(dir / kSweepFilesFile).rfind("\n#")),
            "\n# these (and config.yaml); any other file here is the user's.\nsummary.csv\n");
  EXPECT_TRUE(foreign_top_files(dir, design).empty());
  write_file_atomic(dir / "report.md", "my own notes");
  const ForeignFiles foreign = foreign_top_files(dir, design);
  ASSERT_EQ(foreign.count("report.md"), 1u);
  std::ostringstream log;
  EXPECT_NE(error_of([&] {
              check_top_files(dir, foreign, false, log);
            }).find("report.md: not written by dcabot (not in sweep.files)"),
            std::string::npos);
  // Forced, and left alone (same inode): still the user's, not listed.
  check_top_files(dir, foreign, true, log);
  record_top_files(dir, foreign, design);
  EXPECT_EQ(foreign_top_files(dir, design).count("report.md"), 1u);
  // Forced and replaced (a new inode): now dcabot's.
  write_file_atomic(dir / "report.md", "dcabot's report");
  record_top_files(dir, foreign, design);
  EXPECT_TRUE(foreign_top_files(dir, design).empty());
  fs::remove_all(dir);
}

TEST(OwnFiles, ASecondWriterOfAFolderIsRefusedAtOnce) {
  const fs::path dir = temp_dir("lock");
  {
    const FolderLock first(dir, "sweep");
    EXPECT_NE(error_of([&] { FolderLock second(dir, "sweep"); }).find("another dcabot is writing"),
              std::string::npos);
    const pid_t child = fork();  // another process: flock's own case
    if (child == 0) {
      try {
        FolderLock other(dir, "sweep");
      } catch (const InputError&) {
        _exit(2);
      }
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_EQ(WEXITSTATUS(status), 2);
  }
  const FolderLock again(dir, "sweep");  // released with the first
  fs::remove_all(dir);
}

TEST(OwnFiles, ShardsOfOneSweepShareTheLockAndExcludeAWholeSweep) {
  const fs::path dir = temp_dir("shards");
  constexpr auto shared = FolderLock::Share::shared;
  {
    const FolderLock shard0(dir, "sweep", shared);
    const FolderLock shard1(dir, "sweep", shared);  // a Slurm array's tasks side by side
    EXPECT_NE(error_of([&] { FolderLock whole(dir, "sweep"); }).find("another dcabot is writing"),
              std::string::npos);
    EXPECT_NE(error_of([&] { FolderLock merge(dir, "merge"); }).find("another dcabot is writing"),
              std::string::npos);
  }
  {
    const FolderLock whole(dir, "sweep");
    EXPECT_NE(
        error_of([&] { FolderLock shard(dir, "sweep", shared); }).find("another dcabot is writing"),
        std::string::npos);
  }
  fs::remove_all(dir);
}

// The whole chain on a 2 s sweep: a user's file in a run folder and a
// report.md of the user's are refused before any run; run and replay --out too.
TEST(OwnFiles, SweepRunAndReplayRefuseTheUsersFiles) {
  const config::Config c = config::load_config(
      kRoot / "experiments.yaml",
      {"experiment.medians=[30]", "experiment.runs_per_median=1", "experiment.duration_s=2"});
  const fs::path dir = temp_dir("sweep");
  write_file_atomic(dir / "M030/run0/precious.txt", "mine");
  std::ostringstream log;
  SweepOptions o;
  o.out = dir, o.jobs = 1, o.figures = false, o.log = &log, o.progress = ProgressStyle::quiet;
  EXPECT_NE(error_of([&] { sweep(c, o); }).find("precious.txt: not a file dcabot writes"),
            std::string::npos);
  EXPECT_EQ(read_file(dir / "M030/run0/precious.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir / "M030/run0/config.yaml"));  // refused before the run
  fs::remove(dir / "M030/run0/precious.txt");
  write_file_atomic(dir / "report.md", "my report");
  EXPECT_NE(error_of([&] { sweep(c, o); }).find("report.md: not written by dcabot"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "M030/run0/config.yaml"));
  o.force = true;
  EXPECT_EQ(sweep(c, o).ran, 1);
  EXPECT_NE(read_file(dir / "report.md"), "my report");  // replaced, as --force said
  EXPECT_NE(read_file(dir / kSweepFilesFile).find("\nreport.md\n"), std::string::npos);
  o.force = false;
  EXPECT_EQ(sweep(c, o).skipped, 1);  // dcabot's own files now: no refusal

  const fs::path out = dir / "replayed";
  write_file_atomic(out / "precious.txt", "mine");
  ReplayOptions r;
  r.source = ReplaySource::stream;
  EXPECT_NE(error_of([&] { replay_run(dir / "M030/run0", out, r); }).find("precious.txt"),
            std::string::npos);
  EXPECT_EQ(read_file(out / "precious.txt"), "mine");
  std::ostringstream replay_log;
  r.force = true, r.log = &replay_log;
  replay_run(dir / "M030/run0", out, r);
  EXPECT_FALSE(fs::exists(out / "precious.txt"));
  EXPECT_NE(replay_log.str().find("precious.txt: removed (--force)"), std::string::npos);
  // A complete run of another configuration is not replaced silently.
  r.force = false, r.overrides = {"dca.migration.median=60"};
  EXPECT_NE(error_of([&] {
              replay_run(dir / "M030/run0", out, r);
            }).find("holds a complete run made with a different configuration"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
