// The built-in environments (configs/scenes) and problem configs (configs/problems): every
// config loads with nothing outside the project, each built-in Panda config makes valid
// problems, and each environment matches the original's: primitive scenes object by object,
// URDF scenes joint by joint with primitives that cover the original's meshes, and queries
// that land on the same targets.
#include "fixture.h"

#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/problem_check.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path builtinConfigs() { return test::sourceDir() / "configs"; }
fs::path originalConfigs() { return test::sharedDir() / "packages/motion_bench_maker/configs"; }

// ---- Configs -----------------------------------------------------------------------------------

TEST(BuiltinConfigs, EveryConfigLoadsWithNothingOutsideTheProject) {
  setWarningsEnabled(false);
  const ResourceResolver r;  // no package path: package://mbm is the project
  GeneratorOptions o;
  o.verify = false;
  int n = 0;
  for (const auto& e : fs::directory_iterator(builtinConfigs() / "problems")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const ProblemConfig c = loadProblemConfig(e.path(), r);
    EXPECT_TRUE(fs::exists(c.sensors_file));
    // The robot named in the file name, built in: NAME_panda.yaml -> assets/robots/panda/panda.yaml.
    const std::string stem = e.path().stem().string(), robot = stem.substr(stem.rfind('_') + 1);
    EXPECT_EQ(c.robot_file, test::sourceDir() / "assets/robots" / robot / (robot + ".yaml"));
    // Query objects and variation names exist in the scene (create() throws otherwise).
    const auto g = ProblemGenerator::create(c, r, o);
    EXPECT_FALSE(g->goalQueries().empty());
    ++n;
  }
  EXPECT_GE(n, 9);  // the Panda's nine (bookshelf small/tall/thin, box, cage, kitchen, table bars, pick,
                    // under-pick) and the other built-in robots' (configs/README.md)
  setWarningsEnabled(true);
}

// ---- Generated problems ------------------------------------------------------------------------

// True when the goal's tip meets one goal query of `g` (independently of the IK's own test):
// within half the position tolerance per world axis and within the orientation tolerance's
// norm of the target object pose * offset * ee_offset^-1.
bool goalMeetsAQuery(const ProblemGenerator& g, const GeneratedProblem& p) {
  KinematicState state(g.model());
  applyStartState(p.scene, p.request, state);
  applyGoalJoints(p.request, state);
  forwardKinematics(*g.model(), state);
  const Pose tip = state.linkPose(g.tips()[0]);
  for (const Query& q : g.goalQueries()) {
    const ObjectQuery& oq = q[0];
    const Pose target =
        objectPose(*p.scene.findObject(oq.object)) * oq.offset * g.config().ee_offsets[0].offset.inverse();
    const Vec3 d = tip.translation() - target.translation();
    bool ok = true;
    for (int k = 0; k < 3; ++k) ok = ok && std::abs(d[k]) <= oq.position_tolerance[k] / 2 + 1e-9;
    const double angle = Eigen::AngleAxisd(target.linear().transpose() * tip.linear()).angle();
    if (ok && angle <= oq.orientation_tolerance.norm() + 1e-9) return true;
  }
  return false;
}

class BuiltinPanda : public ::testing::TestWithParam<std::string> {};

// Five problems per config, verified by the config's planner. The planner's timeout is 4 s
// instead of 10 so that a hard draw (the cage's slot, a deep shelf) costs little: the
// attempt is redrawn. All nine configs take about 10 s together on one core.
TEST_P(BuiltinPanda, MakesValidProblems) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  GeneratorOptions o;
  o.planner_timeout = 4.0;
  const ProblemConfig c = loadProblemConfig(builtinConfigs() / "problems" / (GetParam() + ".yaml"), r);
  const auto g = ProblemGenerator::create(c, r, o);
  for (int i = 1; i <= 5; ++i) {
    const GeneratedProblem p = g->generate(i, 1);
    ASSERT_TRUE(p.ok) << GetParam() << " problem " << i;
    const ProblemCheck check = checkProblem(g->model(), p.scene, p.request);
    EXPECT_TRUE(check.start.valid) << GetParam() << " problem " << i << ": start collides";
    EXPECT_TRUE(check.goal.checked && check.goal.valid) << GetParam() << " problem " << i << ": goal collides";
    EXPECT_TRUE(goalMeetsAQuery(*g, p)) << GetParam() << " problem " << i;
    ASSERT_GE(p.path.size(), 2u);
    const PlanningProblemPtr problem = PlanningProblem::create(g->model(), p.scene, p.request);
    EXPECT_TRUE(pathValid(*problem, p.path, 0.0005)) << GetParam() << " problem " << i;
  }
  setWarningsEnabled(true);
}

