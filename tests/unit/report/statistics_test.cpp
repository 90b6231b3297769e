// Statistics of mbm report: quantiles against R's type 7, the bootstrap's determinism and coverage,
// Wilson, Mann-Whitney and Fisher against hand computations (R's defaults), and the smallest
// problem subsets that flip a ranking (checked by recomputing the pooled medians).
#include <mbm/rng.h>
#include <mbm/statistics.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace mbm {
namespace {

// The pooled median of every run of the problems not in `removed`, the way the header defines it.
double pooledMedian(const std::vector<std::vector<double>>& runs, const std::vector<int>& removed) {
  std::vector<double> all;
  for (std::size_t p = 0; p < runs.size(); ++p)
    if (std::find(removed.begin(), removed.end(), static_cast<int>(p)) == removed.end())
      all.insert(all.end(), runs[p].begin(), runs[p].end());
  return median(all);
}

TEST(Quantile, MatchesRType7) {
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.95), 3.85);  // R: quantile(c(1,2,3,4), 0.95)
  EXPECT_DOUBLE_EQ(quantile({10, 1, 7, 3, 5}, 0.3), 3.4);  // unsorted input; h = 1.2 -> 3 + 0.2 * 2
  EXPECT_DOUBLE_EQ(quantile({10, 1, 7, 3, 5}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({10, 1, 7, 3, 5}, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(quantile({4.0}, 0.7), 4.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Quantile, MedianAndMean) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 4}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(mean({})));
}

TEST(Bootstrap, Names) {
  EXPECT_EQ(to_string(Statistic::kMedian), "median");
  EXPECT_EQ(to_string(Statistic::kMean), "mean");
  EXPECT_EQ(to_string(Statistic::kP95), "p95");
}

const std::vector<double> kSkewed = {0.3, 0.4, 0.4, 0.5, 0.6, 0.7, 0.9, 1.1,
                                     1.4, 2.0, 3.1, 4.8, 7.5, 12.0, 30.0};

TEST(Bootstrap, SameSeedSameEstimate) {
  for (Statistic s : {Statistic::kMedian, Statistic::kMean, Statistic::kP95}) {
    const Estimate e1 = bootstrap(kSkewed, s, 42, 500);
    const Estimate e2 = bootstrap(kSkewed, s, 42, 500);
    EXPECT_EQ(e1.value, e2.value) << to_string(s);
    EXPECT_EQ(e1.lo, e2.lo) << to_string(s);
    EXPECT_EQ(e1.hi, e2.hi) << to_string(s);
  }
}

TEST(Bootstrap, OtherSeedOtherInterval) {
  const Estimate e1 = bootstrap(kSkewed, Statistic::kMean, 1, 200);
  const Estimate e2 = bootstrap(kSkewed, Statistic::kMean, 2, 200);
  EXPECT_EQ(e1.value, e2.value);  // the point estimate does not resample
  EXPECT_TRUE(e1.lo != e2.lo || e1.hi != e2.hi);
}

TEST(Bootstrap, IntervalHoldsTheEstimate) {
  const Estimate med = bootstrap(kSkewed, Statistic::kMedian, 7);
  EXPECT_DOUBLE_EQ(med.value, 1.1);
  const Estimate avg = bootstrap(kSkewed, Statistic::kMean, 7);
  EXPECT_DOUBLE_EQ(avg.value, mean(kSkewed));
  const Estimate p95 = bootstrap(kSkewed, Statistic::kP95, 7);
  EXPECT_DOUBLE_EQ(p95.value, quantile(kSkewed, 0.95));
  for (const Estimate& e : {med, avg, p95}) {
    EXPECT_LE(e.lo, e.value);
    EXPECT_GE(e.hi, e.value);
    EXPECT_LT(e.lo, e.hi);  // a real interval, not a point
  }
  // Skewed to the right: the mean's interval reaches further above it than below.
  EXPECT_GT(avg.hi - avg.value, avg.value - avg.lo);
  // A narrower level gives a narrower interval from the same resamples.
  const Estimate narrow = bootstrap(kSkewed, Statistic::kMean, 7, 2000, 0.5);
  EXPECT_GE(narrow.lo, avg.lo);
  EXPECT_LE(narrow.hi, avg.hi);
}

