#pragma once
// FP/FN over time (the paper's Figure 4). At each report time t, every antigen
// type presented up to t is classified by its MCAV over the presentations up to
// t (anomalous iff MCAV > threshold) and compared with the theoretical class.
// Types absent from the truth table (squares outside the arena, reached by
// dead-reckoning drift) are theoretically normal. A rate whose denominator is
// empty is undefined (std::nullopt, an empty CSV field).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/truth.hpp"
#include "dcabot/dca/dca.hpp"

namespace dcabot::analysis {

inline constexpr std::string_view kFpfnHeader =
    "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations";

struct FpfnRow {
  double t_s{0};                  ///< report time, s
  std::optional<double> fp_rate;  ///< FP / (FP + TN); none when FP + TN = 0
  std::optional<double> fn_rate;  ///< FN / (FN + TP); none when FN + TP = 0
  std::uint64_t tp{0}, fp{0}, tn{0}, fn{0};
  std::uint64_t types_seen{0};     ///< distinct antigen types presented so far
  std::uint64_t presentations{0};  ///< presentations so far
};

/// Confusion counts kept up to date one presentation at a time (O(1) amortised).
class FpfnTracker {
 public:
  FpfnTracker(const TruthTable& truth, double mcav_threshold);
  void add(std::uint64_t antigen, int context);
  FpfnRow row(double t_s) const;

 private:
  struct TypeState {
    std::uint64_t presentations{0};
    std::uint64_t mature{0};
    bool truth_anomalous{false};
  };
  std::uint64_t& cell(bool truth_anomalous, bool predicted_anomalous);

  const TruthTable* truth_;
  double threshold_;
  std::unordered_map<std::uint64_t, TypeState> types_;
  std::uint64_t tp_{0}, fp_{0}, tn_{0}, fn_{0}, presentations_{0};
};

enum class AntigenSource {
  robot,      ///< the robot's dead-reckoned antigen: the paper's measure
  true_pose,  ///< the antigen of the true pose when the copy entered
};

/// Report times k * period_s for k = 1 .. floor(duration_s / period_s); a
/// presentation at t_s counts for report time t when t_s <= t (+1e-9 s for
/// rounding). Presentations must be in non-decreasing time order.
std::vector<FpfnRow> compute_fpfn(std::span<const PresentationRecord> presentations,
                                  AntigenSource source, const TruthTable& truth,
                                  double mcav_threshold, double period_s, double duration_s);

/// The same on the DCA's own presentation type (its `antigen`, the robot's).
std::vector<FpfnRow> compute_fpfn(std::span<const dca::Presentation> presentations,
                                  const TruthTable& truth, double mcav_threshold, double period_s,
                                  double duration_s);

/// Rates with 6 decimals, t_s with 3; empty field for an undefined rate.
std::string fpfn_csv(std::span<const FpfnRow> rows);
std::vector<FpfnRow> parse_fpfn(std::string_view text, const std::string& name);
std::vector<FpfnRow> read_fpfn(const std::filesystem::path& file);

/// Reads run_dir/presentations.csv and writes run_dir/fpfn.csv and
/// run_dir/fpfn_truepose.csv (atomically).
void write_run_fpfn(const std::filesystem::path& run_dir, const TruthTable& truth,
                    double mcav_threshold, double period_s, double duration_s);

}  // namespace dcabot::analysis
