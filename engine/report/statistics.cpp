// Statistics for mbm report (see statistics.h). Quantiles follow R's type 7 everywhere, including
// the pooled medians of flipRemoval, through one interpolation helper, so a median computed here
// equals mbm::median of the same values to the last bit.
#include <mbm/rng.h>
#include <mbm/statistics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace mbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Type 7's position: order statistic `lo` (0-based) and the fraction of the way to lo + 1.
struct QuantilePosition {
  std::size_t lo = 0;
  double frac = 0.0;
};

QuantilePosition quantilePosition(std::size_t n, double p) {
  const double h = static_cast<double>(n - 1) * std::clamp(p, 0.0, 1.0);
  QuantilePosition pos;
  pos.lo = std::min(static_cast<std::size_t>(std::floor(h)), n - 1);
  pos.frac = h - static_cast<double>(pos.lo);
  return pos;
}

// Skips the second order statistic where it does not matter, as R does (and so that equal
// infinite values do not give inf - inf).
bool needsNext(const QuantilePosition& pos, std::size_t n) { return pos.frac > 0.0 && pos.lo + 1 < n; }

double interpolate(double x, double y, double frac) { return y == x ? x : x + frac * (y - x); }

// Type 7 quantile of `v`, reordering it (nth_element instead of a full sort: the bootstrap calls
// this thousands of times).
double quantileInPlace(std::vector<double>& v, double p) {
  if (v.empty() || std::isnan(p)) return kNaN;
  const std::size_t n = v.size();
  const QuantilePosition pos = quantilePosition(n, p);
  const auto lo = v.begin() + static_cast<std::ptrdiff_t>(pos.lo);
  std::nth_element(v.begin(), lo, v.end());
  if (!needsNext(pos, n)) return *lo;
  return interpolate(*lo, *std::min_element(lo + 1, v.end()), pos.frac);
}

double statisticInPlace(std::vector<double>& v, Statistic s) {
  switch (s) {
    case Statistic::kMedian: return quantileInPlace(v, 0.5);
    case Statistic::kMean: return mean(v);
    case Statistic::kP95: return quantileInPlace(v, 0.95);
  }
  return kNaN;
}

// Standard normal upper tail doubled: the two-sided p of |z|.
double twoSidedNormalP(double z) { return std::erfc(std::fabs(z) / std::sqrt(2.0)); }

double logChoose(std::size_t n, std::size_t k) {
  return std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(k) + 1.0) -
         std::lgamma(static_cast<double>(n - k) + 1.0);
}

// One planner's runs pooled over the problems, with problems removable and restorable: the pooled
// values sorted once, a Fenwick tree over which sorted positions are still present, and each
// problem's positions. A median then costs O(log N), and a median with one more problem left out
// O(|runs of that problem| log N) without touching the tree, which keeps the exact search's leaves
// and the greedy's candidates cheap.
class Pool {
 public:
  Pool(const std::vector<std::vector<double>>& runs, std::size_t problems) : positions_(problems) {
    std::vector<std::pair<double, std::size_t>> all;  // (time, problem)
    for (std::size_t p = 0; p < runs.size(); ++p)
      for (double t : runs[p]) all.emplace_back(t, p);
    std::sort(all.begin(), all.end());
    sorted_.reserve(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      sorted_.push_back(all[i].first);
      positions_[all[i].second].push_back(i);  // increasing: i increases
    }
    // Every position present: node i of a Fenwick tree of ones covers lowbit(i) positions.
    tree_.resize(sorted_.size() + 1);
    for (std::size_t i = 1; i < tree_.size(); ++i) tree_[i] = static_cast<int>(i & (~i + 1));
    present_ = sorted_.size();
    top_ = 1;
    while (top_ * 2 <= sorted_.size()) top_ *= 2;
  }

  std::size_t total() const { return sorted_.size(); }
  std::size_t present() const { return present_; }
  std::size_t runs(std::size_t p) const { return positions_[p].size(); }
  // Runs left after also leaving out problem p (which must be present).
  std::size_t presentWithout(std::size_t p) const { return present_ - positions_[p].size(); }

  void remove(std::size_t p) { update(p, -1); }
  void restore(std::size_t p) { update(p, +1); }

  double median() const { return medianSkipping(nullptr); }
  // The pooled median with problem p (present) left out as well; NaN when nothing is left.
  double medianWithout(std::size_t p) const { return medianSkipping(&positions_[p]); }

 private:
  void update(std::size_t p, int delta) {
    for (std::size_t pos : positions_[p])
      for (std::size_t i = pos + 1; i < tree_.size(); i += i & (~i + 1)) tree_[i] += delta;
    present_ = delta < 0 ? present_ - positions_[p].size() : present_ + positions_[p].size();
  }

