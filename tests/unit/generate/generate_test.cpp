// Dataset generation: problem configs, the scene sampler's distributions, query grounding
// (checked through forward kinematics, independently of the IK's own tolerance test),
// determinism, resume, articulated scenes, multi-tip and attached objects, bad configs.
#include "fixture.h"

#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/problem_check.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path configsDir() { return test::sharedDir() / "packages/motion_bench_maker/configs"; }
fs::path problemConfig(const std::string& name) { return configsDir() / "problems" / (name + ".yaml"); }

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mbm_generate_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// ---- Variation sampling --------------------------------------------------------------------

struct Moments {
  double mean = 0, var = 0, lo = 1e300, hi = -1e300;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) {
    m.mean += v;
    m.lo = std::min(m.lo, v);
    m.hi = std::max(m.hi, v);
  }
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.var += (v - m.mean) * (v - m.mean);
  m.var /= static_cast<double>(x.size() - 1);
  return m;
}

// n transforms drawn from a variation whose only rotation is a yaw: their x, y, z and yaw.
struct Draws {
  std::vector<double> x, y, z, yaw;
  double max_tilt = 0.0;  // largest deviation of the rotated z axis from z (0 for yaw only)
};
Draws drawYawOnly(const Variation& v, std::uint64_t seed, int n) {
  Rng rng(seed);
  Draws d;
  for (int i = 0; i < n; ++i) {
    const Pose t = sampleVariation(v, rng);
    d.x.push_back(t.translation().x());
    d.y.push_back(t.translation().y());
    d.z.push_back(t.translation().z());
    d.max_tilt = std::max(d.max_tilt, std::abs(t.linear()(2, 2) - 1.0));
    d.yaw.push_back(std::atan2(t.linear()(1, 0), t.linear()(0, 0)));  // R = Rz(yaw)
  }
  return d;
}

TEST(Variation, UniformStaysWithinBoundsAndSpreadsEvenly) {
  Variation v;
  v.names = {"World"};
  v.position = Vec3(0.1, 0.2, 0.0);
  v.orientation = Vec3(0.0, 0.0, 1.5);
  const Draws d = drawYawOnly(v, 7, 40000);
  EXPECT_LE(d.max_tilt, 1e-12);  // only yaw varies
  const auto &x = d.x, &y = d.y, &z = d.z, &yaw = d.yaw;
  const Moments mx = moments(x), my = moments(y), mz = moments(z), myaw = moments(yaw);
  EXPECT_GE(mx.lo, -0.1);
  EXPECT_LE(mx.hi, 0.1);
  EXPECT_GE(my.lo, -0.2);
  EXPECT_LE(my.hi, 0.2);
  EXPECT_EQ(mz.lo, 0.0);
  EXPECT_EQ(mz.hi, 0.0);
  EXPECT_GE(myaw.lo, -1.5);
  EXPECT_LE(myaw.hi, 1.5);
  // Uniform on [-b, b]: variance b^2 / 3; 40 000 draws put the sample variance within 2 %.
  EXPECT_NEAR(mx.var, 0.01 / 3, 0.02 * 0.01 / 3);
  EXPECT_NEAR(my.var, 0.04 / 3, 0.02 * 0.04 / 3);
  EXPECT_NEAR(myaw.var, 2.25 / 3, 0.02 * 2.25 / 3);
  EXPECT_NEAR(mx.mean, 0.0, 0.002);
  // And the bounds are reached, not only respected.
  EXPECT_LT(mx.lo, -0.099);
  EXPECT_GT(myaw.hi, 1.49);
}

TEST(Variation, UniformPitchRespectsItsBound) {
  Variation v;
  v.names = {"World"};
  v.orientation = Vec3(0.0, 0.4, 0.0);
  Rng rng(8);
  double lo = 1, hi = -1;
  for (int i = 0; i < 20000; ++i) {
    const Pose t = sampleVariation(v, rng);
    const double pitch = std::asin(std::clamp(t.linear()(0, 2), -1.0, 1.0));  // R = Ry(pitch): R(0,2) = sin
    lo = std::min(lo, pitch);
    hi = std::max(hi, pitch);
  }
  EXPECT_GE(lo, -0.4 - 1e-12);
  EXPECT_LE(hi, 0.4 + 1e-12);
  EXPECT_LT(lo, -0.39);
  EXPECT_GT(hi, 0.39);
}

TEST(Variation, GaussianHasTheGivenDeviations) {
  Variation v;
  v.names = {"Can1"};
  v.type = Variation::Type::Gaussian;
  v.position = Vec3(0.05, 0.1, 0.02);
  v.orientation = Vec3(0.0, 0.0, 0.3);
  const int n = 40000;
  const Draws d = drawYawOnly(v, 9, n);
  const auto &x = d.x, &y = d.y, &z = d.z, &yaw = d.yaw;
  // The sample variance of n normal draws has a relative standard error sqrt(2 / n) = 0.7 %:
  // 3 % is more than four standard errors.
  for (auto [data, sigma] : {std::pair{&x, 0.05}, {&y, 0.1}, {&z, 0.02}, {&yaw, 0.3}}) {
    const Moments m = moments(*data);
    EXPECT_NEAR(m.var, sigma * sigma, 0.03 * sigma * sigma);
    EXPECT_NEAR(m.mean, 0.0, 5 * sigma / std::sqrt(n));
    EXPECT_GT(m.hi, 3 * sigma);  // unbounded: the tails are there
  }
}

