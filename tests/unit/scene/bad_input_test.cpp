// Every rejected scene or request input, with the message it gives (file name + field path).
#include "fixture.h"

#include <mbm/paths.h>
#include <mbm/request.h>
#include <mbm/scene.h>

namespace {

const mbm::ResourceResolver& noPackages() {
  static const mbm::ResourceResolver r;
  return r;
}

mbm::PlanningScene scene(const std::string& text, const std::string& name = "scene0003.yaml") {
  return mbm::parsePlanningScene(text, name, noPackages());
}

mbm::MotionPlanRequest request(const std::string& text,
                               const std::string& name = "request0001.yaml") {
  return mbm::parseMotionPlanRequest(text, name, noPackages());
}

// A scene whose third object (index 2) has the given primitive.
std::string thirdObjectWith(const std::string& primitive) {
  auto sphere = [](const char* id) {
    return std::string("\n    - id: ") + id +
           "\n      primitives: [{type: sphere, dimensions: [0.1]}]"
           "\n      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]";
  };
  return "world:\n  collision_objects:" + sphere("ok0") + sphere("ok1") +
         "\n    - id: bad\n      primitives: [" + primitive +
         "]\n      primitive_poses: [{position: [0, 0, 0]}]\n";
}

}  // namespace

TEST(SceneBadInput, MalformedYamlNamesFileAndLine) {
  EXPECT_INPUT_ERROR(scene("name: a\nworld:\n  collision_objects: [\n    {id: x,\n"),
                     "scene0003.yaml:", "malformed YAML");
  EXPECT_INPUT_ERROR(scene("name: a\nrobot_state: {joint_state: x\n  foo: ]\n"),
                     "scene0003.yaml:3:", "malformed YAML");
  EXPECT_INPUT_ERROR(request("group_name: arm\n  bad indent: [\n"), "request0001.yaml:2:",
                     "malformed YAML");
}

TEST(SceneBadInput, NotAMap) {
  EXPECT_INPUT_ERROR(scene("- 1\n- 2\n"), "scene0003.yaml: expected a planning scene (a map), got a list of 2");
  EXPECT_INPUT_ERROR(scene(""), "scene0003.yaml: expected a planning scene (a map), got nothing");
  EXPECT_INPUT_ERROR(scene("world: 3\n"), "scene0003.yaml: world: expected a map");
}

TEST(SceneBadInput, BoxWithTwoDimensions) {
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: box, dimensions: [0.1, 0.2]}")),
                     "scene0003.yaml: world.collision_objects[2].primitives[0].dimensions: box "
                     "needs 3 numbers, got 2");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: sphere, dimensions: [0.1, 0.2]}")),
                     "world.collision_objects[2].primitives[0].dimensions: sphere needs 1 number, "
                     "got 2");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: cone, dimensions: [0.1]}")),
                     "dimensions: cone needs 2 numbers, got 1");
}

TEST(SceneBadInput, NegativeOrZeroDimensions) {
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: cylinder, dimensions: [0.14, -0.03]}")),
                     "scene0003.yaml: world.collision_objects[2].primitives[0].dimensions[1]: "
                     "cylinder radius must be positive, got -0.03");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: box, dimensions: [0.1, 0, 0.1]}")),
                     "primitives[0].dimensions[1]: box y size must be positive, got 0");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: sphere, dimensions: [.nan]}")),
                     "sphere radius must be positive, got .nan");
}

TEST(SceneBadInput, PrimitiveTypeAndMissingFields) {
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: torus, dimensions: [1, 2]}")),
                     "world.collision_objects[2].primitives[0].type: expected box, sphere, "
                     "cylinder or cone, got 'torus'");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: box}")),
                     "world.collision_objects[2].primitives[0].dimensions: missing");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: box, dimensions: 3}")),
                     "primitives[0].dimensions: expected a list of numbers, got '3'");
  EXPECT_INPUT_ERROR(scene(thirdObjectWith("{type: box, dimensions: [1, x, 1]}")),
                     "primitives[0].dimensions[1]: expected a number, got 'x'");
}

TEST(SceneBadInput, PoseCountMustMatchShapeCount) {
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - id: two
      primitives: [{type: sphere, dimensions: [0.1]}, {type: sphere, dimensions: [0.2]}]
      primitive_poses: [{position: [0, 0, 0]}]
)"),
                     "scene0003.yaml: world.collision_objects[0].primitive_poses: expected 2 "
                     "poses (one per entry of primitives), got 1");
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - id: nopose
      primitives: [{type: sphere, dimensions: [0.1]}]
)"),
                     "world.collision_objects[0].primitive_poses: missing (expected 1 pose");
}

