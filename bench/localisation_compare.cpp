// The README's three-way comparison (issue 16): final FP and FN rates of run
// folders made with dead reckoning and with MCL on the same seeds, scored
// against the robot's antigen (fpfn.csv) and against the true pose's
// (fpfn_truepose.csv), with 95% Student-t intervals (analysis/stats.hpp) and
// paired differences by run index; plus MCL's and dead reckoning's position
// RMSE from the MCL runs' run.done. Usage:
//   dcabot_localisation_compare DR_M030_DIR MCL_M030_DIR RUNS
// (DIR/runK/ for K = 0..RUNS-1). bench/localisation_compare.sh makes the folders.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dcabot/analysis/stats.hpp"
#include "dcabot/common/files.hpp"

namespace fs = std::filesystem;
using dcabot::read_file;
using Values = std::vector<std::optional<double>>;

namespace {

/// fp_rate (column 1) or fn_rate (column 2) of the last row; empty: undefined.
std::optional<double> final_rate(const fs::path& csv, int column) {
  std::istringstream in(read_file(csv));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::istringstream row(last);
  std::string field;
  for (int i = 0; i <= column; ++i) std::getline(row, field, ',');
  if (field.empty()) return std::nullopt;
  return std::stod(field);
}

/// A number of run.done's line `line: {... key: V ...}`.
std::optional<double> done_value(const fs::path& dir, const std::string& line,
                                 const std::string& key) {
  const std::string text = read_file(dir / "run.done");
  const auto at = text.find("\n" + line + ": {");
  if (at == std::string::npos) return std::nullopt;
  const auto k = text.find(key + ": ", at);
  return std::stod(text.substr(k + key.size() + 2));
}

std::string ci_text(const Values& v) {
  const auto s = dcabot::analysis::summarise(v);
  if (!s.mean) return "undefined";
  std::string out = fmt::format("{:.3f}", *s.mean);
  if (s.ci) out += fmt::format(" [{:.3f}, {:.3f}]", s.ci->lower, s.ci->upper);
  if (s.undefined > 0) out += fmt::format(" ({} undefined)", s.undefined);
  return out;
}

std::string paired_text(const Values& a, const Values& b) {
  const auto c = dcabot::analysis::compare_paired(a, b);
  if (!c.difference.mean) return "undefined";
  std::string out = fmt::format("{:+.3f}", *c.difference.mean);
  if (c.difference.ci)
    out += fmt::format(" [{:+.3f}, {:+.3f}]", c.difference.ci->lower, c.difference.ci->upper);
  if (c.result.p_value) out += fmt::format(", p = {:.3f}", *c.result.p_value);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    fmt::print(stderr, "usage: {} DR_M030_DIR MCL_M030_DIR RUNS\n", argv[0]);
    return 2;
  }
  const fs::path dr_dir = argv[1], mcl_dir = argv[2];
  const int runs = std::atoi(argv[3]);
  Values fp[3], fn[3], rmse_mcl, rmse_dr;  // 0 dead reckoning, 1 MCL, 2 true pose
  for (int k = 0; k < runs; ++k) {
    const fs::path dr = dr_dir / fmt::format("run{}", k), mcl = mcl_dir / fmt::format("run{}", k);
    const fs::path files[3] = {dr / "fpfn.csv", mcl / "fpfn.csv", mcl / "fpfn_truepose.csv"};
    for (int m = 0; m < 3; ++m) {
      fp[m].push_back(final_rate(files[m], 1));
      fn[m].push_back(final_rate(files[m], 2));
    }
    rmse_mcl.push_back(done_value(mcl, "localisation", "position_rmse_m"));
    rmse_dr.push_back(done_value(mcl, "dead_reckoning", "position_rmse_m"));
  }
  const char* names[3] = {"dead reckoning", "MCL", "true pose"};
  fmt::print("| antigen from | final FP rate, mean [95% CI] | final FN rate, mean [95% CI] |\n");
  fmt::print("|---|---|---|\n");
  for (int m = 0; m < 3; ++m)
    fmt::print("| {} | {} | {} |\n", names[m], ci_text(fp[m]), ci_text(fn[m]));
  fmt::print("\npaired by run (mean difference [95% CI], sign-flip p):\n");
  fmt::print("- FP dead reckoning - MCL: {}\n", paired_text(fp[0], fp[1]));
  fmt::print("- FP MCL - true pose: {}\n", paired_text(fp[1], fp[2]));
  fmt::print("- FN dead reckoning - MCL: {}\n", paired_text(fn[0], fn[1]));
  fmt::print("- FN MCL - true pose: {}\n", paired_text(fn[1], fn[2]));
  fmt::print("\nposition RMSE over the run, m: MCL {}, dead reckoning {}\n", ci_text(rmse_mcl),
             ci_text(rmse_dr));
  return 0;
}
