// Reading and writing PlanningScene YAML: the original's files, a file using every part of the
// format, round trips.
#include "compare.h"
#include "fixture.h"

#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/scene.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

namespace fs = std::filesystem;
using mbm::test::expectSame;

namespace {

std::vector<fs::path> sharedFiles(const std::string& prefix) {
  std::vector<fs::path> out;
  for (const auto& dataset : fs::directory_iterator(mbm::test::sharedDir() / "problems"))
    for (const auto& f : fs::directory_iterator(dataset.path()))
      if (f.path().filename().string().rfind(prefix, 0) == 0 && f.path().extension() == ".yaml")
        out.push_back(f.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The original's scene configs (configs/scenes/*/scene*.yaml and kitchen.yaml).
std::vector<fs::path> configScenes() {
  std::vector<fs::path> out;
  const fs::path dir =
      mbm::test::sharedDir() / "packages/motion_bench_maker/configs/scenes";
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    if (f.path().extension() == ".yaml" && (name.rfind("scene", 0) == 0 || name == "kitchen.yaml"))
      out.push_back(f.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

mbm::PlanningScene roundTrip(const mbm::PlanningScene& scene, const std::string& name,
                             const mbm::ResourceResolver& resolver) {
  const std::string text = mbm::planningSceneToYaml(scene);
  mbm::PlanningScene again = mbm::parsePlanningScene(text, name, resolver);
  // Writing what was read back gives the same text.
  EXPECT_EQ(mbm::planningSceneToYaml(again), text) << name;
  return again;
}

fs::path scratchDir(const std::string& name) {
  // Per process: colleagues may run these tests at the same time.
  const fs::path dir =
      fs::temp_directory_path() / ("mbm_test_scene_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(SceneYaml, EverySharedSceneLoadsAndRoundTrips) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto files = sharedFiles("scene");
  ASSERT_GE(files.size(), 19u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto scene = mbm::loadPlanningScene(f, resolver);
    EXPECT_FALSE(scene.objects.empty());
    EXPECT_FALSE(scene.robot_state.empty());
    EXPECT_FALSE(scene.acm.names.empty());
    expectSame(scene, roundTrip(scene, f.string(), resolver));
  }
}

TEST(SceneYaml, BoxPandaScene0001Values) {
  MBM_REQUIRE_SHARED();
  const auto scene = mbm::loadPlanningScene(
      mbm::test::sharedDir() / "problems/box_panda/scene0001.yaml", mbm::test::sharedResolver());
  EXPECT_EQ(scene.name, "");
  EXPECT_EQ(scene.robot_model_name, "panda");
  EXPECT_FALSE(scene.is_diff);
  ASSERT_EQ(scene.objects.size(), 7u);
  const auto* can = scene.findObject("Can1");
  ASSERT_NE(can, nullptr);
  EXPECT_EQ(can->frame_id, "");
  ASSERT_EQ(can->shapes.size(), 1u);
  EXPECT_EQ(can->shapes[0].type, mbm::Shape::Type::Cylinder);
  EXPECT_EQ(can->shapes[0].dimensions, (std::vector<double>{0.14, 0.03}));
  EXPECT_TRUE(can->pose.matrix() == mbm::Pose::Identity().matrix());
  const mbm::Vec3 p = can->shape_poses[0].translation();
  EXPECT_EQ(p.x(), 0.5408380884576693);
  EXPECT_EQ(p.y(), 0.3580155146897772);
  EXPECT_EQ(p.z(), -0.3762264457751537);
  const mbm::Quat q(can->shape_poses[0].linear());
  const mbm::Quat want = mbm::quatFromXYZW(0, 0, 0.07406844364750122, 0.9972531602635496);
  EXPECT_LT(q.angularDistance(want), 1e-15);
  EXPECT_EQ(scene.findObject("nope"), nullptr);
  ASSERT_NE(scene.findObject("side_cap"), nullptr);
  EXPECT_EQ(scene.findObject("side_cap")->shapes[0].dimensions,
            (std::vector<double>{0.7, 0.7, 0.04}));

  EXPECT_EQ(scene.robot_state.joint_names.size(), 9u);
  EXPECT_EQ(scene.robot_state.position("panda_joint4"), 0.0);
  EXPECT_EQ(scene.robot_state.position("no_such_joint"), std::nullopt);
  EXPECT_EQ(scene.robot_state.multi_dof_names, std::vector<std::string>{"virtual_joint"});
  EXPECT_TRUE(scene.robot_state.multi_dof_transforms[0].matrix() ==
              mbm::Pose::Identity().matrix());

  ASSERT_EQ(scene.fixed_frame_transforms.size(), 1u);
  EXPECT_EQ(scene.fixed_frame_transforms[0].parent_frame, "");
  EXPECT_EQ(scene.fixed_frame_transforms[0].child_frame, "world");

  ASSERT_EQ(scene.acm.names.size(), 11u);
  EXPECT_EQ(scene.acm.allowed("panda_hand", "panda_leftfinger"), true);
  EXPECT_EQ(scene.acm.allowed("panda_leftfinger", "panda_hand"), true);
  EXPECT_EQ(scene.acm.allowed("panda_hand", "panda_link0"), false);
  EXPECT_EQ(scene.acm.allowed("panda_link0", "panda_link1"), true);
  EXPECT_EQ(scene.acm.allowed("panda_hand", "Can1"), std::nullopt);
}

TEST(SceneYaml, FetchSceneFramesAndBaxterSize) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto fetch =
      mbm::loadPlanningScene(mbm::test::sharedDir() / "problems/box_fetch/scene0001.yaml", resolver);
  for (const auto& o : fetch.objects) EXPECT_EQ(o.frame_id, "base_link") << o.id;
  EXPECT_EQ(fetch.robot_state.joint_names.size(), 15u);
  const auto baxter = mbm::loadPlanningScene(
      mbm::test::sharedDir() / "problems/bookshelf_tall_both_arms_easy_baxter/scene0001.yaml",
      resolver);
  EXPECT_GT(baxter.objects.size(), 10u);
  EXPECT_EQ(baxter.acm.entries.size(), baxter.acm.names.size());
}

TEST(SceneYaml, OriginalConfigScenesLoad) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto files = configScenes();
  ASSERT_GE(files.size(), 8u);
  bool saw_box = false, saw_small = false;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    if (f.filename() == "kitchen.yaml") {
      // Its object meshes (objs/*.obj) are not in the original's repository: loading fails
      // naming the file and the field, unless someone supplies them.
      const fs::path mesh = f.parent_path() / "objs/dishwasher.obj";
      if (!fs::exists(mesh)) {
        EXPECT_INPUT_ERROR(mbm::loadPlanningScene(f, resolver), "kitchen.yaml",
                           "world.collision_objects[0].meshes[0].resource", "dishwasher.obj",
                           "not found");
        continue;
      }
    }
    const auto scene = mbm::loadPlanningScene(f, resolver);
    EXPECT_FALSE(scene.objects.empty());
    expectSame(scene, roundTrip(scene, f.string(), resolver));
    saw_box = saw_box || f.filename() == "scene_box.yaml";
    saw_small = saw_small || f.filename() == "scene_small.yaml";
  }
  EXPECT_TRUE(saw_box);
  EXPECT_TRUE(saw_small);

  const auto box = mbm::loadPlanningScene(
      mbm::test::sharedDir() / "packages/motion_bench_maker/configs/scenes/box/scene_box.yaml",
      resolver);
  ASSERT_NE(box.findObject("base"), nullptr);  // written "id: base " in the file
  EXPECT_EQ(box.findObject("base")->frame_id, "base_link");
  EXPECT_TRUE(box.robot_state.empty());
}

TEST(SceneYaml, FullTestSceneValues) {
  const auto resolver = mbm::test::sharedResolver();
  const fs::path file = mbm::test::dataDir() / "scene/full_scene.yaml";
  const auto scene = mbm::loadPlanningScene(file, resolver);
  EXPECT_EQ(scene.name, "full test scene");
  EXPECT_FALSE(scene.is_diff);

  const auto& rs = scene.robot_state;
  EXPECT_TRUE(rs.is_diff);
  EXPECT_EQ(rs.position("panda_finger_joint1"), 0.035);
  ASSERT_EQ(rs.multi_dof_transforms.size(), 1u);
  EXPECT_TRUE(rs.multi_dof_transforms[0].translation() == mbm::Vec3(0.5, -0.25, 0));
  EXPECT_NEAR(mbm::Quat(rs.multi_dof_transforms[0].linear()).angularDistance(
                  mbm::Quat(Eigen::AngleAxisd(std::numbers::pi / 4, mbm::Vec3::UnitZ()))),
              0, 1e-15);
  ASSERT_EQ(rs.attached.size(), 1u);
  EXPECT_EQ(rs.attached[0].link_name, "panda_hand");
  EXPECT_EQ(rs.attached[0].object.id, "held_can");
  EXPECT_EQ(rs.attached[0].object.frame_id, "panda_hand");
  EXPECT_EQ(rs.attached[0].touch_links,
            (std::vector<std::string>{"panda_leftfinger", "panda_rightfinger"}));
  EXPECT_EQ(rs.attached[0].weight, 0.25);

  ASSERT_EQ(scene.fixed_frame_transforms.size(), 1u);
  EXPECT_EQ(scene.fixed_frame_transforms[0].parent_frame, "world");
  EXPECT_EQ(scene.fixed_frame_transforms[0].child_frame, "panda_link0");

  // ACM: pair entries first, then the default entries (allowed when either allows).
  EXPECT_EQ(scene.acm.allowed("panda_hand", "table"), true);
  EXPECT_EQ(scene.acm.allowed("panda_hand", "panda_link0"), false);
  EXPECT_EQ(scene.acm.allowed("held_can", "panda_link5"), true);
  EXPECT_EQ(scene.acm.allowed("panda_link5", "held_can"), true);
  EXPECT_EQ(scene.acm.allowed("shelf", "panda_link5"), false);
  EXPECT_EQ(scene.acm.allowed("shelf", "held_can"), true);
  EXPECT_EQ(scene.acm.allowed("panda_hand", "shelf"), false);
  EXPECT_EQ(scene.acm.allowed("panda_link5", "panda_link6"), std::nullopt);

  ASSERT_EQ(scene.objects.size(), 4u);
  const auto* prims = scene.findObject("all_primitives");
  ASSERT_NE(prims, nullptr);
  EXPECT_EQ(prims->frame_id, "world");
  EXPECT_TRUE(prims->pose.translation() == mbm::Vec3(1, 0, 0.5));
  ASSERT_EQ(prims->shapes.size(), 4u);
  EXPECT_EQ(prims->shapes[0].type, mbm::Shape::Type::Box);
  EXPECT_EQ(prims->shapes[1].type, mbm::Shape::Type::Sphere);
  EXPECT_EQ(prims->shapes[2].type, mbm::Shape::Type::Cylinder);
  EXPECT_EQ(prims->shapes[3].type, mbm::Shape::Type::Cone);
  EXPECT_EQ(prims->shapes[3].dimensions, (std::vector<double>{0.3, 0.1}));
  EXPECT_TRUE(prims->shape_poses[2].translation() == mbm::Vec3(-0.5, 0.001, 2.5));
  EXPECT_TRUE(prims->shape_poses[3].matrix() == mbm::Pose::Identity().matrix());
  // [0.1, 0.2, 0.3, 0.4] is normalised.
  EXPECT_NEAR(mbm::Quat(prims->shape_poses[1].linear())
                  .angularDistance(mbm::Quat(0.4, 0.1, 0.2, 0.3).normalized()),
              0, 1e-15);

  const auto* inl = scene.findObject("inline_mesh");
  ASSERT_NE(inl, nullptr);
  ASSERT_EQ(inl->shapes.size(), 1u);
  const auto& im = inl->shapes[0];
  EXPECT_EQ(im.type, mbm::Shape::Type::Mesh);
  EXPECT_TRUE(im.mesh_resource.empty());
  ASSERT_NE(im.mesh, nullptr);
  EXPECT_EQ(im.mesh->vertices.size(), 4u);
  EXPECT_TRUE(im.mesh->vertices[2] == mbm::Vec3(0, 1, 0));
  ASSERT_EQ(im.mesh->triangles.size(), 4u);
  EXPECT_EQ(im.mesh->triangles[2], (std::array<std::uint32_t, 3>{0, 3, 2}));

  const auto* file_mesh = scene.findObject("file_mesh");
  ASSERT_NE(file_mesh, nullptr);
  ASSERT_EQ(file_mesh->shapes.size(), 2u);
  const auto& fm = file_mesh->shapes[0];
  EXPECT_EQ(fm.mesh_resource, "meshes/tetra.obj");
  EXPECT_TRUE(fm.mesh_scale == mbm::Vec3(0.5, 0.25, 2));
  ASSERT_NE(fm.mesh, nullptr);
  EXPECT_EQ(fm.mesh->triangles.size(), 4u);
  const auto [lo, hi] = mbm::meshBounds(*fm.mesh);
  EXPECT_TRUE(lo == mbm::Vec3::Zero());
  EXPECT_TRUE(hi == mbm::Vec3(0.5, 0.25, 2));  // scale applied
  EXPECT_TRUE(file_mesh->shapes[1].mesh_scale == mbm::Vec3::Ones());

  const auto* floor = scene.findObject("floor");
  ASSERT_NE(floor, nullptr);
  ASSERT_EQ(floor->shapes.size(), 1u);
  EXPECT_EQ(floor->shapes[0].type, mbm::Shape::Type::Plane);
  EXPECT_EQ(floor->shapes[0].plane, (std::array<double, 4>{0, 0, 1, 0.02}));
}

TEST(SceneYaml, FullTestSceneRoundTrips) {
  const auto resolver = mbm::test::sharedResolver();
  const fs::path file = mbm::test::dataDir() / "scene/full_scene.yaml";
  const auto scene = mbm::loadPlanningScene(file, resolver);
  // Same name: the relative mesh resources resolve against the same folder.
  expectSame(scene, roundTrip(scene, file.string(), resolver));

  const std::string text = mbm::planningSceneToYaml(scene);
  // Resource meshes are written back as resource + scale, others inline.
  EXPECT_NE(text.find("resource: meshes/tetra.obj"), std::string::npos) << text;
  EXPECT_NE(text.find("dimensions: [0.5, 0.25, 2]"), std::string::npos) << text;
  EXPECT_NE(text.find("vertices:"), std::string::npos) << text;
  EXPECT_NE(text.find("coef: [0, 0, 1, 0.02]"), std::string::npos) << text;
  EXPECT_NE(text.find("default_entry_values: [true, false]"), std::string::npos) << text;
  EXPECT_NE(text.find("frame_id: panda_link0"), std::string::npos) << text;
}

TEST(SceneYaml, WrittenLayoutMatchesTheOriginal) {
  MBM_REQUIRE_SHARED();
  const auto scene = mbm::loadPlanningScene(
      mbm::test::sharedDir() / "problems/box_panda/scene0001.yaml", mbm::test::sharedResolver());
  const std::string text = mbm::planningSceneToYaml(scene);
  for (const char* part :
       {"name: \"\"\n", "robot_model_name: panda\n", "\n  joint_state:\n    name: [panda_joint1, ",
        "\n    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]\n", "multi_dof_joint_state:\n",
        "joint_names: [virtual_joint]", "transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]",
        "fixed_frame_transforms:\n  - child_frame_id: world\n",
        "allowed_collision_matrix:\n  entry_names: [panda_hand, panda_leftfinger,",
        "\n  entry_values:\n    - [false, true, false,", "world:\n  collision_objects:\n    - id: Can1\n",
        "      primitives:\n        - type: cylinder\n          dimensions: [0.14, 0.03]\n",
        "      primitive_poses:\n        - position: [0.5408380884576693, 0.3580155146897772, "
        "-0.3762264457751537]\n          orientation: [0, 0, "})
    EXPECT_NE(text.find(part), std::string::npos) << "missing: " << part << "\nin:\n" << text;
  // No header for the world frame; no object pose when it is the identity.
  EXPECT_EQ(text.find("header"), std::string::npos);
  EXPECT_EQ(text.find("pose:"), std::string::npos);
}

TEST(SceneYaml, SaveAndLoadAgain) {
  MBM_REQUIRE_SHARED();
  const auto resolver = mbm::test::sharedResolver();
  const auto scene = mbm::loadPlanningScene(
      mbm::test::sharedDir() / "problems/table_pick_panda/scene0002.yaml", resolver);
  const fs::path dir = scratchDir("save");
  const fs::path out = dir / "sub/scene0002.yaml";
  mbm::savePlanningScene(scene, out);
  expectSame(scene, mbm::loadPlanningScene(out, resolver));
  fs::remove_all(dir);
}

TEST(SceneYaml, PackageUriMeshResolvesThroughTheResolver) {
  mbm::ResourceResolver resolver;
  resolver.addSearchPath(mbm::test::dataDir());
  const std::string text = R"(
world:
  collision_objects:
    - id: tetra
      meshes:
        - resource: package://scene/meshes/tetra.obj
      mesh_poses:
        - position: [0, 0, 0]
          orientation: [0, 0, 0, 1]
)";
  const auto scene = mbm::parsePlanningScene(text, "inline.yaml", resolver);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].shapes[0].mesh_resource, "package://scene/meshes/tetra.obj");
  EXPECT_EQ(scene.objects[0].shapes[0].mesh->vertices.size(), 4u);
  expectSame(scene, roundTrip(scene, "inline.yaml", resolver));
}