INSTANTIATE_TEST_SUITE_P(Configs, BuiltinPanda,
                         ::testing::Values("bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda",
                                           "box_panda", "cage_panda", "kitchen_panda", "table_bars_panda",
                                           "table_pick_panda", "table_under_pick_panda"));

TEST(BuiltinBox, EasyAndHardQueriesAreReachable) {
  // box_panda.yaml names queries.yaml; the easy and hard queries (the original's box
  // queries, from above) are checked here through a copy of it naming each in turn.
  setWarningsEnabled(false);
  const ResourceResolver r;
  GeneratorOptions o;
  o.verify = false;
  std::ifstream in(builtinConfigs() / "problems/box_panda.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "package://mbm/configs/scenes/box/queries.yaml";
  ASSERT_NE(text.find(from), std::string::npos);
  for (const std::string& kind : std::vector<std::string>{"easy", "hard"}) {
    std::string edited = text;
    edited.replace(edited.find(from), from.size(), (builtinConfigs() / "scenes/box" / (kind + "_queries.yaml")).string());
    const fs::path f = fs::temp_directory_path() / ("mbm_builtin_env_" + std::to_string(::getpid()) + "_" + kind + ".yaml");
    std::ofstream(f) << edited;
    const auto g = ProblemGenerator::create(loadProblemConfig(f, r), r, o);
    for (int i = 1; i <= 5; ++i) {
      const GeneratedProblem p = g->generate(i, 1);
      ASSERT_TRUE(p.ok) << kind << " problem " << i;
      const ProblemCheck check = checkProblem(g->model(), p.scene, p.request);
      EXPECT_TRUE(check.start.valid && check.goal.valid) << kind << " problem " << i;
      EXPECT_TRUE(goalMeetsAQuery(*g, p)) << kind << " problem " << i;
    }
    fs::remove(f);
  }
  setWarningsEnabled(true);
}

// ---- Primitive scenes: where the original has them ---------------------------------------------

// Every object of the original's scene is in ours with the same id, shapes and pose; tolerance
// 1e-9 m (the numbers are the original's, written again).
void expectSameObjects(const fs::path& ours_file, const fs::path& original_file) {
  const ResourceResolver r = test::sharedResolver();
  const PlanningScene ours = loadPlanningScene(ours_file, r), original = loadPlanningScene(original_file, r);
  SCOPED_TRACE(ours_file.filename().string());
  ASSERT_EQ(ours.objects.size(), original.objects.size());
  for (const CollisionObject& o : original.objects) {
    const CollisionObject* m = ours.findObject(o.id);
    ASSERT_NE(m, nullptr) << o.id;
    EXPECT_EQ(m->frame_id, o.frame_id) << o.id;
    ASSERT_EQ(m->shapes.size(), o.shapes.size()) << o.id;
    for (std::size_t i = 0; i < o.shapes.size(); ++i) {
      EXPECT_EQ(m->shapes[i].type, o.shapes[i].type) << o.id;
      ASSERT_EQ(m->shapes[i].dimensions.size(), o.shapes[i].dimensions.size()) << o.id;
      for (std::size_t k = 0; k < o.shapes[i].dimensions.size(); ++k)
        EXPECT_NEAR(m->shapes[i].dimensions[k], o.shapes[i].dimensions[k], 1e-9) << o.id;
    }
    EXPECT_TRUE(objectPose(*m).isApprox(objectPose(o), 1e-9)) << o.id;
  }
}

// The same variation entries (names, bounds, type).
void expectSameVariations(const fs::path& ours, const fs::path& original) {
  const std::vector<Variation> a = loadVariations(ours), b = loadVariations(original);
  ASSERT_EQ(a.size(), b.size()) << ours;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].names, b[i].names) << ours;
    EXPECT_TRUE(a[i].position.isApprox(b[i].position, 1e-12) || a[i].position == b[i].position) << ours;
    EXPECT_TRUE(a[i].orientation.isApprox(b[i].orientation, 1e-12) || a[i].orientation == b[i].orientation) << ours;
    EXPECT_EQ(a[i].type, b[i].type) << ours;
  }
}

