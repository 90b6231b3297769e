// The editor's document model: every built-in config opens and saves nothing, the queries and
// variation writers round-trip every file, edits with undo/redo and merging, saving only what
// changed (in place, by field for configs), Save As making a config that generates.
#include "fixture.h"

#include <mbm/editor_document.h>
#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/scene.h>
#include <mbm/scene_sampler.h>

#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>

namespace mbm {
namespace {

namespace fs = std::filesystem;

// ---- helpers --------------------------------------------------------------------------------

fs::path scratchRoot() { return fs::temp_directory_path() / ("mbm_editor_test_" + std::to_string(::getpid())); }

// A fresh folder per test.
fs::path scratch(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratchRoot(), ec);
  }
};
const auto* const g_cleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (auto p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

fs::path configsDir() { return test::sourceDir() / "configs"; }
fs::path problemsDir() { return configsDir() / "problems"; }

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& contains) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".yaml" && e.path().filename().string().find(contains) != std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Bytes and modification time of files, to show that nothing was written.
struct Snapshot {
  std::map<fs::path, std::pair<std::string, fs::file_time_type>> files;
  explicit Snapshot(const std::vector<fs::path>& paths) {
    for (const auto& p : paths) files[p] = {readBytes(p), fs::last_write_time(p)};
  }
  // Expects every file as it was; puts back any that changed (the built-in configs are the
  // project's own files).
  void expectUnchanged() const {
    for (const auto& [p, v] : files) {
      const std::string now = readBytes(p);
      EXPECT_EQ(now, v.first) << p << " was rewritten";
      EXPECT_TRUE(fs::last_write_time(p) == v.second) << p << " was touched";
      if (now != v.first) writeBytes(p, v.first);
    }
  }
};

// box_panda.yaml and the scene, queries and variation it names, copied into `dir`; the config
// names the copies by relative paths (the robot, OMPL config and sensors stay package:// URIs).
fs::path copyBoxPanda(const fs::path& dir) {
  fs::copy_file(test::sourceDir() / "assets/scenes/box.yaml", dir / "box.yaml");
  fs::copy_file(configsDir() / "scenes/box/queries.yaml", dir / "queries.yaml");
  fs::copy_file(configsDir() / "scenes/box/variation.yaml", dir / "variation.yaml");
  std::string text = readBytes(problemsDir() / "box_panda.yaml");
  text = replaceAll(text, "package://mbm/assets/scenes/box.yaml", "box.yaml");
  text = replaceAll(text, "package://mbm/configs/scenes/box/queries.yaml", "queries.yaml");
  text = replaceAll(text, "package://mbm/configs/scenes/box/variation.yaml", "variation.yaml");
  writeBytes(dir / "box_panda.yaml", text);
  return dir / "box_panda.yaml";
}

Pose poseAt(double x, double y, double z, double yaw = 0.0) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  p.linear() = rotationFromRPY(0, 0, yaw);
  return p;
}

void expectSameQueries(const std::vector<ObjectQuery>& a, const std::vector<ObjectQuery>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(what + " query " + std::to_string(i));
    EXPECT_EQ(a[i].object, b[i].object);
    EXPECT_EQ(a[i].tag, b[i].tag);
    EXPECT_TRUE(a[i].offset.matrix() == b[i].offset.matrix()) << a[i].offset.matrix() << "\n" << b[i].offset.matrix();
    EXPECT_TRUE(a[i].position_tolerance == b[i].position_tolerance);
    EXPECT_TRUE(a[i].orientation_tolerance == b[i].orientation_tolerance);
    EXPECT_EQ(a[i].attached, b[i].attached);
  }
}

void expectSameVariations(const std::vector<Variation>& a, const std::vector<Variation>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(what + " variation " + std::to_string(i));
    EXPECT_EQ(a[i].names, b[i].names);
    EXPECT_TRUE(a[i].position == b[i].position);
    EXPECT_TRUE(a[i].orientation == b[i].orientation);
    EXPECT_EQ(a[i].type, b[i].type);
  }
}

EditorDocument openBox() { return EditorDocument::openConfig(problemsDir() / "box_panda.yaml", ResourceResolver()); }

Shape shape(Shape::Type type, std::vector<double> dimensions) {
  Shape s;
  s.type = type;
  s.dimensions = std::move(dimensions);
  return s;
}

ObjectQuery someQuery(const std::string& object, const std::string& tag) {
  ObjectQuery q;
  q.object = object;
  q.tag = tag;
  q.offset = poseAt(-0.1, 0, 0.05, 0.5);
  q.position_tolerance = Vec3(0.01, 0.02, 0.03);
  q.orientation_tolerance = Vec3(0.1, 0.1, 0.2);
  return q;
}

// ---- round trips ----------------------------------------------------------------------------

TEST(EditorRoundTrip, EveryBuiltinConfigOpensAndSavesNothing) {
  setWarningsEnabled(false);
  const auto configs = filesIn(problemsDir(), "");
  ASSERT_EQ(configs.size(), 47u);
  int urdf = 0;
  for (const fs::path& f : configs) {
    SCOPED_TRACE(f.string());
    EditorDocument doc = EditorDocument::openConfig(f, ResourceResolver());
    ASSERT_TRUE(doc.config().has_value());
    const ProblemConfig& c = *doc.config();
    EXPECT_EQ(doc.file(), f);
    EXPECT_EQ(doc.robot(), c.robot_file.string());
    EXPECT_EQ(doc.sceneIsUrdf(), c.scene_is_urdf);
    EXPECT_FALSE(doc.queries().goal.empty());
    EXPECT_EQ(doc.contents().ee_offsets.size(), c.ee_offsets.size());
    std::vector<fs::path> files{f, c.queries_file, c.variation_file};
    if (c.scene_is_urdf) {
      ++urdf;
      EXPECT_TRUE(doc.scene().objects.empty());
    } else {
      EXPECT_FALSE(doc.scene().objects.empty());
      files.push_back(c.scene_file);
    }
    EXPECT_FALSE(doc.dirty());
    EXPECT_FALSE(doc.canUndo());
    const Snapshot before(files);
    const auto revision = doc.revision();
    doc.save();
    before.expectUnchanged();
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.revision(), revision);
  }
  EXPECT_EQ(urdf, 10);  // the kitchen and the table with bars, five robots each
  setWarningsEnabled(true);
}