  // Sorted position of the t-th (0-based) present value: binary lifting down the tree.
  std::size_t kthPresent(std::size_t t) const {
    std::size_t idx = 0;
    auto remaining = static_cast<long long>(t) + 1;
    for (std::size_t step = top_; step > 0; step /= 2) {
      const std::size_t next = idx + step;
      if (next < tree_.size() && tree_[next] < remaining) {
        idx = next;
        remaining -= tree_[next];
      }
    }
    return idx;  // the tree is 1-based: node idx + 1 holds it, i.e. sorted position idx
  }

  // The j-th present value not in `skip` (sorted positions, all present). Iterates t = j + (number
  // of skipped positions at or before the t-th present one) up to its least fixed point, which is
  // the answer's present rank; a few rounds in practice.
  double kthSkipping(std::size_t j, const std::vector<std::size_t>* skip) const {
    std::size_t t = j;
    std::size_t pos = kthPresent(t);
    if (skip == nullptr) return sorted_[pos];
    for (;;) {
      const auto after = std::upper_bound(skip->begin(), skip->end(), pos);
      const auto c = static_cast<std::size_t>(after - skip->begin());
      if (j + c == t) return sorted_[pos];
      t = j + c;
      pos = kthPresent(t);
    }
  }

  double medianSkipping(const std::vector<std::size_t>* skip) const {
    const std::size_t n = present_ - (skip == nullptr ? 0 : skip->size());
    if (n == 0) return kNaN;
    const QuantilePosition pos = quantilePosition(n, 0.5);
    const double x = kthSkipping(pos.lo, skip);
    if (!needsNext(pos, n)) return x;
    return interpolate(x, kthSkipping(pos.lo + 1, skip), pos.frac);
  }

  std::vector<double> sorted_;
  std::vector<std::vector<std::size_t>> positions_;  // per problem, increasing
  std::vector<int> tree_;                            // Fenwick tree of present flags, 1-based
  std::size_t present_ = 0;
  std::size_t top_ = 1;  // the largest power of two <= total(), for kthPresent
};

// The exact search: subsets of `candidates` of one size in lexicographic order, removed along the
// path from the root so that a leaf only asks for medians without its last problem.
class ExactSearch {
 public:
  ExactSearch(Pool& a, Pool& b, const std::vector<std::size_t>& candidates, bool a_ahead,
              std::uint64_t budget)
      : a_(a), b_(b), candidates_(candidates), a_ahead_(a_ahead), budget_(budget) {}

  enum class Outcome { kFound, kNone, kOverBudget };

  Outcome run(std::size_t size) {
    size_ = size;
    path_.clear();
    return descend(0);
  }
  const std::vector<std::size_t>& path() const { return path_; }

 private:
  bool flips(double ma, double mb) const { return a_ahead_ ? ma > mb : ma < mb; }

  Outcome descend(std::size_t first) {
    const std::size_t depth = path_.size();
    const std::size_t last = candidates_.size() - (size_ - depth);  // leaves room for the rest
    for (std::size_t i = first; i <= last; ++i) {
      const std::size_t p = candidates_[i];
      // Runs of both planners must stay; a set failing that fails with any more removed too.
      if (a_.presentWithout(p) == 0 || b_.presentWithout(p) == 0) continue;
      if (depth + 1 == size_) {
        if (tried_ >= budget_) return Outcome::kOverBudget;
        ++tried_;
        if (flips(a_.medianWithout(p), b_.medianWithout(p))) {
          path_.push_back(p);
          return Outcome::kFound;
        }
        continue;
      }
      a_.remove(p);
      b_.remove(p);
      path_.push_back(p);
      const Outcome o = descend(i + 1);
      if (o == Outcome::kFound) return o;  // leaves the path removed: the caller reads the medians
      path_.pop_back();
      a_.restore(p);
      b_.restore(p);
      if (o == Outcome::kOverBudget) return o;
    }
    return Outcome::kNone;
  }

  Pool& a_;
  Pool& b_;
  const std::vector<std::size_t>& candidates_;
  bool a_ahead_;
  std::uint64_t budget_;
  std::uint64_t tried_ = 0;
  std::size_t size_ = 0;
  std::vector<std::size_t> path_;
};

}  // namespace

double quantile(std::vector<double> values, double p) { return quantileInPlace(values, p); }

double median(const std::vector<double>& values) { return quantile(values, 0.5); }

double mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::string to_string(Statistic s) {
  switch (s) {
    case Statistic::kMedian: return "median";
    case Statistic::kMean: return "mean";
    case Statistic::kP95: return "p95";
  }
  return "unknown";
}

Estimate bootstrap(const std::vector<double>& values, Statistic statistic, std::uint64_t seed, int resamples,
                   double level) {
  Estimate e;
  if (values.empty()) {
    e.value = e.lo = e.hi = kNaN;
    return e;
  }
  std::vector<double> buffer = values;
  e.value = statisticInPlace(buffer, statistic);
  if (values.size() == 1) {
    e.lo = e.hi = e.value;
    return e;
  }
  if (resamples <= 0) {  // no resamples, no interval
    e.lo = e.hi = kNaN;
    return e;
  }
  const std::size_t n = values.size();
  Rng rng(seed);
  std::vector<double> stats;
  stats.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t i = 0; i < n; ++i) buffer[i] = values[static_cast<std::size_t>(rng.below(n))];
    stats.push_back(statisticInPlace(buffer, statistic));
  }
  const double alpha = std::clamp(level, 0.0, 1.0);
  e.lo = quantile(stats, (1.0 - alpha) / 2.0);
  e.hi = quantileInPlace(stats, (1.0 + alpha) / 2.0);
  return e;
}

Estimate wilson(std::size_t successes, std::size_t trials) {
  Estimate e;
  if (trials == 0) {
    e.value = e.lo = e.hi = kNaN;
    return e;
  }
  constexpr double z = 1.959964;
  const double n = static_cast<double>(trials);
  const double phat = static_cast<double>(std::min(successes, trials)) / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (phat + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(phat * (1.0 - phat) / n + z * z / (4.0 * n * n)) / denom;
  e.value = phat;
  e.lo = std::max(0.0, centre - half);
  e.hi = std::min(1.0, centre + half);
  return e;
}

RankTest mannWhitney(const std::vector<double>& a, const std::vector<double>& b) {
  RankTest r;
  if (a.empty() || b.empty()) return r;
  const std::size_t na = a.size(), nb = b.size(), n = na + nb;
  std::vector<std::pair<double, bool>> all;  // (value, from a)
  all.reserve(n);
  for (double x : a) all.emplace_back(x, true);
  for (double x : b) all.emplace_back(x, false);
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });

  // Mid-ranks: a run of t equal values at 0-based positions i..i+t-1 all get rank i + (t + 1) / 2.
  double rank_sum_a = 0.0;
  double ties = 0.0;  // sum of t^3 - t over the runs of equal values
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && all[j].first == all[i].first) ++j;
    const double t = static_cast<double>(j - i);
    const double mid = static_cast<double>(i) + (t + 1.0) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second) rank_sum_a += mid;
    ties += t * t * t - t;
    i = j;
  }
  const double da = static_cast<double>(na), db = static_cast<double>(nb), dn = static_cast<double>(n);
  r.u = rank_sum_a - da * (da + 1.0) / 2.0;
  r.effect = r.u / (da * db);
  const double variance = da * db / 12.0 * ((dn + 1.0) - ties / (dn * (dn - 1.0)));
  if (!(variance > 0.0)) return r;  // every value tied: no evidence either way
  const double d = r.u - da * db / 2.0;
  const double correction = d > 0.0 ? 0.5 : (d < 0.0 ? -0.5 : 0.0);
  r.p = std::clamp(twoSidedNormalP((d - correction) / std::sqrt(variance)), 0.0, 1.0);
  return r;
}

KsTest ksTwoSample(const std::vector<double>& a_in, const std::vector<double>& b_in) {
  std::vector<double> a, b;
  for (double v : a_in)
    if (!std::isnan(v)) a.push_back(v);
  for (double v : b_in)
    if (!std::isnan(v)) b.push_back(v);
  KsTest out;
  if (a.empty() || b.empty()) return out;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    // Step both CDFs past the next value (ties move together).
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    out.d = std::max(out.d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  const double en = std::sqrt(na * nb / (na + nb));
  const double lambda = (en + 0.12 + 0.11 / en) * out.d;
  if (lambda < 1e-3) {
    out.p = 1.0;
    return out;
  }
  double sum = 0.0, sign = 1.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = sign * std::exp(-2.0 * k * k * lambda * lambda);
    sum += term;
    if (std::abs(term) < 1e-12 * std::abs(sum)) break;
    sign = -sign;
  }
  out.p = std::clamp(2.0 * sum, 0.0, 1.0);
  return out;
}

