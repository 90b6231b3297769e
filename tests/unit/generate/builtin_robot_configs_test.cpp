// Problem configs for the built-in UR5, Baxter and ShadowHand in the built-in environments
// (configs/problems/*_{ur5,baxter,shadowhand}.yaml): nothing outside the project, and each of
// a quick subset makes 5 verified, valid problems. The other configs are exercised by the suite
// (issue 5) once it runs; CI runs this subset.
#include "fixture.h"

#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/problem_check.h>

namespace mbm {
namespace {

class BuiltinRobotConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRobotConfig, MakesFiveValidProblems) {
  setWarningsEnabled(false);
  const ResourceResolver r;  // no package path: package://mbm/... only
  const ProblemConfig c = loadProblemConfig(test::sourceDir() / "configs/problems" / (GetParam() + ".yaml"), r);
  GeneratorOptions o;
  o.planner_timeout = 5;
  const auto g = ProblemGenerator::create(c, r, o);
  for (int i = 1; i <= 5; ++i) {
    const GeneratedProblem p = g->generate(i, 1);
    ASSERT_TRUE(p.ok) << GetParam() << " problem " << i;
    const ProblemCheck check = checkProblem(g->model(), p.scene, p.request);
    EXPECT_TRUE(check.start.valid && check.goal.valid) << GetParam() << " problem " << i;
    EXPECT_GE(p.path.size(), 2u);
  }
  setWarningsEnabled(true);
}

INSTANTIATE_TEST_SUITE_P(Configs, BuiltinRobotConfig,
                         ::testing::Values("bookshelf_small_baxter", "bookshelf_tall_both_arms_baxter", "cage_baxter",
                                           "kitchen_baxter", "kitchen_shadowhand", "table_pick_baxter",
                                           "table_under_pick_baxter"));

}  // namespace
}  // namespace mbm
