// The built-in Panda in the built-in box against the real Panda (meshes) in the original's box:
// problems generated the same way (same seed, the same hard query with the same offset, no
// verification, so unsolvable problems stay in), each planned once with RRTConnect; the two
// solve rates must be close. The built-in robot and scene are meant to stand in for the real
// ones in benchmarks: a robot much fatter than the real one, or a box much tighter, would show
// here as a lower rate.
#include "fixture.h"

#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>

#include <cmath>
#include <string>

namespace mbm {
namespace {

struct Rate {
  int problems = 0, solved = 0;
  double rate() const { return problems > 0 ? static_cast<double>(solved) / problems : 0.0; }
};

// `queries` (when given) replaces the config's queries file.
Rate solveRate(const std::filesystem::path& config, const std::filesystem::path& queries, const ResourceResolver& r,
               int problems, double timeout) {
  ProblemConfig c = loadProblemConfig(config, r);
  if (!queries.empty()) c.queries_file = queries;
  GeneratorOptions go;
  go.verify = false;
  const auto g = ProblemGenerator::create(c, r, go);
  PlannerConfig rrt;
  rrt.name = rrt.type = "RRTConnect";
  Rate out;
  for (int i = 1; i <= problems; ++i) {
    const GeneratedProblem p = g->generate(i, 7);
    if (!p.ok) {
      ADD_FAILURE() << config << ": problem " << i << " was not generated";
      continue;
    }
    const auto problem = PlanningProblem::create(g->model(), p.scene, p.request);
    PlanningOptions po;
    po.timeout = timeout;
    po.seed = static_cast<std::uint64_t>(i);
    po.simplify = false;
    ++out.problems;
    out.solved += plan(*problem, rrt, po).solved() ? 1 : 0;
  }
  return out;
}

TEST(SolveRate, BuiltinPandaAndBoxMatchTheRealOnes) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  constexpr int kProblems = 30;
  constexpr double kTimeout = 2.0;
  // The original's box_panda takes its hard queries (a grasp from above, down between the
  // walls); mbm's box has the same query with the same offset.
  const Rate builtin = solveRate(test::sourceDir() / "configs/problems/box_panda.yaml",
                                 test::sourceDir() / "configs/scenes/box/hard_queries.yaml", ResourceResolver{}, kProblems,
                                 kTimeout);
  const Rate real = solveRate(test::sharedDir() / "packages/motion_bench_maker/configs/problems/box_panda.yaml", {},
                              test::sharedResolver(), kProblems, kTimeout);
  setWarningsEnabled(true);
  ASSERT_EQ(builtin.problems, kProblems);
  ASSERT_EQ(real.problems, kProblems);
  RecordProperty("builtin_solved", builtin.solved);
  RecordProperty("real_solved", real.solved);
  // Both mostly solvable, and within 15 points of each other (30 problems: one problem is 3.3).
  EXPECT_GE(real.rate(), 0.8) << real.solved << " of " << real.problems;
  EXPECT_GE(builtin.rate(), 0.8) << builtin.solved << " of " << builtin.problems;
  EXPECT_LE(std::abs(builtin.rate() - real.rate()), 0.15)
      << "built-in " << builtin.solved << " of " << kProblems << ", real " << real.solved << " of " << kProblems;
}

}  // namespace
}  // namespace mbm
