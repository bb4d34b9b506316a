#pragma once
// What dcabot may replace at the top of a sweep folder (issue 24, class 2):
// the files its sweep.files lists (record's own_files.hpp has the rule for
// run folders).
#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>

#include "dcabot/study/design.hpp"

namespace dcabot::experiment {

/// The sweep-level manifest: one name a line, the top-level files merge wrote.
inline constexpr const char* kSweepFilesFile = "sweep.files";

/// Top-level entries of a sweep folder that dcabot did not write, by name, with
/// their inode: regular files and symbolic links not in sweep.files, other than
/// config.yaml (the sweep's, judged by check_sweep_config), sweep.files, NAME.tmp
/// and the design's top folder names (a file there makes its runs fail, not merge
/// write over it).
using ForeignFiles = std::map<std::string, std::uint64_t>;
ForeignFiles foreign_top_files(const std::filesystem::path& dir, const Design& design);

/// Before merge writes: refuses (InputError) when `foreign` is not empty,
/// naming the first, unless `force` (then each may be replaced, said in `log`).
void check_top_files(const std::filesystem::path& dir, const ForeignFiles& foreign, bool force,
                     std::ostream& log);

/// After merge: sweep.files lists every top-level regular file now in `dir`
/// but config.yaml, the design's top folder names and those of `foreign_before`
/// that merge left alone (same inode).
void record_top_files(const std::filesystem::path& dir, const ForeignFiles& foreign_before,
                      const Design& design);

}  // namespace dcabot::experiment
