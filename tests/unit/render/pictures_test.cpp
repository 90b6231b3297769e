// Pictures of problems: the built-in datasets render with their robots and objects; start and
// goal pictures differ only where the arm moved; the red links are the ones the collision
// check names; missing visual meshes fall back to collision geometry.
#include "render_fixture.h"

#include <mbm/collision.h>
#include <mbm/log.h>
#include <mbm/pictures.h>
#include <mbm/problem_check.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>

#include <unistd.h>

#include <functional>
#include <map>
#include <set>

#include <fstream>
#include <random>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::renderer;

fs::path datasetsDir() { return test::sourceDir() / "datasets"; }

struct Loaded {
  RobotModelPtr model;
  std::shared_ptr<const RobotLook> look;
  ProblemData problem;
};

Loaded loadBuiltin(const std::string& dataset, int index = 1) {
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const fs::path dir = datasetsDir() / dataset;
  const auto manifest = loadDatasetManifest(dir, resolver);
  MBM_ASSERT(manifest.has_value());
  Loaded l;
  l.model = loadRobot(manifest->robot, resolver, false);
  l.look = RobotLook::create(*l.model);
  l.problem = loadDatasetProblem(dir, index, resolver, l.model, l.look);
  return l;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Pixels (index) whose id names something starting with one of the prefixes.
std::vector<bool> maskOf(const std::vector<std::uint32_t>& ids, const Picture& pic,
                         const std::function<bool(const std::string&)>& keep) {
  std::vector<bool> m(ids.size(), false);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] > 0 && ids[i] <= pic.id_names.size()) m[i] = keep(pic.id_names[ids[i] - 1]);
  return m;
}

std::vector<bool> dilate(const std::vector<bool>& m, int w, int h, int r) {
  std::vector<bool> out(m.size(), false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!m[static_cast<std::size_t>(y) * w + x]) continue;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int X = x + dx, Y = y + dy;
          if (X >= 0 && Y >= 0 && X < w && Y < h) out[static_cast<std::size_t>(Y) * w + X] = true;
        }
    }
  return out;
}

TEST(Pictures, BoxPandaMatchesTheGoldenPicture) {
  const Loaded l = loadBuiltin("box_panda");
  PictureOptions o;
  o.width = 320;
  o.height = 180;
  test::expectMatchesGolden(renderProblem(renderer(), l.problem, o), "box_panda_1.png");
}

TEST(Pictures, StartAndGoalDifferWhereTheArmMovedAndNowhereElse) {
  const Loaded l = loadBuiltin("box_panda");
  const int w = 320, h = 180;
  PictureOptions o;
  o.width = w;
  o.height = h;
  o.legend = false;
  o.frames = false;
  // One camera for both: the one that frames start and goal together.
  o.camera = composeProblem(l.problem, o).camera;
  o.state = PictureState::Start;
  const Picture start = composeProblem(l.problem, o);
  o.state = PictureState::Goal;
  const Picture goal = composeProblem(l.problem, o);
  const Image a = drawPicture(renderer(), start, o), b = drawPicture(renderer(), goal, o);
  test::keepPicture(a, "box_panda_1_start.png");
  test::keepPicture(b, "box_panda_1_goal.png");

  // Links whose pose differs between the two states.
  KinematicState s(l.model), g(l.model);
  applyStartState(l.problem.scene, *l.problem.request, s);
  forwardKinematics(*l.model, s);
  g = s;
  ASSERT_TRUE(applyGoalJoints(*l.problem.request, g));
  forwardKinematics(*l.model, g);
  std::set<std::string> moved;
  for (int i = 0; i < static_cast<int>(l.model->links().size()); ++i)
    if (!s.linkPose(i).isApprox(g.linkPose(i), 1e-9)) moved.insert(l.model->link(i).name);
  ASSERT_FALSE(moved.empty());
  auto isMoved = [&](const std::string& name) {
    const auto colon = name.find(':');
    return colon != std::string::npos && moved.count(name.substr(colon + 1)) > 0;
  };
  const auto ids_a = renderer().renderIds(start.list, start.camera, w, h);
  const auto ids_b = renderer().renderIds(goal.list, goal.camera, w, h);
  const auto ma = maskOf(ids_a, start, isMoved), mb = maskOf(ids_b, goal, isMoved);
  std::vector<bool> either(ma.size());
  for (std::size_t i = 0; i < ma.size(); ++i) either[i] = ma[i] || mb[i];
  const std::vector<bool> allowed = dilate(either, w, h, 2);
  int differing = 0, outside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int delta = 0;
      for (int c = 0; c < 3; ++c) delta = std::max(delta, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
      if (delta <= 12) continue;
      ++differing;
      if (!allowed[static_cast<std::size_t>(y) * w + x]) ++outside;
    }
  EXPECT_GT(differing, 300) << "the arm moved: the pictures must differ";
  EXPECT_EQ(outside, 0) << "of " << differing << " differing pixels";
}

