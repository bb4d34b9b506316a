#pragma once
// Where each key of a loaded configuration was written, so that an error
// found after loading (a training image that does not decode, a device that
// does not answer) is reported at the key's file:line:column like the
// loader's own errors:
//
//   throw config::located_error(config, "robot.vision.training_image", "cannot decode the PNG");
//   // experiments.yaml:21:21: robot.vision.training_image: cannot decode the PNG
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "dcabot/common/error.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::config {

struct Location {
  std::string file;  ///< as the user named it; "--set" for a command-line override
  int line{0};       ///< 1-based; 0 when not known
  int column{0};     ///< 1-based; 0 when not known
};

/// Filled by the loader: every key (and list item, as `key[i]`) read from a
/// file or --set, by its full path (`scenario.cylinders[1].x_m`).
struct KeyLocations {
  std::string file;  ///< the experiment file, for keys that kept their defaults
  std::map<std::string, Location, std::less<>> by_key;

  /// The key's own location, else the nearest enclosing key that was written.
  std::optional<Location> find(std::string_view key_path) const;
};

/// "file:line:column: key_path: what" at the key, or at the nearest enclosing
/// section written, or naming only the file when the key kept its default.
std::string located_message(const Config& config, std::string_view key_path,
                            const std::string& what);

/// The same as an InputError (exit status 2), ready to throw.
InputError located_error(const Config& config, std::string_view key_path, const std::string& what);

}  // namespace dcabot::config