TEST(Variation, FileErrorsNameTheField) {
  const fs::path f = tempDir("var.yaml");
  std::ofstream(f) << "- names: [World]\n  position: [0.1, 0.1]\n";
  EXPECT_INPUT_ERROR(loadVariations(f), "var.yaml", "[0].position");
  std::ofstream(f) << "- names: [World]\n  type: triangular\n";
  EXPECT_INPUT_ERROR(loadVariations(f), "[0].type", "uniform");
  std::ofstream(f) << "- names: [World, Can1]\n";
  EXPECT_INPUT_ERROR(loadVariations(f), "[0].names", "World");
  std::ofstream(f) << "- names: [Can1]\n  position: [-0.1, 0, 0]\n";
  EXPECT_INPUT_ERROR(loadVariations(f), "[0].position", ">= 0");
  fs::remove(f);
}

// ---- Scene sampler ---------------------------------------------------------------------------

PlanningScene twoBoxes() {
  PlanningScene s;
  for (const char* id : {"A", "B"}) {
    CollisionObject o;
    o.id = id;
    Shape box;
    box.dimensions = {0.1, 0.1, 0.1};
    o.shapes.push_back(box);
    o.shape_poses.push_back(makePose(Vec3(id[0] == 'A' ? 1.0 : 0.0, 0.5, 0.2),
                                     Quat(Eigen::AngleAxisd(id[0] == 'A' ? 0.7 : 0.0, Vec3::UnitZ()))));
    s.objects.push_back(o);
  }
  return s;
}

TEST(SceneSampler, WorldVariationMovesEverythingTogether) {
  Variation world;
  world.names = {"World"};
  world.position = Vec3(0.2, 0.2, 0.2);
  world.orientation = Vec3(0.3, 0.3, 1.0);
  const Pose offset = makePose(Vec3(0, 0, -1), Quat::Identity());
  SceneSampler sampler(twoBoxes(), offset, {world}, "test");
  const PlanningScene nominal = sampler.nominal();
  EXPECT_NEAR(objectPose(nominal.objects[0]).translation().z(), -0.8, 1e-12);  // base offset applied
  Rng rng(1);
  for (int i = 0; i < 50; ++i) {
    bool ok = false;
    const PlanningScene s = sampler.sample(rng, ok);
    ASSERT_TRUE(ok);
    const Pose a = objectPose(s.objects[0]), b = objectPose(s.objects[1]);
    const Pose a0 = objectPose(nominal.objects[0]), b0 = objectPose(nominal.objects[1]);
    EXPECT_TRUE((a.inverse() * b).isApprox(a0.inverse() * b0, 1e-9));  // rigid together
    EXPECT_FALSE(a.isApprox(a0, 1e-6));
  }
}

TEST(SceneSampler, ObjectVariationIsInTheObjectsOwnFrame) {
  Variation local;
  local.names = {"A"};
  local.position = Vec3(0.0, 0.3, 0.0);  // along A's own y axis, which is rotated 0.7 rad about z
  SceneSampler sampler(twoBoxes(), Pose::Identity(), {local}, "test");
  Rng rng(2);
  const PlanningScene nominal = sampler.nominal();
  const Pose a0 = objectPose(nominal.objects[0]);
  for (int i = 0; i < 50; ++i) {
    bool ok = false;
    const PlanningScene s = sampler.sample(rng, ok);
    const Pose a = objectPose(s.objects[0]);
    const Vec3 d = a0.linear().transpose() * (a.translation() - a0.translation());  // in A's frame
    EXPECT_NEAR(d.x(), 0.0, 1e-12);
    EXPECT_NEAR(d.z(), 0.0, 1e-12);
    EXPECT_LE(std::abs(d.y()), 0.3);
    EXPECT_TRUE(a.linear().isApprox(a0.linear(), 1e-12));
    EXPECT_TRUE(objectPose(s.objects[1]).isApprox(objectPose(nominal.objects[1]), 0.0));  // B untouched
  }
}

TEST(SceneSampler, UnknownObjectIsAnError) {
  Variation v;
  v.names = {"Nope"};
  EXPECT_INPUT_ERROR(SceneSampler(twoBoxes(), Pose::Identity(), {v}, "variation.yaml"), "variation.yaml",
                     "[0].names", "unknown object 'Nope'", "A, B");
}

TEST(SceneSampler, KitchenJointsAreSampledCollisionFree) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver r = test::sharedResolver();
  const auto kitchen = ArticulatedScene::load(configsDir() / "scenes/kitchen/kitchen.urdf", r);
  ASSERT_GT(kitchen->model().variableCount(), 0);
  Rng rng(3);
  std::vector<Pose> door;
  for (int i = 0; i < 20; ++i) {
    bool ok = false;
    const PlanningScene s = kitchen->sample(rng, ok);
    ASSERT_TRUE(ok);
    const CollisionObject* d = s.findObject("dishwasher_door");
    ASSERT_NE(d, nullptr);
    ASSERT_FALSE(d->shapes.empty());
    EXPECT_EQ(d->shapes[0].type, Shape::Type::Mesh);
    EXPECT_FALSE(d->shapes[0].mesh_resource.empty());  // written back as its URI
    door.push_back(objectPose(*d));
    EXPECT_NE(s.findObject("cupboard"), nullptr);
  }
  int moved = 0;
  for (std::size_t i = 1; i < door.size(); ++i) moved += !door[i].isApprox(door[0], 1e-6);
  EXPECT_GE(moved, 15);  // the door opens to different angles
}