TEST(Pictures, RedLinksAreTheOnesTheCheckNames) {
  Loaded l = loadBuiltin("box_panda");
  const GroupModel& arm = l.model->group("panda_arm");
  // A start state whose arm reaches into the box's walls: drawn from a fixed seed.
  std::mt19937_64 rng(7);
  KinematicState state(l.model);
  applyStartState(l.problem.scene, *l.problem.request, state);
  ProblemCheck check;
  MotionPlanRequest request = *l.problem.request;
  for (int attempt = 0; attempt < 2000; ++attempt) {
    std::vector<double> q;
    for (int j : arm.active_joints) {
      const JointModel& jm = l.model->joint(j);
      q.push_back(std::uniform_real_distribution<double>(jm.lower, jm.upper)(rng));
    }
    request.start_state.joint_names = groupJointNames(*l.model, arm);
    request.start_state.joint_positions = q;
    check = checkProblem(l.model, l.problem.scene, request);
    bool hits_world = false;
    for (const Contact& c : check.start.contacts) hits_world |= l.problem.scene.findObject(c.body_b) != nullptr;
    if (!check.start.valid && hits_world && check.start.contacts.size() <= 3) break;
  }
  ASSERT_FALSE(check.start.valid);
  std::set<std::string> named;
  for (const Contact& c : check.start.contacts) named.insert({c.body_a, c.body_b});

  ProblemData p = l.problem;
  p.request = request;
  PictureOptions o;
  o.width = 480;
  o.height = 270;
  o.state = PictureState::Start;
  o.frames = false;
  const Picture pic = composeProblem(p, o);
  EXPECT_EQ(pic.start_collisions, named);
  const Image img = drawPicture(renderer(), pic, o);
  test::keepPicture(img, "box_panda_in_collision.png");

  std::set<std::string> red_links;
  for (const auto& n : named)
    if (l.model->linkIndex(n) >= 0) red_links.insert(n);
  ASSERT_FALSE(red_links.empty());
  const auto ids = renderer().renderIds(pic.list, pic.camera, o.width, o.height);
  const auto red_mask = dilate(maskOf(ids, pic, [&](const std::string& s) {
                                 return startsWith(s, "start:") && red_links.count(s.substr(6));
                               }), o.width, o.height, 2);
  int red = 0, stray = 0;
  // The legend's swatch is red too: only the picture above it counts.
  for (int y = 0; y < o.height * 2 / 3; ++y)
    for (int x = 0; x < o.width; ++x) {
      const std::uint8_t* px = img.at(x, y);
      if (!(px[0] > 150 && px[1] < 70 && px[2] < 70)) continue;
      ++red;
      if (!red_mask[static_cast<std::size_t>(y) * o.width + x]) ++stray;
    }
  EXPECT_GT(red, 20) << "links in collision are drawn red";
  EXPECT_EQ(stray, 0) << "red only on the links in collision";
  // And the legend names them.
  bool legend_names = false;
  for (const auto& [colour, text] : pic.legend) legend_names |= text.find("in collision: ") == 0;
  EXPECT_TRUE(legend_names);
}

TEST(Pictures, RobotPixelsLieInsideItsProjectedBounds) {
  const Loaded l = loadBuiltin("table_pick_fetch");
  PictureOptions o;
  o.width = 320;
  o.height = 240;
  o.state = PictureState::Start;
  o.frames = false;
  const Picture pic = composeProblem(l.problem, o);
  Vec3 lo = Vec3::Constant(1e9), hi = -lo;
  for (const DrawItem& item : pic.list.items) {
    if (!startsWith(pic.id_names[item.id - 1], "start:")) continue;
    for (const auto& v : item.mesh->positions) {
      const Vec3 p = item.pose * v.cast<double>().cwiseProduct(item.scale);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
    const auto px = *projectToPixel(pic.camera, c, o.width, o.height);
    x0 = std::min(x0, px.x());
    x1 = std::max(x1, px.x());
    y0 = std::min(y0, px.y());
    y1 = std::max(y1, px.y());
  }
  const auto ids = renderer().renderIds(pic.list, pic.camera, o.width, o.height);
  const auto robot = maskOf(ids, pic, [](const std::string& s) { return startsWith(s, "start:"); });
  int count = 0, outside = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      if (!robot[static_cast<std::size_t>(y) * o.width + x]) continue;
      ++count;
      if (x + 0.5 < x0 - 1 || x + 0.5 > x1 + 1 || y + 0.5 < y0 - 1 || y + 0.5 > y1 + 1) ++outside;
    }
  EXPECT_GT(count, 1000);
  EXPECT_EQ(outside, 0);
}

