// The paper's statements on a study's runs (claims.hpp).
#include "dcabot/analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "dcabot/common/rng.hpp"

namespace dcabot::analysis {

namespace {

using Rate = std::optional<double>;
using Line = std::array<Rate, kClaimPoints>;

/// What each statement computes; the compound ones are the minimum of their parts.
enum class Kind {
  both_m240,
  m240_highest_fp,
  at_most_016,
  fp_start_below_014,
  m30_best,
  m15_worse,
  both_m120,
  m120_lowest_fp,
  m120_fn_high,
  both_m60,
  m60_lowest_fn,
  m60_fp_high,
  rates_rise,
  fp_rises,
  fn_rises,
  less_rise_true,
};

constexpr ClaimDefinition kClaims[] = {
    {"m240_highest_fp_below_016", "highest FP at M240, and no rate above 0.16",
     "the minimum of the next two margins; shows when both do"},
    {"m240_highest_fp", "the highest FP rate is M240's",
     "D = peak FP of M240 - the largest peak FP of the other medians (peak: the line's "
     "maximum over the ten times); shows when D >= 0"},
    {"rates_at_most_016", "no rate above 0.16 over the whole experiment",
     "D = 0.16 - the largest FP or FN of every median's lines at every time; shows when D >= 0"},
    {"fp_start_below_014", "every FP rate starts below 0.14",
     "D = 0.14 - the largest FP of the medians at the first time (a tenth of the run: 60 s); "
     "shows when D > 0"},
    {"m30_best", "M30 best overall",
     "overall error E = time-averaged FP + time-averaged FN (averaged over the ten times); "
     "D = the lowest E of the other medians - E of M30; shows when D > 0"},
    {"m15_worse_than_m30", "M15 worse than M30", "D = E of M15 - E of M30; shows when D > 0"},
    {"m120_lowest_fp_high_fn", "M120 the lowest FP and among the highest FN",
     "the minimum of the next two margins; shows when both do"},
    {"m120_lowest_fp", "M120 the lowest FP",
     "D = the lowest time-averaged FP of the other medians - M120's; shows when D > 0"},
    {"m120_fn_among_highest", "M120 among the highest FN (top 2)",
     "D = M120's time-averaged FN - the second highest of the other medians'; shows when D >= 0"},
    {"m60_lowest_fn_high_fp", "M60 the lowest FN and among the highest FP",
     "the minimum of the next two margins; shows when both do"},
    {"m60_lowest_fn", "M60 the lowest FN",
     "D = the lowest time-averaged FN of the other medians - M60's; shows when D > 0"},
    {"m60_fp_among_highest", "M60 among the highest FP (top 2)",
     "D = M60's time-averaged FP - the second highest of the other medians'; shows when D >= 0"},
    {"rates_rise", "the rates rise over the experiment",
     "the minimum of the next two margins; shows when both do"},
    {"fp_rises", "every median's FP rate rises",
     "D = the smallest final - first FP of the medians' lines; shows when D > 0"},
    {"fn_rises", "every median's FN rate rises",
     "D = the smallest final - first FN of the medians' lines; shows when D > 0"},
    {"less_rise_true_pose", "the rates rise less against the true pose",
     "D = the mean over medians and both rates of (final - first) against the robot's antigen "
     "- the same against the true pose; shows when D > 0"},
};
constexpr std::size_t kClaimCount = std::size(kClaims);

/// Which statements are the parts of a compound one (none: a simple one).
std::vector<std::size_t> parts_of(Kind kind) {
  switch (kind) {
    case Kind::both_m240:
      return {1, 2};
    case Kind::both_m120:
      return {7, 8};
    case Kind::both_m60:
      return {10, 11};
    case Kind::rates_rise:
      return {13, 14};
    default:
      return {};
  }
}

bool strict(Kind kind) {
  return kind != Kind::m240_highest_fp && kind != Kind::at_most_016 && kind != Kind::m120_fn_high &&
         kind != Kind::m60_fp_high;
}

/// The Figure 4 lines of a selection of runs: [source][median].
struct Lines {
  std::array<std::vector<Line>, 2> fp, fn;
};

Lines lines_of(const ClaimData& data, const std::vector<std::vector<std::size_t>>& pick) {
  Lines out;
  for (int s = 0; s < 2; ++s)
    for (std::size_t m = 0; m < data.medians.size(); ++m) {
      Line fp{}, fn{};
      for (int k = 0; k < kClaimPoints; ++k) {
        double fp_sum = 0, fn_sum = 0;
        int fp_n = 0, fn_n = 0;
        for (const std::size_t r : pick[m]) {
          const auto& run = data.runs[s][m][r];
          if (!run) continue;
          if (const Rate v = run->fp[k]) fp_sum += *v, ++fp_n;
          if (const Rate v = run->fn[k]) fn_sum += *v, ++fn_n;
        }
        if (fp_n) fp[k] = fp_sum / fp_n;
        if (fn_n) fn[k] = fn_sum / fn_n;
      }
      out.fp[s].push_back(fp);
      out.fn[s].push_back(fn);
    }
  return out;
}

Rate time_average(const Line& line) {
  double sum = 0;
  int n = 0;
  for (const Rate& v : line)
    if (v) sum += *v, ++n;
  return n ? Rate(sum / n) : std::nullopt;
}

Rate peak(const Line& line) {
  Rate out;
  for (const Rate& v : line)
    if (v && (!out || *v > *out)) out = v;
  return out;
}

Rate rise(const Line& line) {
  if (!line.front() || !line.back()) return std::nullopt;
  return *line.back() - *line.front();
}

/// Per median a value of its line; none when any median's is undefined.
template <class F>
std::optional<std::vector<double>> per_median(const std::vector<Line>& lines, F f) {
  std::vector<double> out;
  for (const Line& line : lines) {
    const Rate v = f(line);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

/// The k-th largest (0: the largest) of the values other than index `skip`.
double kth_largest_other(std::vector<double> values, std::size_t skip, std::size_t k) {
  values.erase(values.begin() + static_cast<std::ptrdiff_t>(skip));
  std::sort(values.begin(), values.end(), std::greater<>());
  return values[k];
}

double lowest_other(std::vector<double> values, std::size_t skip) {
  values.erase(values.begin() + static_cast<std::ptrdiff_t>(skip));
  return *std::min_element(values.begin(), values.end());
}

/// The median indices the statements name (none: not in the data).
struct Named {
  std::optional<std::size_t> m15, m30, m60, m120, m240;
};

Rate overall_error(const Lines& l, std::size_t m) {
  const Rate fp = time_average(l.fp[0][m]), fn = time_average(l.fn[0][m]);
  return fp && fn ? Rate(*fp + *fn) : std::nullopt;
}

/// D of a simple statement on the lines (the statement applicable).
Rate margin(Kind kind, const Lines& l, const Named& n) {
  const auto& fp = l.fp[0];
  const auto& fn = l.fn[0];
  switch (kind) {
    case Kind::m240_highest_fp: {
      const auto peaks = per_median(fp, peak);
      if (!peaks) return std::nullopt;
      return (*peaks)[*n.m240] - kth_largest_other(*peaks, *n.m240, 0);
    }
    case Kind::at_most_016: {
      Rate worst;
      for (const auto* lines : {&fp, &fn})
        for (const Line& line : *lines)
          if (const Rate v = peak(line); v && (!worst || *v > *worst)) worst = v;
      return worst ? Rate(0.16 - *worst) : std::nullopt;
    }
    case Kind::fp_start_below_014: {
      const auto starts = per_median(fp, [](const Line& line) { return line.front(); });
      if (!starts) return std::nullopt;
      return 0.14 - *std::max_element(starts->begin(), starts->end());
    }
    case Kind::m30_best:
    case Kind::m15_worse: {
      std::vector<double> e;
      for (std::size_t m = 0; m < fp.size(); ++m) {
        const Rate v = overall_error(l, m);
        if (!v) return std::nullopt;
        e.push_back(*v);
      }
      if (kind == Kind::m15_worse) return e[*n.m15] - e[*n.m30];
      return lowest_other(e, *n.m30) - e[*n.m30];
    }
    case Kind::m120_lowest_fp:
    case Kind::m60_lowest_fn: {
      const bool fp_rate = kind == Kind::m120_lowest_fp;
      const auto avg = per_median(fp_rate ? fp : fn, time_average);
      if (!avg) return std::nullopt;
      const std::size_t m = fp_rate ? *n.m120 : *n.m60;
      return lowest_other(*avg, m) - (*avg)[m];
    }
    case Kind::m120_fn_high:
    case Kind::m60_fp_high: {
      const bool fn_rate = kind == Kind::m120_fn_high;
      const auto avg = per_median(fn_rate ? fn : fp, time_average);
      if (!avg) return std::nullopt;
      const std::size_t m = fn_rate ? *n.m120 : *n.m60;
      return (*avg)[m] - kth_largest_other(*avg, m, 1);
    }
    case Kind::fp_rises:
    case Kind::fn_rises: {
      const auto rises = per_median(kind == Kind::fp_rises ? fp : fn, rise);
      if (!rises) return std::nullopt;
      return *std::min_element(rises->begin(), rises->end());
    }
    case Kind::less_rise_true: {
      double sum = 0;
      for (int s = 0; s < 2; ++s)
        for (const auto* lines : {&l.fp[s], &l.fn[s]}) {
          const auto rises = per_median(*lines, rise);
          if (!rises) return std::nullopt;
          for (const double r : *rises) sum += s == 0 ? r : -r;
        }
      return sum / static_cast<double>(2 * fp.size());
    }
    default:
      return std::nullopt;  // compound: evaluated from its parts
  }
}

bool applicable(Kind kind, const Named& n, std::size_t medians) {
  switch (kind) {
    case Kind::m240_highest_fp:
      return n.m240 && medians >= 2;
    case Kind::m30_best:
      return n.m30 && medians >= 2;
    case Kind::m15_worse:
      return n.m15 && n.m30;
    case Kind::m120_lowest_fp:
      return n.m120 && medians >= 2;
    case Kind::m60_lowest_fn:
      return n.m60 && medians >= 2;
    case Kind::m120_fn_high:
      return n.m120 && medians >= 3;
    case Kind::m60_fp_high:
      return n.m60 && medians >= 3;
    default: {
      const auto parts = parts_of(kind);
      return std::all_of(parts.begin(), parts.end(), [&](std::size_t p) {
        return applicable(static_cast<Kind>(p), n, medians);
      });
    }
  }
}

/// Each statement's D and whether it shows, on one selection's lines.
struct Outcome {
  std::array<Rate, kClaimCount> d{};
  std::array<bool, kClaimCount> shows{};
};

Outcome outcome(const Lines& lines, const Named& n, const std::array<bool, kClaimCount>& use) {
  Outcome out;
  for (std::size_t i = 0; i < kClaimCount; ++i) {
    const auto kind = static_cast<Kind>(i);
    if (!use[i] || !parts_of(kind).empty()) continue;
    out.d[i] = margin(kind, lines, n);
    out.shows[i] = out.d[i] && (strict(kind) ? *out.d[i] > 0 : *out.d[i] >= 0);
  }
  for (std::size_t i = 0; i < kClaimCount; ++i) {
    const auto parts = parts_of(static_cast<Kind>(i));
    if (!use[i] || parts.empty()) continue;
    bool defined = true, shows = true;
    double d = std::numeric_limits<double>::infinity();
    for (const std::size_t p : parts) {
      defined = defined && out.d[p].has_value();
      shows = shows && out.shows[p];
      if (out.d[p]) d = std::min(d, *out.d[p]);
    }
    if (defined) out.d[i] = d;
    out.shows[i] = defined && shows;
  }
  return out;
}

/// R's type 7 quantile of sorted values.
double quantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// Every k-subset of `items` in lexicographic order.
std::vector<std::vector<std::size_t>> combinations(const std::vector<std::size_t>& items,
                                                   std::size_t k) {
  std::vector<std::vector<std::size_t>> out;
  std::vector<std::size_t> index(k);
  for (std::size_t i = 0; i < k; ++i) index[i] = i;
  while (true) {
    std::vector<std::size_t> pick;
    for (const std::size_t i : index) pick.push_back(items[i]);
    out.push_back(std::move(pick));
    std::size_t i = k;
    while (i > 0 && index[i - 1] == items.size() - k + i - 1) --i;
    if (i == 0) return out;
    ++index[i - 1];
    for (std::size_t j = i; j < k; ++j) index[j] = index[j - 1] + 1;
  }
}

/// C(n, k), or `cap` + 1 when larger than `cap`.
std::uint64_t choose_capped(std::uint64_t n, std::uint64_t k, std::uint64_t cap) {
  long double c = 1;
  for (std::uint64_t i = 0; i < k; ++i) c = c * static_cast<long double>(n - i) / (i + 1);
  return c > static_cast<long double>(cap) ? cap + 1 : static_cast<std::uint64_t>(std::llround(c));
}

void check_shape(const ClaimData& data, const ClaimOptions& options) {
  if (!(options.level > 0 && options.level < 1))
    throw std::invalid_argument("claims: level must lie in (0, 1)");
  if (options.resamples < 1 || options.draws < 1 || options.subset_runs < 1)
    throw std::invalid_argument("claims: resamples, draws and subset_runs must be at least 1");
  for (const auto& source : data.runs) {
    if (source.size() != data.medians.size())
      throw std::invalid_argument("claims: runs given for a different number of medians");
    for (const auto& median : source)
      if (median.size() != source.front().size())
        throw std::invalid_argument("claims: the medians have different numbers of runs");
  }
}

/// Tallies the 3-run subsets drawn per median into each result's chance.
class SubsetTally {
 public:
  SubsetTally(const ClaimData& data, const Named& named, const std::array<bool, kClaimCount>& use)
      : data_(data), named_(named), use_(use) {}
  void add(const std::vector<std::vector<std::size_t>>& pick) {
    const Outcome o = outcome(lines_of(data_, pick), named_, use_);
    for (std::size_t i = 0; i < kClaimCount; ++i) {
      shown_[i] += o.shows[i];
      undefined_[i] += !o.d[i].has_value();
    }
    ++draws_;
  }
  void write(std::vector<ClaimResult>& results, bool exhaustive) const {
    for (std::size_t i = 0; i < kClaimCount; ++i) {
      if (!use_[i] || draws_ == 0) continue;
      results[i].chance = static_cast<double>(shown_[i]) / static_cast<double>(draws_);
      results[i].draws = draws_;
      results[i].undefined_draws = undefined_[i];
      results[i].exhaustive = exhaustive;
    }
  }

 private:
  const ClaimData& data_;
  const Named& named_;
  const std::array<bool, kClaimCount>& use_;
  std::array<std::size_t, kClaimCount> shown_{}, undefined_{};
  std::size_t draws_{0};
};

void draw_subsets(const ClaimData& data, const Named& named,
                  const std::array<bool, kClaimCount>& use, const ClaimOptions& options,
                  std::vector<ClaimResult>& results) {
  const auto k = static_cast<std::size_t>(options.subset_runs);
  std::vector<std::vector<std::size_t>> present(data.medians.size());
  std::uint64_t total = 1;
  for (std::size_t m = 0; m < data.medians.size(); ++m) {
    for (std::size_t r = 0; r < data.runs[0][m].size(); ++r)
      if (data.runs[0][m][r]) present[m].push_back(r);
    if (present[m].size() < k) return;  // no subset of that size: no chance
    total = std::min(options.draws + 1, total * choose_capped(present[m].size(), k, options.draws));
  }
  SubsetTally tally(data, named, use);
  std::vector<std::vector<std::size_t>> pick(data.medians.size());
  if (total <= options.draws) {  // every combination, the last median fastest
    std::vector<std::vector<std::vector<std::size_t>>> each;
    for (const auto& p : present) each.push_back(combinations(p, k));
    std::vector<std::size_t> digit(each.size(), 0);
    while (true) {
      for (std::size_t m = 0; m < each.size(); ++m) pick[m] = each[m][digit[m]];
      tally.add(pick);
      std::size_t m = each.size();
      while (m > 0 && ++digit[m - 1] == each[m - 1].size()) digit[--m] = 0;
      if (m == 0) break;
    }
    tally.write(results, true);
    return;
  }
  Rng rng(derive_seed(options.seed, "claims_subsets"));
  for (std::uint64_t draw = 0; draw < options.draws; ++draw) {
    for (std::size_t m = 0; m < present.size(); ++m) {
      std::vector<std::size_t> pool = present[m];
      for (std::size_t i = 0; i < k; ++i)  // a partial Fisher-Yates shuffle
        std::swap(pool[i], pool[i + rng.below(pool.size() - i)]);
      pick[m].assign(pool.begin(), pool.begin() + static_cast<std::ptrdiff_t>(k));
    }
    tally.add(pick);
  }
  tally.write(results, false);
}

void bootstrap(const ClaimData& data, const Named& named, const std::array<bool, kClaimCount>& use,
               const ClaimOptions& options, std::vector<ClaimResult>& results) {
  const std::size_t runs = data.runs[0].empty() ? 0 : data.runs[0].front().size();
  if (runs < 2) return;
  Rng rng(derive_seed(options.seed, "claims_bootstrap"));
  std::array<std::vector<double>, kClaimCount> ds;
  std::vector<std::vector<std::size_t>> pick(data.medians.size());
  for (std::uint64_t b = 0; b < options.resamples; ++b) {
    std::vector<std::size_t> drawn(runs);
    for (auto& r : drawn) r = rng.below(runs);
    std::fill(pick.begin(), pick.end(), drawn);  // the same indices for every median
    const Outcome o = outcome(lines_of(data, pick), named, use);
    for (std::size_t i = 0; i < kClaimCount; ++i)
      if (o.d[i]) ds[i].push_back(*o.d[i]);
  }
  const double tail = 0.5 * (1 - options.level);
  for (std::size_t i = 0; i < kClaimCount; ++i) {
    if (ds[i].empty()) continue;
    std::sort(ds[i].begin(), ds[i].end());
    results[i].ci = Interval{quantile(ds[i], tail), quantile(ds[i], 1 - tail)};
  }
}

}  // namespace

ClaimTimes claim_times(double duration_s) {
  ClaimTimes out{};
  for (int k = 0; k < kClaimPoints; ++k) out[k] = duration_s * (k + 1) / kClaimPoints;
  return out;
}

ClaimRun claim_run(std::span<const FpfnRow> rows, const ClaimTimes& times) {
  ClaimRun out;
  std::size_t next = 0;  // rows are in time order
  const FpfnRow* last = nullptr;
  for (int k = 0; k < kClaimPoints; ++k) {
    // A report time written with 6 decimals may sit a hair after the point.
    while (next < rows.size() && rows[next].t_s <= times[k] + 1e-6) last = &rows[next++];
    if (last) out.fp[k] = last->fp_rate, out.fn[k] = last->fn_rate;
  }
  return out;
}

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::holds:
      return "holds";
    case Verdict::refuted:
      return "refuted";
    case Verdict::undecided:
      return "undecided";
    default:
      return "not applicable";
  }
}

std::span<const ClaimDefinition> claim_definitions() { return kClaims; }

std::vector<ClaimResult> evaluate_claims(const ClaimData& data, const ClaimOptions& options) {
  check_shape(data, options);
  Named named;
  for (std::size_t m = 0; m < data.medians.size(); ++m) {
    switch (data.medians[m]) {
      case 15:
        named.m15 = m;
        break;
      case 30:
        named.m30 = m;
        break;
      case 60:
        named.m60 = m;
        break;
      case 120:
        named.m120 = m;
        break;
      case 240:
        named.m240 = m;
        break;
      default:
        break;
    }
  }
  std::vector<ClaimResult> results(kClaimCount);
  std::array<bool, kClaimCount> use{};
  for (std::size_t i = 0; i < kClaimCount; ++i) {
    results[i].claim = &kClaims[i];
    use[i] = applicable(static_cast<Kind>(i), named, data.medians.size());
  }
  std::vector<std::vector<std::size_t>> all(data.medians.size());
  for (std::size_t m = 0; m < data.medians.size(); ++m)
    for (std::size_t r = 0; r < data.runs[0][m].size(); ++r) all[m].push_back(r);
  const Outcome observed = outcome(lines_of(data, all), named, use);
  bootstrap(data, named, use, options, results);
  draw_subsets(data, named, use, options, results);
  for (std::size_t i = 0; i < kClaimCount; ++i) {
    ClaimResult& r = results[i];
    if (!use[i]) {
      r = ClaimResult{};
      r.claim = &kClaims[i];
      continue;
    }
    r.observed = observed.d[i];
    r.verdict = !r.ci             ? Verdict::undecided
                : r.ci->lower > 0 ? Verdict::holds
                : r.ci->upper < 0 ? Verdict::refuted
                                  : Verdict::undecided;
  }
  return results;
}

}  // namespace dcabot::analysis
