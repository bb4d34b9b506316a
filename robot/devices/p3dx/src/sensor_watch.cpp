#include "sensor_watch.hpp"

#include <cstdio>

namespace dcabot::p3dx {
namespace {

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", s);
  return text;
}

}  // namespace

int SensorWatch::expect(Expected sensor) {
  sensors_.push_back({std::move(sensor), std::nullopt});
  return static_cast<int>(sensors_.size()) - 1;
}

void SensorWatch::start(double now_s) {
  start_s_ = now_s;
  for (Watched& w : sensors_) w.last_s.reset();
}

void SensorWatch::heard(int sensor, double now_s) {
  sensors_.at(static_cast<std::size_t>(sensor)).last_s = now_s;
}

std::optional<std::string> SensorWatch::silent(double now_s) const {
  for (const Watched& w : sensors_) {
    const double since_s = now_s - w.last_s.value_or(start_s_);
    if (since_s <= timeout_s_) continue;
    std::string message =
        w.what.name + ": no " + w.what.item + " for " + seconds_text(timeout_s_) + " s";
    if (w.last_s)
      message += " (the last came " + seconds_text(*w.last_s - start_s_) + " s after the start); " +
                 w.what.requested;
    else
      message += " after " + w.what.requested;
    if (!w.what.hint.empty()) message += "; " + w.what.hint;
    return message;
  }
  return std::nullopt;
}

}  // namespace dcabot::p3dx
