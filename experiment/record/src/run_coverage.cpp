// run.done's coverage lines (run_coverage.hpp).
#include "dcabot/record/run_coverage.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cstddef>
#include <utility>
#include <vector>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/record/run_done.hpp"

namespace dcabot::experiment {

namespace {

constexpr std::string_view kArea = "coverage_area: ";
constexpr std::string_view kTypes = "coverage_types: ";
constexpr std::string_view kNoArea = "none";

/// One line of run.done, for error messages.
struct Line {
  std::string_view text;
  std::size_t number{0};  ///< 1-based
  const std::string* name{nullptr};
  [[noreturn]] void fail(std::size_t column, std::string_view key, std::string_view why) const {
    throw InputError(fmt::format("{}:{}:{}: {}: {}", *name, number, column + 1, key, why));
  }
};

/// "{k1: v1, k2: v2}" with exactly `keys`, in that order -> the values.
template <std::size_t N>
std::array<std::string_view, N> flow_values(const Line& line, std::size_t start,
                                            std::string_view key,
                                            const std::array<std::string_view, N>& keys) {
  std::string_view rest = line.text.substr(start);
  if (rest.size() < 2 || rest.front() != '{' || rest.back() != '}')
    line.fail(start, key, "expected {key: value, ...}");
  std::array<std::string_view, N> out;
  std::size_t at = start + 1;
  for (std::size_t k = 0; k < N; ++k) {
    const std::string expect = std::string(keys[k]) + ": ";
    if (line.text.substr(at, expect.size()) != expect)
      line.fail(at, key, fmt::format("expected '{}' here", keys[k]));
    at += expect.size();
    const std::size_t end = line.text.find(k + 1 < N ? ", " : "}", at);
    if (end == std::string_view::npos || (k + 1 == N && end + 1 != line.text.size()))
      line.fail(at, key, "expected " + std::string(k + 1 < N ? "', '" : "'}' at the end"));
    out[k] = line.text.substr(at, end - at);
    at = end + (k + 1 < N ? 2 : 1);
  }
  return out;
}

template <typename T>
T number(const Line& line, std::string_view value, std::string_view key) {
  T v{};
  const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || p != value.data() + value.size() || value.empty())
    line.fail(static_cast<std::size_t>(value.data() - line.text.data()), key,
              fmt::format("expected a number, got '{}'", value));
  return v;
}

std::optional<analysis::AreaCoverage> parse_area(const Line& line) {
  const std::size_t start = kArea.size();
  const std::string_view value = line.text.substr(start);
  if (value.substr(0, kNoArea.size()) == kNoArea &&
      (value.size() == kNoArea.size() || value.substr(kNoArea.size(), 3) == "  #"))
    return std::nullopt;
  static constexpr std::array<std::string_view, 4> keys{"visited_cells", "free_cells", "cell_m",
                                                        "fraction"};
  const auto v = flow_values(line, start, "coverage_area", keys);
  analysis::AreaCoverage area;
  area.visited_cells = number<std::size_t>(line, v[0], "coverage_area.visited_cells");
  area.free_cells = number<std::size_t>(line, v[1], "coverage_area.free_cells");
  area.cell_m = number<double>(line, v[2], "coverage_area.cell_m");
  if (area.visited_cells > area.free_cells)
    line.fail(start, "coverage_area", "more cells visited than free");
  if (!(area.cell_m > 0)) line.fail(start, "coverage_area.cell_m", "must be positive");
  if (v[3] != analysis::rate_text(area.fraction(), 6))
    line.fail(static_cast<std::size_t>(v[3].data() - line.text.data()), "coverage_area.fraction",
              fmt::format("{} is not visited_cells / free_cells ({})", v[3],
                          analysis::rate_text(area.fraction(), 6)));
  return area;
}

analysis::AntigenCoverage parse_types(const Line& line) {
  static constexpr std::array<std::string_view, 5> keys{"presented", "outside", "model",
                                                        "anomalous_presented", "anomalous"};
  const auto v = flow_values(line, kTypes.size(), "coverage_types", keys);
  analysis::AntigenCoverage t;
  t.presented_types = number<std::size_t>(line, v[0], "coverage_types.presented");
  t.outside_types = number<std::size_t>(line, v[1], "coverage_types.outside");
  t.model_types = number<std::size_t>(line, v[2], "coverage_types.model");
  t.presented_anomalous = number<std::size_t>(line, v[3], "coverage_types.anomalous_presented");
  t.anomalous_types = number<std::size_t>(line, v[4], "coverage_types.anomalous");
  if (t.presented_types > t.model_types || t.anomalous_types > t.model_types ||
      t.presented_anomalous > t.anomalous_types || t.presented_anomalous > t.presented_types)
    line.fail(kTypes.size(), "coverage_types", "a count exceeds the one it is part of");
  return t;
}

}  // namespace

std::string coverage_lines(const RunDoneCoverage& c) {
  std::string out(kArea);
  if (c.area) {
    out += fmt::format("{{visited_cells: {}, free_cells: {}, cell_m: {}, fraction: {}}}\n",
                       c.area->visited_cells, c.area->free_cells, format_double(c.area->cell_m),
                       analysis::rate_text(c.area->fraction(), 6));
  } else {
    out += std::string(kNoArea) +
           "  # no true pose (a real robot): its path is only dead-reckoned, so the floor it "
           "covered is not known\n";
  }
  const analysis::AntigenCoverage& t = c.types;
  out += fmt::format(
      "{}{{presented: {}, outside: {}, model: {}, anomalous_presented: {}, anomalous: {}}}\n",
      kTypes, t.presented_types, t.outside_types, t.model_types, t.presented_anomalous,
      t.anomalous_types);
  return out;
}

std::optional<RunDoneCoverage> parse_coverage_lines(std::string_view text,
                                                    const std::string& name) {
  std::optional<Line> area, types;
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const Line line{text.substr(0, end), ++number, &name};
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (line.text == "files:") break;  // the manifest follows
    for (auto [prefix, slot] : {std::pair{kArea, &area}, std::pair{kTypes, &types}}) {
      if (line.text.substr(0, prefix.size()) != prefix) continue;
      if (*slot) line.fail(0, prefix.substr(0, prefix.size() - 2), "given twice");
      *slot = line;
    }
  }
  if (!area && !types) return std::nullopt;
  if (!area || !types)
    throw InputError(fmt::format("{}: {}: missing (it has {})", name,
                                 area ? "coverage_types" : "coverage_area",
                                 area ? "coverage_area" : "coverage_types"));
  return RunDoneCoverage{parse_area(*area), parse_types(*types)};
}

std::optional<RunDoneCoverage> read_run_coverage(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kRunDoneFile;
  return parse_coverage_lines(read_file(file), file.string());
}

}  // namespace dcabot::experiment