TEST(SceneYaml, EmptyAndMinimalScenes) {
  const mbm::ResourceResolver resolver;
  const auto empty = mbm::parsePlanningScene("{}", "empty.yaml", resolver);
  EXPECT_TRUE(empty.objects.empty());
  EXPECT_TRUE(empty.robot_state.empty());
  EXPECT_TRUE(empty.acm.empty());
  expectSame(empty, roundTrip(empty, "empty.yaml", resolver));

  mbm::PlanningScene built;
  built.name = "true";  // would read back as a bool if not quoted
  built.robot_model_name = "1.5";
  mbm::CollisionObject o;
  o.id = "null";
  o.pose = mbm::makePose(mbm::Vec3(0.1, 0.2, 0.3),
                         mbm::Quat(Eigen::AngleAxisd(1.0, mbm::Vec3(1, 2, 3).normalized())));
  mbm::Shape s;
  s.type = mbm::Shape::Type::Sphere;
  s.dimensions = {0.1};
  o.shapes.push_back(s);
  o.shape_poses.push_back(mbm::makePose(mbm::Vec3(1e-300, -0.0, 12345678.9),
                                        mbm::Quat(Eigen::AngleAxisd(-2.5, mbm::Vec3::UnitY()))));
  built.objects.push_back(o);
  const auto again =
      mbm::parsePlanningScene(mbm::planningSceneToYaml(built), "built.yaml", resolver);
  EXPECT_EQ(again.name, "true");
  EXPECT_EQ(again.robot_model_name, "1.5");
  EXPECT_EQ(again.objects[0].id, "null");
  // Rotations that did not come from a file read back within an ulp or so.
  EXPECT_TRUE(again.objects[0].pose.matrix().isApprox(o.pose.matrix(), 1e-15));
  EXPECT_TRUE(again.objects[0].shape_poses[0].translation() == o.shape_poses[0].translation());
  expectSame(again, roundTrip(again, "built.yaml", resolver));
}