// ---- Configs -----------------------------------------------------------------------------------

TEST(ProblemConfig, EveryOriginalConfigLoads) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver r = test::sharedResolver();
  // The original's configs that name files its repository lacks: an error naming the file.
  const std::map<std::string, std::string> broken = {
      {"pregrasp_shadowhand", "queries"},          {"pregrasp_shadowhand_ball", "ompl_config"},
      {"pregrasp_shadowhand_mug", "ompl_config"},  {"pregrasp_shadowhand_scissors", "ompl_config"},
      {"pregrasp_shadowhand_metal", "ompl_config"}};
  int loaded = 0;
  for (const auto& e : fs::directory_iterator(configsDir() / "problems")) {
    const std::string name = e.path().stem().string();
    if (auto it = broken.find(name); it != broken.end()) {
      try {
        loadProblemConfig(e.path(), r);
        ++loaded;  // fine too, if the file exists after all
      } catch (const InputError& err) {
        EXPECT_THAT(err.what(), ::testing::HasSubstr(it->second)) << name;
      }
      continue;
    }
    const ProblemConfig c = loadProblemConfig(e.path(), r);
    EXPECT_TRUE(fs::exists(c.scene_file)) << name;
    EXPECT_GT(c.samples, 0) << name;
    EXPECT_FALSE(c.ee_offsets.empty()) << name;
    if (c.ee_offset_list) {
      for (const EeOffset& o : c.ee_offsets) EXPECT_FALSE(o.tip.empty()) << name;
    }
    ++loaded;
  }
  EXPECT_GE(loaded, 45);
}

TEST(ProblemConfig, MultiTipFieldsAreRead) {
  MBM_REQUIRE_SHARED();
  const ProblemConfig c = loadProblemConfig(problemConfig("bookshelf_small_shadowhand"), test::sharedResolver());
  ASSERT_EQ(c.ee_offsets.size(), 5u);
  EXPECT_EQ(c.ee_offsets[0].tip, "ffdistal");
  EXPECT_EQ(c.ee_offsets[4].tip, "thdistal");
  EXPECT_TRUE(c.ee_dependency);
  EXPECT_TRUE(c.scene_file.string().find("scene_small.yaml") != std::string::npos);
  const ProblemConfig b = loadProblemConfig(problemConfig("bookshelf_tall_both_arms_easy_baxter"), test::sharedResolver(),
                                            (test::sharedDir() / "robots/baxter.yaml").string());
  ASSERT_EQ(b.ee_offsets.size(), 2u);
  EXPECT_FALSE(b.ee_dependency);
  EXPECT_EQ(b.robot_file, test::sharedDir() / "robots/baxter.yaml");
}

// Writes a copy of box_panda.yaml with one field replaced, and the files it names.
fs::path editedConfig(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = readAll(problemConfig("box_panda"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path f = tempDir(name + ".yaml");
  std::ofstream(f) << text;
  return f;
}

// mbm's ik_approximate key: read, used when the options leave it unset, overridden by them,
// and kept in the config written with a dataset; a negative value is an error naming the key.
TEST(ProblemConfig, IkApproximateKey) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  const fs::path file = test::sourceDir() / "configs/problems/box_shadowhand.yaml";
  const ProblemConfig c = loadProblemConfig(file, r);
  ASSERT_TRUE(c.ik_approximate.has_value());
  EXPECT_DOUBLE_EQ(*c.ik_approximate, 0.5);
  EXPECT_DOUBLE_EQ(*ProblemGenerator::create(c, r, {})->options().multi_tip_approximate, 0.5);
  GeneratorOptions o;
  o.multi_tip_approximate = 0.2;
  const auto g = ProblemGenerator::create(c, r, o);
  EXPECT_DOUBLE_EQ(*g->options().multi_tip_approximate, 0.2);
  EXPECT_THAT(problemConfigToYaml(g->config(), {}), ::testing::HasSubstr("ik_approximate: 0.2"));
  // Without the key: the original's 0.05, and nothing written.
  const ProblemConfig k = loadProblemConfig(test::sourceDir() / "configs/problems/bookshelf_tall_both_arms_baxter.yaml", r);
  EXPECT_FALSE(k.ik_approximate.has_value());
  const auto gk = ProblemGenerator::create(k, r, {});
  EXPECT_DOUBLE_EQ(*gk->options().multi_tip_approximate, 0.05);
  EXPECT_THAT(problemConfigToYaml(gk->config(), {}), ::testing::Not(::testing::HasSubstr("ik_approximate")));
  const fs::path bad = tempDir("ikapprox") / "bad.yaml";
  fs::create_directories(bad.parent_path());
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("ik_approximate: 0.5"), 19, "ik_approximate: -1");
  std::ofstream(bad) << text;
  EXPECT_THROW(
      {
        try {
          loadProblemConfig(bad, r);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("ik_approximate"));
          throw;
        }
      },
      InputError);
  fs::remove_all(bad.parent_path());
  setWarningsEnabled(true);
}

