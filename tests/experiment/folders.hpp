#pragma once
// Helpers of the experiment tests: fresh temporary folders and folder contents.
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "dcabot/common/files.hpp"

namespace dcabot::experiment::testing {

/// An empty folder under /tmp, unique per process (ctest runs cases in parallel).
inline std::filesystem::path temp_dir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dcabot_" + prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

/// Every file below dir (relative path -> bytes).
inline std::map<std::string, std::string> tree(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).generic_string()] = read_file(e.path());
  return files;
}

}  // namespace dcabot::experiment::testing
