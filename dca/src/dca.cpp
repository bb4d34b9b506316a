#include "dcabot/dca/dca.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dcabot/common/rng.hpp"

namespace dcabot::dca {
namespace {

double normalised(const WeightRow& row, const Signals& s) {
  const double sum = row[0] * s.pamp + row[1] * s.danger + row[2] * s.safe;
  return sum / (std::fabs(row[0]) + std::fabs(row[1]) + std::fabs(row[2]));
}

/// Copies of one type from one cycle, kept in the order they arrived.
struct Held {
  AntigenType type{0};
  std::uint64_t origin{0};
  std::uint64_t copies{0};
};

struct Cell {
  double csm{0};
  double semi{0};
  double mature{0};
  double k{0};
  double threshold{0};
  std::vector<Held> antigen;
  std::uint64_t copies{0};
};

}  // namespace

Outputs classic_outputs(const Weights& weights, const Signals& signals) {
  return {normalised(weights.csm, signals), normalised(weights.semi, signals),
          normalised(weights.mature, signals)};
}

DdcaOutputs ddca_outputs(const DdcaWeights& weights, const Signals& signals) {
  const double danger = signals.pamp + signals.danger;
  return {danger + signals.safe, danger - weights.safe_weight * signals.safe};
}

struct Dca::State {
  Params params;
  Rng rng;
  std::vector<Cell> cells;
  std::uint64_t next_cell{0};  // round-robin position, never reset

  State(const Params& p, std::uint64_t seed) : params(p), rng(seed) {
    validate_params(params);
    cells.resize(static_cast<std::size_t>(params.cells));
    for (std::size_t i = 0; i < cells.size(); ++i) cells[i].threshold = draw_threshold(i);
  }

  double draw_threshold(std::size_t index) {
    if (!params.thresholds.empty()) return params.thresholds[index];
    const double median = params.migration_median;
    const double spread = params.migration_spread;
    return rng.uniform(median * (1.0 - spread), median * (1.0 + spread));
  }

  std::size_t pick_cell() {
    const std::uint64_t n = cells.size();
    if (params.assignment == Assignment::round_robin) return (next_cell++) % n;
    return rng.below(n);
  }

  void hand_out(const AntigenInput& input) {
    for (int copy = 0; copy < input.copies; ++copy) {
      Cell& cell = cells[pick_cell()];
      // Runs of the same type and cycle are merged; order of arrival is kept.
      if (cell.antigen.empty() || cell.antigen.back().type != input.type ||
          cell.antigen.back().origin != input.origin) {
        cell.antigen.push_back({input.type, input.origin, 0});
      }
      ++cell.antigen.back().copies;
      ++cell.copies;
    }
  }

  void add_signals(const Signals& signals) {
    if (params.variant == Variant::classic) {
      const Outputs out = classic_outputs(params.weights, signals);
      for (Cell& cell : cells) {
        cell.csm += out.csm;
        cell.semi += out.semi;
        cell.mature += out.mature;
      }
    } else {
      const DdcaOutputs out = ddca_outputs(params.ddca, signals);
      for (Cell& cell : cells) {
        cell.csm += out.csm;
        cell.k += out.k;
      }
    }
  }

  int context(const Cell& cell) const {
    if (params.variant == Variant::classic) return cell.mature > cell.semi ? 1 : 0;
    return cell.k > 0.0 ? 1 : 0;
  }

  /// Presents every copy the cell holds, then resets it (new threshold unless fixed).
  void migrate(std::size_t index, double t_s, std::vector<Presentation>& out) {
    Cell& cell = cells[index];
    const int ctx = context(cell);
    for (const Held& held : cell.antigen) {
      for (std::uint64_t i = 0; i < held.copies; ++i) {
        out.push_back({t_s, static_cast<int>(index), held.type, held.origin, ctx, cell.k});
      }
    }
    cell = Cell{};
    cell.threshold = draw_threshold(index);
  }
};

Dca::Dca(const Params& params, std::uint64_t seed)
    : state_(std::make_unique<State>(params, seed)) {}

Dca::~Dca() = default;
Dca::Dca(Dca&&) noexcept = default;
Dca& Dca::operator=(Dca&&) noexcept = default;

void Dca::cycle(double t_s, const Signals& signals, const AntigenInput* antigen,
                std::vector<Presentation>& out) {
  State& s = *state_;
  if (antigen != nullptr) {
    if (antigen->copies < 0) {
      throw std::invalid_argument("antigen copies must be >= 0, got " +
                                  std::to_string(antigen->copies));
    }
    s.hand_out(*antigen);
  }
  s.add_signals(signals);
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    if (s.cells[i].csm > s.cells[i].threshold) s.migrate(i, t_s, out);
  }
}

void Dca::finish(double t_s, std::vector<Presentation>& out) {
  State& s = *state_;
  if (!s.params.flush_at_end) return;
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    if (s.cells[i].copies > 0) s.migrate(i, t_s, out);
  }
}

const Params& Dca::params() const { return state_->params; }

CellView Dca::cell(int index) const {
  const Cell& c = state_->cells.at(static_cast<std::size_t>(index));
  return {c.csm, c.semi, c.mature, c.k, c.threshold, c.copies};
}

}  // namespace dcabot::dca
