// Pictures of problems, what `mbm render` draws: the robot at its start state (solid) and goal
// state (a translucent ghost of another colour), the scene's objects, links in collision in
// red (from the collision engine's contacts), goal regions, tip frames, a stored path as
// ghosts along it with the tips' trace, a legend; contact sheets and frames along a path.
// Sensed scenes (scene_sensedNNNN.yaml): the OctoMap's occupied cells as voxels coloured by
// height and the point cloud (scene_pcdNNNN.pcd) as points, in place of the objects.
//
//   auto look = RobotLook::create(*model);                 // meshes read once, shared
//   ProblemData p = loadDatasetProblem("datasets/box_panda", 1, resolver, model, look);
//   Image picture = renderProblem(renderer, p, {});        // 1280 x 720, start and goal
//   ProblemData s = loadDatasetProblem("d", 1, resolver, model, look, /*sensed=*/true);
#pragma once

#include <mbm/image.h>
#include <mbm/kinematics.h>
#include <mbm/render.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mbm {

/// One piece of a link as drawn: a mesh in the link frame, in a colour.
struct LinkPiece {
  RenderMeshPtr mesh;
  Pose origin = Pose::Identity();
  std::array<float, 4> colour{0.7f, 0.7f, 0.7f, 1.0f};
  bool mesh_colours = false;  // the mesh's own material colours (no URDF colour)
};

/// How a robot looks: per link (model order) its visual pieces and its collision pieces.
/// Immutable; share it between pictures.
class RobotLook {
 public:
  /// Reads the visual meshes with their materials (URDF material colours win, else the
  /// mesh's). A link whose visuals are missing (or fail to load: one warning) is drawn with its
  /// collision geometry.
  static std::shared_ptr<const RobotLook> create(const RobotModel& model);
  /// Per link: what is drawn normally, and with `collision geometry` on.
  const std::vector<std::vector<LinkPiece>>& visual() const { return visual_; }
  const std::vector<std::vector<LinkPiece>>& collision() const { return collision_; }

 private:
  std::vector<std::vector<LinkPiece>> visual_, collision_;
};

/// How a sensed scene is drawn: the OctoMap's occupied cells as cubes a little smaller than
/// their cells, coloured by height, and the point cloud as small beads (dark on the light
/// background, light on the dark), each one mesh in the world frame, built once per problem
/// (a renderer keeps every mesh it has drawn).
struct SensedLook {
  RenderMeshPtr cells;   // null: no occupied cell
  RenderMeshPtr points;  // null: no cloud
  std::size_t cell_count = 0, point_count = 0;
  double resolution = 0;         // the map's finest cell size (m)
  double z_low = 0, z_high = 0;  // world height of the lowest and the highest occupied cell centre
  bool translucent = false;      // cells drawn see-through so that the points inside them show
};

/// The colour of an occupied cell at fraction `t` of the cells' height range (0 lowest, 1
/// highest): deep blue, violet, magenta, orange, yellow (apart from the goal's teal and the
/// collisions' red).
std::array<float, 4> heightColour(double t);

/// The look of `scene`'s OctoMap (world.octomap at its frame and origin; link frames at the
/// scene's robot state) and of `cloud` (world frame, e.g. readPcd of scene_pcdNNNN.pcd). With a
/// cloud, the cells are see-through.
std::shared_ptr<const SensedLook> makeSensedLook(const RobotModelPtr& model, const PlanningScene& scene,
                                                 const std::vector<Eigen::Vector3f>& cloud = {});

/// A problem to draw: a robot, a scene, and optionally a request and a stored path.
struct ProblemData {
  RobotModelPtr model;
  std::shared_ptr<const RobotLook> look;
  PlanningScene scene;
  std::optional<MotionPlanRequest> request;  // none: the scene's robot state only
  std::vector<std::string> path_joints;      // a stored path (pathNNNN.yaml), if any
  std::vector<VecX> path;
  std::filesystem::path path_file;  // the stored path's file (named in messages)
  std::string label;  // e.g. "box_panda 0001", the picture's title
  /// A sensed scene's voxels and points, drawn with the scene (loadDatasetProblem with
  /// `sensed`, or makeSensedLook); null: none drawn, even when the scene holds an OctoMap.
  std::shared_ptr<const SensedLook> sensed;
};

