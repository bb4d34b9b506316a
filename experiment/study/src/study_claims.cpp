// The paper's statements per slice of a study (study_claims.hpp).
#include "study_claims.hpp"

#include <fmt/format.h>

#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/common/rng.hpp"
#include "study_compare.hpp"

namespace dcabot::experiment {

namespace {

using analysis::ClaimResult;

std::optional<std::size_t> median_factor(const Design& design) {
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    if (design.factors[f].key == config::kMedianKey) return f;
  return std::nullopt;
}

/// The runs of the cells that differ from `first` in the median only.
analysis::ClaimData slice_data(const Design& design, const StudyResults& results, const Cell& first,
                               std::size_t mf) {
  analysis::ClaimData data;
  data.times_s = analysis::claim_times(first.config.experiment.duration_s);
  for (std::size_t level = 0; level < design.factors[mf].levels.size(); ++level) {
    std::vector<std::size_t> index = first.index;
    index[mf] = level;
    const std::size_t c = cell_of(design, index);
    data.medians.push_back(design.cells[c].median);
    for (int s = 0; s < 2; ++s) {
      std::vector<std::optional<analysis::ClaimRun>> runs(static_cast<std::size_t>(design.runs));
      for (const analysis::RunSeries& series : results.cells[c].runs[s])
        runs[static_cast<std::size_t>(series.run)] = analysis::claim_run(series.rows, data.times_s);
      data.runs[s].push_back(std::move(runs));
    }
  }
  return data;
}

std::string chance_text(const ClaimResult& r) {
  if (!r.chance) return "-";
  return fmt::format("{}%", format_fixed(100 * *r.chance, 1));
}

}  // namespace

std::vector<ClaimSlice> study_claims(const Design& design, const StudyResults& results) {
  std::vector<ClaimSlice> out;
  const auto mf = median_factor(design);
  if (!mf || design.factors[*mf].levels.size() < 2) return out;
  for (const Cell& cell : design.cells) {
    if (cell.index[*mf] != 0) continue;  // one slice per combination of the other factors
    ClaimSlice slice{at_text(design, cell, *mf), {}};
    analysis::ClaimOptions options;
    options.seed = derive_seed(design.seed, "claims", {fnv1a64(slice.at)});
    slice.results = analysis::evaluate_claims(slice_data(design, results, cell, *mf), options);
    out.push_back(std::move(slice));
  }
  return out;
}

std::string claims_table(const std::vector<ClaimSlice>& slices) {
  std::string out =
      "at,statement,claim,observed,ci_low,ci_high,verdict,chance_3_runs,draws,undefined_draws,"
      "draw_method\n";
  for (const ClaimSlice& slice : slices)
    for (const ClaimResult& r : slice.results)
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(slice.at), r.claim->id,
                         csv_field(r.claim->text), number(r.observed),
                         number(r.ci ? std::optional(r.ci->lower) : std::nullopt),
                         number(r.ci ? std::optional(r.ci->upper) : std::nullopt),
                         analysis::verdict_name(r.verdict), number(r.chance), r.draws,
                         r.undefined_draws,
                         r.draws == 0   ? ""
                         : r.exhaustive ? "every_combination"
                                        : "random");
  return out;
}

std::string claims_section(const std::vector<ClaimSlice>& slices, int runs) {
  std::string out = "## The paper's statements\n\n";
  if (slices.empty())
    return out + "Not evaluated: they compare medians, and this study has fewer than two.\n\n";
  out += fmt::format(
      "Sections 4.5-4.6 of Oates et al. (2007), each a margin D of the medians' mean FP and FN "
      "lines read at ten times (a tenth of the run apart), defined in the README (\"The "
      "paper's statements\"); `claims.csv` has the same. Verdict: a 95% percentile bootstrap "
      "of D over the {} run indices (2000 resamples): holds when the interval lies above 0, "
      "refuted when below, undecided otherwise. *3 runs*: the share of 3-run subsets, drawn "
      "per median (1000 seeded draws, or every combination when fewer), in which the "
      "statement shows: what three runs per median, as the paper had, show by chance.\n\n",
      runs);
  for (const ClaimSlice& slice : slices) {
    if (!slice.at.empty()) out += fmt::format("### {}\n\n", slice.at);
    out +=
        "| statement | D, all runs | 95% interval | verdict | 3 runs show it |\n"
        "|---|---|---|---|---|\n";
    for (const ClaimResult& r : slice.results) {
      out += fmt::format(
          "| {} | {} | {} | {} | {} |\n", r.claim->text,
          r.observed ? format_fixed(*r.observed, 3) : "-",
          r.ci ? fmt::format("[{}, {}]", format_fixed(r.ci->lower, 3), format_fixed(r.ci->upper, 3))
               : "-",
          analysis::verdict_name(r.verdict), chance_text(r));
    }
    out += "\n";
  }
  return out;
}

}  // namespace dcabot::experiment
