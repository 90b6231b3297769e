// Statistics for reading benchmark results (mbm report): order statistics, bootstrap confidence
// intervals, rank tests and the adversarial problem subsets of the paper's "wrong hypothesis".
// Plain functions on plain vectors; every random choice (the bootstrap's resamples) flows from
// the seed given, so a report's numbers repeat exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mbm {

/// Quantile p in [0, 1] of `values` with linear interpolation between order statistics (R's
/// default, type 7: h = (n - 1) p). NaN when empty. The input need not be sorted.
double quantile(std::vector<double> values, double p);
/// quantile(values, 0.5).
double median(const std::vector<double>& values);
/// Arithmetic mean; NaN when empty.
double mean(const std::vector<double>& values);

/// A point estimate with a confidence interval.
struct Estimate {
  double value = 0.0;  // the statistic on the data (NaN when there are no data)
  double lo = 0.0, hi = 0.0;  // the interval's ends (NaN when there are no data)
};

/// Which statistic a bootstrap estimates.
enum class Statistic { kMedian, kMean, kP95 };
std::string to_string(Statistic s);

/// The statistic of `values` with a percentile bootstrap interval of level `level` (e.g.
/// 0.95) from `resamples` resamples drawn with an Rng seeded by `seed`. One value: the interval
/// is that value. Deterministic in (values, seed, resamples).
Estimate bootstrap(const std::vector<double>& values, Statistic statistic, std::uint64_t seed,
                   int resamples = 2000, double level = 0.95);

/// Wilson score interval of a proportion `successes` / `trials` at level 0.95 (z = 1.959964);
/// value = successes / trials. trials = 0: NaN throughout.
Estimate wilson(std::size_t successes, std::size_t trials);

/// Two-sided Mann-Whitney U test of samples a and b (mid-ranks for ties; the normal
/// approximation with tie correction and continuity correction 0.5). u = U of sample a
/// (the number of pairs with a > b, ties counting one half); p in [0, 1]; p = 1 when either
/// sample is empty or every value is tied. `effect` is the common-language effect size
/// u / (n_a n_b): the chance that a value of a exceeds one of b.
struct RankTest {
  double u = 0.0;
  double p = 1.0;
  double effect = 0.5;
};
RankTest mannWhitney(const std::vector<double>& a, const std::vector<double>& b);

/// Two-sided test that two proportions differ: Fisher's exact test on the 2x2 table
/// (sa of na against sb of nb). p in [0, 1]; 1 when na or nb is 0.
double fisherExact(std::size_t sa, std::size_t na, std::size_t sb, std::size_t nb);

/// Two-sample Kolmogorov-Smirnov test: d = the largest gap between the two empirical CDFs, p
/// two-sided from the asymptotic Kolmogorov distribution with Stephens' small-sample
/// correction (lambda = (sqrt(ne) + 0.12 + 0.11 / sqrt(ne)) d, ne = n m / (n + m)). NaN values
/// are left out; p = 1 (d = 0) when either sample is empty.
struct KsTest {
  double d = 0.0;
  double p = 1.0;
};
KsTest ksTwoSample(const std::vector<double>& a, const std::vector<double>& b);

/// The paper's "wrong hypothesis": problems p = 0..n-1, each with the run times of planners A
/// and B on it (a[p], b[p]). Pooling every run of the chosen problems, A is ranked ahead of B
/// when median(A's times) < median(B's times). `flipRemoval` finds a smallest set of problems
/// whose removal reverses the ranking of the whole set (A ahead becomes B ahead or a tie broken
/// the other way, and the reverse); problems with no runs of either planner count as present
/// but change nothing. Exact (subsets by increasing size) while the search stays under
/// `exact_budget` subsets, else greedy (remove the problem whose removal moves the pooled
/// medians most toward a flip, repeat; then put back each removed problem whose return keeps
/// the ranking reversed, so that the set is irreducible). `removed` lists problem indices in increasing order;
/// empty with found = false when no removal flips it (e.g. a single problem).
struct FlipResult {
  bool a_ahead = true;   // the ranking on every problem
  bool found = false;
  bool exact = true;     // the set is a proven smallest one
  std::vector<int> removed;
  double median_a = 0.0, median_b = 0.0;          // on every problem
  double median_a_after = 0.0, median_b_after = 0.0;  // on the problems left
};
FlipResult flipRemoval(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                       std::uint64_t exact_budget = 200000);

}  // namespace mbm
