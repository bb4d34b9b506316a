#pragma once
// A scenario through time: where each object stands, whether it is there and
// whether it is marked anomalous at a time t, after the events up to t
// (config/events.hpp), and the times the theoretical model changes.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "dcabot/config/scenario.hpp"

namespace dcabot::config {

/// A cylinder (box false) or a box of a scenario, by index.
struct ObjectRef {
  bool box{false};
  std::size_t index{0};
  bool operator==(const ObjectRef&) const = default;
};

/// The object of that name, or nothing.
std::optional<ObjectRef> find_object(const ScenarioSpec& s, std::string_view name);

/// The scenario as it stands at t_s: the events at or before t_s applied
/// (in time order, list order within one time), every object following a
/// path placed where it is at t_s. The events themselves are kept.
ScenarioSpec scenario_at(const ScenarioSpec& s, double t_s);

/// The objects some event changes (each once, cylinders then boxes, by index).
std::vector<ObjectRef> changing_objects(const ScenarioSpec& s);

/// When a follow event's object reaches its last waypoint (t_s itself for
/// an empty path): `event` indexes s.events.
double arrival_s(const ScenarioSpec& s, std::size_t event);

/// The starts of the epochs of constant truth in [0, duration_s): 0, every
/// event time, and every epoch_s while an object follows a path (from the
/// event to its arrival). Ascending, distinct. No events: {0}.
std::vector<double> epoch_starts(const ScenarioSpec& s, double epoch_s, double duration_s);

/// The time an epoch's scenario is taken at: its middle (the end of the last
/// is duration_s), so a moving object stands where it is halfway through.
double epoch_sample_s(const std::vector<double>& starts, std::size_t epoch, double duration_s);

}  // namespace dcabot::config