TEST(ProblemConfig, BadConfigsAreClearErrors) {
  MBM_REQUIRE_SHARED();
  const ResourceResolver r = test::sharedResolver();
  const GeneratorOptions o;
  // Unknown group.
  fs::path f = editedConfig("group", "planning_group: panda_arm", "planning_group: panda_legs");
  const std::string group_file = f.filename().string();
  EXPECT_INPUT_ERROR(ProblemGenerator::create(loadProblemConfig(f, r), r, o), group_file.c_str(), "planning_group",
                     "panda_legs", "panda_arm");
  // Zero samples.
  f = editedConfig("samples", "samples: 100", "samples: 0");
  EXPECT_INPUT_ERROR(loadProblemConfig(f, r), "samples", "positive");
  // A missing query object, and a negative tolerance.
  const fs::path q = tempDir("queries.yaml");
  std::ofstream(q) << "goal_queries:\n  - objects: [\"Can1\", \"Can7\"]\n    tag: T\n    offset:\n"
                      "      position: [0, 0, 0.25]\n      orientation: [0, 0.707, 0, 0.707]\n"
                      "      position_tol: [0.01, 0.01, 0.01]\n      orientation_tol: [0.01, 0.01, 0.01]\n";
  f = editedConfig("objects", "package://motion_bench_maker/configs/scenes/box/hard_queries_box.yaml", q.string());
  EXPECT_INPUT_ERROR(ProblemGenerator::create(loadProblemConfig(f, r), r, o), "queries.yaml",
                     "goal_queries[0].objects[1]", "unknown object 'Can7'", "Can1");
  std::ofstream(q) << "goal_queries:\n  - objects: [\"Can1\"]\n    tag: T\n    offset:\n"
                      "      position_tol: [0.01, -0.01, 0.01]\n";
  EXPECT_INPUT_ERROR(loadQueries(q), "queries.yaml", "goal_queries[0].offset.position_tol", ">= 0");
  // A missing file the config names.
  f = editedConfig("missing", "variation_box.yaml", "variation_nope.yaml");
  EXPECT_INPUT_ERROR(loadProblemConfig(f, r), "variation", "variation_nope.yaml");
  // An unknown tip link.
  f = editedConfig("tip", "ee_offset:\n", "ee_dependency: false\nee_offset:\n  - ee_tip: panda_link99\n");
  EXPECT_INPUT_ERROR(ProblemGenerator::create(loadProblemConfig(f, r), r, o), "ee_offset[0].ee_tip", "panda_link99");
}

// ---- Generated problems ------------------------------------------------------------------------

// Checks a generated problem independently of the generator's IK: start and goal are
// collision-free (checkProblem) and every tip at the goal lies within the query's tolerance
// of its target (object pose in the saved scene * offset * ee_offset^-1), for one of the
// goal queries. Returns the index of the query that matches, -1 if none.
int checkGenerated(const ProblemGenerator& g, const GeneratedProblem& p) {
  const RobotModelPtr& model = g.model();
  const ProblemCheck check = checkProblem(model, p.scene, p.request);
  EXPECT_TRUE(check.start.valid) << "problem " << p.index << " start collides";
  EXPECT_TRUE(check.goal.checked && check.goal.valid) << "problem " << p.index << " goal collides";
  KinematicState state(model);
  applyStartState(p.scene, p.request, state);
  applyGoalJoints(p.request, state);
  forwardKinematics(*model, state);
  const double approx = g.tips().size() > 1 ? *g.options().multi_tip_approximate : 0.0;
  for (std::size_t qi = 0; qi < g.goalQueries().size(); ++qi) {
    const Query& query = g.goalQueries()[qi];
    bool all = true;
    for (std::size_t i = 0; i < query.size() && all; ++i) {
      const ObjectQuery& oq = query[i];
      const Pose target = objectPose(*p.scene.findObject(oq.object)) * oq.offset *
                          g.config().ee_offsets[std::min(i, g.config().ee_offsets.size() - 1)].offset.inverse();
      const Pose tip = state.linkPose(g.tips()[i]);
      const Vec3 dp = tip.translation() - target.translation();  // world axes, as the original's box
      double beyond_p = 0.0;
      for (int k = 0; k < 3; ++k) beyond_p = std::max(beyond_p, std::abs(dp[k]) - oq.position_tolerance[k] / 2);
      const double angle = Eigen::AngleAxisd(target.linear().transpose() * tip.linear()).angle();
      const double beyond_r = angle - oq.orientation_tolerance.norm();
      all = beyond_p <= 1e-9 + approx && beyond_r <= 1e-9 + approx;
    }
    if (all) return static_cast<int>(qi);
  }
  ADD_FAILURE() << "problem " << p.index << ": the goal meets no goal query";
  return -1;
}

