// Dataset profiles (mbm profile): per problem of a dataset, how hard it looks before any
// planner runs: the start's and goal's clearance from the world, the start-goal distance, and
// whether the straight start-goal motion is already valid. Difficulty from results is added by
// addDifficulty (report.h).
#pragma once

#include <mbm/benchmark.h>
#include <mbm/report.h>

#include <vector>

namespace mbm {

/// Profiles `problems` (as loadBenchmarkProblems gives them) into a profile of `dataset`.
/// `segment_fraction`: the motion checking resolution of the straight motion (as planning's).
/// Deterministic: no random choice.
DatasetProfile profileProblems(const std::string& dataset, const std::vector<BenchmarkProblem>& problems,
                               double segment_fraction = 0.005);

}  // namespace mbm