// Every sample dataset (each built-in robot in each environment) renders: the robot and the
// objects both cover a visible part of the picture, in more than a few colours.
TEST(Pictures, EveryBuiltinDatasetRenders) {
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  std::map<std::string, std::pair<RobotModelPtr, std::shared_ptr<const RobotLook>>> robots;
  int datasets = 0;
  for (const auto& e : fs::directory_iterator(datasetsDir())) {
    if (!fs::exists(e.path() / "config.yaml")) continue;
    const std::string name = e.path().filename().string();
    SCOPED_TRACE(name);
    const auto manifest = loadDatasetManifest(e.path(), resolver);
    auto& [model, look] = robots[manifest->robot];
    if (!model) {
      model = loadRobot(manifest->robot, resolver, false);
      look = RobotLook::create(*model);
    }
    const ProblemData p = loadDatasetProblem(e.path(), 1, resolver, model, look);
    PictureOptions o;
    o.width = 240;
    o.height = 135;
    o.legend = false;
    const Picture pic = composeProblem(p, o);
    const Image img = drawPicture(renderer(), pic, o);
    test::keepPicture(img, "suite/" + name + ".png");
    const auto ids = renderer().renderIds(pic.list, pic.camera, o.width, o.height);
    const auto robot = maskOf(ids, pic, [](const std::string& s) { return startsWith(s, "start:"); });
    const auto objects = maskOf(ids, pic, [](const std::string& s) { return startsWith(s, "object:"); });
    const double n = static_cast<double>(ids.size());
    EXPECT_GT(std::count(robot.begin(), robot.end(), true) / n, 0.002);
    EXPECT_GT(std::count(objects.begin(), objects.end(), true) / n, 0.02);
    std::set<int> colours;
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (robot[i] || objects[i]) colours.insert((img.pixels[4 * i] >> 4) << 8 | (img.pixels[4 * i + 1] >> 4) << 4 | (img.pixels[4 * i + 2] >> 4));
    EXPECT_GT(colours.size(), 20u);
    ++datasets;
  }
  EXPECT_GE(datasets, 47);
}

// A robot's URDF colours come through, and a link whose visual mesh is missing or unreadable is
// drawn with its collision geometry (one warning).
TEST(Pictures, UrdfColoursAndMissingVisualMeshes) {
  const fs::path dir = fs::temp_directory_path() / ("mbm_look_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  { std::ofstream(dir / "broken.stl") << "this is not a mesh"; }
  const std::string urdf = R"(<robot name="two">
  <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.4 0.4 0.4"/></geometry><material name="red"/></visual>
    <collision><geometry><box size="0.4 0.4 0.4"/></geometry></collision>
  </link>
  <link name="arm">
    <visual><geometry><mesh filename="missing.stl"/></geometry></visual>
    <collision><geometry><cylinder length="0.5" radius="0.05"/></geometry></collision>
  </link>
  <link name="hand">
    <visual><geometry><mesh filename="broken.stl"/></geometry></visual>
    <collision><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.45"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="0 0 0.3"/></joint>
</robot>)";
  setWarningsEnabled(false);
  const int before = warningCount();
  ResourceResolver resolver;
  const auto model = RobotModel::fromStrings(urdf, "", resolver, (dir / "two.urdf").string());
  const auto look = RobotLook::create(*model);
  setWarningsEnabled(true);
  EXPECT_GE(warningCount() - before, 2);
  ASSERT_EQ(look->visual().size(), 3u);
  EXPECT_EQ(look->visual()[1].size(), 1u);
  EXPECT_EQ(look->visual()[1][0].mesh, look->collision()[1][0].mesh) << "arm: the collision cylinder";
  EXPECT_EQ(look->visual()[2][0].mesh, look->collision()[2][0].mesh) << "hand: the collision sphere";

  ProblemData p;
  p.model = model;
  p.look = look;
  PictureOptions o;
  o.width = 160;
  o.height = 120;
  o.legend = false;
  o.frames = false;
  const Picture pic = composeProblem(p, o);
  const Image img = drawPicture(renderer(), pic, o);
  test::keepPicture(img, "urdf_colours.png");
  const auto ids = renderer().renderIds(pic.list, pic.camera, o.width, o.height);
  const auto base = maskOf(ids, pic, [](const std::string& s) { return s == "start:base"; });
  int red = 0, total = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!base[i]) continue;
    ++total;
    const std::uint8_t* px = &img.pixels[4 * i];
    if (px[0] > 2 * px[1] && px[0] > 2 * px[2]) ++red;
  }
  EXPECT_GT(total, 200);
  EXPECT_GT(red, total * 9 / 10) << "the base is drawn in its URDF red";
  fs::remove_all(dir);
}

