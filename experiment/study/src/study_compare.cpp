// Paired comparisons between the levels of each factor (study_compare.hpp).
#include "study_compare.hpp"

#include "dcabot/common/hash.hpp"
#include "dcabot/common/rng.hpp"

namespace dcabot::experiment {

const char* p_method_name(analysis::PValueMethod method) {
  switch (method) {
    case analysis::PValueMethod::exact:
      return "exact";
    case analysis::PValueMethod::monte_carlo:
      return "monte_carlo";
    case analysis::PValueMethod::normal_approximation:
      return "normal_approximation";
    case analysis::PValueMethod::t_distribution:
      return "t_distribution";
  }
  return "";
}

std::size_t cell_of(const Design& design, const std::vector<std::size_t>& index) {
  std::size_t cell = 0;
  for (std::size_t f = 0; f < design.factors.size(); ++f)
    cell = cell * design.factors[f].levels.size() + index[f];
  return cell;
}

std::string at_text(const Design& design, const Cell& cell, std::size_t skip) {
  std::string out;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    if (f == skip) continue;
    out += (out.empty() ? "" : "; ") + design.factors[f].key + "=" + cell.levels[f];
  }
  return out;
}

std::vector<ComparisonRow> compare_levels(const Design& design, const StudyResults& results) {
  std::vector<ComparisonRow> rows;
  const std::uint64_t seed = design.seed;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    const auto& levels = design.factors[f].levels;
    for (const Cell& cell : design.cells) {
      if (cell.index[f] != 0) continue;  // one pass per combination of the other factors
      const std::string at = at_text(design, cell, f);
      for (std::size_t a = 0; a < levels.size(); ++a) {
        for (std::size_t b = a + 1; b < levels.size(); ++b) {
          std::vector<std::size_t> ia = cell.index, ib = cell.index;
          ia[f] = a, ib[f] = b;
          const CellResults& ra = results.cells[cell_of(design, ia)];
          const CellResults& rb = results.cells[cell_of(design, ib)];
          for (int m = 0; m < 4; ++m) {
            analysis::PairedOptions options;
            options.sign_flip.seed =
                derive_seed(seed, "comparison",
                            {fnv1a64(design.factors[f].key), fnv1a64(levels[a]), fnv1a64(levels[b]),
                             fnv1a64(at), static_cast<std::uint64_t>(m)});
            rows.push_back({design.factors[f].key, levels[a], levels[b], at, static_cast<Metric>(m),
                            analysis::compare_paired(ra.values[0][m], rb.values[0][m], options)});
          }
        }
      }
    }
  }
  return rows;
}

}  // namespace dcabot::experiment
