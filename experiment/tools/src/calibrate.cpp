#include "dcabot/tools/calibrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/run/device.hpp"
#include "dcabot/run/run_loop.hpp"

namespace dcabot::experiment {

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

/// The line of `key:` (after indentation) and where its value starts, or npos.
std::size_t find_key_line(const std::string& text, const std::string& key, std::size_t& value) {
  for (std::size_t line = 0; line < text.size();) {
    const std::size_t end = std::min(text.find('\n', line), text.size());
    const std::size_t first = text.find_first_not_of(" \t", line);
    if (first < end && text.compare(first, key.size() + 1, key + ":") == 0) {
      value = first + key.size() + 1;
      return line;
    }
    line = end + 1;
  }
  return std::string::npos;
}

}  // namespace

void write_pamp_scale(const std::filesystem::path& file, double pamp_scale) {
  std::string text = read_file(file);
  const std::string value = fmt::format("{:.6g}", pamp_scale);
  std::size_t value_at = 0;
  if (find_key_line(text, "pamp_scale", value_at) != std::string::npos) {
    // Keep the indentation and any trailing comment; replace the number.
    const std::size_t end = std::min(text.find('\n', value_at), text.size());
    const std::size_t comment = std::min(text.find('#', value_at), end);
    text.replace(value_at, comment - value_at, " " + value + (comment < end ? "   " : ""));
  } else if (text.rfind("robot:", 0) != 0 && text.find("\nrobot:") == std::string::npos) {
    text +=
        fmt::format("\nrobot:\n  vision:\n    pamp_scale: {}   # from dcabot calibrate\n", value);
  } else {
    throw InputError(fmt::format(
        "{}: has a robot section without robot.vision.pamp_scale; add `pamp_scale: {}` under "
        "robot.vision yourself",
        file.string(), value));
  }
  write_file_atomic(file, text);
  const config::Config check = config::load_config(file);  // the edit must still load
  if (std::abs(check.robot.vision.pamp_scale - std::stod(value)) > 1e-12)
    throw std::runtime_error(file.string() + ": pamp_scale was not written where it is read");
}

}  // namespace dcabot::experiment