TEST(Pictures, VisualMeshesKeepTheirMaterialColours) {
  const fs::path dir = fs::temp_directory_path() / ("mbm_obj_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  { std::ofstream(dir / "m.mtl") << "newmtl green\nKd 0.1 0.8 0.2\n"; }
  {
    std::ofstream(dir / "m.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl green\n"
                                    "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  }
  const RenderMeshPtr m = loadVisualMesh(dir / "m.obj", Vec3(2, 2, 2));
  EXPECT_TRUE(m->has_colours);
  EXPECT_NEAR(m->colours.front()[1], 0.8f, 1e-5f);
  EXPECT_NEAR(m->hi.x(), 2.0f, 1e-5f) << "scaled";
  EXPECT_INPUT_ERROR(loadVisualMesh(dir / "absent.obj"), "absent.obj", "cannot load mesh");
  fs::remove_all(dir);
}

TEST(Pictures, PathFramesFollowThePath) {
  const Loaded l = loadBuiltin("box_panda", 2);
  ASSERT_FALSE(l.problem.path.empty());
  PictureOptions o;
  o.width = 240;
  o.height = 135;
  const std::vector<Image> frames = renderPathFrames(renderer(), l.problem, o, 4);
  ASSERT_EQ(frames.size(), 4u);
  for (std::size_t k = 0; k < frames.size(); ++k) test::keepPicture(frames[k], "path_frame" + std::to_string(k + 1) + ".png");
  const ImageDifference d = compareImages(frames.front(), frames.back(), 12);
  EXPECT_GT(d.differing_fraction, 0.005) << "the robot moves between the first and the last frame";
  const Image strip = filmstrip(frames, 120, 4);
  EXPECT_EQ(strip.width, 4 * 120 + 5 * 4);
  test::keepPicture(strip, "path_filmstrip.png");
  o.state = PictureState::Path;
  test::keepPicture(renderProblem(renderer(), l.problem, o), "box_panda_2_path.png");
  ProblemData no_path = l.problem;
  no_path.path.clear();
  EXPECT_INPUT_ERROR(renderPathFrames(renderer(), no_path, o, 4), "no stored path");
}

TEST(Pictures, DatasetProblemsByNumber) {
  const ResourceResolver resolver = ResourceResolver::fromEnvironment();
  const Loaded l = loadBuiltin("box_panda");
  EXPECT_EQ(datasetProblemNumbers(datasetsDir() / "box_panda"), (std::vector<int>{1, 2}));
  EXPECT_INPUT_ERROR(loadDatasetProblem(datasetsDir() / "box_panda", 9, resolver, l.model, l.look), "box_panda",
                     "--problem", "no problem 9", "1 to 2");
  EXPECT_INPUT_ERROR(parsePictureState("middle"), "--state", "start, goal, both or path");
}

// The real Panda's meshes (../shared), as the original's datasets are seen.
TEST(Pictures, RealPandaMeshesRender) {
  MBM_REQUIRE_SHARED();
  ResourceResolver resolver = test::sharedResolver();
  const auto model = loadRobot((test::sharedDir() / "packages/motion_bench_maker/configs/robots/panda.yaml").string(),
                               resolver, false);
  const auto look = RobotLook::create(*model);
  std::size_t triangles = 0;
  for (const auto& link : look->visual())
    for (const auto& piece : link) triangles += piece.mesh->indices.size() / 3;
  EXPECT_GT(triangles, 10000u) << "the visual meshes, not the collision ones";
  ProblemData p = loadDatasetProblem(test::sharedDir() / "problems/box_panda", 1, resolver, model, look);
  PictureOptions o;
  o.width = 320;
  o.height = 180;
  const Picture pic = composeProblem(p, o);
  EXPECT_TRUE(pic.start_collisions.empty());
  EXPECT_TRUE(pic.goal_collisions.empty());
  test::keepPicture(drawPicture(renderer(), pic, o), "real_box_panda_1.png");
}

}  // namespace
}  // namespace mbm