TEST(Bootstrap, MatchesTheSpecifiedResampling) {
  // The resampling spelled out: n indices from rng.below(n) per resample, then type 7 quantiles
  // of the resampled statistics at (1 - level) / 2 and (1 + level) / 2.
  const std::uint64_t seed = 99;
  const int resamples = 300;
  for (Statistic s : {Statistic::kMedian, Statistic::kMean, Statistic::kP95}) {
    Rng rng(seed);
    std::vector<double> stats;
    for (int r = 0; r < resamples; ++r) {
      std::vector<double> x;
      for (std::size_t i = 0; i < kSkewed.size(); ++i) x.push_back(kSkewed[rng.below(kSkewed.size())]);
      stats.push_back(s == Statistic::kMean ? mean(x) : quantile(x, s == Statistic::kMedian ? 0.5 : 0.95));
    }
    const Estimate e = bootstrap(kSkewed, s, seed, resamples, 0.9);
    EXPECT_DOUBLE_EQ(e.lo, quantile(stats, 0.05)) << to_string(s);
    EXPECT_DOUBLE_EQ(e.hi, quantile(stats, 0.95)) << to_string(s);
  }
}

TEST(Bootstrap, DegenerateSamples) {
  const Estimate one = bootstrap({2.5}, Statistic::kMedian, 3);
  EXPECT_EQ(one.value, 2.5);
  EXPECT_EQ(one.lo, 2.5);
  EXPECT_EQ(one.hi, 2.5);
  const Estimate none = bootstrap({}, Statistic::kMean, 3);
  EXPECT_TRUE(std::isnan(none.value));
  EXPECT_TRUE(std::isnan(none.lo));
  EXPECT_TRUE(std::isnan(none.hi));
}

TEST(Bootstrap, MedianIntervalCoverage) {
  // 200 samples of 50 standard normals (true median 0); a 95 % interval should miss rarely.
  Rng rng(2024);
  int covered = 0;
  for (int s = 0; s < 200; ++s) {
    std::vector<double> sample(50);
    for (double& x : sample) x = rng.gaussian();
    const Estimate e = bootstrap(sample, Statistic::kMedian, static_cast<std::uint64_t>(s), 1000);
    if (e.lo <= 0.0 && 0.0 <= e.hi) ++covered;
  }
  EXPECT_GE(covered, 170);  // 85 %
}

TEST(Wilson, KnownInterval) {
  const Estimate e = wilson(8, 10);  // R: prop.test(8, 10, correct = FALSE)$conf.int
  EXPECT_DOUBLE_EQ(e.value, 0.8);
  EXPECT_NEAR(e.lo, 0.4902, 5e-5);
  EXPECT_NEAR(e.hi, 0.9433, 5e-5);
  const Estimate all = wilson(10, 10);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
  EXPECT_LT(all.lo, 1.0);
  const Estimate zero = wilson(0, 10);
  EXPECT_NEAR(zero.lo, 0.0, 1e-12);
  EXPECT_GT(zero.hi, 0.0);
  EXPECT_TRUE(std::isnan(wilson(0, 0).value));
  EXPECT_TRUE(std::isnan(wilson(0, 0).lo));
}

TEST(MannWhitney, SeparatedSmallSamples) {
  // No ties: U = 0, mu = 4 * 5 / 2 = 10, var = 4 * 5 * (9 + 1) / 12 = 16.667;
  // z = (0 - 10 + 0.5) / sqrt(16.667) = -2.32702, p = erfc(2.32702 / sqrt 2) = 0.0199645
  // (R: wilcox.test(a, b, exact = FALSE)).
  const std::vector<double> a = {1.1, 2.2, 3.3, 4.4}, b = {5.5, 6.6, 7.7, 8.8, 9.9};
  const RankTest t = mannWhitney(a, b);
  EXPECT_DOUBLE_EQ(t.u, 0.0);
  EXPECT_NEAR(t.p, 0.019964453, 1e-8);
  EXPECT_DOUBLE_EQ(t.effect, 0.0);
  const RankTest r = mannWhitney(b, a);
  EXPECT_DOUBLE_EQ(r.u, 20.0);
  EXPECT_NEAR(r.p, t.p, 1e-12);
  EXPECT_DOUBLE_EQ(r.effect, 1.0);
}

