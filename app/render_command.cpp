// mbm render: pictures of problems (PNG), contact sheets, frames along a path (PNGs, a
// filmstrip and a GIF), drawn offscreen through OSMesa: no display, no GPU.
#include "commands.h"

#include <mbm/error.h>
#include <mbm/pictures.h>
#include <mbm/problem_check.h>
#include <mbm/planning.h>
#include <mbm/problem_config.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

namespace mbm::app {

namespace fs = std::filesystem;

namespace {

struct RenderOptions {
  std::string dataset;
  int problem = 1;
  std::string state = "both";
  std::string out;
  int width = 1280;
  int height = 720;
  std::string view = "iso";
  std::string camera;
  bool ortho = false;
  bool collision = false;
  bool no_robot = false;
  bool no_legend = false;
  std::string background = "light";
  std::string robot;
  std::string scene;
  std::string request;
  std::string path;
  bool sheet = false;
  std::string problems;
  int columns = 4;
  int frames = 0;
  bool sensed = false;
  bool timing = false;
};

// "1-16", "3", "1,4,7-9" -> numbers, in the order given.
std::vector<int> parseRange(const std::string& spec) {
  std::vector<int> out;
  std::stringstream in(spec);
  std::string part;
  const std::string expected = "expected problem numbers like 1-16 or 1,3,5-8, got '" + spec + "'";
  while (std::getline(in, part, ',')) {
    const auto dash = part.find('-');
    try {
      std::size_t used = 0;
      const int a = std::stoi(part.substr(0, dash), &used);
      if (used != part.substr(0, dash).size() || a < 1) throw InputError("--problems", "", expected);
      int b = a;
      if (dash != std::string::npos) {
        b = std::stoi(part.substr(dash + 1), &used);
        if (used != part.substr(dash + 1).size() || b < a) throw InputError("--problems", "", expected);
      }
      if (b - a > 10000) throw InputError("--problems", "", "at most 10000 problems in one range");
      for (int i = a; i <= b; ++i) out.push_back(i);
    } catch (const std::logic_error&) {
      throw InputError("--problems", "", expected);
    }
  }
  if (out.empty()) throw InputError("--problems", "", expected);
  return out;
}

PictureOptions pictureOptions(const RenderOptions& o) {
  auto side = [](int v, const char* flag) {
    if (v < 1 || v > kMaxPictureSide)
      throw InputError(flag, "", "expected 1 to " + std::to_string(kMaxPictureSide) + " pixels, got " + std::to_string(v));
  };
  side(o.width, "--width");
  side(o.height, "--height");
  PictureOptions p;
  p.state = parsePictureState(o.state);
  p.width = o.width;
  p.height = o.height;
  p.view = parseView(o.view);
  if (!o.camera.empty()) p.camera = parseCamera(o.camera);
  p.orthographic = o.ortho;
  p.collision_geometry = o.collision;
  p.robot = !o.no_robot;
  p.legend = !o.no_legend;
  if (o.background == "light") p.background = DrawList::Background::Light;
  else if (o.background == "dark") p.background = DrawList::Background::Dark;
  else throw InputError("--background", "", "expected light or dark, got '" + o.background + "'");
  return p;
}

// The robot of a dataset: --robot, else the one its manifest names.
std::string datasetRobot(const RenderOptions& o, const ResourceResolver& resolver) {
  if (!o.robot.empty()) return o.robot;
  if (auto m = loadDatasetManifest(o.dataset, resolver)) return m->robot;
  throw InputError(o.dataset, "", "has no config.yaml naming its robot: give --robot");
}

// The output folder for frames: made if missing; an error when it cannot be.
void makeFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir.string(), "--out", "cannot make the folder: " + ec.message());
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A contact sheet written to --out: tiles of the --width x --height picture's proportions, the
// sheet --width wide.
Image saveSheet(Renderer& renderer, const std::vector<ProblemData>& problems, const std::vector<std::string>& labels,
                const PictureOptions& popts, const RenderOptions& o) {
  const int columns = std::min<int>(o.columns, static_cast<int>(problems.size()));
  const int tile_w = std::max(64, (o.width - 4 * (columns + 1)) / columns);
  const int tile_h = std::max(48, static_cast<int>(std::lround(static_cast<double>(tile_w) * o.height / o.width)));
  Image sheet = contactSheet(renderer, problems, labels, popts, columns, tile_w, tile_h);
  savePng(sheet, o.out);
  return sheet;
}

// A folder of dataset folders (datasets/ of the suite): each subfolder with problems.
std::vector<fs::path> datasetFolders(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && fs::exists(e.path() / "request0001.yaml") ) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool holdsProblems(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("scene", 0) == 0 && e.path().extension() == ".yaml") return true;
  }
  return false;
}