std::shared_ptr<const ProblemGenerator> makeGenerator(const std::string& config, GeneratorOptions o = {},
                                                      const std::string& robot = "") {
  const ResourceResolver r = test::sharedResolver();
  return ProblemGenerator::create(loadProblemConfig(problemConfig(config), r, robot), r, o);
}

class PandaConfigs : public ::testing::TestWithParam<std::string> {};

TEST_P(PandaConfigs, ProblemsAreValidAndMeetTheirQueries) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  const auto g = makeGenerator(GetParam());
  for (int i = 1; i <= 4; ++i) {
    const GeneratedProblem p = g->generate(i, 11);
    ASSERT_TRUE(p.ok) << GetParam() << " problem " << i;
    checkGenerated(*g, p);
    // The verified path runs from the start to the goal and is valid at the fine resolution.
    ASSERT_GE(p.path.size(), 2u);
    const PlanningProblemPtr problem = PlanningProblem::create(g->model(), p.scene, p.request);
    EXPECT_TRUE(p.path.front().isApprox(problem->start(), 1e-12));
    EXPECT_TRUE(p.path.back().isApprox(problem->goal(), 1e-6));
    EXPECT_TRUE(pathValid(*problem, p.path, 0.0005));
  }
  setWarningsEnabled(true);
}

INSTANTIATE_TEST_SUITE_P(Original, PandaConfigs,
                         ::testing::Values("box_panda", "table_pick_panda", "bookshelf_small_panda", "kitchen_panda",
                                           "cage_panda"));

TEST(Generator, SameSeedSameProblemDifferentSeedDifferent) {
  MBM_REQUIRE_SHARED();
  const auto g = makeGenerator("box_panda");
  const GeneratedProblem a = g->generate(3, 5), b = g->generate(3, 5), c = g->generate(3, 6);
  ASSERT_TRUE(a.ok && b.ok && c.ok);
  EXPECT_EQ(planningSceneToYaml(a.scene), planningSceneToYaml(b.scene));
  EXPECT_EQ(motionPlanRequestToYaml(a.request), motionPlanRequestToYaml(b.request));
  EXPECT_EQ(a.path.size(), b.path.size());
  EXPECT_NE(planningSceneToYaml(a.scene), planningSceneToYaml(c.scene));
}

TEST(Generator, ScenesFollowTheVariation) {
  MBM_REQUIRE_SHARED();
  // box_panda: World moves by up to 0.1 m per axis and 1.57 rad of yaw; Can1 by up to 0.2 m
  // along its own y. The box's base keeps its height within 0.1 m of the nominal.
  const auto g = makeGenerator("box_panda", {});
  const PlanningScene nominal = g->sampler().nominal();
  const Pose base0 = objectPose(*nominal.findObject("base"));
  Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    bool ok = false;
    const PlanningScene s = g->sampler().sample(rng, ok);
    const Pose base = objectPose(*s.findObject("base"));
    EXPECT_LE(std::abs(base.translation().z() - base0.translation().z()), 0.1 + 1e-12);
    const double yaw = Eigen::AngleAxisd(base0.linear().transpose() * base.linear()).angle();
    EXPECT_LE(yaw, 1.57 + 1e-9);
  }
}

TEST(Generator, DatasetIsTheSameWhateverTheThreadsAndResumes) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  const auto g = makeGenerator("bookshelf_small_panda");
  const ResourceResolver r = test::sharedResolver();
  GenerateOptions o;
  o.samples = 6;
  o.seed = 9;
  o.robot = "panda.yaml";
  const fs::path d1 = tempDir("j1"), d2 = tempDir("j2");
  o.out_dir = d1;
  o.threads = 1;
  const GenerationSummary s1 = generateDataset(*g, o, r);
  EXPECT_EQ(s1.stats.problems, 6u);
  o.out_dir = d2;
  o.threads = 2;
  generateDataset(*g, o, r);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(d1)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), 6u * 3 + 1);  // scene, request, path per problem + config.yaml
  for (const std::string& n : names) EXPECT_EQ(readAll(d1 / n), readAll(d2 / n)) << n;

  // Resume: remove one problem's request (its last file) and run again: only it is made,
  // with the same bytes.
  const std::string before = readAll(o.out_dir / "request0004.yaml");
  fs::remove(o.out_dir / "request0004.yaml");
  const GenerationSummary s3 = generateDataset(*g, o, r);
  EXPECT_EQ(s3.progress.skipped, 5u);
  EXPECT_EQ(s3.stats.problems, 1u);
  EXPECT_EQ(readAll(o.out_dir / "request0004.yaml"), before);
  // More samples later: the first six stay, two more come.
  o.samples = 8;
  const GenerationSummary s4 = generateDataset(*g, o, r);
  EXPECT_EQ(s4.progress.skipped, 6u);
  EXPECT_TRUE(fs::exists(o.out_dir / "scene0008.yaml"));
  // Another seed into the same folder is refused.
  o.seed = 10;
  EXPECT_INPUT_ERROR(generateDataset(*g, o, r), "config.yaml", "other settings");
  fs::remove_all(d1);
  fs::remove_all(d2);
  setWarningsEnabled(true);
}

