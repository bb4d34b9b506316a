// Rules between sections of an experiment file: they name the key to blame.
#include <fmt/format.h>

#include <cmath>

#include "dcabot/config/load.hpp"
#include "dcabot/config/timeline.hpp"

namespace dcabot::config {
namespace {

constexpr int kMaxSquareIndex = 999;  ///< antigen ids hold |square index| < 1000
constexpr double kMaxAntigenTypes =
    2e6;  ///< squares x segments in the arena (a 100 m pen at 300 mm: 1.3e6)
constexpr double kMaxTruthPositions = 1e6;     ///< positions the theoretical model samples
constexpr std::size_t kMaxTruthEpochs = 1000;  ///< theoretical models of one run model

}  // namespace

std::optional<schema::Problem> theory_problem(const ScenarioSpec& s, const AntigenSpec& antigen,
                                              const AnalysisSpec& analysis) {
  const double square_m = antigen.square_mm / 1000.0;
  // As analysis::compute_truth counts them: squares overlapping the arena.
  const double x0 = std::floor(s.min_x_m / square_m + 1e-9),
               x1 = std::ceil(s.max_x_m / square_m - 1e-9);
  const double y0 = std::floor(s.min_y_m / square_m + 1e-9),
               y1 = std::ceil(s.max_y_m / square_m - 1e-9);
  const double reach = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
  if (reach > kMaxSquareIndex)
    return schema::Problem{
        "robot.antigen.square_mm",
        fmt::format("{} mm squares number the arena up to {}; antigen ids hold square indices "
                    "-{}..{}",
                    format_double(antigen.square_mm), reach, kMaxSquareIndex, kMaxSquareIndex)};
  const double squares = (x1 - x0) * (y1 - y0);
  const double types = squares * std::round(360.0 / antigen.segment_deg);
  if (types > kMaxAntigenTypes)
    return schema::Problem{
        "robot.antigen.square_mm",
        fmt::format("the arena holds {} antigen types (squares x heading segments); at most {}",
                    types, kMaxAntigenTypes)};
  const double grid = std::max(1.0, std::round(antigen.square_mm / analysis.truth_grid_mm));
  if (squares * grid * grid > kMaxTruthPositions)
    return schema::Problem{
        "analysis.truth_grid_mm",
        fmt::format("the theoretical model would sample {} positions (at most {}): choose a "
                    "coarser grid",
                    squares * grid * grid, kMaxTruthPositions)};
  return std::nullopt;
}

std::optional<schema::Problem> config_problem(const Config& c) {
  const auto& sonars = c.robot.signals.danger_sonars;
  for (std::size_t i = 0; i < sonars.size(); ++i)
    if (sonars[i] >= static_cast<int>(c.sensors.sonar.transducers.size()))
      return schema::Problem{fmt::format("robot.signals.danger_sonars[{}]", i),
                             fmt::format("transducer {} does not exist ({} transducers)", sonars[i],
                                         c.sensors.sonar.transducers.size())};
  const double cycle_s = 1.0 / c.robot.controller.rate_hz;
  if (c.analysis.report_period_s < cycle_s * (1 - 1e-9))
    return schema::Problem{
        "analysis.report_period_s",
        fmt::format("{} s is shorter than one control cycle ({} s at robot.controller.rate_hz)",
                    format_double(c.analysis.report_period_s), format_double(cycle_s))};
  if (c.analysis.segment_s < cycle_s * (1 - 1e-9))
    return schema::Problem{
        "analysis.segment_s",
        fmt::format("{} s is shorter than one control cycle ({} s at robot.controller.rate_hz)",
                    format_double(c.analysis.segment_s), format_double(cycle_s))};
  if (auto p = theory_problem(c.scenario, c.robot.antigen, c.analysis)) return p;
  if (const std::size_t epochs =
          epoch_starts(c.scenario, c.analysis.truth_epoch_s, c.experiment.duration_s).size();
      epochs > kMaxTruthEpochs)
    return schema::Problem{"analysis.truth_epoch_s",
                           fmt::format("the scenario's events make {} epochs of the theoretical "
                                       "model (at most {}): choose longer epochs",
                                       epochs, kMaxTruthEpochs)};
  if (auto p = start_pose_problem(c.scenario, c.robot.body.radius_m))
    return schema::Problem{"scenario." + p->key, p->reason};
  return std::nullopt;
}

}  // namespace dcabot::config