TEST(EditorRoundTrip, EveryQueriesFileReparsesToTheSameQueries) {
  const fs::path dir = scratch("queries");
  const auto files = filesIn(configsDir() / "scenes", "queries");
  ASSERT_GE(files.size(), 25u);
  bool saw_multi_object = false;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const QuerySet q = loadQueries(f);
    const std::string text = queriesToYaml(q);
    writeBytes(dir / f.filename(), text);
    const QuerySet again = loadQueries(dir / f.filename());
    expectSameQueries(again.start, q.start, "start");
    expectSameQueries(again.goal, q.goal, "goal");
    // The original's layout: as many queries (objects lists regrouped) as the file has.
    const YAML::Node orig = YAML::LoadFile(f.string()), written = YAML::Load(text);
    for (const char* key : {"start_queries", "goal_queries"}) {
      EXPECT_EQ(written[key].IsDefined() ? written[key].size() : 0u, orig[key].IsDefined() ? orig[key].size() : 0u)
          << key;
      for (std::size_t i = 0; orig[key].IsDefined() && i < orig[key].size(); ++i) {
        EXPECT_EQ(written[key][i]["objects"].as<std::vector<std::string>>(),
                  orig[key][i]["objects"].as<std::vector<std::string>>());
        saw_multi_object = saw_multi_object || orig[key][i]["objects"].size() > 1;
      }
    }
    EXPECT_EQ(queriesToYaml(again), text) << "writing what was read back gives the same text";
  }
  EXPECT_TRUE(saw_multi_object);
}

TEST(EditorRoundTrip, EveryVariationFileReparsesToTheSameVariations) {
  const fs::path dir = scratch("variations");
  const auto files = filesIn(configsDir() / "scenes", "variation");
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const auto v = loadVariations(f);
    const std::string text = variationsToYaml(v);
    writeBytes(dir / f.filename(), text);
    expectSameVariations(loadVariations(dir / f.filename()), v, f.filename().string());
    EXPECT_EQ(YAML::Load(text).size(), YAML::LoadFile(f.string()).size());
  }
  writeBytes(dir / "empty.yaml", variationsToYaml({}));
  EXPECT_TRUE(loadVariations(dir / "empty.yaml").empty());
}

TEST(EditorRoundTrip, WritersUseTheOriginalsLayout) {
  const QuerySet q = loadQueries(configsDir() / "scenes/box/queries.yaml");
  EXPECT_EQ(queriesToYaml(q),
            "goal_queries:\n"
            "  - objects: [\"can\"]\n"
            "    tag: \"Front\"\n"
            "    offset:\n"
            "      position: [-0.02, 0, 0.02]\n"
            "      orientation: [0, 0, 0, 1]\n"
            "      position_tol: [0.01, 0.01, 0.01]\n"
            "      orientation_tol: [0.02, 0.02, 0.02]\n"
            "    attached: \"False\"\n"
            "  - objects: [\"can\"]\n"
            "    tag: \"FrontHigh\"\n"
            "    offset:\n"
            "      position: [-0.12, 0, 0.1]\n"
            "      orientation: [0, 0, 0, 1]\n"
            "      position_tol: [0.01, 0.01, 0.01]\n"
            "      orientation_tol: [0.02, 0.02, 0.02]\n"
            "    attached: \"False\"\n");
  EXPECT_EQ(variationsToYaml(loadVariations(configsDir() / "scenes/box/variation.yaml")),
            "- names: [\"World\"]\n"
            "  position: [0.05, 0.05, 0]\n"
            "  orientation: [0, 0, 0.3]\n"
            "  type: \"uniform\"\n"
            "- names: [\"can\"]\n"
            "  position: [0.08, 0.08, 0]\n"
            "  orientation: [0, 0, 0]\n"
            "  type: \"uniform\"\n");
  // A file's objects list comes back as one query; the same query made twice in the editor too;
  // start queries first, attached as the original writes it.
  QuerySet multi = loadQueries(configsDir() / "scenes/bookshelf/easy_queries_tall.yaml");
  ASSERT_EQ(multi.goal.size(), 3u);
  multi.start = {someQuery("a", "T"), someQuery("b", "T"), someQuery("c", "U")};
  multi.start[2].attached = true;
  const std::string text = queriesToYaml(multi);
  EXPECT_THAT(text, ::testing::HasSubstr("objects: [\"Can3\", \"Can6\", \"Can9\"]"));
  EXPECT_THAT(text, ::testing::HasSubstr("objects: [\"a\", \"b\"]"));
  EXPECT_THAT(text, ::testing::HasSubstr("attached: \"True\""));
  EXPECT_LT(text.find("start_queries:"), text.find("goal_queries:"));
  // An edited entry of a list leaves it: the list splits around it.
  multi.goal[1].tag = "Other";
  const YAML::Node split = YAML::Load(queriesToYaml(multi));
  EXPECT_EQ(split["goal_queries"].size(), 3u);
}

// ---- edits, undo, redo ----------------------------------------------------------------------

TEST(EditorEdits, MoveKeepsTheObjectsShapesTogether) {
  EditorDocument doc = openBox();
  const Pose target = poseAt(0.5, -0.1, 0.08, 0.3);
  doc.setObjectPose("can", target);
  EXPECT_TRUE(objectPose(*doc.scene().findObject("can")).matrix() == target.matrix());
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.undoLabel(), "move can");

  // An object with an object pose and several shapes (the test scene's all_primitives).
  EditorDocument full = EditorDocument::openScene("panda", test::dataDir() / "scene/full_scene.yaml", ResourceResolver());
  const CollisionObject before = *full.scene().findObject("all_primitives");
  full.setObjectPose("all_primitives", target);
  const CollisionObject& after = *full.scene().findObject("all_primitives");
  EXPECT_TRUE(objectPose(after).isApprox(target, 1e-12));
  ASSERT_EQ(after.shape_poses.size(), before.shape_poses.size());
  for (std::size_t i = 0; i < after.shape_poses.size(); ++i)
    EXPECT_TRUE(after.shape_poses[i].matrix() == before.shape_poses[i].matrix()) << "shape " << i << " moved";
  // World-pose shapes (object pose identity) move together: relative poses kept.
  EditorDocument doc2 = openBox();
  doc2.addObject(shape(Shape::Type::Sphere, {0.05}), poseAt(0.2, 0.2, 0.2), "ball");
  doc2.setShapeDimensions("ball", 0, {0.06});
  EXPECT_EQ(doc2.scene().findObject("ball")->shapes[0].dimensions, std::vector<double>{0.06});
}

