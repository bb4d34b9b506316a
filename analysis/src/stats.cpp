// Summaries, Student-t intervals, the paired t test, compare_paired and the
// percentile bootstrap. The sign-flip and Wilcoxon tests are in paired_tests.cpp.
#include "dcabot/analysis/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dcabot/common/rng.hpp"

namespace dcabot::analysis {
namespace {

void check_level(double level) {
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("confidence level must be in (0, 1), got " + std::to_string(level));
  }
}

double mean_of(std::span<const double> values) {
  // A constant sample's mean is its value exactly (0.2 + 0.2 + 0.2 = 0.6000000000000001),
  // so its sd and interval width are exactly 0.
  if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values[0]; })) {
    return values[0];
  }
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// Sample standard deviation about `mean` (two-pass, divisor n - 1); n >= 2.
double sd_of(std::span<const double> values, double mean) {
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

// R's type 7 quantile of sorted values: linear between order statistics.
double sorted_quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

double t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) {
    throw std::invalid_argument("t_quantile needs 0 < p < 1 and df > 0, got p = " +
                                std::to_string(p) + ", df = " + std::to_string(df));
  }
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

Summary summarise(std::span<const double> values, double level) {
  check_level(level);
  Summary s;
  s.level = level;
  s.n = values.size();
  if (s.n == 0) return s;
  s.mean = mean_of(values);
  if (s.n < 2) return s;
  s.sd = sd_of(values, *s.mean);
  const double half = t_quantile(0.5 * (1.0 + level), static_cast<double>(s.n - 1)) * *s.sd /
                      std::sqrt(static_cast<double>(s.n));
  s.ci = Interval{*s.mean - half, *s.mean + half};
  return s;
}

Summary summarise(std::span<const std::optional<double>> values, double level) {
  std::vector<double> defined;
  for (const auto& v : values) {
    if (v) defined.push_back(*v);
  }
  Summary s = summarise(defined, level);
  s.undefined = values.size() - defined.size();
  return s;
}

TestResult paired_t_test(std::span<const double> differences) {
  TestResult r;
  r.n = differences.size();
  r.nonzero = static_cast<std::size_t>(
      std::count_if(differences.begin(), differences.end(), [](double d) { return d != 0.0; }));
  r.method = PValueMethod::t_distribution;
  if (r.n < 2) return r;
  const double mean = mean_of(differences);
  const double sd = sd_of(differences, mean);
  if (!(sd > 0.0)) return r;  // constant differences: t is 0/0 or infinite
  const double t = mean / (sd / std::sqrt(static_cast<double>(r.n)));
  const boost::math::students_t_distribution<double> dist(static_cast<double>(r.n - 1));
  r.statistic = t;
  r.p_value = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t))));
  return r;
}

std::vector<double> paired_differences(std::span<const std::optional<double>> a,
                                       std::span<const std::optional<double>> b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("paired samples differ in length: " + std::to_string(a.size()) +
                                " and " + std::to_string(b.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i] || !b[i]) continue;
    const double scale = std::max(std::abs(*a[i]), std::abs(*b[i]));
    const double d = *a[i] - *b[i];
    out.push_back(std::abs(d) <= kTieRelTolerance * scale ? 0.0 : d);
  }
  return out;
}

PairedComparison compare_paired(std::span<const std::optional<double>> a,
                                std::span<const std::optional<double>> b,
                                const PairedOptions& options) {
  check_level(options.level);
  const std::vector<double> d = paired_differences(a, b);
  PairedComparison c;
  c.pairs = d.size();
  c.unpaired = a.size() - d.size();
  c.difference = summarise(d, options.level);
  c.test = options.test;
  switch (options.test) {
    case PairedTest::sign_flip:
      c.result = sign_flip_test(d, options.sign_flip);
      break;
    case PairedTest::wilcoxon:
      c.result = wilcoxon_signed_rank_test(d, options.wilcoxon_exact_max_n);
      break;
    case PairedTest::t:
      c.result = paired_t_test(d);
      break;
  }
  return c;
}

std::optional<Interval> bootstrap_mean_ci(std::span<const double> values,
                                          const BootstrapOptions& options) {
  check_level(options.level);
  if (options.resamples < 1) throw std::invalid_argument("bootstrap needs at least one resample");
  if (values.size() < 2) return std::nullopt;
  Rng rng(options.seed);
  std::vector<double> means;
  means.reserve(options.resamples);
  for (std::uint64_t b = 0; b < options.resamples; ++b) {
    double sum = 0;
    for (std::size_t i = 0; i < values.size(); ++i) sum += values[rng.below(values.size())];
    means.push_back(sum / static_cast<double>(values.size()));
  }
  std::sort(means.begin(), means.end());
  const double tail = 0.5 * (1.0 - options.level);
  return Interval{sorted_quantile(means, tail), sorted_quantile(means, 1.0 - tail)};
}

}  // namespace dcabot::analysis