TEST(Generator, BothArmsOfBaxter) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  GeneratorOptions o;
  o.multi_tip_approximate = 0.0;  // exact: both grippers within the queries' tolerances
  const auto g = makeGenerator("bookshelf_tall_both_arms_easy_baxter", o,
                               (test::sharedDir() / "robots/baxter.yaml").string());
  ASSERT_EQ(g->tips().size(), 2u);
  EXPECT_EQ(g->goalQueries().size(), 6u);  // ordered pairs of 3 cans
  for (const Query& q : g->goalQueries()) EXPECT_NE(q[0].object, q[1].object);
  const GeneratedProblem p = g->generate(1, 3);
  ASSERT_TRUE(p.ok);
  checkGenerated(*g, p);
  setWarningsEnabled(true);
}

TEST(Generator, FingertipsOfTheShadowHandShareOneObject) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  GeneratorOptions o;
  o.verify = false;
  o.multi_tip_approximate = 0.5;  // the configs' fingertip orientations cannot all be met exactly
  const auto g = makeGenerator("bookshelf_small_shadowhand", o);
  ASSERT_EQ(g->tips().size(), 5u);
  for (const Query& q : g->goalQueries())
    for (const ObjectQuery& oq : q) EXPECT_EQ(oq.object, q[0].object);  // ee_dependency: True
  const GeneratedProblem p = g->generate(1, 3);
  ASSERT_TRUE(p.ok);
  EXPECT_GT(p.stats.ik_approximate, 0u);
  checkGenerated(*g, p);
  setWarningsEnabled(true);
}

TEST(Generator, AttachedObjectsRideOnTheEndEffector) {
  MBM_REQUIRE_SHARED();
  setWarningsEnabled(false);
  // Grasp Can1 from above at the start, then hold it 60 cm above the box's base.
  const fs::path q = tempDir("attach_queries.yaml");
  std::ofstream(q) << "start_queries:\n  - objects: [\"Can1\"]\n    tag: Grasp\n    offset:\n"
                      "      position: [0, 0, 0.25]\n      orientation: [0, 0.707, 0, 0.707]\n"
                      "      position_tol: [0.01, 0.01, 0.01]\n      orientation_tol: [0.01, 0.01, 0.01]\n"
                      "    attached: \"True\"\n"
                      "goal_queries:\n  - objects: [\"base\"]\n    tag: Above\n    offset:\n"
                      "      position: [0, 0, 0.6]\n      orientation: [0, 0.707, 0, 0.707]\n"
                      "      position_tol: [0.02, 0.02, 0.02]\n      orientation_tol: [0.05, 0.05, 0.05]\n"
                      "    attached: \"False\"\n";
  const fs::path f = editedConfig("attach", "package://motion_bench_maker/configs/scenes/box/hard_queries_box.yaml",
                                  q.string());
  const ResourceResolver r = test::sharedResolver();
  GeneratorOptions o;
  o.verify = false;
  const auto g = ProblemGenerator::create(loadProblemConfig(f, r), r, o);
  const GeneratedProblem p = g->generate(1, 2);
  ASSERT_TRUE(p.ok) << "start IK failures " << p.stats.start_ik_failures.size() << ", goal IK failures "
                    << p.stats.goal_ik_failures.size() << ", colliding " << p.stats.ik_only_colliding << " of "
                    << p.stats.ik_solves;
  ASSERT_EQ(p.request.start_state.attached.size(), 1u);
  const AttachedObject& a = p.request.start_state.attached[0];
  EXPECT_EQ(a.link_name, "panda_link8");
  EXPECT_EQ(a.object.id, "Can1");
  // At the start the object sits where the scene has it: link pose * attached pose.
  KinematicState state(g->model());
  applyStartState(p.scene, p.request, state);
  forwardKinematics(*g->model(), state);
  const Pose world = state.linkPose(g->model()->linkIndex("panda_link8")) * a.object.pose * a.object.shape_poses[0];
  EXPECT_TRUE(world.isApprox(objectPose(*p.scene.findObject("Can1")), 1e-9));
  // The goal is collision-free with the can in the hand, and the can went with the hand.
  checkGenerated(*g, p);
  applyGoalJoints(p.request, state);
  forwardKinematics(*g->model(), state);
  const Pose at_goal = state.linkPose(g->model()->linkIndex("panda_link8")) * a.object.pose * a.object.shape_poses[0];
  EXPECT_GT((at_goal.translation() - world.translation()).norm(), 0.05);
  setWarningsEnabled(true);
}

TEST(Generator, BuiltinBoxConfigNeedsNothingOutsideTheProject) {
  // No package path at all: package://mbm/... is the project's own data.
  setWarningsEnabled(false);
  const ResourceResolver r;
  const ProblemConfig c = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", r);
  const auto g = ProblemGenerator::create(c, r, {});
  EXPECT_EQ(g->model()->name(), "panda");
  EXPECT_EQ(g->planner().name, "RRTConnectkConfigDefault");
  GenerateOptions o;
  o.samples = 5;
  o.out_dir = tempDir("builtin");
  const GenerationSummary s = generateDataset(*g, o, r);
  EXPECT_EQ(s.stats.problems, 5u);
  for (int i = 1; i <= 5; ++i) {
    const std::string n = "000" + std::to_string(i) + ".yaml";
    const PlanningScene scene = loadPlanningScene(o.out_dir / ("scene" + n), r);
    const MotionPlanRequest request = loadMotionPlanRequest(o.out_dir / ("request" + n), r);
    const ProblemCheck check = checkProblem(g->model(), scene, request);
    EXPECT_TRUE(check.start.valid && check.goal.valid) << n;
  }
  fs::remove_all(o.out_dir);
  setWarningsEnabled(true);
}

}  // namespace
}  // namespace mbm