TEST(SceneBadInput, WrongTypes) {
  EXPECT_INPUT_ERROR(scene("robot_state:\n  joint_state:\n    name: [a]\n    position: [zero]\n"),
                     "scene0003.yaml: robot_state.joint_state.position[0]: expected a number, "
                     "got 'zero'");
  EXPECT_INPUT_ERROR(scene("robot_state: idle\n"),
                     "scene0003.yaml: robot_state: expected a robot state (a map), got 'idle'");
  EXPECT_INPUT_ERROR(scene("is_diff: maybe\n"), "scene0003.yaml: is_diff: expected true or false, got 'maybe'");
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - id: q
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 1]}]
)"),
                     "world.collision_objects[0].primitive_poses[0].orientation: expected 4 "
                     "numbers, got 3");
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - id: q
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: {x: 1, y: 2}}]
)"),
                     "world.collision_objects[0].primitive_poses[0].position.z: missing");
}

TEST(SceneBadInput, MismatchedJointNamesAndPositions) {
  EXPECT_INPUT_ERROR(
      scene("robot_state:\n  joint_state:\n    name: [a, b, c]\n    position: [0, 1]\n"),
      "scene0003.yaml: robot_state.joint_state.position: expected 3 numbers (one per "
      "joint_state.name), got 2");
  EXPECT_INPUT_ERROR(scene("robot_state:\n  joint_state:\n    name: [a]\n"),
                     "robot_state.joint_state.position: expected 1 number (one per "
                     "joint_state.name), got 0");
  EXPECT_INPUT_ERROR(scene("robot_state:\n  multi_dof_joint_state:\n    joint_names: [v]\n"
                           "    transforms: []\n"),
                     "robot_state.multi_dof_joint_state.transforms: expected 1 transform (one "
                     "per joint_names), got 0");
  EXPECT_INPUT_ERROR(
      request("group_name: g\nstart_state:\n  joint_state:\n    name: [a]\n    position: [1, 2]\n"),
      "request0001.yaml: start_state.joint_state.position: expected 1 number");
}

TEST(SceneBadInput, NonSquareAcm) {
  EXPECT_INPUT_ERROR(scene(R"(
allowed_collision_matrix:
  entry_names: [a, b, c]
  entry_values:
    - [false, true, true]
    - [true, false, true]
)"),
                     "scene0003.yaml: allowed_collision_matrix.entry_values: expected a square "
                     "matrix of 3 rows (one per entry_names), got 2 rows");
  EXPECT_INPUT_ERROR(scene(R"(
allowed_collision_matrix:
  entry_names: [a, b]
  entry_values:
    - [false, true]
    - [true]
)"),
                     "scene0003.yaml: allowed_collision_matrix.entry_values[1]: expected 2 values "
                     "(one per entry_names), got 1");
  EXPECT_INPUT_ERROR(scene(R"(
allowed_collision_matrix:
  entry_names: [a]
  entry_values: [[perhaps]]
)"),
                     "allowed_collision_matrix.entry_values[0][0]: expected true or false, got "
                     "'perhaps'");
  EXPECT_INPUT_ERROR(scene(R"(
allowed_collision_matrix:
  default_entry_names: [a, b]
  default_entry_values: [true]
)"),
                     "allowed_collision_matrix.default_entry_values: expected 2 values (one per "
                     "default_entry_names), got 1");
}

TEST(SceneBadInput, MissingMeshFile) {
  const auto file = mbm::test::dataDir() / "scene/missing_mesh.yaml";
  EXPECT_INPUT_ERROR(mbm::loadPlanningScene(file, noPackages()), "missing_mesh.yaml",
                     "world.collision_objects[0].meshes[0].resource: mesh file "
                     "'meshes/does_not_exist.stl' not found",
                     "does_not_exist.stl");
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - id: pkg
      meshes: [{resource: "package://nowhere/mesh.stl"}]
      mesh_poses: [{}]
)"),
                     "scene0003.yaml: world.collision_objects[0].meshes[0].resource: mesh file "
                     "'package://nowhere/mesh.stl' not found");
}