// One tile per dataset of a folder of datasets: problem --problem of each, its robot from its
// manifest, the tile labelled with the dataset's name.
int runSuiteSheet(const RenderOptions& o, const ResourceResolver& resolver, PictureOptions popts) {
  const std::vector<fs::path> dirs = datasetFolders(o.dataset);
  if (dirs.empty())
    throw InputError(o.dataset, "", "holds no problems (sceneNNNN.yaml) and no dataset folders");
  std::map<std::string, std::pair<RobotModelPtr, std::shared_ptr<const RobotLook>>> robots;
  std::vector<ProblemData> problems;
  std::vector<std::string> labels;
  for (const fs::path& dir : dirs) {
    const auto manifest = loadDatasetManifest(dir, resolver);
    if (!manifest) throw InputError(dir.string(), "", "has no config.yaml naming its robot");
    auto& [model, look] = robots[manifest->robot];
    if (!model) {
      model = loadRobot(manifest->robot, resolver, /*visual_meshes=*/false);
      look = RobotLook::create(*model);
    }
    problems.push_back(loadDatasetProblem(dir, o.problem, resolver, model, look, o.sensed));
    labels.push_back(dir.filename().string() + (o.sensed ? ", sensed" : ""));
  }
  auto context = OffscreenContext::create();
  Renderer renderer(context->procLoader());
  const Image sheet = saveSheet(renderer, problems, labels, popts, o);
  std::printf("%s: %zu datasets, %d x %d\n", o.out.c_str(), problems.size(), sheet.width, sheet.height);
  return 0;
}

int run(const RenderOptions& o, const ResourceResolver& resolver) {
  const auto t0 = std::chrono::steady_clock::now();
  PictureOptions popts = pictureOptions(o);
  if (o.out.empty()) throw InputError("--out", "", "expected an output file (.png), or a folder with --frames");
  if (o.frames < 0) throw InputError("--frames", "", "expected a positive number of frames, got " + std::to_string(o.frames));
  if (o.frames > 0 && popts.state != PictureState::Path && o.state != "both")
    throw InputError("--frames", "", "frames follow a path: use --state path (or leave --state out)");
  if (o.columns < 1 || o.columns > 64) throw InputError("--columns", "", "expected 1 to 64 columns, got " + std::to_string(o.columns));
  const bool loose = o.dataset.empty();
  if (loose && (o.robot.empty() || o.scene.empty()))
    throw InputError("mbm render", "", "expected a DATASET folder, or --robot and --scene (with --request or --path)");
  if (!loose && (!o.scene.empty() || !o.request.empty() || !o.path.empty()))
    throw InputError("mbm render", "", "--scene, --request and --path are for loose files, not with a DATASET");
  if (o.sheet && loose) throw InputError("--sheet", "", "a contact sheet needs a DATASET folder");
  if (o.sensed && loose)
    throw InputError("--sensed", "", "draws a DATASET's sensed scenes (scene_sensedNNNN.yaml); for loose files give --scene "
                                     "scene_sensedNNNN.yaml");
  if (!loose && !fs::is_directory(o.dataset))
    throw InputError(o.dataset, "", "not a folder (expected a dataset folder with sceneNNNN.yaml files)");
  if (o.sheet && !holdsProblems(o.dataset)) return runSuiteSheet(o, resolver, popts);

  const RobotModelPtr model = loadRobot(loose ? o.robot : datasetRobot(o, resolver), resolver, /*visual_meshes=*/false);
  const auto look = RobotLook::create(*model);
  auto context = OffscreenContext::create();
  Renderer renderer(context->procLoader());
  const double setup = secondsSince(t0);

  if (o.sheet) {
    std::vector<int> numbers = o.problems.empty() ? datasetProblemNumbers(o.dataset) : parseRange(o.problems);
    if (o.problems.empty() && numbers.size() > 16) numbers.resize(16);
    std::vector<ProblemData> problems;
    std::vector<std::string> labels;
    for (int n : numbers) {
      problems.push_back(loadDatasetProblem(o.dataset, n, resolver, model, look, o.sensed));
      labels.push_back(std::to_string(n) + (o.sensed ? " sensed" : ""));
    }
    const Image sheet = saveSheet(renderer, problems, labels, popts, o);
    std::printf("%s: %zu problems, %d x %d\n", o.out.c_str(), problems.size(), sheet.width, sheet.height);
  } else {
    ProblemData p;
    if (loose) {
      p.model = model;
      p.look = look;
      p.scene = loadPlanningScene(o.scene, resolver);
      validateSceneState(*model, p.scene, o.scene);
      if (!o.request.empty()) p.request = loadMotionPlanRequest(o.request, resolver);
      if (!o.path.empty()) std::tie(p.path_joints, p.path) = loadTrajectory(o.path);
      p.path_file = o.path;
      p.label = fs::path(o.scene).stem().string();
      if (p.scene.octomap) p.sensed = makeSensedLook(model, p.scene);  // a sensed scene given as a file
      if (!o.path.empty() && o.state == "both" && o.frames == 0) popts.state = PictureState::Path;
    } else {
      p = loadDatasetProblem(o.dataset, o.problem, resolver, model, look, o.sensed);
    }
    if (o.frames > 0) {
      const fs::path dir = o.out;
      makeFolder(dir);
      const std::vector<Image> frames = renderPathFrames(renderer, p, popts, o.frames);
      for (std::size_t k = 0; k < frames.size(); ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame%04zu.png", k + 1);
        savePng(frames[k], dir / name);
      }
      savePng(filmstrip(frames, std::max(64, std::min(o.width / 4, 480)), 4), dir / "filmstrip.png");
      std::vector<Image> small;  // the animation at half size keeps the file small
      for (const Image& f : frames) small.push_back(resizeImage(f, std::max(1, f.width / 2), std::max(1, f.height / 2)));
      saveGif(small, 1000 / 12, dir / "path.gif");
      std::printf("%s: %zu frames (frame0001.png ...), filmstrip.png, path.gif\n", dir.string().c_str(), frames.size());
    } else {
      const Picture picture = composeProblem(p, popts);
      const Image img = drawPicture(renderer, picture, popts);
      savePng(img, o.out);
      std::printf("%s: %d x %d", o.out.c_str(), img.width, img.height);
      auto names = [](const std::set<std::string>& s) {
        std::string out;
        for (const auto& n : s) out += (out.empty() ? "" : ", ") + n;
        return out;
      };
      if (!picture.start_collisions.empty()) std::printf("; start in collision: %s", names(picture.start_collisions).c_str());
      if (!picture.goal_collisions.empty()) std::printf("; goal in collision: %s", names(picture.goal_collisions).c_str());
      if (p.sensed) std::printf("; sensed scene: %zu cells, %zu points", p.sensed->cell_count, p.sensed->point_count);
      std::printf("\n");
    }
  }
  if (o.timing)
    std::fprintf(stderr, "mbm render: %.3f s (setup %.3f s: robot, meshes, OpenGL context; %s)\n", secondsSince(t0), setup,
                 renderer.describe().c_str());
  return 0;
}

}  // namespace