TEST(MannWhitney, IdenticalSamples) {
  const std::vector<double> a = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const RankTest t = mannWhitney(a, a);
  EXPECT_DOUBLE_EQ(t.u, 50.0);
  EXPECT_NEAR(t.p, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.effect, 0.5);
}

TEST(MannWhitney, ShiftedLargeSamples) {
  Rng rng(5);
  std::vector<double> a(200), b(200);
  for (double& x : a) x = rng.gaussian();
  for (double& x : b) x = rng.gaussian(2.0, 1.0);
  const RankTest t = mannWhitney(a, b);
  EXPECT_LT(t.p, 1e-6);
  EXPECT_LT(t.effect, 0.2);
}

TEST(MannWhitney, Ties) {
  // Mid-ranks give U = 6.5; the tie term sum(t^3 - t) = 24 + 120 + 0 makes var = 18.75, so
  // z = (6.5 - 12.5 + 0.5) / sqrt(18.75) = -1.27017 and p = 0.204024.
  const RankTest t = mannWhitney({1, 1, 1, 2, 2}, {1, 2, 2, 2, 3});
  EXPECT_DOUBLE_EQ(t.u, 6.5);
  EXPECT_NEAR(t.p, 0.20402387, 1e-7);
  EXPECT_DOUBLE_EQ(t.effect, 6.5 / 25.0);
  // Many equal values in large samples.
  std::vector<double> a, b;
  for (int i = 0; i < 300; ++i) {
    a.push_back(static_cast<double>(i % 3));
    b.push_back(static_cast<double>(i % 4));
  }
  const RankTest m = mannWhitney(a, b);
  EXPECT_GE(m.p, 0.0);
  EXPECT_LE(m.p, 1.0);
  EXPECT_FALSE(std::isnan(m.u));
  // Every value tied, or a sample empty: no evidence.
  const RankTest tied = mannWhitney({5, 5, 5}, {5, 5});
  EXPECT_EQ(tied.p, 1.0);
  EXPECT_DOUBLE_EQ(tied.u, 3.0);
  EXPECT_DOUBLE_EQ(tied.effect, 0.5);
  EXPECT_EQ(mannWhitney({}, {1, 2}).p, 1.0);
  EXPECT_EQ(mannWhitney({1, 2}, {}).p, 1.0);
}

TEST(FisherExact, TeaTasting) {
  // R: fisher.test(matrix(c(3, 1, 1, 3), 2))$p.value = 0.4857 (= 34 / 70).
  EXPECT_NEAR(fisherExact(3, 4, 1, 4), 34.0 / 70.0, 1e-12);
  EXPECT_NEAR(fisherExact(3, 4, 1, 4), 0.4857, 5e-5);
}

TEST(FisherExact, KnownValuesAndSymmetry) {
  EXPECT_NEAR(fisherExact(7, 12, 2, 10), 0.0990712074, 1e-9);  // sum of exact hypergeometric terms
  EXPECT_NEAR(fisherExact(0, 10, 10, 10), 1.0825088224e-05, 1e-13);
  // The same table read another way: swapped rows, swapped columns.
  EXPECT_NEAR(fisherExact(2, 10, 7, 12), fisherExact(7, 12, 2, 10), 1e-12);
  EXPECT_NEAR(fisherExact(5, 12, 8, 10), fisherExact(7, 12, 2, 10), 1e-12);
  EXPECT_NEAR(fisherExact(5, 10, 5, 10), 1.0, 1e-12);
  EXPECT_EQ(fisherExact(0, 0, 3, 5), 1.0);
  EXPECT_EQ(fisherExact(3, 5, 0, 0), 1.0);
  EXPECT_NEAR(fisherExact(0, 5, 0, 7), 1.0, 1e-12);
}