TEST(EditorEdits, UndoRedoAndRevisions) {
  EditorDocument doc = openBox();
  const EditorContents original = doc.contents();
  std::uint64_t rev = doc.revision();
  auto bumped = [&] {
    const bool up = doc.revision() > rev;
    rev = doc.revision();
    return up;
  };
  doc.setObjectPose("can", poseAt(0.6, 0, 0.08));
  EXPECT_TRUE(bumped());
  const std::string id = doc.addObject(shape(Shape::Type::Box, {0.1, 0.2, 0.3}), poseAt(0.3, 0.3, 0.1), "box");
  EXPECT_EQ(id, "box");
  EXPECT_EQ(doc.scene().findObject("box")->frame_id, "world");  // the scene's objects' frame
  EXPECT_EQ(doc.addObject(shape(Shape::Type::Box, {0.1, 0.2, 0.3}), poseAt(0.3, 0.3, 0.1), "box"), "box_1");
  EXPECT_TRUE(bumped());
  EXPECT_EQ(doc.undoLabel(), "add box_1");
  EXPECT_TRUE(doc.canUndo());
  EXPECT_FALSE(doc.canRedo());

  doc.undo();
  EXPECT_TRUE(bumped());
  EXPECT_EQ(doc.scene().findObject("box_1"), nullptr);
  EXPECT_EQ(doc.redoLabel(), "add box_1");
  doc.redo();
  EXPECT_TRUE(bumped());
  EXPECT_NE(doc.scene().findObject("box_1"), nullptr);
  doc.undo();
  doc.undo();
  doc.undo();
  EXPECT_TRUE(doc.contents() == original);
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(doc.canUndo());
  EXPECT_EQ(doc.undoLabel(), "");
  doc.undo();  // nothing to undo: nothing happens
  EXPECT_TRUE(doc.contents() == original);
  EXPECT_TRUE(doc.canRedo());
  // A new edit clears what could be redone.
  doc.setBaseOffset(poseAt(0, 0, 0.1));
  EXPECT_FALSE(doc.canRedo());
  EXPECT_EQ(doc.redoLabel(), "");
  EXPECT_EQ(doc.undoLabel(), "move base offset");
  EXPECT_TRUE(doc.dirty());
}

TEST(EditorEdits, MergeKeysMakeOneStepPerDrag) {
  EditorDocument doc = openBox();
  const EditorContents original = doc.contents();
  doc.setObjectPose("can", poseAt(0.61, 0.08, 0.08), "drag can");
  doc.setObjectPose("can", poseAt(0.62, 0.08, 0.08), "drag can");
  doc.setObjectPose("can", poseAt(0.63, 0.08, 0.08), "drag can");
  doc.undo();
  EXPECT_TRUE(doc.contents() == original) << "three frames of one drag: one step";
  EXPECT_FALSE(doc.canUndo());
  doc.redo();
  EXPECT_TRUE(objectPose(*doc.scene().findObject("can")).matrix() == poseAt(0.63, 0.08, 0.08).matrix());

  // Released and grabbed again: two steps.
  doc.endMerge();
  doc.setObjectPose("can", poseAt(0.7, 0.08, 0.08), "drag can");
  doc.undo();
  EXPECT_TRUE(objectPose(*doc.scene().findObject("can")).matrix() == poseAt(0.63, 0.08, 0.08).matrix());
  doc.undo();
  EXPECT_TRUE(doc.contents() == original);

  // Another key, or none, starts a new step.
  EditorDocument d2 = openBox();
  d2.setObjectPose("can", poseAt(0.61, 0.08, 0.08), "drag can");
  d2.setObjectPose("base", poseAt(0.6, 0, 0.02), "drag base");
  d2.setObjectPose("base", poseAt(0.6, 0, 0.03), "drag base");
  d2.setObjectPose("can", poseAt(0.62, 0.08, 0.08), "drag can");
  int steps = 0;
  while (d2.canUndo()) d2.undo(), ++steps;
  EXPECT_EQ(steps, 3);

  // A drag that ends where it began leaves no step.
  EditorDocument d3 = openBox();
  const Pose start = objectPose(*d3.scene().findObject("can"));
  d3.setObjectPose("can", poseAt(0.5, 0, 0.08), "drag can");
  d3.setObjectPose("can", start, "drag can");
  EXPECT_FALSE(d3.canUndo());
  EXPECT_FALSE(d3.dirty());
  // A slider of a query merges the same way.
  ObjectQuery q = d3.queries().goal[0];
  q.position_tolerance.x() = 0.02;
  d3.setQuery(true, 0, q, "tol");
  q.position_tolerance.x() = 0.03;
  d3.setQuery(true, 0, q, "tol");
  d3.undo();
  EXPECT_FALSE(d3.canUndo());
  EXPECT_FALSE(d3.dirty());
}

TEST(EditorEdits, NoOpEditsAddNoStep) {
  EditorDocument doc = openBox();
  const auto rev = doc.revision();
  doc.setObjectPose("can", objectPose(*doc.scene().findObject("can")));
  doc.setShapeDimensions("can", 0, doc.scene().findObject("can")->shapes[0].dimensions);
  doc.renameObject("can", "can");
  doc.setQuery(true, 1, doc.queries().goal[1]);
  doc.setVariation(0, doc.variations()[0]);
  doc.setBaseOffset(doc.contents().base_offset);
  doc.setEeOffset(0, doc.contents().ee_offsets[0]);
  doc.setRobotJoints({"panda_joint1"}, {*doc.scene().robot_state.position("panda_joint1")});
  doc.setRobotJoints({}, {});
  EXPECT_FALSE(doc.canUndo());
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.revision(), rev);
}