TEST(SceneBadInput, BadMeshes) {
  const std::string head = "world:\n  collision_objects:\n    - id: m\n      mesh_poses: [{}]\n";
  EXPECT_INPUT_ERROR(scene(head + "      meshes: [{vertices: [[0, 0, 0]], triangles: [[0, 0, 1]]}]\n"),
                     "world.collision_objects[0].meshes[0].triangles[0][2]: vertex index 1 out of "
                     "range (the mesh has 1 vertex)");
  EXPECT_INPUT_ERROR(scene(head + "      meshes: [{vertices: [[0, 0, 0]], triangles: []}]\n"),
                     "world.collision_objects[0].meshes[0].triangles: a mesh needs at least one "
                     "triangle");
  EXPECT_INPUT_ERROR(scene(head + "      meshes: [{vertices: [[0, 0, 0]], triangles: [[0, 0]]}]\n"),
                     "meshes[0].triangles[0]: expected 3 vertex indices, got 2");
  EXPECT_INPUT_ERROR(scene(head + "      meshes: [{}]\n"),
                     "world.collision_objects[0].meshes[0].vertices: missing");
  EXPECT_INPUT_ERROR(
      scene(head + "      meshes: [{resource: x.stl, dimensions: [1, -1, 1]}]\n"),
      "world.collision_objects[0].meshes[0].dimensions[1]: mesh scale must be positive, got -1");
  EXPECT_INPUT_ERROR(scene("world:\n  collision_objects:\n    - id: p\n      planes: [{coef: [0, 0, "
                           "0, 1]}]\n      plane_poses: [{}]\n"),
                     "world.collision_objects[0].planes[0].coef: the plane normal (a, b, c) must "
                     "not be zero");
}

TEST(SceneBadInput, MissingOrDuplicateObjectId) {
  EXPECT_INPUT_ERROR(scene(R"(
world:
  collision_objects:
    - primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{}]
)"),
                     "scene0003.yaml: world.collision_objects[0].id: missing (expected a string)");
  EXPECT_INPUT_ERROR(scene("world:\n  collision_objects:\n    - id: \"\"\n"),
                     "world.collision_objects[0].id: must not be empty");
  EXPECT_INPUT_ERROR(scene("world:\n  collision_objects:\n    - id: a\n    - id: a\n"),
                     "world.collision_objects[1].id: object 'a' appears twice");
  EXPECT_INPUT_ERROR(
      scene("robot_state:\n  attached_collision_objects:\n    - link_name: hand\n      object: "
            "{primitives: []}\n"),
      "robot_state.attached_collision_objects[0].object.id: missing");
}

TEST(RequestBadInput, WrongTypeInAJointConstraint) {
  EXPECT_INPUT_ERROR(request(R"(
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - {joint_name: j1, position: 0}
      - {joint_name: j2, position: 0}
      - {joint_name: j3, position: 0}
      - {joint_name: j4, position: abc}
)"),
                     "request0001.yaml: goal_constraints[0].joint_constraints[3].position: "
                     "expected a number, got 'abc'");
  EXPECT_INPUT_ERROR(request("group_name: g\ngoal_constraints:\n  - joint_constraints:\n      - "
                             "{position: 1}\n"),
                     "request0001.yaml: goal_constraints[0].joint_constraints[0].joint_name: "
                     "missing");
  EXPECT_INPUT_ERROR(request("group_name: g\ngoal_constraints:\n  - joint_constraints:\n      - "
                             "{joint_name: j}\n"),
                     "goal_constraints[0].joint_constraints[0].position: missing");
  EXPECT_INPUT_ERROR(request("group_name: g\nnum_planning_attempts: 1.5\n"),
                     "request0001.yaml: num_planning_attempts: expected an integer, got '1.5'");
  EXPECT_INPUT_ERROR(request("group_name: g\nallowed_planning_time: -1\n"),
                     "allowed_planning_time: expected a time of at least 0 seconds, got '-1'");
}

TEST(RequestBadInput, MissingGroupName) {
  EXPECT_INPUT_ERROR(request("planner_id: RRTConnect\n"),
                     "request0001.yaml: group_name: missing (expected a planning group name)");
  EXPECT_INPUT_ERROR(request("group_name: \"\"\n"), "request0001.yaml: group_name: must not be empty");
}

TEST(RequestBadInput, ConstraintFields) {
  EXPECT_INPUT_ERROR(request(R"(
group_name: g
goal_constraints:
  - orientation_constraints:
      - {link_name: hand, orientation: [0, 0, 0, 1], parameterization: 2}
)"),
                     "goal_constraints[0].orientation_constraints[0].parameterization: expected 0 "
                     "(XYZ Euler angles) or 1 (rotation vector), got '2'");
  EXPECT_INPUT_ERROR(request(R"(
group_name: g
goal_constraints:
  - position_constraints:
      - link_name: hand
        target_point_offset: [0, 0]
)"),
                     "goal_constraints[0].position_constraints[0].target_point_offset: expected 3 "
                     "numbers, got 2");
  EXPECT_INPUT_ERROR(request(R"(
group_name: g
path_constraints:
  position_constraints:
    - link_name: hand
      constraint_region:
        primitives: [{type: box, dimensions: [1, 1]}]
        primitive_poses: [{}]
)"),
                     "path_constraints.position_constraints[0].constraint_region.primitives[0]."
                     "dimensions: box needs 3 numbers, got 2");
}