CommandRun addRenderCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Pictures of problems: PNG, contact sheets, frames along a path (offscreen, no display)");
  cmd->add_option("dataset", o->dataset, "Dataset folder (sceneNNNN.yaml, requestNNNN.yaml, pathNNNN.yaml, config.yaml)");
  cmd->add_option("--problem", o->problem, "Problem number (the NNNN of sceneNNNN.yaml)")->capture_default_str();
  cmd->add_option("--state", o->state, "start, goal, both (start solid, goal a ghost) or path")->capture_default_str();
  cmd->add_option("--out", o->out, "Output PNG (a folder with --frames)");
  cmd->add_option("--width", o->width, "Picture width (px)")->capture_default_str();
  cmd->add_option("--height", o->height, "Picture height (px)")->capture_default_str();
  cmd->add_option("--view", o->view, "front, side, top or iso")->capture_default_str();
  cmd->add_option("--camera", o->camera, "eye_x,eye_y,eye_z,target_x,target_y,target_z[,fov] (m, degrees)");
  cmd->add_flag("--ortho", o->ortho, "Orthographic projection");
  cmd->add_flag("--collision", o->collision, "Draw the robot's collision geometry instead of its visual meshes");
  cmd->add_flag("--no-robot", o->no_robot, "Draw the scene without the robot");
  cmd->add_flag("--no-legend", o->no_legend, "No legend and no title");
  cmd->add_option("--background", o->background, "light or dark")->capture_default_str();
  cmd->add_option("--robot", o->robot, "Robot (built-in name, description YAML or URDF); default: the dataset's");
  cmd->add_option("--scene", o->scene, "A scene YAML (MoveIt PlanningScene), without a DATASET");
  cmd->add_option("--request", o->request, "A MotionPlanRequest YAML, with --scene");
  cmd->add_option("--path", o->path, "A path (RobotTrajectory YAML), with --scene");
  cmd->add_flag("--sheet", o->sheet,
               "A contact sheet of the dataset's problems, one numbered tile each; of a folder of datasets "
               "(datasets/), one tile per dataset (its --problem)");
  cmd->add_option("--problems", o->problems, "Problems of the sheet, e.g. 1-16 or 1,3,5-8 (default: the first 16)");
  cmd->add_option("--columns", o->columns, "Tiles per row of the sheet")->capture_default_str();
  cmd->add_option("--frames", o->frames, "K frames along the stored path into the --out folder, with a filmstrip and a GIF");
  cmd->add_flag("--sensed", o->sensed,
                "Draw the sensed scene (scene_sensedNNNN.yaml, from `mbm sense`): the OctoMap's cells coloured by height, "
                "and the cloud of scene_pcdNNNN.pcd as points when there is one; also with --sheet and --frames");
  cmd->add_flag("--timing", o->timing, "Print the time taken on stderr");
  return [o, &global]() { return run(*o, makeResolver(global)); };
}

int renderDatasetFolder(const std::string& dir, const std::string& robot, const ResourceResolver& resolver) {
  const RobotModelPtr model = loadRobot(robot, resolver, /*visual_meshes=*/false);
  auto context = OffscreenContext::create();
  Renderer renderer(context->procLoader());
  return renderDatasetPictures(renderer, dir, resolver, model, PictureOptions{});
}

}  // namespace mbm::app
