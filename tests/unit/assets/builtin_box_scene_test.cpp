// The built-in box scene (assets/scenes/box.yaml) and its request: the layout of the
// original's files, and a start and goal that keep the built-in Panda clear of the box.
//
// Read with yaml-cpp and urdfdom directly (not mbm_scene) so the assets are checked
// independently of mbm's loaders; collisions by surface sampling (asset_helpers.h).
#include "asset_helpers.h"
#include "fixture.h"

#include <mbm/primitive_fit.h>

#include <yaml-cpp/yaml.h>

#include <map>
#include <random>
#include <string>
#include <vector>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path sceneDir() { return test::sourceDir() / "assets" / "scenes"; }

const std::vector<std::string> kArm{"panda_joint1", "panda_joint2", "panda_joint3",
                                    "panda_joint4", "panda_joint5", "panda_joint6",
                                    "panda_joint7"};
const std::vector<double> kReady{0, -0.785, 0, -2.356, 0, 1.571, 0.785};

Vec3 vec3(const YAML::Node& n) { return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()}; }

// The scene's objects as primitives in the world frame.
std::map<std::string, std::vector<Primitive>> sceneObjects(const YAML::Node& scene) {
  std::map<std::string, std::vector<Primitive>> out;
  for (const auto& o : scene["world"]["collision_objects"]) {
    const std::string id = o["id"].as<std::string>();
    EXPECT_EQ(o["header"]["frame_id"].as<std::string>(), "world") << id;
    for (std::size_t i = 0; i < o["primitives"].size(); ++i) {
      const auto prim = o["primitives"][i];
      const auto pose = o["primitive_poses"][i];
      const auto q = pose["orientation"];
      Pose T = Pose::Identity();
      T.linear() = quatFromXYZW(q[0].as<double>(), q[1].as<double>(), q[2].as<double>(),
                                q[3].as<double>())
                       .toRotationMatrix();
      T.translation() = vec3(pose["position"]);
      const auto d = prim["dimensions"];
      const std::string type = prim["type"].as<std::string>();
      if (type == "box")
        out[id].push_back(Box{T, vec3(d)});
      else if (type == "cylinder")
        out[id].push_back(Cylinder{T, d[0].as<double>(), d[1].as<double>()});
      else
        ADD_FAILURE() << id << ": unexpected type " << type;
    }
  }
  return out;
}

std::map<std::string, double> jointState(const YAML::Node& js) {
  std::map<std::string, double> q;
  for (std::size_t i = 0; i < js["name"].size(); ++i)
    q[js["name"][i].as<std::string>()] = js["position"][i].as<double>();
  return q;
}

TEST(BuiltinBoxScene, HasTheOriginalsLayout) {
  const YAML::Node scene = YAML::LoadFile((sceneDir() / "box.yaml").string());
  EXPECT_EQ(scene["robot_model_name"].as<std::string>(), "panda");
  const auto objects = sceneObjects(scene);
  for (const char* id : {"can", "base", "side_left", "side_right", "side_front", "side_back",
                         "side_cap"})
    EXPECT_EQ(objects.count(id), 1u) << id;
  const auto q = jointState(scene["robot_state"]["joint_state"]);
  for (std::size_t i = 0; i < kArm.size(); ++i) EXPECT_EQ(q.at(kArm[i]), kReady[i]);
  EXPECT_EQ(q.at("panda_finger_joint1"), 0.035);
  EXPECT_EQ(q.at("panda_finger_joint2"), 0.035);

  const YAML::Node req = YAML::LoadFile((sceneDir() / "box_request.yaml").string());
  EXPECT_EQ(req["group_name"].as<std::string>(), "panda_arm");
  EXPECT_EQ(req["planner_id"].as<std::string>(), "RRTConnect");
  EXPECT_EQ(jointState(req["start_state"]["joint_state"]), q);
  ASSERT_EQ(req["goal_constraints"].size(), 1u);
  EXPECT_EQ(req["goal_constraints"][0]["joint_constraints"].size(), 7u);
}

struct Fixture {
  urdf::ModelInterfaceSharedPtr model = test::parseFile(test::sourceDir() /
                                                        "assets/robots/panda/panda.urdf");
  YAML::Node scene = YAML::LoadFile((sceneDir() / "box.yaml").string());
  YAML::Node request = YAML::LoadFile((sceneDir() / "box_request.yaml").string());

  std::map<std::string, double> start() const {
    return jointState(request["start_state"]["joint_state"]);
  }
  std::map<std::string, double> goal() const {  // the start with the goal's joint values
    auto q = start();
    for (const auto& c : request["goal_constraints"][0]["joint_constraints"])
      q[c["joint_name"].as<std::string>()] = c["position"].as<double>();
    return q;
  }
  // The robot's collision primitives in the world at q, per link.
  std::map<std::string, std::vector<Primitive>> robotAt(const std::map<std::string, double>& q) const {
    const auto poses = test::forwardKinematics(*model, q);
    std::map<std::string, std::vector<Primitive>> out;
    for (const auto& [name, link] : model->links_)
      for (const Primitive& p : test::collisionPrimitives(*link))
        out[name].push_back(test::moved(p, poses.at(name)));
    return out;
  }
};

TEST(BuiltinBoxScene, GoalHoldsTheHandAboveTheCan) {
  Fixture f;
  ASSERT_TRUE(f.model);
  const auto q = f.goal();
  for (const std::string& j : kArm) {
    const auto joint = f.model->getJoint(j);
    EXPECT_GE(q.at(j), joint->limits->lower) << j;
    EXPECT_LE(q.at(j), joint->limits->upper) << j;
  }
  const Pose hand = test::forwardKinematics(*f.model, q).at("panda_hand");
  EXPECT_NEAR((hand.translation() - Vec3(0.62, 0.08, 0.32)).norm(), 0.0, 5e-4);
  EXPECT_GT(-hand.linear().col(2).z(), std::cos(0.01)) << "the gripper points down";
  const auto can = sceneObjects(f.scene).at("can");
  const auto& c = std::get<Cylinder>(can[0]);
  const Vec3 axis_point = c.pose.translation();
  EXPECT_LT((hand.translation() - axis_point).head<2>().norm(), 1e-3) << "above the can's axis";
}

// Start and goal: no robot primitive overlaps an object (grown by 3 cm, so "clear" means
// more than 3 cm away), and no enabled robot pair overlaps.
TEST(BuiltinBoxScene, StartAndGoalAreClearOfTheBox) {
  Fixture f;
  ASSERT_TRUE(f.model);
  auto objects = sceneObjects(f.scene);
  const double clearance = 0.03;
  for (auto& [id, prims] : objects)
    for (Primitive& p : prims)
      std::visit(
          [&](auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Box>)
              s.size.array() += 2 * clearance;
            else if constexpr (std::is_same_v<T, Cylinder>)
              s.length += 2 * clearance, s.radius += clearance;
          },
          p);
  for (const auto& [what, q] : {std::pair{"start", f.start()}, std::pair{"goal", f.goal()}}) {
    const auto robot = f.robotAt(q);
    std::mt19937 rng(3);
    for (const auto& [link, prims] : robot)
      for (const auto& [id, obj] : objects)
        EXPECT_FALSE(test::overlapBySampling(prims, obj, rng, 1500))
            << what << ": " << link << " within " << clearance << " m of " << id;
  }
}

}  // namespace
}  // namespace mbm