TEST(SceneYaml, UnknownKeysWarnNamingFileAndKey) {
  const mbm::ResourceResolver resolver;
  const std::string text = R"(
world:
  collision_objects:
    - id: a
      colour: red
      primitives:
        - type: sphere
          dimensions: [0.1]
      primitive_poses:
        - position: [0, 0, 0]
flavour: vanilla
)";
  const int before = mbm::warningCount();
  ::testing::internal::CaptureStderr();
  const auto scene = mbm::parsePlanningScene(text, "unknown_keys.yaml", resolver);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(mbm::warningCount(), before + 2);
  EXPECT_THAT(err, ::testing::HasSubstr("unknown_keys.yaml: world.collision_objects[0].colour: unknown key"));
  EXPECT_THAT(err, ::testing::HasSubstr("unknown_keys.yaml: flavour: unknown key"));
  ASSERT_EQ(scene.objects.size(), 1u);
}

// OctoMaps are read (tests/unit/scene/octomap_msg_test.cpp); data that is not a compressed
// tree is an error naming the field.
TEST(SceneYaml, OctomapWithBadDataIsAnError) {
  const mbm::ResourceResolver resolver;
  const std::string text = R"(
world:
  octomap:
    header: {frame_id: world}
    octomap: {binary: true, id: OcTree, resolution: 0.05, data: "00"}
)";
  EXPECT_INPUT_ERROR(mbm::parsePlanningScene(text, "octo.yaml", resolver),
                     "octo.yaml: world.octomap.octomap.data: expected the hex of a zlib",
                     "no zlib header");
}

