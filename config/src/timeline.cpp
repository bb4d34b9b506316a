// Where the objects of a scenario are at a time, from its events.
#include "dcabot/config/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace dcabot::config {
namespace {

constexpr double kTimeTolS = 1e-9;

/// An object following a path: from `from` at t0_s through the waypoints.
struct Path {
  double t0_s{0};
  PointSpec from{};
  const EventSpec* event{nullptr};
};

PointSpec along(const Path& p, double t_s) {
  double left_m = std::max(0.0, t_s - p.t0_s) * p.event->speed_mps;
  PointSpec at = p.from;
  for (const PointSpec& w : p.event->waypoints) {
    const double leg_m = std::hypot(w.x_m - at.x_m, w.y_m - at.y_m);
    if (left_m <= leg_m) {
      if (leg_m <= 0) return w;
      const double f = left_m / leg_m;
      return {at.x_m + f * (w.x_m - at.x_m), at.y_m + f * (w.y_m - at.y_m)};
    }
    left_m -= leg_m;
    at = w;
  }
  return at;
}

/// The events' indices in time order, list order within one time.
std::vector<std::size_t> in_time_order(const ScenarioSpec& s) {
  std::vector<std::size_t> order(s.events.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return s.events[a].t_s < s.events[b].t_s; });
  return order;
}

template <class Object>
void apply(Object& o, std::optional<Path>& path, const EventSpec& e) {
  if (path) {  // where it is when the event comes
    const PointSpec p = along(*path, e.t_s);
    o.x_m = p.x_m, o.y_m = p.y_m;
  }
  switch (e.action) {
    case EventAction::appear:
      o.present = true;
      if (e.at.size() == 2) o.x_m = e.at[0], o.y_m = e.at[1], path.reset();
      break;
    case EventAction::disappear:
      o.present = false;
      break;
    case EventAction::move:
      if (e.at.size() == 2) o.x_m = e.at[0], o.y_m = e.at[1];
      path.reset();
      break;
    case EventAction::follow:
      path = Path{e.t_s, {o.x_m, o.y_m}, &e};
      break;
    case EventAction::anomalous:
      o.anomalous = e.anomalous;
      break;
  }
}

}  // namespace

std::optional<ObjectRef> find_object(const ScenarioSpec& s, std::string_view name) {
  for (std::size_t i = 0; i < s.cylinders.size(); ++i)
    if (s.cylinders[i].name == name) return ObjectRef{false, i};
  for (std::size_t i = 0; i < s.boxes.size(); ++i)
    if (s.boxes[i].name == name) return ObjectRef{true, i};
  return std::nullopt;
}

ScenarioSpec scenario_at(const ScenarioSpec& s, double t_s) {
  ScenarioSpec out = s;
  std::vector<std::optional<Path>> cylinder_paths(s.cylinders.size()), box_paths(s.boxes.size());
  for (const std::size_t i : in_time_order(s)) {
    const EventSpec& e = s.events[i];
    if (e.t_s > t_s + kTimeTolS) break;
    const auto ref = find_object(s, e.object);
    if (!ref) continue;  // the schema refuses it; a Config built in code may not
    if (ref->box)
      apply(out.boxes[ref->index], box_paths[ref->index], e);
    else
      apply(out.cylinders[ref->index], cylinder_paths[ref->index], e);
  }
  for (std::size_t i = 0; i < s.cylinders.size(); ++i)
    if (const auto& p = cylinder_paths[i]) {
      const PointSpec at = along(*p, t_s);
      out.cylinders[i].x_m = at.x_m, out.cylinders[i].y_m = at.y_m;
    }
  for (std::size_t i = 0; i < s.boxes.size(); ++i)
    if (const auto& p = box_paths[i]) {
      const PointSpec at = along(*p, t_s);
      out.boxes[i].x_m = at.x_m, out.boxes[i].y_m = at.y_m;
    }
  return out;
}

std::vector<ObjectRef> changing_objects(const ScenarioSpec& s) {
  std::set<std::pair<bool, std::size_t>> seen;
  for (const EventSpec& e : s.events)
    if (const auto ref = find_object(s, e.object)) seen.insert({ref->box, ref->index});
  std::vector<ObjectRef> out;
  for (const auto& [box, index] : seen) out.push_back({box, index});
  return out;
}

double arrival_s(const ScenarioSpec& s, std::size_t event) {
  const EventSpec& e = s.events.at(event);
  if (e.action != EventAction::follow) return e.t_s;
  const ScenarioSpec before = scenario_at(s, e.t_s);
  const auto ref = find_object(s, e.object);
  if (!ref) return e.t_s;
  PointSpec at =
      ref->box ? PointSpec{before.boxes[ref->index].x_m, before.boxes[ref->index].y_m}
               : PointSpec{before.cylinders[ref->index].x_m, before.cylinders[ref->index].y_m};
  double length_m = 0;
  for (const PointSpec& w : e.waypoints) {
    length_m += std::hypot(w.x_m - at.x_m, w.y_m - at.y_m);
    at = w;
  }
  return e.t_s + length_m / e.speed_mps;
}

std::vector<double> epoch_starts(const ScenarioSpec& s, double epoch_s, double duration_s) {
  std::set<double> starts{0.0};
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventSpec& e = s.events[i];
    if (e.t_s < duration_s) starts.insert(e.t_s);
    if (e.action != EventAction::follow) continue;
    const double end_s = std::min(arrival_s(s, i), duration_s);
    for (long k = 1; e.t_s + double(k) * epoch_s < end_s - kTimeTolS; ++k)
      starts.insert(e.t_s + double(k) * epoch_s);
    if (end_s < duration_s) starts.insert(end_s);  // it stands still from here
  }
  return {starts.begin(), starts.end()};
}

double epoch_sample_s(const std::vector<double>& starts, std::size_t epoch, double duration_s) {
  const double end_s = epoch + 1 < starts.size() ? starts[epoch + 1] : duration_s;
  return (starts.at(epoch) + std::max(starts[epoch], end_s)) / 2;
}

}  // namespace dcabot::config