TEST(EditorEdits, BadIdsAndValuesThrowAndChangeNothing) {
  EditorDocument doc = openBox();
  doc.setObjectPose("can", poseAt(0.6, 0, 0.08));  // something to undo, so that the stack is seen unchanged
  const EditorContents before = doc.contents();
  const auto rev = doc.revision();
  EXPECT_INPUT_ERROR(doc.setObjectPose("nope", Pose::Identity()), "box.yaml", "no object 'nope'");
  EXPECT_INPUT_ERROR(doc.deleteObject("nope"), "no object 'nope'");
  EXPECT_INPUT_ERROR(doc.duplicateObject("nope"), "no object 'nope'");
  EXPECT_INPUT_ERROR(doc.renameObject("nope", "x"), "no object 'nope'");
  EXPECT_INPUT_ERROR(doc.renameObject("can", "base"), "'base' is taken");
  EXPECT_INPUT_ERROR(doc.renameObject("can", ""), "must not be empty");
  EXPECT_INPUT_ERROR(doc.renameObject("can", "World"), "World");
  EXPECT_INPUT_ERROR(doc.setShapeDimensions("can", 1, {0.1, 0.1}), "no shape 1");
  EXPECT_INPUT_ERROR(doc.setShapeDimensions("can", 0, {0.1}), "cylinder needs 2 numbers, got 1");
  EXPECT_INPUT_ERROR(doc.setShapeDimensions("can", 0, {0.1, -1}), "must be positive");
  Pose bad = Pose::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_INPUT_ERROR(doc.setObjectPose("can", bad), "finite");
  EXPECT_INPUT_ERROR(doc.addObject(shape(Shape::Type::Box, {0.1}), Pose::Identity(), "b"), "box needs 3 numbers");
  EXPECT_INPUT_ERROR(doc.addObject(shape(Shape::Type::Mesh, {}), Pose::Identity(), "m"), "mesh");
  EXPECT_INPUT_ERROR(doc.setQuery(true, 2, doc.queries().goal[0]), "queries.yaml", "goal_queries", "no query 2");
  EXPECT_INPUT_ERROR(doc.setQuery(false, 0, doc.queries().goal[0]), "start_queries", "no query 0");
  EXPECT_INPUT_ERROR(doc.deleteQuery(true, 5), "no query 5");
  ObjectQuery q = doc.queries().goal[0];
  q.orientation_tolerance.y() = -1;
  EXPECT_INPUT_ERROR(doc.addQuery(true, q), "orientation_tol", "tolerances >= 0");
  q = doc.queries().goal[0];
  q.object = "";
  EXPECT_INPUT_ERROR(doc.setQuery(true, 0, q), "needs an object");
  EXPECT_INPUT_ERROR(doc.setVariation(2, doc.variations()[0]), "variation.yaml", "no variation 2");
  EXPECT_INPUT_ERROR(doc.deleteVariation(7), "no variation 7");
  Variation v;
  v.names = {"World", "can"};
  EXPECT_INPUT_ERROR(doc.addVariation(v), "cannot be listed with object ids");
  v.names = {};
  EXPECT_INPUT_ERROR(doc.addVariation(v), "at least one");
  v.names = {"can"};
  v.position.x() = -0.1;
  EXPECT_INPUT_ERROR(doc.setVariation(0, v), "position", ">= 0");
  EXPECT_INPUT_ERROR(doc.setEeOffset(1, {}), "ee_offset", "no end-effector offset 1");
  EXPECT_INPUT_ERROR(doc.setEeOffset(0, {Pose::Identity(), "panda_hand"}), "names no ee_tip");
  EXPECT_INPUT_ERROR(doc.setRobotJoints({"a", "b"}, {1.0}), "2 joint names but 1 values");
  EXPECT_INPUT_ERROR(doc.setRobotJoints({"a"}, {std::nan("")}), "finite");
  EXPECT_TRUE(doc.contents() == before);
  EXPECT_EQ(doc.revision(), rev);
  EXPECT_EQ(doc.undoLabel(), "move can");
  doc.undo();
  EXPECT_FALSE(doc.canUndo());
}

TEST(EditorEdits, RenameUpdatesEveryReference) {
  // The test scene has colours and collision matrix entries; the box config queries and
  // variations: rename in both.
  EditorDocument doc = openBox();
  doc.renameObject("can", "jar");
  EXPECT_EQ(doc.scene().findObject("can"), nullptr);
  EXPECT_NE(doc.scene().findObject("jar"), nullptr);
  for (const auto& q : doc.queries().goal) EXPECT_EQ(q.object, "jar");
  EXPECT_EQ(doc.variations()[1].names, std::vector<std::string>{"jar"});
  EXPECT_EQ(doc.variations()[0].names, std::vector<std::string>{"World"});
  EXPECT_EQ(doc.undoLabel(), "rename can to jar");
  doc.undo();
  EXPECT_FALSE(doc.dirty());

  EditorDocument full = EditorDocument::openScene("panda", test::dataDir() / "scene/full_scene.yaml", ResourceResolver());
  // held_can is attached to the hand: its id is taken too.
  EXPECT_INPUT_ERROR(full.renameObject("floor", "held_can"), "taken");
  full.duplicateObject("floor");
  full.renameObject("floor", "ground");
  EXPECT_NE(full.scene().findObject("ground"), nullptr);
  EXPECT_NE(full.scene().findObject("floor_1"), nullptr);
}