// The same object queries, by object and tag, with offsets from the same object pose.
void expectSameQueries(const fs::path& ours, const fs::path& original) {
  const QuerySet a = loadQueries(ours), b = loadQueries(original);
  for (auto [x, y] : {std::pair{&a.start, &b.start}, {&a.goal, &b.goal}}) {
    ASSERT_EQ(x->size(), y->size()) << ours;
    for (std::size_t i = 0; i < x->size(); ++i) {
      EXPECT_EQ((*x)[i].name(), (*y)[i].name()) << ours;
      EXPECT_TRUE((*x)[i].offset.isApprox((*y)[i].offset, 1e-9)) << ours;
      EXPECT_TRUE((*x)[i].position_tolerance.isApprox((*y)[i].position_tolerance, 1e-12)) << ours;
      EXPECT_TRUE((*x)[i].orientation_tolerance.isApprox((*y)[i].orientation_tolerance, 1e-12)) << ours;
    }
  }
}

TEST(BuiltinScenes, PrimitiveScenesMatchTheOriginal) {
  MBM_REQUIRE_SHARED();
  const fs::path b = builtinConfigs() / "scenes", o = originalConfigs() / "scenes";
  for (const std::string& shelf : std::vector<std::string>{"small", "tall", "thin"}) {
    expectSameObjects(b / "bookshelf" / ("scene_" + shelf + ".yaml"), o / "bookshelf" / ("scene_" + shelf + ".yaml"));
    expectSameVariations(b / "bookshelf" / ("variation_" + shelf + ".yaml"),
                         o / "bookshelf" / ("variation_" + shelf + ".yaml"));
    for (const std::string& kind : std::vector<std::string>{"all", "easy", "hard"})
      expectSameQueries(b / "bookshelf" / (kind + "_queries_" + shelf + ".yaml"),
                        o / "bookshelf" / (kind + "_queries_" + shelf + ".yaml"));
  }
  expectSameQueries(b / "bookshelf/medium_queries_tall.yaml", o / "bookshelf/medium_queries_tall.yaml");
  for (const std::string& shelf : std::vector<std::string>{"small", "tall", "thin"})
    expectSameQueries(b / "bookshelf" / ("easy_queries_" + shelf + "_shadow.yaml"),
                      o / "bookshelf" / ("easy_queries_" + shelf + "_shadow.yaml"));
  for (const std::string& kind : std::vector<std::string>{"limited", "medium"})
    expectSameVariations(b / "bookshelf" / ("variation_tall_" + kind + ".yaml"),
                         o / "bookshelf" / ("variation_tall_" + kind + ".yaml"));
  // The original's box (the other robots'; mbm's own box, for the Panda, has no original).
  expectSameObjects(b / "box/scene_box.yaml", o / "box/scene_box.yaml");
  expectSameVariations(b / "box/variation_box.yaml", o / "box/variation_box.yaml");
  for (const std::string& kind : std::vector<std::string>{"all", "easy", "hard"})
    expectSameQueries(b / "box" / (kind + "_queries_box.yaml"), o / "box" / (kind + "_queries_box.yaml"));
  expectSameObjects(b / "cage/scene_cage.yaml", o / "cage/scene_cage.yaml");
  expectSameVariations(b / "cage/variation_cage.yaml", o / "cage/variation_cage.yaml");
  expectSameQueries(b / "cage/queries_cage.yaml", o / "cage/queries_cage.yaml");
  expectSameObjects(b / "table/scene_table.yaml", o / "table/scene_table.yaml");
  expectSameVariations(b / "table/variation_table.yaml", o / "table/variation_table.yaml");
  expectSameQueries(b / "table/queries_pick_table.yaml", o / "table/queries_pick_table.yaml");
  expectSameQueries(b / "table/queries_under_pick_table.yaml", o / "table/queries_under_pick_table.yaml");
  expectSameQueries(b / "table/queries_under_pick_table_shadow.yaml", o / "table/queries_under_pick_table_shadow.yaml");
}

// ---- URDF scenes: the original's joints, its meshes covered ------------------------------------

// Whether `p` (in the link frame) lies inside the primitive `g` grown by `margin`.
bool inside(const LinkGeometry& g, const Vec3& p, double margin) {
  const Vec3 l = g.origin.inverse() * p;
  const std::vector<double>& d = g.shape.dimensions;
  switch (g.shape.type) {
    case Shape::Type::Box:
      return std::abs(l.x()) <= d[0] / 2 + margin && std::abs(l.y()) <= d[1] / 2 + margin &&
             std::abs(l.z()) <= d[2] / 2 + margin;
    case Shape::Type::Cylinder:  // length, radius; axis z
      return std::abs(l.z()) <= d[0] / 2 + margin && std::hypot(l.x(), l.y()) <= d[1] + margin;
    case Shape::Type::Sphere:
      return l.norm() <= d[0] + margin;
    default:
      return false;
  }
}

