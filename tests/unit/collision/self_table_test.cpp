// The configuration-space tables of self pairs (engine/collision/self_table.h): a cell marked
// safe for a geometry pair never holds a configuration where the pair is within the padding,
// on every built-in robot; and the fast path that uses them answers as the general path. And
// the per-model cache (model_cache.h) of link geometries.
#include "fixture.h"

#include "primitive_path.h"
#include "self_table.h"
#include "world_impl.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

namespace mbm {
namespace {

using detail::PrimGeom;
using detail::PrimitivePath;
using detail::SelfTable;

struct LinkGeoms {
  std::vector<PrimGeom> geoms;
  std::vector<const PrimGeom*> ptrs() const {
    std::vector<const PrimGeom*> p;
    for (const PrimGeom& g : geoms) p.push_back(&g);
    return p;
  }
};

LinkGeoms geomsOf(const CollisionWorldImpl& w, const RobotBody& rb) {
  LinkGeoms out;
  for (int g = rb.first; g < rb.last; ++g) {
    PrimGeom pg = PrimitivePath::describe(*w.robot_geoms[static_cast<std::size_t>(g)].geom);
    pg.link = rb.link;
    out.geoms.push_back(pg);
  }
  return out;
}

struct Counts {
  std::size_t tables = 0, cleared = 0, hits = 0;
};

// For every self pair with a table: random configurations within the table's range (the
// other joints at their defaults); wherever the table clears a geometry pair, the exact test
// must find it apart.
Counts checkTables(const RobotModelPtr& model, double pad, std::size_t samples, std::uint64_t seed) {
  CollisionOptions options;
  options.padding = pad;
  auto world = CollisionWorld::create(model, PlanningScene{}, options);
  const CollisionWorldImpl& w = world->impl();
  Counts counts;
  Rng rng(seed);
  KinematicState state(model);
  std::uint64_t fallbacks = 0;
  for (const BodyPair& bp : w.self_pairs) {
    const RobotBody& ra = w.robot_bodies[static_cast<std::size_t>(bp.a)];
    const RobotBody& rb = w.robot_bodies[static_cast<std::size_t>(bp.b)];
    const LinkGeoms ga = geomsOf(w, ra), gb = geomsOf(w, rb);
    auto table = detail::selfTable(w, ra.link, rb.link, ga.ptrs(), gb.ptrs(), pad);
    if (!table) continue;
    ++counts.tables;
    const std::string pair = model->link(ra.link).name + "-" + model->link(rb.link).name;
    for (std::size_t i = 0; i < samples; ++i) {
      state.setToDefault();
      for (const SelfTable::Axis& a : table->axes)
        state.setPosition(a.variable, a.lo + rng.uniform01() * a.cells / a.inv_width);
      forwardKinematics(*model, state);
      const int cell = table->cell(state.positions().data());
      EXPECT_GE(cell, 0) << pair;
      if (cell < 0) continue;
      const Pose& A = state.linkPose(ra.link);
      const Pose& B = state.linkPose(rb.link);
      bool any = false;
      for (std::size_t ia = 0; ia < ga.geoms.size(); ++ia)
        for (std::size_t ib = 0; ib < gb.geoms.size(); ++ib) {
          const PrimGeom& pa = ga.geoms[ia];
          const PrimGeom& pb = gb.geoms[ib];
          const bool hit = PrimitivePath::pairHit(pa, A * pa.pos, A.linear() * pa.rot, pb, B * pb.pos,
                                                  B.linear() * pb.rot, pad, fallbacks);
          any = any || hit;
          counts.hits += hit ? 1 : 0;
          const int set = static_cast<int>(ia * gb.geoms.size() + ib);
          if (table->clears(set, cell)) {
            ++counts.cleared;
            EXPECT_FALSE(hit) << pair << " geometries " << ia << ", " << ib << " cleared in a collision (cell " << cell
                              << ", padding " << pad << ")";
          }
        }
      if (table->clears(table->geom_pairs, cell)) {
        EXPECT_FALSE(any) << pair << " cleared whole in a collision";
      }
    }
  }
  return counts;
}

class BuiltinRobotTables : public ::testing::TestWithParam<const char*> {};

TEST_P(BuiltinRobotTables, NeverClearAPairInCollision) {
  ResourceResolver resolver;
  const RobotModelPtr model = loadRobot(GetParam(), resolver);
  std::size_t hits = 0;
  for (double pad : {0.0, 0.01}) {
    const Counts c = checkTables(model, pad, 2000, 11);
    SCOPED_TRACE(std::string(GetParam()) + " padding " + std::to_string(pad));
    EXPECT_GT(c.tables, 0u);
    EXPECT_GT(c.cleared, 0u);
    hits += c.hits;
  }
  // The samples reach collisions, so the check could fail: with 1 cm of padding at least (the
  // ShadowHand's tabled pairs, all across one or two joints, never touch unpadded: the pairs
  // that did are disabled, assets/robots/README.md).
  EXPECT_GT(hits, 0u);
}

// The fast path with its tables against the general path, self collision only, at random
// states of every variable: half uniform within the limits, half near the default state (one
// in twenty variables moved; a hand's fingers collide somewhere at almost every uniform state).
TEST_P(BuiltinRobotTables, FastPathAgreesWithTheGeneralPath) {
  ResourceResolver resolver;
  const RobotModelPtr model = loadRobot(GetParam(), resolver);
  for (double pad : {0.0, 0.001}) {
    CollisionOptions fast, general;
    fast.padding = general.padding = pad;
    general.primitive_fast_path = false;
    CollisionContext f(CollisionWorld::create(model, PlanningScene{}, fast));
    CollisionContext g(CollisionWorld::create(model, PlanningScene{}, general));
    ASSERT_TRUE(f.world().usesPrimitivePath());
    KinematicState s(model);
    Rng rng(5);
    std::size_t valid = 0, disagreements = 0;
    const std::size_t states = 3000;
    for (std::size_t i = 0; i < states; ++i) {
      for (int v = 0; v < model->variableCount(); ++v) {
        const JointModel& j = model->joint(model->variableJoint(v));
        const double def = model->defaultPositions()[static_cast<std::size_t>(v)];
        // Near the default: one in twenty variables moved anywhere within their limits.
        const bool move = i % 2 == 0 || rng.uniform01() < 0.05;
        s.setPosition(v, move ? rng.uniform(j.lower, j.upper) : def);
      }
      const bool fv = f.isValid(s), gv = g.isValid(s);
      valid += gv ? 1 : 0;
      if (fv != gv) ++disagreements;
    }
    EXPECT_EQ(disagreements, 0u) << GetParam() << " padding " << pad;
    EXPECT_GT(valid, 0u) << GetParam() << " padding " << pad;
    EXPECT_LT(valid, states) << GetParam() << " padding " << pad;
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, BuiltinRobotTables, ::testing::Values("panda", "ur5", "baxter", "shadowhand", "fetch"));

TEST(SelfTable, WrapsAnglesAndRefusesValuesOutsideItsRange) {
  EXPECT_DOUBLE_EQ(SelfTable::wrapAngle(1.0), 1.0);
  EXPECT_NEAR(SelfTable::wrapAngle(1.0 + 4 * std::numbers::pi), 1.0, 1e-12);
  EXPECT_NEAR(SelfTable::wrapAngle(-1.0 - 2 * std::numbers::pi), -1.0, 1e-12);
  EXPECT_NEAR(SelfTable::wrapAngle(std::numbers::pi), -std::numbers::pi, 1e-12);
  SelfTable t;
  SelfTable::Axis a;
  a.variable = 0;
  a.lo = -1.0;
  a.cells = 4;
  a.inv_width = 2.0;  // cells of 0.5 over [-1, 1)
  t.axes.push_back(a);
  t.cells = 4;
  const double inside[] = {0.26}, below[] = {-1.01}, above[] = {1.0}, nan[] = {std::nan("")};
  EXPECT_EQ(t.cell(inside), 2);
  EXPECT_EQ(t.cell(below), -1);
  EXPECT_EQ(t.cell(above), -1);
  EXPECT_EQ(t.cell(nan), -1);
}

// Worlds of one model share its links' prepared geometries (built once); another model of the
// same robot gets its own.
TEST(ModelCache, WorldsOfOneModelShareTheLinkGeometries) {
  ResourceResolver resolver;
  const RobotModelPtr a = loadRobot("panda", resolver), b = loadRobot("panda", resolver);
  auto w1 = CollisionWorld::create(a, PlanningScene{});
  auto w2 = CollisionWorld::create(a, PlanningScene{});
  auto w3 = CollisionWorld::create(b, PlanningScene{});
  ASSERT_FALSE(w1->impl().robot_geoms.empty());
  EXPECT_EQ(w1->impl().robot_geoms[0].geom.get(), w2->impl().robot_geoms[0].geom.get());
  EXPECT_NE(w1->impl().robot_geoms[0].geom.get(), w3->impl().robot_geoms[0].geom.get());
}

}  // namespace
}  // namespace mbm