enum class PictureState { Start, Goal, Both, Path };
/// "start", "goal", "both" or "path"; throws InputError naming `field` otherwise.
PictureState parsePictureState(const std::string& name, const std::string& field = "--state");

struct PictureOptions {
  PictureState state = PictureState::Both;
  bool collision_geometry = false;  // draw links with their collision shapes, not visuals
  bool robot = true;                // false: the scene alone
  bool legend = true;               // the legend and the title
  bool frames = true;               // world frame and the group's tip frames
  DrawList::Background background = DrawList::Background::Light;
  int width = 1280;
  int height = 720;
  NamedView view = NamedView::Iso;
  std::optional<Camera> camera;     // replaces the view's framing
  bool orthographic = false;
  int path_ghosts = 5;              // robot states drawn between a path's ends (state path)
  /// Bodies known to be in collision at the start (goal), e.g. found by the editor's worker
  /// thread: composeProblem then builds no collision world of its own. Unset: it checks.
  std::optional<std::set<std::string>> known_start_collisions, known_goal_collisions;
};

/// What a picture shows, before drawing: the items, the camera, the legend, and which bodies
/// were found in collision (for tests and messages).
struct Picture {
  DrawList list;
  Camera camera;
  std::vector<std::pair<std::array<float, 4>, std::string>> legend;  // swatch colour, text
  std::string title;
  std::set<std::string> start_collisions;  // bodies (links, objects) in collision at the start
  std::set<std::string> goal_collisions;   // ... at the goal (empty for a pose goal)
  /// DrawItem::id -> what it is: "start:LINK", "goal:LINK", "path:K:LINK", "object:ID",
  /// "attached:ID", "region", "frame", "trace", "octomap", "cloud".
  std::vector<std::string> id_names;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounds of what is drawn (the floor aside)
};

/// Builds the picture of a problem (no drawing: no GL needed). Throws InputError for requests
/// or paths that name joints the robot lacks.
Picture composeProblem(const ProblemData& problem, const PictureOptions& options);
/// Draws a composed picture and paints its legend and title.
Image drawPicture(Renderer& renderer, const Picture& picture, const PictureOptions& options);
/// composeProblem then drawPicture.
Image renderProblem(Renderer& renderer, const ProblemData& problem, const PictureOptions& options);

/// `frames` pictures of the robot moving along the stored path, evenly spaced by joint-space
/// distance (the first at the start, the last at the end), all from one camera that frames the
/// whole motion. Throws InputError when the problem has no path.
std::vector<Image> renderPathFrames(Renderer& renderer, const ProblemData& problem, const PictureOptions& options,
                                    int frames);
/// The frames side by side, scaled to `tile_width` each, on rows of at most `columns`.
Image filmstrip(const std::vector<Image>& frames, int tile_width, int columns);

/// A contact sheet: one tile per problem, numbered with `labels`, `columns` per row, each tile
/// tile_width x tile_height, 4 px apart.
Image contactSheet(Renderer& renderer, const std::vector<ProblemData>& problems,
                   const std::vector<std::string>& labels, const PictureOptions& options, int columns,
                   int tile_width, int tile_height);

/// Problem `index` (1-based, the NNNN of sceneNNNN.yaml) of a dataset folder, with its path when
/// pathNNNN.yaml is there. Throws InputError naming the folder when it lacks that problem.
/// `sensed`: the scene is scene_sensedNNNN.yaml instead (its OctoMap, with the cloud of
/// scene_pcdNNNN.pcd when there is one, in `sensed`; the label says "sensed scene"); throws
/// InputError naming the file, and `mbm sense`, when the problem has none.
ProblemData loadDatasetProblem(const std::filesystem::path& dir, int index, const ResourceResolver& resolver,
                               const RobotModelPtr& model, const std::shared_ptr<const RobotLook>& look,
                               bool sensed = false);
/// The problem numbers of a dataset folder, in order.
std::vector<int> datasetProblemNumbers(const std::filesystem::path& dir);

/// Writes sceneNNNN.png beside every problem of a dataset folder that lacks one (`all`: every
/// problem), and scene_sensedNNNN.png beside every sensed scene (scene_sensedNNNN.yaml), 1280 x
/// 720 unless `options` say otherwise. Returns the number written.
int renderDatasetPictures(Renderer& renderer, const std::filesystem::path& dir, const ResourceResolver& resolver,
                          const RobotModelPtr& model, const PictureOptions& options, bool all = false);

}  // namespace mbm