double fisherExact(std::size_t sa, std::size_t na, std::size_t sb, std::size_t nb) {
  if (na == 0 || nb == 0) return 1.0;
  sa = std::min(sa, na);
  sb = std::min(sb, nb);
  // Tables with the margins fixed: x successes in row a out of k = sa + sb, hypergeometric.
  const std::size_t k = sa + sb;
  const std::size_t lo = k > nb ? k - nb : 0;
  const std::size_t hi = std::min(k, na);
  std::vector<double> logd(hi - lo + 1);
  for (std::size_t x = lo; x <= hi; ++x) logd[x - lo] = logChoose(na, x) + logChoose(nb, k - x);
  // Relative to the most likely table, so that nothing overflows and the common factor cancels.
  const double top = *std::max_element(logd.begin(), logd.end());
  const double observed = std::exp(logd[sa - lo] - top);
  const double cutoff = observed * (1.0 + 1e-7);  // R's tolerance for tables as likely as this one
  double total = 0.0, extreme = 0.0;
  for (double l : logd) {
    const double d = std::exp(l - top);
    total += d;
    if (d <= cutoff) extreme += d;
  }
  return std::clamp(extreme / total, 0.0, 1.0);
}

FlipResult flipRemoval(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b,
                       std::uint64_t exact_budget) {
  FlipResult result;
  const std::size_t problems = std::max(a.size(), b.size());  // a missing problem has no runs
  Pool pa(a, problems), pb(b, problems);
  result.median_a = result.median_a_after = pa.median();
  result.median_b = result.median_b_after = pb.median();
  if (pa.total() == 0 || pb.total() == 0) return result;  // no ranking to reverse
  result.a_ahead = result.median_a <= result.median_b;
  const bool a_ahead = result.a_ahead;
  const auto flips = [a_ahead](double ma, double mb) { return a_ahead ? ma > mb : ma < mb; };

  // Problems without runs change nothing, so no smallest set holds one: leave them out.
  std::vector<std::size_t> candidates;
  for (std::size_t p = 0; p < problems; ++p)
    if (pa.runs(p) + pb.runs(p) > 0) candidates.push_back(p);

  ExactSearch search(pa, pb, candidates, a_ahead, exact_budget);
  for (std::size_t size = 1; size <= candidates.size(); ++size) {
    const ExactSearch::Outcome o = search.run(size);
    if (o == ExactSearch::Outcome::kNone) continue;
    if (o == ExactSearch::Outcome::kFound) {
      // The path's problems but the last are removed from the pools; the last one is the leaf.
      const std::vector<std::size_t>& path = search.path();
      result.found = true;
      result.median_a_after = pa.medianWithout(path.back());
      result.median_b_after = pb.medianWithout(path.back());
      for (std::size_t p : path) result.removed.push_back(static_cast<int>(p));
      return result;
    }
    result.exact = false;  // over budget: every removal restored, the pools are whole again
    break;
  }
  if (result.exact) return result;  // every subset tried: no removal flips the ranking

  // Greedy: each round removes the problem that moves median_a - median_b furthest in the
  // flipping direction (lowest index on ties), even when no problem moves it that way.
  std::vector<bool> gone(problems, false);
  std::vector<int> removed;
  for (;;) {
    bool any = false;
    double best_score = 0.0;
    std::size_t best = 0;
    for (std::size_t p : candidates) {
      if (gone[p] || pa.presentWithout(p) == 0 || pb.presentWithout(p) == 0) continue;
      const double d = pa.medianWithout(p) - pb.medianWithout(p);
      const double score = a_ahead ? d : -d;
      if (!any || score > best_score) {
        any = true;
        best_score = score;
        best = p;
      }
    }
    if (!any) return result;  // never flipped: found stays false, removed empty
    pa.remove(best);
    pb.remove(best);
    gone[best] = true;
    removed.push_back(static_cast<int>(best));
    if (flips(pa.median(), pb.median())) break;
  }
  // Then prune: put back every removed problem (in the order removed) whose return keeps the
  // ranking reversed, so that the set is irreducible (no problem of it can be kept).
  std::vector<int> kept;
  for (int p : removed) {
    const std::size_t q = static_cast<std::size_t>(p);
    pa.restore(q);
    pb.restore(q);
    if (flips(pa.median(), pb.median())) continue;  // not needed: it stays in the pools
    pa.remove(q);
    pb.remove(q);
    kept.push_back(p);
  }
  removed = std::move(kept);
  std::sort(removed.begin(), removed.end());
  result.found = true;
  result.removed = std::move(removed);
  result.median_a_after = pa.median();
  result.median_b_after = pb.median();
  return result;
}

}  // namespace mbm