TEST(FisherExact, EquallyLikelyTablesCount) {
  // Tables as likely as the observed one count although their lgamma sums round differently
  // (R's relative tolerance). Margins 2 | 8 with 5 successes: C(2, x) C(8, 5 - x) = 56, 140, 56.
  EXPECT_NEAR(fisherExact(0, 2, 5, 8), 112.0 / 252.0, 1e-12);
  // Margins 2 | 8 with 3 successes: 56, 56, 8; the observed x = 1 is as likely as the mode.
  EXPECT_NEAR(fisherExact(1, 2, 2, 8), 1.0, 1e-12);
}

TEST(FisherExact, LargeTables) {
  // 51 % against 49 % of 20000 each; the reference sums the exact big-integer terms.
  EXPECT_NEAR(fisherExact(10200, 20000, 9800, 20000), 6.603875e-05, 1e-10);
  EXPECT_NEAR(fisherExact(10000, 20000, 10000, 20000), 1.0, 1e-9);
  const double p = fisherExact(30000, 40000, 29000, 40000);
  EXPECT_GE(p, 0.0);
  EXPECT_LT(p, 1e-6);
}

TEST(FlipRemoval, UniqueSmallestPair) {
  // Pooled medians 5 (A) and 6.5 (B): A ahead. A wins clearly on problems 1 and 3 (2 against
  // 6, 6 and 4 against 8, 9); without them A's runs are {5, 9, 5, 5} (5) and B's {1, 7, 9, 2}
  // (4.5). No single removal flips the ranking and no other pair does (checked by brute force).
  const std::vector<std::vector<double>> a = {{5}, {2}, {9}, {4}, {5, 5}};
  const std::vector<std::vector<double>> b = {{1}, {6, 6}, {7}, {8, 9}, {9, 2}};
  const FlipResult r = flipRemoval(a, b);
  EXPECT_TRUE(r.a_ahead);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.removed, (std::vector<int>{1, 3}));
  EXPECT_DOUBLE_EQ(r.median_a, 5.0);
  EXPECT_DOUBLE_EQ(r.median_b, 6.5);
  EXPECT_DOUBLE_EQ(r.median_a_after, 5.0);
  EXPECT_DOUBLE_EQ(r.median_b_after, 4.5);
  // Every single removal keeps A ahead, so the pair is smallest.
  for (int p = 0; p < 5; ++p) EXPECT_LE(pooledMedian(a, {p}), pooledMedian(b, {p})) << p;

  // The other direction: with the planners swapped, B's lead is reversed by the same pair.
  const FlipResult s = flipRemoval(b, a);
  EXPECT_FALSE(s.a_ahead);
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.removed, (std::vector<int>{1, 3}));
  EXPECT_DOUBLE_EQ(s.median_a_after, 4.5);
  EXPECT_DOUBLE_EQ(s.median_b_after, 5.0);
}

TEST(FlipRemoval, ProblemsWithoutRunsChangeNothing) {
  // The same problems with empty ones interleaved (and b one problem shorter): same answer,
  // shifted indices.
  const std::vector<std::vector<double>> a = {{5}, {}, {2}, {9}, {}, {4}, {5, 5}, {}};
  const std::vector<std::vector<double>> b = {{1}, {}, {6, 6}, {7}, {}, {8, 9}, {9, 2}};
  const FlipResult r = flipRemoval(a, b);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.removed, (std::vector<int>{2, 5}));
  EXPECT_DOUBLE_EQ(r.median_a_after, 5.0);
  EXPECT_DOUBLE_EQ(r.median_b_after, 4.5);
  // Nor do they cost budget: 5 single removals, then 6 pairs up to {2, 5} in lexicographic order.
  EXPECT_TRUE(flipRemoval(a, b, 11).exact);
  EXPECT_EQ(flipRemoval(a, b, 11).removed, (std::vector<int>{2, 5}));
  EXPECT_FALSE(flipRemoval(a, b, 10).exact);
  // The longer list decides the number of problems, whichever planner it is.
  const FlipResult s = flipRemoval(b, a);
  EXPECT_FALSE(s.a_ahead);
  EXPECT_EQ(s.removed, (std::vector<int>{2, 5}));
  // B's list longer, its last problem B's alone: removing it hands the lead back to A.
  const FlipResult t = flipRemoval({{1}, {2}}, {{5}, {6}, {0.5, 0.5, 0.5}});
  EXPECT_FALSE(t.a_ahead);
  EXPECT_EQ(t.removed, (std::vector<int>{2}));
  EXPECT_DOUBLE_EQ(t.median_b_after, 5.5);
}

