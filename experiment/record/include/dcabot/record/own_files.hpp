#pragma once
// What dcabot may delete or replace (issue 24, class 2). One rule: dcabot
// deletes only files it recorded writing. In a run folder those are the files
// a run writes (config.yaml, the recordings, fpfn*.csv, run.done, run.partial,
// error.txt, each also as NAME.part and NAME.tmp) and whatever its run.done or
// run.partial lists; at the top of a sweep folder, the files its sweep.files
// lists. Anything else is the user's: refused (InputError, exit 2) naming it,
// unless --force, which says what it removes. No symbolic link below --out is
// followed. (The sweep folder's top level: study's top_files.hpp.)
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace dcabot::experiment {

/// The files a run writes in its folder (each also as NAME.part and NAME.tmp).
const std::vector<std::string>& run_file_names();

/// Whether `name`, an entry of a run folder, is one of those (or its .part, .tmp).
bool own_run_file(const std::string& name);

/// Whether `name`, an entry of a run folder, is a fleet robot's folder (robot0, robot1, ...),
/// itself a run folder.
bool is_robot_folder(const std::string& name);

/// Refuses (InputError) a symbolic link at `root / relative` or at any folder
/// between it and `root` (`root` itself, the user's --out, may be one).
void refuse_links(const std::filesystem::path& root, const std::filesystem::path& relative);

/// --out naming something that is not a folder: InputError.
void check_out_dir(const std::filesystem::path& dir);

/// Makes `root / relative` ready for a run, or refuses: a symbolic link on the
/// way (`relative` and each folder above it up to `root`) is always refused; a
/// file where the folder belongs, or an entry that is not the run's
/// (own_run_file, the names its run.done/run.partial lists; a folder or a
/// symbolic link never is), is refused unless `force`, which removes it and
/// says so in `log`. Leaves the run's own files (clear_run_folder removes them).
void check_run_folder(const std::filesystem::path& root, const std::filesystem::path& relative,
                      bool force, std::ostream& log, const char* who);

/// `run --out DIR` and `replay --out DIR`: DIR must be a folder (a file there:
/// InputError) and, as check_run_folder, hold only a run's files; a complete
/// run (run.done) made with another configuration than `config_yaml` is
/// refused too unless `force` (it is then replaced, said in `log`).
void check_out_folder(const std::filesystem::path& dir, const std::string& config_yaml, bool force,
                      std::ostream& log, const char* who);

/// An advisory lock (flock) on a folder, held while a sweep, merge, run or
/// replay writes into it: a second one exits 2 at once (InputError) instead
/// of writing the same files. Released by the destructor (or the process's end).
/// The shards of one sweep (`--shard I/N`, a Slurm array) write their own
/// runs side by side, so they share the lock: they exclude a whole sweep, a
/// merge or a run, and not each other.
class FolderLock {
 public:
  enum class Share { exclusive, shared };
  FolderLock(const std::filesystem::path& dir, const char* who, Share share = Share::exclusive);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_{-1};
};

}  // namespace dcabot::experiment