TEST(EditorEdits, DeleteAndDuplicate) {
  EditorDocument doc = openBox();
  const CollisionObject can = *doc.scene().findObject("can");
  const std::string copy = doc.duplicateObject("can");
  EXPECT_EQ(copy, "can_1");
  EXPECT_EQ(doc.duplicateObject("can_1"), "can_2");
  const CollisionObject& c1 = *doc.scene().findObject("can_1");
  EXPECT_TRUE(objectPose(c1).translation().isApprox(objectPose(can).translation() + Vec3(0.1, 0, 0)));
  EXPECT_TRUE(objectPose(c1).linear() == objectPose(can).linear());
  EXPECT_EQ(doc.scene().objects[1].id, "can_1") << "the copy follows its original";
  EXPECT_EQ(doc.undoLabel(), "duplicate can_1");

  doc.deleteObject("can");
  EXPECT_EQ(doc.scene().findObject("can"), nullptr);
  ASSERT_EQ(doc.variations().size(), 1u) << "the can's variation went with it";
  EXPECT_TRUE(doc.variations()[0].isWorld());
  EXPECT_EQ(doc.queries().goal.size(), 2u) << "queries stay (the caller warns)";
  EXPECT_EQ(doc.queries().goal[0].object, "can");
  doc.undo();
  EXPECT_EQ(doc.variations().size(), 2u);
  EXPECT_NE(doc.scene().findObject("can"), nullptr);

  // A variation listing several objects keeps the others.
  Variation v;
  v.names = {"base", "can"};
  v.position = Vec3(0.01, 0.01, 0);
  doc.addVariation(v);
  doc.deleteObject("can");
  ASSERT_EQ(doc.variations().size(), 2u);
  EXPECT_EQ(doc.variations()[1].names, std::vector<std::string>{"base"});

  EditorDocument full = EditorDocument::openScene("panda", test::dataDir() / "scene/full_scene.yaml", ResourceResolver());
  EXPECT_EQ(full.duplicateObject("inline_mesh"), "inline_mesh_1");
  full.deleteObject("inline_mesh_1");
  EXPECT_FALSE(full.dirty()) << "duplicate then delete: the scene as it was";
}

TEST(EditorEdits, ColoursAndCollisionMatrixFollowTheirObjects) {
  const fs::path dir = scratch("colours");
  writeBytes(dir / "box.yaml", readBytes(test::sourceDir() / "assets/scenes/box.yaml") +
                                   "object_colors:\n"
                                   "  - id: can\n"
                                   "    color: {r: 1, g: 0, b: 0, a: 1}\n"
                                   "allowed_collision_matrix:\n"
                                   "  entry_names: [can, panda_hand]\n"
                                   "  entry_values: [[false, true], [true, false]]\n"
                                   "  default_entry_names: [can]\n"
                                   "  default_entry_values: [false]\n");
  EditorDocument doc = EditorDocument::openScene("panda", dir / "box.yaml", ResourceResolver());
  ASSERT_NE(doc.scene().findColor("can"), nullptr);
  doc.duplicateObject("can");
  ASSERT_NE(doc.scene().findColor("can_1"), nullptr);
  EXPECT_EQ(doc.scene().findColor("can_1")->rgba, doc.scene().findColor("can")->rgba);
  doc.renameObject("can", "jar");
  EXPECT_EQ(doc.scene().findColor("can"), nullptr);
  ASSERT_NE(doc.scene().findColor("jar"), nullptr);
  EXPECT_EQ(doc.scene().acm.names, (std::vector<std::string>{"jar", "panda_hand"}));
  EXPECT_EQ(doc.scene().acm.default_names, std::vector<std::string>{"jar"});
  doc.deleteObject("jar");
  EXPECT_EQ(doc.scene().findColor("jar"), nullptr);
  EXPECT_NE(doc.scene().findColor("can_1"), nullptr);
  doc.save();
  const PlanningScene saved = loadPlanningScene(dir / "box.yaml", ResourceResolver());
  EXPECT_EQ(saved.object_colors.size(), 1u);
  EXPECT_EQ(saved.findObject("jar"), nullptr);
  EXPECT_NE(saved.findObject("can_1"), nullptr);
}

TEST(EditorEdits, QueryAndVariationEdits) {
  EditorDocument doc = openBox();
  doc.addQuery(false, someQuery("can", "Start"));
  ASSERT_EQ(doc.queries().start.size(), 1u);
  EXPECT_EQ(doc.undoLabel(), "add start query can_Start");
  ObjectQuery q = doc.queries().goal[1];
  q.tag = "Top";
  doc.setQuery(true, 1, q);
  EXPECT_EQ(doc.queries().goal[1].tag, "Top");
  doc.deleteQuery(true, 0);
  ASSERT_EQ(doc.queries().goal.size(), 1u);
  EXPECT_EQ(doc.queries().goal[0].tag, "Top");
  Variation v = doc.variations()[1];
  v.type = Variation::Type::Gaussian;
  doc.setVariation(1, v);
  EXPECT_EQ(doc.variations()[1].type, Variation::Type::Gaussian);
  doc.deleteVariation(0);
  EXPECT_EQ(doc.variations().size(), 1u);
  doc.setRobotJoints({"panda_joint1", "new_joint"}, {0.5, 0.25});
  EXPECT_EQ(*doc.scene().robot_state.position("panda_joint1"), 0.5);
  EXPECT_EQ(*doc.scene().robot_state.position("new_joint"), 0.25);
  int steps = 0;
  while (doc.canUndo()) doc.undo(), ++steps;
  EXPECT_EQ(steps, 6);
  EXPECT_FALSE(doc.dirty());
}

TEST(EditorEdits, UrdfScenesHaveNoEditableObjects) {
  EditorDocument doc = EditorDocument::openConfig(problemsDir() / "kitchen_panda.yaml", ResourceResolver());
  EXPECT_TRUE(doc.sceneIsUrdf());
  EXPECT_TRUE(doc.scene().objects.empty());
  EXPECT_INPUT_ERROR(doc.addObject(shape(Shape::Type::Sphere, {0.1}), Pose::Identity(), "s"), "kitchen.urdf", "URDF");
  EXPECT_INPUT_ERROR(doc.setObjectPose("cabinet", Pose::Identity()), "URDF");
  EXPECT_INPUT_ERROR(doc.deleteObject("cabinet"), "URDF");
  EXPECT_INPUT_ERROR(doc.setRobotJoints({"panda_joint1"}, {0.1}), "URDF");
  EXPECT_FALSE(doc.dirty());
  // Queries and variations still are.
  doc.addVariation(doc.variations()[0]);
  EXPECT_TRUE(doc.dirty());
}