TEST(FlipRemoval, NothingFlips) {
  // One problem: removing it leaves no runs.
  const FlipResult one = flipRemoval({{1, 2, 3}}, {{4, 5, 6}});
  EXPECT_TRUE(one.a_ahead);
  EXPECT_FALSE(one.found);
  EXPECT_TRUE(one.removed.empty());
  EXPECT_DOUBLE_EQ(one.median_a, 2.0);
  EXPECT_DOUBLE_EQ(one.median_b, 5.0);
  // A faster on every run: no subset flips, and the exhaustive search proves it.
  const FlipResult all = flipRemoval({{1, 2}, {1, 3}, {2, 2}}, {{5, 6}, {7, 8}, {9, 9}});
  EXPECT_FALSE(all.found);
  EXPECT_TRUE(all.exact);
  EXPECT_TRUE(all.removed.empty());
  EXPECT_DOUBLE_EQ(all.median_a_after, all.median_a);
  // No runs of B at all: nothing to rank.
  EXPECT_FALSE(flipRemoval({{1}, {2}}, {{}, {}}).found);
}

// A wins by 10 on problems 0..6 and loses by about 100 on 7..9 (two runs each): the smallest
// flipping sets have four of A's wins (35 of them).
std::vector<std::vector<double>> tenA() {
  std::vector<std::vector<double>> a;
  for (int p = 0; p < 7; ++p) a.push_back({10.0 + p, 11.0 + p});
  for (int p = 7; p < 10; ++p) a.push_back({100.0 + p, 101.0 + p});
  return a;
}
std::vector<std::vector<double>> tenB() {
  std::vector<std::vector<double>> b;
  for (int p = 0; p < 7; ++p) b.push_back({20.0 + p, 21.0 + p});
  for (int p = 7; p < 10; ++p) b.push_back({1.0 + p, 2.0 + p});
  return b;
}

TEST(FlipRemoval, ExactSearchFindsLexicographicallyFirst) {
  const FlipResult r = flipRemoval(tenA(), tenB());
  EXPECT_TRUE(r.a_ahead);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.removed, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(r.median_a, 15.0);
  EXPECT_DOUBLE_EQ(r.median_b, 22.0);
  EXPECT_DOUBLE_EQ(r.median_a_after, 62.0);
  EXPECT_DOUBLE_EQ(r.median_b_after, 17.5);
}

TEST(FlipRemoval, GreedyPastTheBudget) {
  // The ten single removals use the budget up; the greedy then finds a set that really flips.
  const auto a = tenA(), b = tenB();
  const FlipResult r = flipRemoval(a, b, 10);
  EXPECT_TRUE(r.a_ahead);
  EXPECT_TRUE(r.found);
  EXPECT_FALSE(r.exact);
  ASSERT_FALSE(r.removed.empty());
  EXPECT_TRUE(std::is_sorted(r.removed.begin(), r.removed.end()));
  EXPECT_EQ(std::set<int>(r.removed.begin(), r.removed.end()).size(), r.removed.size());
  EXPECT_EQ(r.removed, (std::vector<int>{1, 2, 3, 4}));  // a separate greedy (Python) takes these
  const double ma = pooledMedian(a, r.removed), mb = pooledMedian(b, r.removed);
  EXPECT_GT(ma, mb);
  EXPECT_DOUBLE_EQ(r.median_a_after, ma);
  EXPECT_DOUBLE_EQ(r.median_b_after, mb);
  // A budget of nothing goes straight to the greedy, which finds the same set.
  const FlipResult g = flipRemoval(a, b, 0);
  EXPECT_FALSE(g.exact);
  EXPECT_EQ(g.removed, r.removed);
}