TEST(AllowedCollisionMatrix, DefaultsAndPairs) {
  mbm::AllowedCollisionMatrix acm;
  EXPECT_TRUE(acm.empty());
  EXPECT_EQ(acm.allowed("a", "b"), std::nullopt);
  acm.names = {"a", "b"};
  acm.entries = {{false, true}, {true, false}};
  EXPECT_FALSE(acm.empty());
  EXPECT_EQ(acm.allowed("a", "b"), true);
  EXPECT_EQ(acm.allowed("a", "c"), std::nullopt);
  acm.default_names = {"c", "a"};
  acm.default_values = {false, true};
  EXPECT_EQ(acm.allowed("a", "c"), true);   // a's default allows
  EXPECT_EQ(acm.allowed("c", "d"), false);  // only c's default speaks
  EXPECT_EQ(acm.allowed("a", "b"), true);   // the pair entry wins
  acm.entries = {{false, false}, {false, false}};
  EXPECT_EQ(acm.allowed("b", "a"), false);  // even over a's default
}

// Files hold quaternions, a Pose holds a rotation matrix: reading a file, writing it and
// reading again must still give the same bits, for any quaternion a file may hold.
TEST(SceneYaml, RandomRotationsRoundTripExactly) {
  const mbm::ResourceResolver resolver;
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(-3, 3);
  std::string text = "world:\n  collision_objects:\n";
  const int objects = 400;
  char buf[512];
  std::vector<mbm::Mat3> plain;  // the rotation without the ulp adjustment
  for (int i = 0; i < objects; ++i) {
    double q[4] = {gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
    if (i % 4 == 0) q[0] = q[1] = 0;  // rotations about z, as in most of the original's files
    plain.push_back(mbm::quatFromXYZW(q[0], q[1], q[2], q[3]).toRotationMatrix());
    std::snprintf(buf, sizeof buf,
                  "    - id: o%d\n      primitives: [{type: sphere, dimensions: [0.1]}]\n"
                  "      primitive_poses: [{position: [%.17g, %.17g, %.17g], "
                  "orientation: [%.17g, %.17g, %.17g, %.17g]}]\n",
                  i, uniform(rng), uniform(rng), uniform(rng), q[0], q[1], q[2], q[3]);
    text += buf;
  }
  const auto first = mbm::parsePlanningScene(text, "random.yaml", resolver);
  ASSERT_EQ(first.objects.size(), static_cast<std::size_t>(objects));
  for (int i = 0; i < objects; ++i)
    EXPECT_LT((first.objects[i].shape_poses[0].linear() - plain[i]).cwiseAbs().maxCoeff(), 2e-15)
        << first.objects[i].id;
  expectSame(first, roundTrip(first, "random.yaml", resolver));
}

// object_colors (moveit_msgs/ObjectColor) are read for drawing and written back unchanged.
TEST(SceneYaml, ObjectColorsRoundTrip) {
  const std::string text = R"(world:
  collision_objects:
    - id: shelf
      primitives: [{type: box, dimensions: [0.5, 0.5, 0.1]}]
      primitive_poses: [{position: [1, 0, 0.5], orientation: [0, 0, 0, 1]}]
object_colors:
  - {id: shelf, color: {r: 0.25, g: 0.5, b: 0.75, a: 1}}
  - {id: other, color: {r: 1, g: 0, b: 0}}
)";
  const mbm::ResourceResolver none;
  const mbm::PlanningScene s = mbm::parsePlanningScene(text, "colours.yaml", none);
  ASSERT_EQ(s.object_colors.size(), 2u);
  ASSERT_NE(s.findColor("shelf"), nullptr);
  EXPECT_EQ(s.findColor("shelf")->rgba, (std::array<double, 4>{0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(s.findColor("other")->rgba[3], 1.0) << "alpha defaults to 1";
  EXPECT_EQ(s.findColor("absent"), nullptr);
  const std::string yaml = mbm::planningSceneToYaml(s);
  const mbm::PlanningScene again = mbm::parsePlanningScene(yaml, "again.yaml", none);
  EXPECT_EQ(mbm::planningSceneToYaml(again), yaml);
  EXPECT_EQ(again.findColor("shelf")->rgba, s.findColor("shelf")->rgba);
  // A scene without colours writes none (the original's files stay as they were).
  EXPECT_EQ(mbm::planningSceneToYaml(mbm::PlanningScene{}).find("object_colors"), std::string::npos);
  EXPECT_INPUT_ERROR(mbm::parsePlanningScene("object_colors: [{id: a, color: {r: 2}}]", "bad.yaml", none), "bad.yaml",
                     "object_colors[0].color.r", "[0, 1]");
}