// ---- saving ---------------------------------------------------------------------------------

TEST(EditorSave, WritesOnlyWhatChanged) {
  const fs::path dir = scratch("save");
  const fs::path config = copyBoxPanda(dir);
  const ResourceResolver r;
  EditorDocument doc = EditorDocument::openConfig(config, r);
  const std::string config_text = readBytes(config);

  // The scene only.
  const Pose target = poseAt(0.55, -0.05, 0.08, 0.7);
  doc.setObjectPose("can", target);
  ASSERT_TRUE(doc.dirty());
  {
    const Snapshot others({dir / "box_panda.yaml", dir / "queries.yaml", dir / "variation.yaml"});
    const std::string scene_before = readBytes(dir / "box.yaml");
    const auto rev = doc.revision();
    doc.save();
    others.expectUnchanged();
    EXPECT_NE(readBytes(dir / "box.yaml"), scene_before);
    EXPECT_FALSE(doc.dirty());
    EXPECT_GT(doc.revision(), rev);
    EXPECT_TRUE(doc.canUndo()) << "saving keeps the history";
  }
  EditorDocument again = EditorDocument::openConfig(config, r);
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_TRUE(objectPose(*again.scene().findObject("can")).matrix() == target.matrix());

  // Queries and variations, each in its own file.
  doc.addQuery(false, someQuery("can", "Start"));
  Variation v = doc.variations()[1];
  v.position = Vec3(0.02, 0.03, 0);
  doc.setVariation(1, v);
  {
    const Snapshot others({dir / "box_panda.yaml", dir / "box.yaml"});
    doc.save();
    others.expectUnchanged();
  }
  again = EditorDocument::openConfig(config, r);
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_EQ(again.queries().start.size(), 1u);

  // Undo back to what was saved at first: the files change back, and then nothing is dirty.
  doc.undo();
  doc.undo();
  doc.undo();
  EXPECT_TRUE(doc.dirty());
  doc.save();
  EXPECT_FALSE(doc.dirty());
  again = EditorDocument::openConfig(config, r);
  EXPECT_TRUE(again.contents() == doc.contents());

  // The base offset: only that field of the config changes; comments and URIs stay.
  const Pose base = poseAt(0.1, -0.2, 0.05, 0.25);
  doc.setBaseOffset(base);
  {
    const Snapshot others({dir / "box.yaml", dir / "queries.yaml", dir / "variation.yaml"});
    doc.save();
    others.expectUnchanged();
  }
  const std::string text = readBytes(config);
  EXPECT_NE(text, config_text);
  EXPECT_THAT(text, ::testing::HasSubstr("# The grasp frame 8 cm beyond panda_link8"));
  EXPECT_THAT(text, ::testing::HasSubstr("robot_description: package://mbm/assets/robots/panda/panda.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("  orientation: [-0.271, -0.653, -0.271, 0.653]\n")) << "ee_offset as written";
  EXPECT_THAT(text, ::testing::HasSubstr("base_offset:\n  position: [0.1, -0.2, 0.05]\n"));
  // Everything but base_offset is the text it was.
  auto without = [](const std::string& t) {
    const auto b = t.find("base_offset:"), e = t.find("# The grasp frame");
    return t.substr(0, b) + t.substr(e);
  };
  EXPECT_EQ(without(text), without(config_text));
  again = EditorDocument::openConfig(config, r);
  EXPECT_TRUE(again.contents().base_offset.matrix() == base.matrix());
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_EQ(again.config()->base_offset.matrix(), base.matrix());
  EXPECT_EQ(doc.config()->base_offset.matrix(), base.matrix());

  // The end-effector offset (a single pose, written as one).
  EeOffset ee = doc.contents().ee_offsets[0];
  ee.offset.translation().z() = -0.1;
  doc.setEeOffset(0, ee);
  doc.save();
  again = EditorDocument::openConfig(config, r);
  EXPECT_FALSE(again.config()->ee_offset_list);
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_THAT(readBytes(config), ::testing::HasSubstr("ee_offset:\n  position: [0, 0, -0.1]\n"));
}

TEST(EditorSave, EeOffsetListStaysAListAndKeepsUnchangedEntries) {
  // The config alone, copied: its files stay the project's (package:// URIs), untouched.
  const fs::path dir = scratch("ee_list");
  const fs::path config = dir / "both_arms.yaml";
  fs::copy_file(problemsDir() / "bookshelf_tall_both_arms_baxter.yaml", config);
  const ResourceResolver r;
  EditorDocument doc = EditorDocument::openConfig(config, r);
  ASSERT_EQ(doc.contents().ee_offsets.size(), 2u);
  const auto& c = *doc.config();
  const Snapshot project({c.scene_file, c.queries_file, c.variation_file});
  EeOffset right = doc.contents().ee_offsets[1];
  right.offset = poseAt(0, 0.01, -0.2, 0.1);
  doc.setEeOffset(1, right);
  EXPECT_INPUT_ERROR(doc.setEeOffset(0, {Pose::Identity(), ""}), "ee_tip");
  doc.save();
  project.expectUnchanged();
  const std::string text = readBytes(config);
  EXPECT_THAT(text, ::testing::HasSubstr("  - position: [0, 0, -0.25]\n    orientation: [0, -0.707, 0, 0.707]\n"
                                         "    ee_tip: left_gripper\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("ee_dependency: false"));
  const EditorDocument again = EditorDocument::openConfig(config, r);
  EXPECT_TRUE(again.config()->ee_offset_list);
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_EQ(again.contents().ee_offsets[1].tip, "right_gripper");
}

TEST(EditorSave, ConfigLayoutsTheLineEditCannotFollowStillSave) {
  // Flow-style offsets, a list at column 0, comments between: values written, others kept.
  const fs::path dir = scratch("layouts");
  std::string text = readBytes(problemsDir() / "bookshelf_tall_both_arms_baxter.yaml");
  const auto b = text.find("base_offset:");
  text = text.substr(0, b) +
         "base_offset: {position: [0.5, 0, -1], orientation: [0, 0, 0, 1]}  # flow\n"
         "# between\n"
         "ee_offset:\n"
         "- position: [0, 0, -0.25]\n"
         "  orientation: [0, -0.707, 0, 0.707]\n"
         "  ee_tip: left_gripper\n"
         "# inside\n"
         "- position: [0, 0, -0.25]\n"
         "  orientation: [0, -0.707, 0, 0.707]\n"
         "  ee_tip: right_gripper\n"
         "ee_dependency: false\n"
         "# the end";  // no final newline
  writeBytes(dir / "c.yaml", text);
  const ResourceResolver r;
  EditorDocument doc = EditorDocument::openConfig(dir / "c.yaml", r);
  doc.setBaseOffset(poseAt(0.4, 0, -1));
  EeOffset left = doc.contents().ee_offsets[0];
  left.offset.translation().x() = 0.01;
  doc.setEeOffset(0, left);
  doc.save();
  const std::string out = readBytes(dir / "c.yaml");
  EXPECT_THAT(out, ::testing::HasSubstr("# between\n"));
  EXPECT_THAT(out, ::testing::HasSubstr("ee_dependency: false\n# the end"));
  EXPECT_EQ(out.substr(0, b), text.substr(0, b));
  const EditorDocument again = EditorDocument::openConfig(dir / "c.yaml", r);
  EXPECT_TRUE(again.contents() == doc.contents());
  EXPECT_TRUE(again.config()->ee_offset_list);
}

TEST(EditorSave, ConfigTheLineEditCannotReadIsWrittenWhole) {
  // A quoted key: the line-wise edit does not find it, and the config is written again whole
  // (its values kept, its comments not).
  const fs::path dir = scratch("quoted");
  std::string text = readBytes(problemsDir() / "box_panda.yaml");
  text = replaceAll(text, "base_offset:", "\"base_offset\":");
  writeBytes(dir / "c.yaml", text);
  const ResourceResolver r;
  EditorDocument doc = EditorDocument::openConfig(dir / "c.yaml", r);
  doc.setBaseOffset(poseAt(0.3, 0.2, 0.1, -0.4));
  doc.save();
  const EditorDocument again = EditorDocument::openConfig(dir / "c.yaml", r);
  EXPECT_TRUE(again.contents() == doc.contents());
  const YAML::Node out = YAML::LoadFile((dir / "c.yaml").string());
  EXPECT_EQ(out.size(), YAML::Load(text).size());
  EXPECT_EQ(out["scene"].as<std::string>(), "package://mbm/assets/scenes/box.yaml");
}

// Makes `dir` unwritable, even for root: the folder moves away and a file takes its place.
struct Unwritable {
  fs::path dir, moved;
  explicit Unwritable(const fs::path& d) : dir(d), moved(d.string() + ".away") {
    fs::rename(dir, moved);
    writeBytes(dir, "not a folder");
  }
  ~Unwritable() {
    fs::remove(dir);
    fs::rename(moved, dir);
  }
};

TEST(EditorSave, UnwritableFolderIsAnInputErrorAndStaysDirty) {
  const fs::path dir = scratch("readonly") / "box";
  fs::create_directories(dir);
  const fs::path config = copyBoxPanda(dir);
  EditorDocument doc = EditorDocument::openConfig(config, ResourceResolver());
  doc.setObjectPose("can", poseAt(0.6, 0.1, 0.08));
  const EditorContents edited = doc.contents();
  const std::string scene_file = (dir / "box.yaml").string(), folder = dir.string();
  {
    const Unwritable lock(dir);
    EXPECT_INPUT_ERROR(doc.save(), scene_file.c_str(), "cannot write");
    EXPECT_TRUE(doc.dirty());
    EXPECT_TRUE(doc.contents() == edited);
    EXPECT_INPUT_ERROR(doc.saveAs(dir / "sub" / "x.yaml"), folder.c_str());
    EXPECT_EQ(doc.file(), config);
    EXPECT_TRUE(doc.dirty());
  }
  // The base offset's config, after the scene went through.
  doc.save();
  EXPECT_FALSE(doc.dirty());
  doc.setBaseOffset(poseAt(0.1, 0, 0));
  {
    const Unwritable lock(dir);
    EXPECT_INPUT_ERROR(doc.save(), "box_panda.yaml");
    EXPECT_TRUE(doc.dirty());
  }
  doc.save();
  EXPECT_FALSE(doc.dirty());
  EXPECT_TRUE(EditorDocument::openConfig(config, ResourceResolver()).contents() == doc.contents());
}

TEST(EditorSave, SaveAsWritesAConfigThatGenerates) {
  setWarningsEnabled(false);
  const fs::path dir = scratch("save_as") / "out";
  const ResourceResolver r;
  EditorDocument doc = openBox();
  doc.setObjectPose("can", poseAt(0.6, 0.05, 0.08, 0.2));
  ObjectQuery q = doc.queries().goal[1];
  q.position_tolerance = Vec3(0.02, 0.02, 0.02);
  doc.setQuery(true, 1, q);
  const Snapshot project({problemsDir() / "box_panda.yaml", test::sourceDir() / "assets/scenes/box.yaml",
                          configsDir() / "scenes/box/queries.yaml", configsDir() / "scenes/box/variation.yaml"});
  doc.saveAs(dir / "edited.yaml");
  project.expectUnchanged();
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.file(), dir / "edited.yaml");
  EXPECT_TRUE(doc.canUndo()) << "saving as keeps the history";
  for (const char* f : {"edited.yaml", "edited_scene.yaml", "edited_queries.yaml", "edited_variation.yaml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string text = readBytes(dir / "edited.yaml");
  EXPECT_THAT(text, ::testing::HasSubstr("robot_description: package://mbm/assets/robots/panda/panda.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("ompl_config: package://mbm/configs/ompl/ompl_planning_panda.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("scene: edited_scene.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("queries: edited_queries.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("variation: edited_variation.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("sensors: package://mbm/configs/scenes/box/sensors.yaml\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("# The grasp frame")) << "the config's comments stay";

  const ProblemConfig c = loadProblemConfig(dir / "edited.yaml", r);
  EXPECT_EQ(c.scene_file, dir / "edited_scene.yaml");
  EXPECT_EQ(c.planning_group, "panda_arm");
  EXPECT_TRUE(EditorDocument::openConfig(dir / "edited.yaml", r).contents() == doc.contents());
  GeneratorOptions o;
  o.planner_timeout = 5;
  const auto g = ProblemGenerator::create(c, r, o);
  const GeneratedProblem p = g->generate(1, 1);
  EXPECT_TRUE(p.ok);
  EXPECT_GE(p.path.size(), 2u);

  // Later saves go to the new files only.
  doc.setObjectPose("can", poseAt(0.62, 0.05, 0.08));
  doc.save();
  project.expectUnchanged();
  EXPECT_TRUE(objectPose(*loadPlanningScene(dir / "edited_scene.yaml", r).findObject("can")).matrix() ==
              poseAt(0.62, 0.05, 0.08).matrix());
  setWarningsEnabled(true);
}

TEST(EditorSave, SaveAsKeepsAUrdfSceneWhereItIs) {
  const fs::path dir = scratch("save_as_urdf");
  const ResourceResolver r;
  EditorDocument doc = EditorDocument::openConfig(problemsDir() / "kitchen_panda.yaml", r);
  doc.saveAs(dir / "k.yaml");
  EXPECT_FALSE(fs::exists(dir / "k_scene.yaml"));
  EXPECT_THAT(readBytes(dir / "k.yaml"), ::testing::HasSubstr("scene: package://mbm/configs/scenes/kitchen/kitchen.urdf\n"));
  const ProblemConfig c = loadProblemConfig(dir / "k.yaml", r);
  EXPECT_TRUE(c.scene_is_urdf);
  EXPECT_TRUE(doc.sceneIsUrdf());
  EXPECT_TRUE(EditorDocument::openConfig(dir / "k.yaml", r).contents() == doc.contents());

  // A config naming its files by relative paths: the saved one names them by absolute paths.
  const fs::path box = copyBoxPanda(scratch("save_as_rel"));
  std::string text = readBytes(box);
  text = replaceAll(text, "package://mbm/configs/scenes/box/sensors.yaml", "sensors.yaml");
  fs::copy_file(configsDir() / "scenes/box/sensors.yaml", box.parent_path() / "sensors.yaml");
  writeBytes(box, text);
  EditorDocument rel = EditorDocument::openConfig(box, r);
  rel.saveAs(dir / "rel" / "r.yaml");
  EXPECT_THAT(readBytes(dir / "rel" / "r.yaml"),
              ::testing::HasSubstr("sensors: " + fs::absolute(box.parent_path() / "sensors.yaml").string() + "\n"));
  EXPECT_NO_THROW(loadProblemConfig(dir / "rel" / "r.yaml", r));
}

TEST(EditorSave, DocumentsWithoutAConfig) {
  const fs::path dir = scratch("loose");
  const ResourceResolver r;
  // A new document: nowhere to save until Save As, which takes what it lacks from mbm's configs.
  EditorDocument doc = EditorDocument::create("panda");
  EXPECT_EQ(doc.robot(), "panda");
  EXPECT_TRUE(doc.file().empty());
  EXPECT_FALSE(doc.dirty());
  doc.addObject(shape(Shape::Type::Cylinder, {0.12, 0.03}), poseAt(0.5, 0, 0.3), "can");
  doc.addObject(shape(Shape::Type::Box, {0.4, 0.6, 0.02}), poseAt(0.5, 0, 0.23), "table");
  doc.addQuery(true, someQuery("can", "Front"));
  EXPECT_TRUE(doc.dirty());
  EXPECT_INPUT_ERROR(doc.save(), "Save As");
  doc.saveAs(dir / "new.yaml");
  EXPECT_FALSE(doc.dirty());
  ASSERT_TRUE(doc.config().has_value());
  EXPECT_EQ(doc.config()->planning_group, "panda_arm");
  EXPECT_EQ(doc.contents().ee_offsets.size(), 1u);
  EXPECT_TRUE(EditorDocument::openConfig(dir / "new.yaml", r).contents() == doc.contents());
  doc.undo();  // the steps before Save As carry the config's ee_offset too
  EXPECT_EQ(doc.contents().ee_offsets.size(), 1u);

  // A scene alone: save() writes the scene; queries need a config.
  fs::create_directories(dir / "scene/meshes");
  fs::copy_file(test::dataDir() / "scene/full_scene.yaml", dir / "scene/full_scene.yaml");
  fs::copy_file(test::dataDir() / "scene/meshes/tetra.obj", dir / "scene/meshes/tetra.obj");
  EditorDocument loose = EditorDocument::openScene("panda", dir / "scene/full_scene.yaml", r);
  EXPECT_EQ(loose.file(), dir / "scene/full_scene.yaml");
  loose.save();
  EXPECT_EQ(readBytes(dir / "scene/full_scene.yaml"), readBytes(test::dataDir() / "scene/full_scene.yaml"));
  loose.setObjectPose("floor", poseAt(0, 0, -0.01));
  loose.save();
  EXPECT_FALSE(loose.dirty());
  EXPECT_TRUE(objectPose(*loadPlanningScene(dir / "scene/full_scene.yaml", r).findObject("floor")).matrix() ==
              poseAt(0, 0, -0.01).matrix());
  loose.setShapeDimensions("file_mesh", 0, {1, 1, 1});
  loose.addQuery(true, someQuery("floor", "Top"));
  EXPECT_INPUT_ERROR(loose.save(), "full_scene.yaml", "problem config");
  EXPECT_TRUE(loose.dirty());
  // Save As elsewhere: the mesh named relative to the old scene is named by its absolute path.
  loose.saveAs(dir / "other" / "s.yaml");
  EXPECT_THAT(readBytes(dir / "other" / "s_scene.yaml"),
              ::testing::HasSubstr(fs::absolute(dir / "scene/meshes/tetra.obj").lexically_normal().string()));
  EXPECT_TRUE(EditorDocument::openConfig(dir / "other" / "s.yaml", r).contents() == loose.contents());
}

}  // namespace
}  // namespace mbm
