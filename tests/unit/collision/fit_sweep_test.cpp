// pairsOnlyTheFitTouches (fit_sweep.h): a pair is reported when the fitted shapes touch
// somewhere over the joints between the links and the reference shapes touch nowhere there.
#include "fixture.h"

#include <mbm/fit_sweep.h>
#include <mbm/robot_model.h>

#include <optional>
#include <string>

namespace mbm {
namespace {

// A wide base box (top at z 0.05) with two arms on hinges about x at z 0.1: at 0 and 0.5 m
// along x. Each arm is `a` or `b`; rotated by +90 degrees, an arm's points at y > 0 sink to
// 0.1 - y.
std::string twoHinges(const std::string& a, const std::string& b) {
  const std::string joint = R"(<limit lower="-1.5708" upper="1.5708" effort="1" velocity="1"/><axis xyz="1 0 0"/>)";
  return R"(<robot name="hinges">
  <link name="base"><collision><origin xyz="0.25 0 0"/><geometry><box size="1.2 0.1 0.1"/></geometry></collision></link>
  <link name="arm_a"><collision>)" + a + R"(</collision></link>
  <link name="arm_b"><collision>)" + b + R"(</collision></link>
  <joint name="ja" type="revolute"><parent link="base"/><child link="arm_a"/><origin xyz="0 0 0.1"/>)" + joint + R"(</joint>
  <joint name="jb" type="revolute"><parent link="base"/><child link="arm_b"/><origin xyz="0.5 0 0.1"/>)" + joint + R"(</joint>
</robot>)";
}

TEST(FitSweep, ReportsPairsOnlyTheFitBringsIntoContact) {
  const ResourceResolver r;
  // A small ball 3 cm above the hinge never reaches the base (its lowest point: z 0.06). A box
  // 5 cm off the axis does, at +90 degrees; arm_b's box is the same in both models.
  const std::string ball = R"(<origin xyz="0 0 0.03"/><geometry><sphere radius="0.01"/></geometry>)";
  const std::string box = R"(<origin xyz="0 0.05 0"/><geometry><box size="0.02 0.02 0.02"/></geometry>)";
  const auto reference = RobotModel::fromStrings(twoHinges(ball, box), "", r);
  const auto fitted = RobotModel::fromStrings(twoHinges(box, box), "", r);
  const auto pairs = pairsOnlyTheFitTouches(reference, fitted);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].link_a, "base");
  EXPECT_EQ(pairs[0].link_b, "arm_a");
  EXPECT_TRUE(pairs[0].adjacent);
  EXPECT_EQ(pairs[0].joints, 1);
  // A grid of three values (-90, 0 and +90 degrees) holds the contact at +90: found. Both models
  // the same: nothing.
  SweepOptions coarse;
  coarse.steps_one = 3;
  EXPECT_EQ(pairsOnlyTheFitTouches(reference, fitted, coarse).size(), 1u);
  EXPECT_TRUE(pairsOnlyTheFitTouches(fitted, fitted).empty());
  EXPECT_EQ(touchesOverJointsBetween(reference, "base", "arm_a"), std::optional<bool>(false));
  EXPECT_EQ(touchesOverJointsBetween(fitted, "arm_a", "base"), std::optional<bool>(true));
  // The fitted arms touch each other only through the two joints between them: a longer box on
  // each arm, reaching 0.3 m toward the other along x, meets it when both turn.
  const std::string reach_b = R"(<origin xyz="-0.2 0.05 0"/><geometry><box size="0.2 0.02 0.02"/></geometry>)";
  const std::string reach_a = R"(<origin xyz="0.2 0 0.05"/><geometry><box size="0.2 0.02 0.02"/></geometry>)";
  const auto reach = RobotModel::fromStrings(twoHinges(reach_a, reach_b), "", r);
  const auto short_arms = RobotModel::fromStrings(twoHinges(ball, ball), "", r);
  bool arms = false;
  for (const SweptPair& p : pairsOnlyTheFitTouches(short_arms, reach))
    if (p.link_a == "arm_a" && p.link_b == "arm_b") arms = !p.adjacent && p.joints == 2;
  EXPECT_TRUE(arms);
}

}  // namespace
}  // namespace mbm
