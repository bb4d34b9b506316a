#include "dcabot/config/locations.hpp"

namespace dcabot::config {
namespace {

/// "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> "".
std::string_view parent_of(std::string_view key) {
  const auto cut = key.find_last_of(".[");
  return cut == std::string_view::npos ? std::string_view{} : key.substr(0, cut);
}

}  // namespace

std::optional<Location> KeyLocations::find(std::string_view key_path) const {
  for (std::string_view key = key_path; !key.empty(); key = parent_of(key)) {
    if (const auto it = by_key.find(key); it != by_key.end()) return it->second;
  }
  return std::nullopt;
}

std::string located_message(const Config& config, std::string_view key_path,
                            const std::string& what) {
  const std::string key(key_path);
  if (!config.locations) {
    return located(config.source_file.empty() ? "(configuration)" : config.source_file, 0, 0, key,
                   what);
  }
  if (const auto where = config.locations->find(key_path))
    return located(where->file, where->line, where->column, key, what);
  return located(config.locations->file, 0, 0, key, what);
}

InputError located_error(const Config& config, std::string_view key_path, const std::string& what) {
  return InputError(located_message(config, key_path, what));
}

}  // namespace dcabot::config
