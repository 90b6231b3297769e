// Timing of collision checks at pre-drawn states, shared by the collision benchmarks: every
// check timed on its own with steady_clock; counters for the mean, median, 90th percentile,
// maximum, the mean over the checks that found the state free (those test every pair) and the
// share of free states; each case's figures kept by name for the ratio cases.
#pragma once

#include <benchmark/benchmark.h>

#include <mbm/kinematics.h>
#include <mbm/robot_model.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mbm::bench {

struct Figures {
  double mean_ns = 0.0;
  double median_ns = 0.0;
  double free_mean_ns = 0.0;  // over the checks that found the state valid (no early exit)
  double p90_ns = 0.0;
  double valid_frac = 0.0;
};

/// The figures of the cases run so far, by name.
inline std::map<std::string, Figures>& figures() {
  static std::map<std::string, Figures> f;
  return f;
}

/// Times `check` (FK + collision check of a state; true when valid) at `states` in turn, one
/// state per iteration, starting over after the last.
inline void timeChecks(benchmark::State& st, const std::string& name, const RobotModelPtr& model,
                       const std::vector<VecX>& states, const std::function<bool(KinematicState&)>& check) {
  KinematicState state(model);
  std::vector<double> ns;
  ns.reserve(static_cast<std::size_t>(st.max_iterations));
  std::size_t i = 0, valid = 0;
  double valid_sum = 0.0;
  using clock = std::chrono::steady_clock;
  for (auto _ : st) {
    state.setPositions(states[i]);
    const auto t0 = clock::now();
    const bool ok = check(state);
    const auto t1 = clock::now();
    benchmark::DoNotOptimize(ok);
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    if (ok) {
      ++valid;
      valid_sum += ns.back();
    }
    if (++i == states.size()) i = 0;
  }
  if (ns.empty()) return;
  double sum = 0.0;
  for (double x : ns) sum += x;
  Figures f;
  f.mean_ns = sum / static_cast<double>(ns.size());
  auto mid = ns.begin() + static_cast<std::ptrdiff_t>(ns.size() / 2);
  std::nth_element(ns.begin(), mid, ns.end());
  f.median_ns = *mid;
  f.free_mean_ns = valid > 0 ? valid_sum / static_cast<double>(valid) : 0.0;
  f.valid_frac = static_cast<double>(valid) / static_cast<double>(ns.size());
  auto p90 = ns.begin() + static_cast<std::ptrdiff_t>(ns.size() * 9 / 10);
  std::nth_element(ns.begin(), p90, ns.end());
  f.p90_ns = *p90;
  // With repetitions, the ratios take each case's best (lowest mean) repetition: on this
  // shared machine the others carry the load of whatever else ran.
  auto it = figures().find(name);
  if (it == figures().end() || f.mean_ns < it->second.mean_ns) figures()[name] = f;
  st.counters["mean_ns"] = f.mean_ns;
  st.counters["median_ns"] = f.median_ns;
  st.counters["p90_ns"] = f.p90_ns;
  st.counters["max_ns"] = *std::max_element(p90, ns.end());
  st.counters["free_mean_ns"] = f.free_mean_ns;
  st.counters["valid_frac"] = f.valid_frac;
}

}  // namespace mbm::bench
