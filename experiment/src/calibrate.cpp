#include "dcabot/experiment/calibrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/locations.hpp"
#include "dcabot/robot/controller.hpp"
#include "device.hpp"
#include "run_loop.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double index = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(index));
  const auto hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (values[hi] - values[lo]) * (index - static_cast<double>(lo));
}

}  // namespace

Calibration calibrate(const config::Config& c, double duration_s,
                      const std::function<void(double)>& on_second) {
  DeviceHandle handle = make_device(c, derive_seed(c.experiment.seed, "calibrate-world"));
  robot::Controller controller(c, derive_seed(c.experiment.seed, "calibrate-behaviour"),
                               derive_seed(c.experiment.seed, "calibrate-dca"));
  Calibration out;
  out.duration_s = duration_s;
  std::vector<double> areas;
  const auto cycles =
      static_cast<std::uint64_t>(std::llround(duration_s * c.robot.controller.rate_hz));
  RunHooks hooks;
  hooks.on_second = on_second;
  run_loop(
      *handle.device, controller_step(controller), cycles,
      [&](const robot::SensorFrame& frame, const robot::CycleRecord& record) {
        if (!frame.camera) return;
        ++out.frames;
        if (record.area_px > 0) areas.push_back(record.area_px);
      },
      hooks);
  out.frames_with_pink = static_cast<int>(areas.size());
  if (areas.empty())
    throw std::runtime_error(fmt::format(
        "calibrate: no pink region in any of {} camera frames; check the training image and the "
        "scenario",
        out.frames));
  out.median_area_px = percentile(areas, 0.5);
  out.p95_area_px = percentile(areas, 0.95);
  out.max_area_px = percentile(areas, 1.0);
  out.pamp_scale = 100.0 / out.p95_area_px;
  return out;
}

namespace {

constexpr const char* kScaleKey = "robot.vision.pamp_scale";

/// The byte offset of (1-based) line:column in `text`, or npos.
std::size_t offset_of(const std::string& text, int line, int column) {
  std::size_t at = 0;
  for (int l = 1; l < line; ++l) {
    at = text.find('\n', at);
    if (at == std::string::npos) return at;
    ++at;
  }
  at += static_cast<std::size_t>(column - 1);
  return at < text.size() ? at : std::string::npos;
}

/// Where the loader read robot.vision.pamp_scale's value in `file` (the yaml-cpp
/// mark of its node, block or flow style alike): [begin, end) of the number, or
/// InputError saying why it cannot be edited safely.
std::pair<std::size_t, std::size_t> scale_token(const std::filesystem::path& file,
                                                const std::string& text,
                                                const config::Location& where) {
  auto refuse = [&](const std::string& why) {
    return InputError(located(file.string(), where.line, where.column, kScaleKey,
                              why + ": set it by hand (calibrate printed the value)"));
  };
  const std::size_t begin = offset_of(text, where.line, where.column);
  if (begin == std::string::npos) throw refuse("the loader's location is not in the file");
  std::size_t end = begin;
  while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) ||
                               text[end] == '.' || text[end] == '+' || text[end] == '-'))
    ++end;
  double old = 0;
  const auto [ptr, ec] = std::from_chars(text.data() + begin, text.data() + end, old);
  if (end == begin || ec != std::errc() || ptr != text.data() + end)
    throw refuse("the value there is not a plain number (quoted, an alias or a tag)");
  return {begin, end};
}

}  // namespace

void write_pamp_scale(const std::filesystem::path& file, double pamp_scale) {
  const config::Config loaded = config::load_config(file);  // no --set: where the file has it
  std::string text = read_file(file);
  const std::string value = fmt::format("{:.6g}", pamp_scale);
  if (!loaded.locations) throw std::logic_error("load_config recorded no key locations");
  const auto& by_key = loaded.locations->by_key;
  if (const auto where = by_key.find(kScaleKey); where != by_key.end() && where->second.line > 0) {
    // Only the number changes: indentation, comments and flow style stay.
    const auto [begin, end] = scale_token(file, text, where->second);
    text.replace(begin, end - begin, value);
  } else if (by_key.count("robot") == 0) {
    text +=
        fmt::format("\nrobot:\n  vision:\n    pamp_scale: {}   # from dcabot calibrate\n", value);
  } else {
    throw InputError(fmt::format(
        "{}: has a robot section without robot.vision.pamp_scale; add `pamp_scale: {}` under "
        "robot.vision yourself",
        file.string(), value));
  }
  // The edit must load, with the new value where it is read, before it replaces the
  // file (a key added after a flow-style document would not).
  double written = 0;
  try {
    written = config::parse_config(text, file.string(), fs::absolute(file).parent_path())
                  .robot.vision.pamp_scale;
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: cannot add robot.vision.pamp_scale to this file safely ({}); "
                                 "add `pamp_scale: {}` under robot.vision yourself",
                                 file.string(), e.what(), value));
  }
  if (std::abs(written - std::stod(value)) > 1e-12)
    throw InputError(fmt::format(
        "{}: robot.vision.pamp_scale is not read where the edit wrote it; add `pamp_scale: {}` "
        "under robot.vision yourself",
        file.string(), value));
  write_file_atomic(file, text);
}

}  // namespace dcabot::experiment