// The corners of a primitive's bounding box in the link frame (boxes and cylinders).
std::vector<Vec3> corners(const LinkGeometry& g) {
  const std::vector<double>& d = g.shape.dimensions;
  const Vec3 h = g.shape.type == Shape::Type::Box ? Vec3(d[0] / 2, d[1] / 2, d[2] / 2) : Vec3(d[1], d[1], d[0] / 2);
  std::vector<Vec3> out;
  for (int i = 0; i < 8; ++i)
    out.push_back(g.origin * Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
  return out;
}

// Our URDF scene against the original's: the same links with collision geometry, the same
// joints (type, parent, child, origin, axis, limits), only primitives in ours; every point of
// each original mesh's surface lies inside one of the link's primitives (0.1 mm for rounding), and
// the primitives' bounds exceed the mesh's by at most `fit` (m) per side.
void expectCoveredUrdf(const fs::path& ours_file, const fs::path& original_file, double fit) {
  const auto ours = ArticulatedScene::load(ours_file, ResourceResolver{});
  const auto original = ArticulatedScene::load(original_file, test::sharedResolver());
  const RobotModel &a = ours->model(), &b = original->model();
  SCOPED_TRACE(ours_file.filename().string());
  ASSERT_EQ(a.joints().size(), b.joints().size());
  for (const JointModel& jb : b.joints()) {
    const int ja_index = a.jointIndex(jb.name);
    ASSERT_GE(ja_index, 0) << jb.name;
    const JointModel& ja = a.joint(ja_index);
    EXPECT_EQ(ja.type, jb.type) << jb.name;
    EXPECT_EQ(a.link(ja.parent_link).name, b.link(jb.parent_link).name) << jb.name;
    EXPECT_EQ(a.link(ja.child_link).name, b.link(jb.child_link).name) << jb.name;
    EXPECT_TRUE(ja.origin.isApprox(jb.origin, 1e-9)) << jb.name;
    if (jb.type != JointModel::Type::Fixed) {
      EXPECT_TRUE(ja.axis.isApprox(jb.axis, 1e-12)) << jb.name;
      EXPECT_DOUBLE_EQ(ja.lower, jb.lower) << jb.name;
      EXPECT_DOUBLE_EQ(ja.upper, jb.upper) << jb.name;
    }
  }
  for (const LinkModel& lb : b.links()) {
    if (lb.collision.empty()) continue;
    const int la_index = a.linkIndex(lb.name);
    ASSERT_GE(la_index, 0) << lb.name;
    const LinkModel& la = a.link(la_index);
    ASSERT_FALSE(la.collision.empty()) << lb.name;
    Vec3 mesh_lo = Vec3::Constant(1e9), mesh_hi = Vec3::Constant(-1e9);
    int outside = 0;
    for (const LinkGeometry& gb : lb.collision) {
      ASSERT_EQ(gb.shape.type, Shape::Type::Mesh) << lb.name;
      const Mesh& mesh = *gb.shape.mesh;
      for (const Vec3& v : mesh.vertices) {
        mesh_lo = mesh_lo.cwiseMin(gb.origin * v);
        mesh_hi = mesh_hi.cwiseMax(gb.origin * v);
      }
      // Points on every triangle (a barycentric grid, corners and edges included), not only
      // the vertices: a board's corners may all lie inside the walls it spans.
      const int n = 6;
      for (const auto& t : mesh.triangles) {
        for (int i = 0; i <= n; ++i) {
          for (int j = 0; i + j <= n; ++j) {
            const double u = double(i) / n, w = double(j) / n;
            const Vec3 p = gb.origin * ((1 - u - w) * mesh.vertices[t[0]] + u * mesh.vertices[t[1]] +
                                        w * mesh.vertices[t[2]]);
            bool covered = false;
            for (const LinkGeometry& ga : la.collision) covered = covered || inside(ga, p, 1e-4);
            outside += !covered;
          }
        }
      }
    }
    EXPECT_EQ(outside, 0) << lb.name << ": points of the mesh's surface outside every primitive";
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const LinkGeometry& ga : la.collision) {
      EXPECT_NE(ga.shape.type, Shape::Type::Mesh) << lb.name;
      for (const Vec3& c : corners(ga)) {
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
    }
    EXPECT_LE((mesh_lo - lo).maxCoeff(), fit) << lb.name;
    EXPECT_LE((hi - mesh_hi).maxCoeff(), fit) << lb.name;
  }
}

// Each query of ours lands where the original's with the same name does, at the scenes'
// default joint values: object pose * offset, in the scene's frame (1e-9 m, rad).
void expectSameTargets(const fs::path& ours_urdf, const fs::path& original_urdf, const fs::path& ours_queries,
                       const fs::path& original_queries) {
  const auto ours = ArticulatedScene::load(ours_urdf, ResourceResolver{});
  const auto original = ArticulatedScene::load(original_urdf, test::sharedResolver());
  const PlanningScene sa = ours->at(VecX::Zero(ours->model().variableCount()));
  const PlanningScene sb = original->at(VecX::Zero(original->model().variableCount()));
  const QuerySet a = loadQueries(ours_queries), b = loadQueries(original_queries);
  SCOPED_TRACE(ours_queries.filename().string());
  for (auto [x, y] : {std::pair{&a.start, &b.start}, {&a.goal, &b.goal}}) {
    ASSERT_EQ(x->size(), y->size());
    for (std::size_t i = 0; i < x->size(); ++i) {
      const ObjectQuery &qa = (*x)[i], &qb = (*y)[i];
      EXPECT_EQ(qa.name(), qb.name());
      const Pose ta = objectPose(*sa.findObject(qa.object)) * qa.offset;
      const Pose tb = objectPose(*sb.findObject(qb.object)) * qb.offset;
      EXPECT_TRUE(ta.isApprox(tb, 1e-9)) << qa.name() << ": " << ta.translation().transpose() << " vs "
                                         << tb.translation().transpose();
      EXPECT_TRUE(qa.position_tolerance.isApprox(qb.position_tolerance, 1e-12)) << qa.name();
    }
  }
}

TEST(BuiltinScenes, KitchenHasTheOriginalsJointsAndCoversItsMeshes) {
  MBM_REQUIRE_SHARED();
  const fs::path b = builtinConfigs() / "scenes/kitchen", o = originalConfigs() / "scenes/kitchen";
  // 2 mm: bounds rounded outward to the millimetre, the slightly tilted door panels boxed.
  expectCoveredUrdf(b / "kitchen.urdf", o / "kitchen.urdf", 0.002);
  for (const std::string& kind : std::vector<std::string>{"all", "easy", "hard"})
    expectSameTargets(b / "kitchen.urdf", o / "kitchen.urdf", b / (kind + "_queries.yaml"), o / (kind + "_queries.yaml"));
  expectSameVariations(b / "variation.yaml", o / "variation.yaml");
}

TEST(BuiltinScenes, TableBarsHasTheOriginalsJointsAndCoversItsMeshes) {
  MBM_REQUIRE_SHARED();
  const fs::path b = builtinConfigs() / "scenes/table_bars", o = originalConfigs() / "scenes/table_bars";
  expectCoveredUrdf(b / "table_bars.urdf", o / "table_bars.urdf", 0.002);
  expectSameTargets(b / "table_bars.urdf", o / "table_bars.urdf", b / "single_arm_queries.yaml",
                    o / "single_arm_queries.yaml");
  expectSameTargets(b / "table_bars.urdf", o / "table_bars.urdf", b / "queries.yaml", o / "queries.yaml");
  expectSameVariations(b / "variation.yaml", o / "variation.yaml");
}

TEST(BuiltinScenes, KitchenDoorsAreDrawnCollisionFree) {
  const auto kitchen = ArticulatedScene::load(builtinConfigs() / "scenes/kitchen/kitchen.urdf", ResourceResolver{});
  EXPECT_EQ(kitchen->model().variableCount(), 3);
  Rng rng(5);
  std::set<std::string> ids;
  int open = 0;
  for (int i = 0; i < 20; ++i) {
    bool ok = false;
    const PlanningScene s = kitchen->sample(rng, ok);
    ASSERT_TRUE(ok);
    for (const CollisionObject& obj : s.objects) ids.insert(obj.id);
    const CollisionObject* door = s.findObject("dishwasher_door");
    ASSERT_NE(door, nullptr);
    // The door panel's centre drops below its closed height (0.45 m) as it opens.
    open += objectPose(*door).translation().z() < 0.4;
  }
  EXPECT_EQ(ids, (std::set<std::string>{"cupboard", "cupboard_door_l", "cupboard_door_r", "kitchen_counter",
                                         "dishwasher_door"}));
  EXPECT_GE(open, 10);
}

}  // namespace
}  // namespace mbm
