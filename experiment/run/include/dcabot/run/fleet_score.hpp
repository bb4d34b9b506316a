#pragma once
// A fleet run's scores (fleet_run.hpp): the FP/FN score of a set of presentations
// written as it goes (a robot's merged view, the fleet's union), and the
// fleet's coverage of the theoretical model's antigen types over time.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/stream/part_file.hpp"

namespace dcabot::experiment {

/// An FpfnScorer whose rows go to `file` (NAME.part until commit), fpfn.csv's format.
class ScoreFile {
 public:
  ScoreFile(const config::Config& c, const analysis::TheoreticalModel& theory,
            const analysis::TruthEpochs* epochs, const std::filesystem::path& file);
  void advance(double t_s) { scorer_.advance(t_s); }
  /// `mature` and `semi` presentations of `antigen` at t_s (k: their k summed).
  void add(double t_s, std::uint64_t antigen, std::uint64_t mature, std::uint64_t semi,
           double k_sum = 0);
  void flush() { file_.flush(); }
  /// The rows up to end_s, and the file under its name.
  void commit(double end_s);
  void discard() noexcept { file_.discard(); }
  const std::optional<analysis::FpfnRow>& last() const { return last_; }
  const dca::McavTable& mcav() const { return scorer_.mcav(); }

 private:
  PartFile file_;
  std::string row_;
  std::optional<analysis::FpfnRow> last_;
  analysis::FpfnScorer scorer_;
};

/// The robots' scores pooled: at each report time the sum of every robot's
/// confusion counts (each robot's classification of each type it has seen
/// counts once), the rates from those sums. The runs of one fleet share one
/// report clock, so row k of each is the same time (std::invalid_argument
/// otherwise).
std::vector<analysis::FpfnRow> pooled_rows(
    const std::vector<std::vector<analysis::FpfnRow>>& robots);

inline constexpr const char* kFleetCoverageHeader =
    "t_s,types_presented,types_share,anomalous_presented,anomalous_share";

/// The share of the model's antigen types the fleet has presented, and of its
/// anomalous types, once a second; and when 90% of the anomalous were.
class CoverageFile {
 public:
  CoverageFile(const analysis::TheoreticalModel& theory, const std::filesystem::path& file);
  /// A presentation of `antigen` (any robot) at t_s; the rows before t_s first.
  void add(double t_s, std::uint64_t antigen);
  void advance(double t_s);
  void flush() { file_.flush(); }
  void commit(double end_s);
  void discard() noexcept { file_.discard(); }
  /// The first second at whose end 90% of the anomalous types were presented.
  std::optional<double> time_to_90_s() const { return time_to_90_s_; }
  std::size_t presented() const { return presented_.size(); }
  std::size_t anomalous_presented() const { return anomalous_presented_; }

 private:
  void row(double t_s);

  const analysis::TheoreticalModel& theory_;
  std::size_t model_types_{0}, anomalous_types_{0};
  PartFile file_;
  std::set<std::uint64_t> presented_;
  std::size_t anomalous_presented_{0};
  double next_s_{1.0};
  std::optional<double> time_to_90_s_;
};

}  // namespace dcabot::experiment
