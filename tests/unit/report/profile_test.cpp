// Dataset profiles on constructed data with known answers: the Kolmogorov-Smirnov test, the
// measures against a reference, difficulty from results, and the JSON.
#include "fixture.h"

#include <mbm/report.h>
#include <mbm/rng.h>
#include <mbm/statistics.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The largest gap between the empirical CDFs, by brute force over every value of either sample.
double bruteD(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  auto cdf = [](const std::vector<double>& v, double x) {
    return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double y) { return y <= x; })) /
           static_cast<double>(v.size());
  };
  for (const auto* s : {&a, &b})
    for (double x : *s) d = std::max(d, std::abs(cdf(a, x) - cdf(b, x)));
  return d;
}

TEST(KsTwoSample, KnownValues) {
  // Values from the asymptotic formula with Stephens' correction (Numerical Recipes' probks),
  // computed independently in Python.
  KsTest t = ksTwoSample({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(t.d, 1.0);
  EXPECT_NEAR(t.p, 0.0037813540593701, 1e-12);
  t = ksTwoSample({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, {6, 7, 8, 9, 10, 11, 12, 13, 14, 15});
  EXPECT_DOUBLE_EQ(t.d, 0.5);
  EXPECT_NEAR(t.p, 0.11084033741322809, 1e-12);
  t = ksTwoSample({3, 1, 2}, {2, 3, 1});
  EXPECT_DOUBLE_EQ(t.d, 0.0);
  EXPECT_DOUBLE_EQ(t.p, 1.0);
  t = ksTwoSample({}, {1, 2});
  EXPECT_DOUBLE_EQ(t.p, 1.0);
  t = ksTwoSample({1, kNaN, 2}, {1, 2});  // NaN left out
  EXPECT_DOUBLE_EQ(t.d, 0.0);
}

TEST(KsTwoSample, DistanceMatchesBruteForceWithTies) {
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> a(1 + rng.below(30)), b(1 + rng.below(30));
    for (double& x : a) x = static_cast<double>(rng.below(8));  // many ties
    for (double& x : b) x = static_cast<double>(rng.below(8)) + (trial % 3 == 0 ? 1.0 : 0.0);
    const KsTest t = ksTwoSample(a, b);
    EXPECT_NEAR(t.d, bruteD(a, b), 1e-12) << trial;
    EXPECT_GE(t.p, 0.0);
    EXPECT_LE(t.p, 1.0);
  }
  // Same distribution, large samples: rarely significant; shifted: always.
  std::vector<double> x(400), y(400), z(400);
  for (double& v : x) v = rng.gaussian();
  for (double& v : y) v = rng.gaussian();
  for (double& v : z) v = rng.gaussian() + 0.5;
  EXPECT_GT(ksTwoSample(x, y).p, 0.01);
  EXPECT_LT(ksTwoSample(x, z).p, 1e-6);
}

ProblemProfile problem(const std::string& name, double distance, double start_mm, double goal_mm, bool straight) {
  ProblemProfile p;
  p.name = name;
  p.joint_distance = distance;
  p.start_clearance = start_mm * 1e-3;
  p.goal_clearance = goal_mm * 1e-3;
  p.straight_valid = straight;
  p.median_time = kNaN;
  return p;
}

TEST(ProfileMeasures, AgainstAReference) {
  DatasetProfile a, ref;
  a.dataset = "mine";
  ref.dataset = "original";
  for (int i = 0; i < 4; ++i)
    a.problems.push_back(problem("mine/000" + std::to_string(i + 1), 1.0 + i, 100.0 + i, 10.0 + i, i < 2));
  for (int i = 0; i < 6; ++i)
    ref.problems.push_back(problem("original/000" + std::to_string(i + 1), 3.0 + i, 100.0 + i, 30.0 + i, false));
  ProblemProfile no_goal = problem("mine/0005", kNaN, 50.0, kNaN, false);
  no_goal.has_goal = false;  // left out of every measure
  a.problems.push_back(no_goal);

  const std::vector<ProfileMeasure> m = profileMeasures(a, &ref);
  ASSERT_EQ(m.size(), 4u);  // no difficulty without runs
  EXPECT_EQ(m[0].name, "start-goal distance");
  EXPECT_EQ(m[0].n, 4u);
  EXPECT_DOUBLE_EQ(m[0].median, 2.5);
  EXPECT_DOUBLE_EQ(m[0].ref_median, 5.5);
  const KsTest dist = ksTwoSample({1, 2, 3, 4}, {3, 4, 5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(m[0].d, dist.d);
  EXPECT_DOUBLE_EQ(m[0].p, dist.p);
  EXPECT_EQ(m[1].name, "start clearance");
  EXPECT_NEAR(m[1].median, 101.5, 1e-9);
  EXPECT_EQ(m[2].name, "goal clearance");
  EXPECT_NEAR(m[2].ref_median, 32.5, 1e-9);
  EXPECT_DOUBLE_EQ(m[2].d, 1.0);  // every goal of mine is closer than every reference goal
  EXPECT_EQ(m[3].name, "straight motion valid");
  EXPECT_DOUBLE_EQ(m[3].median, 50.0);
  EXPECT_DOUBLE_EQ(m[3].ref_median, 0.0);
  EXPECT_DOUBLE_EQ(m[3].d, 50.0);
  EXPECT_DOUBLE_EQ(m[3].p, fisherExact(2, 4, 0, 6));

  // Without a reference: the medians alone.
  const std::vector<ProfileMeasure> alone = profileMeasures(a, nullptr);
  EXPECT_TRUE(std::isnan(alone[0].ref_median));
  EXPECT_TRUE(std::isnan(alone[0].p));
}

// The goals' joint values, joint by joint, matched to the reference's joints by name (its
// order may differ); a joint the reference lacks has no reference side.
TEST(ProfileMeasures, GoalJointsJointByJoint) {
  DatasetProfile a, ref;
  a.joint_names = {"shoulder", "elbow", "wrist"};
  a.joint_units = {"rad", "rad", "m"};
  ref.joint_names = {"elbow", "shoulder"};
  ref.joint_units = {"rad", "rad"};
  for (int i = 0; i < 5; ++i) {
    ProblemProfile p = problem("mine/000" + std::to_string(i + 1), 1.0, 10.0, 10.0, true);
    p.goal_joints = {0.1 * i, -1.0 - i, 0.5};
    a.problems.push_back(p);
  }
  ProblemProfile no_goal = problem("mine/0006", kNaN, 10.0, kNaN, false);
  no_goal.has_goal = false;  // no goal state: left out
  a.problems.push_back(no_goal);
  for (int i = 0; i < 4; ++i) {
    ProblemProfile p = problem("original/000" + std::to_string(i + 1), 1.0, 10.0, 10.0, true);
    p.goal_joints = {-1.0 - i, 2.0 + i};  // elbow as mine, shoulder far from mine
    ref.problems.push_back(p);
  }
  const std::vector<ProfileMeasure> m = profileMeasures(a, &ref);
  ASSERT_EQ(m.size(), 4u + 3u);
  EXPECT_EQ(m[4].name, "goal shoulder");
  EXPECT_EQ(m[4].unit, "rad");
  EXPECT_EQ(m[4].n, 5u);
  EXPECT_NEAR(m[4].median, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m[4].ref_median, 3.5);
  EXPECT_DOUBLE_EQ(m[4].d, 1.0);  // every shoulder value of mine below every reference value
  EXPECT_EQ(m[5].name, "goal elbow");
  EXPECT_DOUBLE_EQ(m[5].median, -3.0);
  EXPECT_DOUBLE_EQ(m[5].ref_median, -2.5);
  const KsTest elbow = ksTwoSample({-1, -2, -3, -4, -5}, {-1, -2, -3, -4});
  EXPECT_DOUBLE_EQ(m[5].d, elbow.d);
  EXPECT_DOUBLE_EQ(m[5].p, elbow.p);
  EXPECT_EQ(m[6].name, "goal wrist");
  EXPECT_EQ(m[6].unit, "m");
  EXPECT_EQ(m[6].ref_n, 0u);
  EXPECT_TRUE(std::isnan(m[6].ref_median));
  EXPECT_TRUE(std::isnan(m[6].p));
}

TEST(ProfileMeasures, DifficultyFromResults) {
  DatasetProfile a;
  a.dataset = "d";
  a.problems = {problem("d/0001", 1, 1, 1, true), problem("d/0002", 2, 2, 2, false), problem("d/0003", 3, 3, 3, false)};
  ResultsSet results;
  results.experiments = {ReportExperiment{"d/0002", "d", 10, "", "", ""}, ReportExperiment{"other/0001", "other", 10, "", "", ""},
                         ReportExperiment{"d/0001", "d", 10, "", "", ""}};
  results.planners = {"A", "B"};
  auto run = [](int id, int experiment, int planner, bool solved, double time) {
    ReportRun r;
    r.id = id;
    r.experiment = experiment;
    r.planner = planner;
    r.solved = solved;
    r.time = time;
    return r;
  };
  results.runs = {run(1, 0, 0, true, 0.1), run(2, 0, 1, true, 0.3), run(3, 0, 1, false, 10.0),
                  run(4, 1, 0, true, 5.0), run(5, 2, 0, true, 0.2), run(6, 2, 1, true, 0.4)};
  EXPECT_EQ(addDifficulty(a, results), 2u);  // d/0003 has no runs; other/0001 is not ours
  EXPECT_EQ(a.problems[0].runs, 2u);
  EXPECT_DOUBLE_EQ(a.problems[0].median_time, 0.3);
  EXPECT_EQ(a.problems[1].runs, 3u);
  EXPECT_EQ(a.problems[1].solved, 2u);
  EXPECT_DOUBLE_EQ(a.problems[1].median_time, 0.3);
  EXPECT_EQ(a.problems[2].runs, 0u);
  EXPECT_EQ(a.runs, 5u);
  EXPECT_EQ(a.unsolved, 1u);
  EXPECT_EQ(a.run_times.size(), 5u);

  const std::vector<ProfileMeasure> m = profileMeasures(a, nullptr);
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m[4].name, "median time per problem");
  EXPECT_EQ(m[4].n, 2u);
  EXPECT_DOUBLE_EQ(m[4].median, 0.3);
  EXPECT_EQ(m[5].name, "time per run");
  EXPECT_DOUBLE_EQ(m[5].median, 0.3);
  EXPECT_EQ(m[6].name, "unsolved runs");
  EXPECT_DOUBLE_EQ(m[6].median, 20.0);

  const nlohmann::json j = nlohmann::json::parse(profileJson({a}, nullptr));
  ASSERT_EQ(j["datasets"].size(), 1u);
  EXPECT_EQ(j["datasets"][0]["dataset"], "d");
  EXPECT_EQ(j["datasets"][0]["difficulty"]["runs"], 5);
  EXPECT_EQ(j["datasets"][0]["difficulty"]["unsolved"], 1);
  EXPECT_DOUBLE_EQ(j["datasets"][0]["difficulty"]["time_median"].get<double>(), 0.3);
  EXPECT_EQ(j["datasets"][0]["per_problem"].size(), 3u);
  EXPECT_FALSE(j.contains("reference"));
}

}  // namespace
}  // namespace mbm

namespace mbm {
namespace {

// The greedy flip search (over its exact budget) returns an irreducible set: the ranking stays
// reversed without each removed problem, and comes back when any one of them is returned.
double pooled(const std::vector<std::vector<double>>& runs, const std::vector<int>& removed) {
  std::vector<double> all;
  for (std::size_t p = 0; p < runs.size(); ++p)
    if (std::find(removed.begin(), removed.end(), static_cast<int>(p)) == removed.end())
      all.insert(all.end(), runs[p].begin(), runs[p].end());
  return median(all);
}

TEST(FlipRemovalGreedy, SetsAreIrreducible) {
  Rng rng(21);
  int checked = 0, pruned_somewhere = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 6 + rng.below(20);
    std::vector<std::vector<double>> a(n), b(n);
    for (std::size_t p = 0; p < n; ++p) {
      const double scale_a = std::exp(2.0 * rng.gaussian()), scale_b = std::exp(2.0 * rng.gaussian());
      for (int r = 0; r < 3; ++r) {
        a[p].push_back(scale_a * (1.0 + 0.1 * rng.uniform01()));
        b[p].push_back(scale_b * (1.1 + 0.1 * rng.uniform01()));
      }
    }
    const FlipResult f = flipRemoval(a, b, 0);  // no exact search: greedy at once
    if (!f.found) continue;
    ++checked;
    EXPECT_FALSE(f.exact);
    const auto reversed = [&](const std::vector<int>& removed) {
      const double ma = pooled(a, removed), mb = pooled(b, removed);
      return f.a_ahead ? ma > mb : ma < mb;
    };
    ASSERT_TRUE(reversed(f.removed)) << trial;
    EXPECT_DOUBLE_EQ(f.median_a_after, pooled(a, f.removed));
    for (std::size_t k = 0; k < f.removed.size(); ++k) {
      std::vector<int> fewer = f.removed;
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(k));
      EXPECT_FALSE(reversed(fewer)) << "trial " << trial << ": problem " << f.removed[k] << " is not needed";
    }
    pruned_somewhere += f.removed.size() < n / 2;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(pruned_somewhere, 0);
}

}  // namespace
}  // namespace mbm