// ---- --compat original (issue 17) ------------------------------------------------------------

namespace mbm {
namespace {

// The original's sampler swaps the types: a `uniform` variation draws a gaussian position with
// those deviations, a `gaussian` one a uniform position within those bounds; the orientation
// is uniform within its bounds either way (robowflex's TF::samplePose*).
TEST(CompatOriginal, VariationTypesAreSwappedAsTheOriginalDoes) {
  const int n = 40000;
  for (const auto type : {Variation::Type::Uniform, Variation::Type::Gaussian}) {
    Variation v;
    v.names = {"Can1"};
    v.type = type;
    v.position = Vec3(0.1, 0.0, 0.0);
    v.orientation = Vec3(0.0, 0.0, 0.3);
    Rng rng(12);
    std::vector<double> x, yaw;
    for (int i = 0; i < n; ++i) {
      const Pose t = sampleVariation(v, rng, true);
      x.push_back(t.translation().x());
      EXPECT_EQ(t.translation().y(), 0.0);
      yaw.push_back(std::atan2(t.linear()(1, 0), t.linear()(0, 0)));
    }
    const Moments mx = moments(x), myaw = moments(yaw);
    if (type == Variation::Type::Uniform) {  // a gaussian of deviation 0.1: unbounded
      EXPECT_NEAR(mx.var, 0.01, 0.03 * 0.01);
      EXPECT_GT(mx.hi, 0.3);
    } else {  // uniform within +-0.1
      EXPECT_NEAR(mx.var, 0.01 / 3, 0.02 * 0.01 / 3);
      EXPECT_LE(mx.hi, 0.1);
      EXPECT_GE(mx.lo, -0.1);
    }
    // The yaw uniform within +-0.3 for both types.
    EXPECT_LE(myaw.hi, 0.3 + 1e-12);
    EXPECT_GE(myaw.lo, -0.3 - 1e-12);
    EXPECT_NEAR(myaw.var, 0.09 / 3, 0.02 * 0.09 / 3);
  }
}

TEST(CompatOriginal, RecordedDeterministicAndGoalsSeededFromTheScratchChain) {
  // The built-in box for the built-in Panda: nothing from ../shared.
  setWarningsEnabled(false);
  const ResourceResolver r;
  const ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", r);
  GeneratorOptions o;
  o.verify = false;
  const auto plain = ProblemGenerator::create(config, r, o);
  o.compat = "original";
  const auto original = ProblemGenerator::create(config, r, o);
  EXPECT_EQ(original->config().compat, "original");
  EXPECT_EQ(original->options().compat, "original");
  EXPECT_EQ(plain->options().compat, "mbm");
  // The manifest records it (a config's `compat: original` sets it as the flag does).
  const std::string yaml = problemConfigToYaml(original->config(), {});
  EXPECT_NE(yaml.find("compat: original"), std::string::npos) << yaml;
  EXPECT_EQ(problemConfigToYaml(plain->config(), {}).find("compat:"), std::string::npos);

  // The scratch state a problem's goal IK starts from: where a chain of earlier attempts
  // leaves it, a function of (seed, index, attempt) only; no chain leaves the default state.
  const VecX s1 = original->originalScratch(1, 3);
  EXPECT_EQ(s1, original->originalScratch(1, 3));
  EXPECT_NE(s1, original->originalScratch(2, 3));
  EXPECT_NE(s1, original->originalScratch(1, 4));
  GeneratorOptions none = o;
  none.original_chain = 0;
  const auto unchained = ProblemGenerator::create(config, r, none);
  KinematicState def(unchained->model());
  def.setPositions(unchained->defaultState());
  EXPECT_EQ(unchained->originalScratch(1, 3), def.groupPositions(unchained->group()));
  // One link of chain: an IK result of a goal query in a sampled scene (the hand near where the
  // query puts it in the nominal scene), or a random state when that search failed.
  GeneratorOptions one = o;
  one.original_chain = 1;
  const auto single = ProblemGenerator::create(config, r, one);
  const PlanningScene nominal = single->sampler().nominal();
  auto nearAQuery = [&](const VecX& q) {
    KinematicState st(single->model());
    st.setPositions(single->defaultState());
    st.setGroupPositions(single->group(), q.data());
    forwardKinematics(*single->model(), st);
    double nearest = 1e300;
    for (const Query& gq : single->goalQueries())
      for (const IkTarget& t : single->targets(gq, nominal))
        nearest = std::min(nearest, (tipPose(st, t).translation() - t.pose.translation()).norm());
    return nearest < 0.25;
  };
  int chain_near = 0, random_near = 0;
  Rng rng(5);
  for (int i = 1; i <= 40; ++i) {
    chain_near += nearAQuery(single->originalScratch(i, 3)) ? 1 : 0;
    VecX q(static_cast<Eigen::Index>(single->group().variables.size()));
    for (std::size_t k = 0; k < single->group().active_joints.size(); ++k) {
      const JointModel& j = single->model()->joint(single->group().active_joints[k]);
      q[static_cast<Eigen::Index>(k)] = rng.uniform(j.lower, j.upper);
    }
    random_near += nearAQuery(q) ? 1 : 0;
  }
  std::printf("one-link chains with the hand within 25 cm of a query: %d of 40 (random states: %d)\n", chain_near,
              random_near);
  // Some chains end on a solution (the IK of box's queries fails often), random states never
  // put the hand there.
  EXPECT_GE(chain_near, 3);
  EXPECT_LE(random_near, 1);
  EXPECT_LT(chain_near, 40);  // some searches failed and left a random state
  // And the problems' IK starts there: the same problems made with the chain and without it
  // (from the default state) differ, and each is deterministic per (seed, index).
  int differ = 0;
  for (int i = 1; i <= 12; ++i) {
    const GeneratedProblem b = original->generate(i, 3), c = unchained->generate(i, 3);
    ASSERT_TRUE(b.ok && c.ok) << i;
    EXPECT_EQ(motionPlanRequestToYaml(original->generate(i, 3).request), motionPlanRequestToYaml(b.request));
    const VecX gb = PlanningProblem::create(original->model(), b.scene, b.request)->goal();
    const VecX gc = PlanningProblem::create(unchained->model(), c.scene, c.request)->goal();
    differ += gb.size() != gc.size() || (gb - gc).norm() > 1e-6 ? 1 : 0;
  }
  EXPECT_GE(differ, 6);

  // Bad values are one clear error.
  o.compat = "ros";
  EXPECT_INPUT_ERROR(ProblemGenerator::create(config, r, o), "--compat", "original, original-code or mbm", "ros");
  setWarningsEnabled(true);
}

// The original's createRequest tries the goal's IK whether or not the start's succeeded, and
// its search moves the scratch state on: --compat original does the same; mbm's own mode stops
// at the start's failure.
TEST(CompatOriginal, GoalIkIsTriedWhenTheStartsFails) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  const ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems/table_under_pick_panda.yaml", r);
  for (const std::string mode : {"mbm", "original"}) {
    SCOPED_TRACE(mode);
    GeneratorOptions o;
    o.verify = false;
    o.compat = mode;
    const auto g = ProblemGenerator::create(config, r, o);
    ASSERT_FALSE(g->startQueries().empty());
    GenerationStats s;
    for (int i = 1; i <= 6; ++i) {
      const GeneratedProblem p = g->generate(i, 5);
      ASSERT_TRUE(p.ok) << i;
      s.add(p.stats);
    }
    std::size_t start_failures = 0;
    for (const auto& [query, n] : s.start_ik_failures) start_failures += n;
    ASSERT_GT(start_failures, 0u) << "no start IK failed: the test shows nothing";
    const std::size_t attempts = s.attempts - s.scene_failures;
    if (mode == "original")
      EXPECT_EQ(s.ik_solves, 2 * attempts);
    else
      EXPECT_EQ(s.ik_solves, 2 * attempts - start_failures);
  }
  setWarningsEnabled(true);
}

// The original's published datasets show no swap of the variation types (docs/FIDELITY.md:
// their "uniform" World offsets stay within the bounds), so `original` samples what the file
// says; `original-code` swaps them as the original's code does as shipped. Both seed the IK
// as the original does.
TEST(CompatOriginal, OnlyOriginalCodeSwapsTheVariationTypes) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  const ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", r);
  GeneratorOptions o;
  o.verify = false;
  for (const std::string mode : {"mbm", "original", "original-code"}) {
    o.compat = mode;
    const auto g = ProblemGenerator::create(config, r, o);
    EXPECT_EQ(g->options().compat, mode);
    EXPECT_EQ(g->sampler().originalSampling(), mode == "original-code") << mode;
    if (mode != "mbm") {
      EXPECT_NE(problemConfigToYaml(g->config(), {}).find("compat: " + mode), std::string::npos) << mode;
    }
  }
  setWarningsEnabled(true);
}

TEST(CompatOriginal, SameBytesWhateverTheThreads) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", r);
  config.compat = "original";  // as the config key `compat: original` sets it
  GeneratorOptions go;
  go.planner_timeout = 5;
  const auto g = ProblemGenerator::create(config, r, go);
  GenerateOptions o;
  o.samples = 4;
  o.seed = 2;
  o.robot = "panda";
  const fs::path d1 = tempDir("compat1"), d2 = tempDir("compat2");
  o.out_dir = d1;
  o.threads = 1;
  generateDataset(*g, o, r);
  o.out_dir = d2;
  o.threads = 2;
  generateDataset(*g, o, r);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d1)) {
    ++files;
    EXPECT_EQ(readAll(e.path()), readAll(d2 / e.path().filename())) << e.path().filename();
  }
  EXPECT_EQ(files, 4u * 3 + 1);
  EXPECT_NE(readAll(d1 / "config.yaml").find("compat: original"), std::string::npos);
  fs::remove_all(d1);
  fs::remove_all(d2);
  setWarningsEnabled(true);
}

}  // namespace
}  // namespace mbm