TEST(FlipRemoval, GreedyBreaksTiesByLowestIndex) {
  // One run per problem: A 10 against B 20 on problems 0..6, A 100 against B 1 on 7..9. Every
  // first removal leaves the medians at 10 and 20, so the greedy takes 0, then 1 and 2; after
  // those only another of A's wins moves the medians (to 55 and 10.5), and 3 is the lowest.
  std::vector<std::vector<double>> a, b;
  for (int p = 0; p < 7; ++p) {
    a.push_back({10});
    b.push_back({20});
  }
  for (int p = 7; p < 10; ++p) {
    a.push_back({100});
    b.push_back({1});
  }
  const FlipResult r = flipRemoval(a, b, 0);
  EXPECT_TRUE(r.found);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.removed, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(r.median_a_after, 55.0);
  EXPECT_DOUBLE_EQ(r.median_b_after, 10.5);
}

TEST(FlipRemoval, GreedyCanFail) {
  // Greedy over budget where no removal can flip: found false, nothing removed.
  const FlipResult r = flipRemoval({{1, 2}, {1, 3}, {2, 2}}, {{5, 6}, {7, 8}, {9, 9}}, 1);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(r.removed.empty());
}

TEST(FlipRemoval, MatchesBruteForceOnRandomCases) {
  // Small random cases against a direct search over every subset by size, recomputing medians.
  Rng rng(11);
  int flips = 0, none = 0;
  for (int c = 0; c < 60; ++c) {
    const std::size_t n = 2 + rng.below(5);
    std::vector<std::vector<double>> a(n), b(n);
    for (std::size_t p = 0; p < n; ++p) {
      for (std::uint64_t k = rng.below(4); k > 0; --k) a[p].push_back(static_cast<double>(1 + rng.below(9)));
      for (std::uint64_t k = rng.below(4); k > 0; --k) b[p].push_back(static_cast<double>(1 + rng.below(9)));
    }
    const FlipResult r = flipRemoval(a, b);
    const double ma = pooledMedian(a, {}), mb = pooledMedian(b, {});
    if (std::isnan(ma) || std::isnan(mb)) {
      EXPECT_FALSE(r.found);
      continue;
    }
    const bool ahead = ma <= mb;
    EXPECT_EQ(r.a_ahead, ahead);
    std::vector<int> expected;  // the first flipping subset by size, then lexicographically
    bool found = false;
    for (std::size_t size = 1; size <= n && !found; ++size) {
      std::vector<bool> pick(n, false);
      std::fill(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(size), true);
      do {  // prev_permutation on a sorted-descending mask walks subsets lexicographically
        std::vector<int> s;
        for (std::size_t p = 0; p < n; ++p)
          if (pick[p]) s.push_back(static_cast<int>(p));
        const double xa = pooledMedian(a, s), xb = pooledMedian(b, s);
        if (std::isnan(xa) || std::isnan(xb)) continue;
        if (ahead ? xa > xb : xa < xb) {
          // A subset holding a problem without runs is never the first: the same set without it
          // (smaller) flips too.
          expected = s;
          found = true;
          break;
        }
      } while (std::prev_permutation(pick.begin(), pick.end()));
    }
    EXPECT_EQ(r.found, found) << "case " << c;
    ++(found ? flips : none);
    EXPECT_TRUE(r.exact);
    EXPECT_EQ(r.removed, expected) << "case " << c;
    if (found) {
      EXPECT_EQ(r.median_a_after, pooledMedian(a, expected));
      EXPECT_EQ(r.median_b_after, pooledMedian(b, expected));
    }
  }
  // Both outcomes are exercised.
  EXPECT_GE(flips, 20);
  EXPECT_GE(none, 5);
}

}  // namespace
}  // namespace mbm
