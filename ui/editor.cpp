// The editor's window: GLFW for the window and its OpenGL 3.3 context, Dear ImGui 1.86 for the
// panels, engine/render for the viewport (the same renderer as `mbm render`). The document,
// the collision worker and the camera live in scene_view.h and mbm/editor_document.h; this
// file only lays out panels and turns input into document calls.
#include "editor.h"

#include "scene_view.h"

#include <mbm/editor_jobs.h>
#include <mbm/error.h>
#include <mbm/image.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/pictures.h>
#include <mbm/planning.h>
#include <mbm/render.h>
#include <mbm/scene_sampler.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

namespace mbm::ui {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr float kLeftWidth = 340.0f, kRightWidth = 360.0f;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

Vec3 rpyOf(const Pose& p) {
  // Rx(roll) Ry(pitch) Rz(yaw), the variation files' convention (scene_sampler.h).
  const Eigen::Matrix3d R = p.linear();
  const double pitch = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(0, 2)) < 0.999999) {
    roll = std::atan2(-R(1, 2), R(2, 2));
    yaw = std::atan2(-R(0, 1), R(0, 0));
  } else {
    roll = std::atan2(R(2, 1), R(1, 1));
    yaw = 0;
  }
  return Vec3(roll, pitch, yaw);
}

Pose poseOf(const Vec3& xyz, const Vec3& rpy) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()))
                   .toRotationMatrix();
  p.translation() = xyz;
  return p;
}

// The most recently opened files, newest first, in $XDG_CONFIG_HOME/mbm/recent (or ~/.config).
fs::path recentFile() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "mbm" / "recent";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "mbm" / "recent";
  return {};
}

std::vector<std::string> loadRecent() {
  std::vector<std::string> out;
  std::ifstream in(recentFile());
  for (std::string line; std::getline(in, line) && out.size() < 10;)
    if (!trim(line).empty()) out.push_back(trim(line));
  return out;
}

void rememberRecent(const std::string& file) {
  const fs::path f = recentFile();
  if (f.empty() || file.empty()) return;
  std::vector<std::string> list = loadRecent();
  const std::string abs = fs::absolute(file).lexically_normal().string();
  list.erase(std::remove(list.begin(), list.end(), abs), list.end());
  list.insert(list.begin(), abs);
  if (list.size() > 10) list.resize(10);
  std::string text;
  for (const auto& l : list) text += l + "\n";
  std::error_code ec;
  fs::create_directories(f.parent_path(), ec);
  try {
    writeFileAtomic(f, text);
  } catch (const std::exception&) {
    // Recent files are a convenience: a read-only home is not an error.
  }
}

struct Gizmo {
  int axis = -1;  // 0..2 while dragging
  double start_x = 0, start_y = 0;
  Pose start_world = Pose::Identity();
  std::string object;
  // Every object the drag moves (the selection) and where each was when it began.
  std::vector<std::pair<std::string, Pose>> moving;
};

class Editor {
 public:
  explicit Editor(const EditorOptions& o) : options_(o), resolver_(o.resolver) {}
  int run();

 private:
  // Loading and saving.
  bool open(const std::string& file, const std::string& robot = "", const std::string& scene = "");
  void adopt(EditorDocument doc);
  void save();
  void saveAs(const std::string& file);
  void screenshot(const std::string& file, int width, int height);
  void captureWindow(const std::string& file);

  // Per frame.
  void refresh();
  void drawMenu();
  void drawScenePanel();
  void drawInspector();
  void drawRightPanel();
  void drawRobotTab();
  void drawQueriesTab();
  void drawVariationTab();
  void drawStatusBar();
  void drawModals();
  void viewportInput();
  void drawGizmo();
  void shortcuts();
  void frameAll(NamedView view);
  void frameSelection();
  bool stepScript();

  // Edits through the document, errors shown in the window.
  template <class F>
  void edit(F&& f) {
    if (!doc_) return;
    try {
      f(*doc_);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  int objectIndex(const std::string& id) const;
  void selectAll() {
    also_selected_.clear();
    selected_is_link_ = false;
    for (const CollisionObject& o : doc_->scene().objects) {
      if (selected_.empty() || selected_ == o.id) selected_ = o.id;
      else also_selected_.insert(o.id);
    }
    composed_ = UINT64_MAX;
  }
  Pose objectWorldPose(const std::string& id) const;
  void setObjectWorldPose(const std::string& id, const Pose& world, const std::string& merge);

  EditorOptions options_;
  ResourceResolver resolver_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<Renderer> renderer_;
  std::optional<EditorDocument> doc_;
  RobotModelPtr model_;
  std::shared_ptr<const RobotLook> look_;
  // A URDF scene (the kitchen): its links as objects at joint values the scene panel's
  // sliders set (a view setting: the URDF itself is not edited).
  std::shared_ptr<const ArticulatedScene> articulated_;
  VecX urdf_joints_;
  CollisionWorker worker_;
  std::optional<CheckResult> check_;
  std::uint64_t submitted_ = UINT64_MAX, composed_ = UINT64_MAX;
  std::uint64_t ticket_ = 0, first_ticket_ = 1;
  std::uint64_t compose_count_ = 0;
  // The viewport is drawn fast (no multisampling) while it changes, then once smooth (4x)
  // when it has rested a moment; an unchanged view is only copied to the window again.
  std::vector<double> view_key_;
  std::chrono::steady_clock::time_point view_changed_;
  bool view_smooth_ = false;
  void drawViewport();
  // The robot's joints: a scene edit (robot_state), or for a URDF scene a view setting.
  RobotStateMsg view_robot_;
  void setJoints(const std::vector<std::string>& names, const std::vector<double>& values, const std::string& merge) {
    if (!doc_) return;
    if (!doc_->sceneIsUrdf()) {
      edit([&](EditorDocument& d) { d.setRobotJoints(names, values, merge); });
      return;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = std::find(view_robot_.joint_names.begin(), view_robot_.joint_names.end(), names[i]);
      if (it == view_robot_.joint_names.end()) {
        view_robot_.joint_names.push_back(names[i]);
        view_robot_.joint_positions.push_back(values[i]);
      } else {
        view_robot_.joint_positions[static_cast<std::size_t>(it - view_robot_.joint_names.begin())] = values[i];
      }
    }
    submitted_ = UINT64_MAX;  // a new world scene, check and picture
  }
  // Dataset browser (a DATASET folder opened): one problem shown, its path played back.
  std::filesystem::path dataset_dir_;
  std::vector<int> dataset_numbers_;
  int dataset_problem_ = 0;  // 0: the document (editing), else the problem shown
  std::optional<ProblemData> problem_;
  double play_t_ = 0;  // 0..1 along the stored path
  bool playing_ = false;
  double speed_ = 1.0;
  void showProblem(int n);
  void drawDatasetTab();
  // Gizmo mode: translate (W) or rotate (R); rotation snap in degrees.
  bool rotate_mode_ = false;
  double snap_deg_ = 5.0;
  bool mesh_popup_ = false;
  std::string want_tab_;
  // Queries: the one being edited, its live IK (newest request wins, off the UI thread).
  bool query_goal_ = true;
  int query_index_ = -1;  // -1: none selected
  bool gizmo_on_query_ = false;  // the gizmo moves the grasp frame, not the selected object
  QueryProbe probe_;
  std::uint64_t probe_ticket_ = 0, probe_shown_ = 0, probe_revision_ = UINT64_MAX;
  std::optional<QueryProbe::Result> probe_result_;
  std::chrono::steady_clock::time_point probe_sent_;
  double probe_latency_ = 0;  // seconds from the edit to the result shown
  void updateProbe();
  void addQueryItems();
  Pose queryWorldPose() const;
  void setQueryWorldPose(const Pose& world, const std::string& merge);
  // Variation preview: N sampled scenes as ghosts, IK success per query.
  VariationPreview preview_;
  int preview_n_ = 10, preview_seed_ = 1;
  bool preview_ghosts_ = true;
  std::size_t preview_shown_ = 0;
  // Run: generation and benchmarks in the background, as the CLI runs them.
  GenerateJob generate_;
  BenchmarkJob benchmark_;
  int gen_samples_ = 10, gen_seed_ = 1, gen_jobs_ = 2;
  bool gen_verify_ = true;
  std::string gen_out_, bench_planners_ = "RRTConnect,BiEST", bench_dir_;
  int bench_runs_ = 5;
  double bench_timeout_ = 5.0;
  // The report's plots of the last benchmark as textures (made on this thread from the
  // pictures the job decoded; remade when another outcome arrives).
  std::vector<unsigned> plot_textures_;
  const Image* plot_key_ = nullptr;
  void freePlotTextures();
  void drawRunTab();
  void startGenerate();
  void startBenchmark();  // a tab of the right panel to bring forward (a dataset opened, a script)
  void addMesh(const std::string& uri);  // numbers the worker's jobs across documents (results of an old one are not taken)
  bool checkCurrent() const { return check_ && check_->revision == ticket_; }
  std::uint64_t composed_check_ = 0;
  PlanningScene world_scene_;
  std::vector<Pose> frames_;
  Picture picture_;
  OrbitCamera camera_;
  bool framed_ = false;
  std::string selected_;   // an object id or a link name
  bool selected_is_link_ = false;
  std::string rename_buffer_;
  // More selected objects (Shift+click, Ctrl+A): the gizmo moves them with the selection as one.
  std::set<std::string> also_selected_;
  bool isSelected(const std::string& id) const { return id == selected_ || also_selected_.count(id) > 0; }
  void selectAlso(const std::string& id) {
    if (selected_.empty() || selected_is_link_) {
      selected_ = id;
      selected_is_link_ = false;
    } else if (id == selected_) {  // deselect the first one: another takes its place
      if (!also_selected_.empty()) {
        selected_ = *also_selected_.begin();
        also_selected_.erase(also_selected_.begin());
      }
    } else if (!also_selected_.erase(id)) {
      also_selected_.insert(id);
    }
    composed_ = UINT64_MAX;
  }
  std::string error_;      // shown in a modal, one line as the CLI prints it
  std::string status_;
  std::vector<std::string> recent_;
  bool force_quit_ = false;
  // Opening another file with unsaved changes asks first.
  std::optional<std::pair<std::string, std::string>> pending_open_;  // file, robot
  void requestOpen(const std::string& file, const std::string& robot = "") {
    if (doc_ && doc_->dirty()) pending_open_ = std::make_pair(file, robot);
    else open(file, robot);
  }
  bool want_quit_ = false, ask_quit_ = false, open_popup_ = false, save_as_popup_ = false;
  std::string path_buffer_;
  bool collision_geometry_ = false, dark_ = false, local_frame_ = false, grid_ = true;
  double snap_ = 0.01;
  Gizmo gizmo_;
  bool dragging_view_ = false;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  bool drag_moved_ = false;
  int shot_width_ = 1920, shot_height_ = 1080, shot_count_ = 0;
  std::string group_;
  // Script.
  std::vector<std::string> script_;
  std::size_t script_line_ = 0;
  int wait_frames_ = 0;
  int script_status_ = 0;
  bool script_quit_ = false;
  std::string capture_request_;
  double fps_ = 0;
  int measure_frames_ = 0, measure_left_ = 0;  // script's measure-fps
  bool measure_orbit_ = false, measure_drag_ = false;
  std::chrono::steady_clock::time_point sleep_until_, wait_deadline_;
 public:
  // Key presses reported by GLFW since the last frame (with their modifiers), for shortcuts.
  std::vector<int> key_taps_;
  bool tap_ctrl_ = false, tap_shift_ = false;
 private:
  // A script's mouse (click X Y): fed to ImGui after the GLFW backend has read the real one.
  bool inject_ = false, inject_down_ = false;
  double inject_x_ = 0, inject_y_ = 0;
  std::chrono::steady_clock::time_point measure_start_;
  int fb_width_ = 1, fb_height_ = 1;
  // The viewport: the window between the panels (top-left origin, pixels).
  int vx_ = 0, vy_ = 0, vw_ = 1, vh_ = 1;
};

int Editor::objectIndex(const std::string& id) const {
  for (std::size_t i = 0; i < world_scene_.objects.size(); ++i)
    if (world_scene_.objects[i].id == id) return static_cast<int>(i);
  return -1;
}

Pose Editor::objectWorldPose(const std::string& id) const {
  const int i = objectIndex(id);
  return i < 0 ? Pose::Identity() : objectPose(world_scene_.objects[static_cast<std::size_t>(i)]);
}

void Editor::setObjectWorldPose(const std::string& id, const Pose& world, const std::string& merge) {
  const int i = objectIndex(id);
  if (i < 0) return;
  const Pose file = frames_[static_cast<std::size_t>(i)].inverse() * world;
  edit([&](EditorDocument& d) { d.setObjectPose(id, file, merge); });
}

bool Editor::open(const std::string& file, const std::string& robot, const std::string& scene) {
  try {
    if (!file.empty()) {
      fs::path f = file;
      const bool dataset = fs::is_directory(f);
      if (dataset) f /= "config.yaml";  // a dataset: its manifest is a problem config
      adopt(EditorDocument::openConfig(f, resolver_));
      rememberRecent(dataset ? file : f.string());
      if (dataset) {
        dataset_dir_ = file;
        dataset_numbers_ = datasetProblemNumbers(dataset_dir_);
        want_tab_ = "Dataset";
        if (!dataset_numbers_.empty()) showProblem(dataset_numbers_.front());
      }
    } else if (!scene.empty()) {
      adopt(EditorDocument::openScene(robot, scene, resolver_));
      rememberRecent(scene);
    } else {
      adopt(EditorDocument::create(robot.empty() ? "panda" : robot));
    }
    recent_ = loadRecent();
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();  // the document stays as it was
    return false;
  }
}

void Editor::adopt(EditorDocument doc) {
  RobotModelPtr model = loadRobot(doc.robot(), resolver_, /*visual_meshes=*/false);
  auto look = RobotLook::create(*model);
  std::shared_ptr<const ArticulatedScene> articulated;
  if (doc.sceneIsUrdf() && doc.config()) articulated = ArticulatedScene::load(doc.config()->scene_file, resolver_);
  articulated_ = std::move(articulated);
  if (articulated_) {
    const auto& d = articulated_->model().defaultPositions();
    urdf_joints_ = Eigen::Map<const VecX>(d.data(), static_cast<Eigen::Index>(d.size()));
  }
  doc_.emplace(std::move(doc));
  model_ = std::move(model);
  look_ = std::move(look);
  check_.reset();
  view_robot_ = RobotStateMsg{};
  dataset_dir_.clear();
  dataset_numbers_.clear();
  dataset_problem_ = 0;
  problem_.reset();
  playing_ = false;
  submitted_ = composed_ = UINT64_MAX;
  first_ticket_ = ticket_ + 1;
  selected_.clear();
  framed_ = false;
  group_.clear();
  if (doc_->config()) group_ = doc_->config()->planning_group;
  if (group_.empty() && !model_->groups().empty()) group_ = model_->groups().front().name;
  status_ = "opened " + (doc_->file().empty() ? std::string("a new document") : doc_->file().string());
}

void Editor::save() {
  if (!doc_) return;
  if (doc_->file().empty()) {
    save_as_popup_ = true;
    return;
  }
  try {
    doc_->save();
    status_ = "saved " + doc_->file().string();
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void Editor::saveAs(const std::string& file) {
  if (!doc_ || file.empty()) return;
  try {
    doc_->saveAs(file);
    rememberRecent(file);
    recent_ = loadRecent();
    status_ = "saved " + file;
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

// F12: the viewport's picture at any size, through the same renderer and composition as
// `mbm render` (no panels).
void Editor::screenshot(const std::string& file, int width, int height) {
  try {
    Camera c = camera_.camera();
    const Image img = renderer_->render(picture_.list, c, {width, height, 4});
    savePng(img, file);
    status_ = "screenshot " + file + " (" + std::to_string(width) + " x " + std::to_string(height) + ")";
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

// The whole window as it is on screen (panels included), read back from the frame just drawn.
void Editor::captureWindow(const std::string& file) {
  using ReadPixels = void (*)(int, int, int, int, unsigned, unsigned, void*);
  using PixelStore = void (*)(unsigned, int);
  using ReadBuffer = void (*)(unsigned);
  auto read = reinterpret_cast<ReadPixels>(glfwGetProcAddress("glReadPixels"));
  auto store = reinterpret_cast<PixelStore>(glfwGetProcAddress("glPixelStorei"));
  auto buffer = reinterpret_cast<ReadBuffer>(glfwGetProcAddress("glReadBuffer"));
  const unsigned kBack = 0x0405, kRgba = 0x1908, kUnsignedByte = 0x1401, kPackAlignment = 0x0D05;
  buffer(kBack);
  store(kPackAlignment, 1);
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(fb_width_) * fb_height_ * 4);
  read(0, 0, fb_width_, fb_height_, kRgba, kUnsignedByte, rows.data());
  Image img(fb_width_, fb_height_);
  const std::size_t row = static_cast<std::size_t>(fb_width_) * 4;
  for (int y = 0; y < fb_height_; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(fb_height_ - 1 - y) * row, row, img.at(0, y));
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
  try {
    savePng(img, file);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

// After an edit: a new world scene, a collision check on the worker, and a new draw list
// (with the newest collisions the worker has given).
void Editor::refresh() {
  if (!doc_) return;
  if (auto r = worker_.take(std::max(first_ticket_, check_ ? check_->revision + 1 : 0))) {
    check_ = std::move(r);
  }
  const std::uint64_t rev = doc_->revision();
  if (submitted_ != rev) {
    try {
      world_scene_ = worldScene(*doc_, model_, &frames_);
      if (!view_robot_.empty()) {
        for (std::size_t i = 0; i < view_robot_.joint_names.size(); ++i) {
          auto& rs = world_scene_.robot_state;
          const auto it = std::find(rs.joint_names.begin(), rs.joint_names.end(), view_robot_.joint_names[i]);
          if (it == rs.joint_names.end()) {
            rs.joint_names.push_back(view_robot_.joint_names[i]);
            rs.joint_positions.push_back(view_robot_.joint_positions[i]);
          } else {
            rs.joint_positions[static_cast<std::size_t>(it - rs.joint_names.begin())] = view_robot_.joint_positions[i];
          }
        }
      }
      if (articulated_) {
        PlanningScene links = articulated_->at(urdf_joints_);
        const Pose& base = doc_->contents().base_offset;
        for (CollisionObject& o : links.objects) {
          moveObjectGlobal(o, base);
          world_scene_.objects.push_back(std::move(o));
        }
        frames_.resize(world_scene_.objects.size(), Pose::Identity());
      }
      worker_.submit(++ticket_, model_, world_scene_);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    submitted_ = rev;
  }
  updateProbe();
  if (preview_ghosts_ && preview_.done() != preview_shown_) composed_ = UINT64_MAX;
  const std::uint64_t check_rev = check_ ? check_->revision : 0;
  if (dataset_problem_ > 0 && problem_) {
    if (composed_ != rev || playing_ || composed_check_ != UINT64_MAX - 1) {
      ProblemData p = *problem_;
      PictureOptions o;
      o.state = PictureState::Both;
      o.collision_geometry = collision_geometry_;
      o.legend = false;
      o.background = dark_ ? DrawList::Background::Dark : DrawList::Background::Light;
      if (!p.path.empty() && p.request && play_t_ > 0) {
        // The robot at play_t_ along the stored path (equal time per waypoint), goal as a ghost.
        const double u = play_t_ * static_cast<double>(p.path.size() - 1);
        const std::size_t i = std::min(static_cast<std::size_t>(u), p.path.size() - 1);
        const std::size_t j = std::min(i + 1, p.path.size() - 1);
        const VecX q = p.path[i] + (u - static_cast<double>(i)) * (p.path[j] - p.path[i]);
        RobotStateMsg& st = p.request->start_state;
        for (std::size_t k = 0; k < p.path_joints.size(); ++k) {
          const auto it = std::find(st.joint_names.begin(), st.joint_names.end(), p.path_joints[k]);
          if (it == st.joint_names.end()) {
            st.joint_names.push_back(p.path_joints[k]);
            st.joint_positions.push_back(q[static_cast<Eigen::Index>(k)]);
          } else {
            st.joint_positions[static_cast<std::size_t>(it - st.joint_names.begin())] = q[static_cast<Eigen::Index>(k)];
          }
        }
      }
      try {
        picture_ = composeProblem(p, o);
      } catch (const std::exception& e) {
        error_ = e.what();
        dataset_problem_ = 0;
      }
      picture_.list.grid = grid_;
      composed_ = rev;
      composed_check_ = UINT64_MAX - 1;
      ++compose_count_;
      if (!framed_) {
        frameAll(NamedView::Iso);
        framed_ = true;
      }
    }
    return;
  }
  if (composed_ != rev || composed_check_ != check_rev) {
    ProblemData p;
    p.model = model_;
    p.look = look_;
    p.scene = world_scene_;
    p.label = doc_->file().filename().string();
    PictureOptions o;
    o.state = PictureState::Start;
    o.collision_geometry = collision_geometry_;
    o.legend = false;
    o.background = dark_ ? DrawList::Background::Dark : DrawList::Background::Light;
    o.known_start_collisions = check_ ? check_->colliding : std::set<std::string>{};
    try {
      picture_ = composeProblem(p, o);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    addQueryItems();
    if (preview_ghosts_) {
      // The variation preview's sampled scenes: their objects as one translucent ghost each.
      const VariationPreview::Results pr = preview_.results();
      int ghost = 20;
      for (const auto& sample : pr.samples) {
        ++ghost;
        for (const CollisionObject& o : sample.scene.objects)
          for (std::size_t k = 0; k < o.shapes.size(); ++k)
            picture_.list.items.push_back({meshForShape(o.shapes[k]), o.pose * o.shape_poses[k], Vec3::Ones(),
                                           {0.35f, 0.45f, 0.85f, 0.12f}, false, ghost, 0, false});
      }
      preview_shown_ = pr.samples.size();
    }
    // The selection, tinted blue.
    if (!selected_.empty())
      for (DrawItem& item : picture_.list.items) {
        if (item.id == 0 || item.id > picture_.id_names.size()) continue;
        const std::string& n = picture_.id_names[item.id - 1];
        const bool object = n.rfind("object:", 0) == 0 && also_selected_.count(n.substr(7));
        if (object || n == "object:" + selected_ || n == "start:" + selected_ || n == "attached:" + selected_) {
          item.colour = {0.25f, 0.55f, 0.95f, item.colour[3]};
          item.mesh_colours = false;
        }
      }
    picture_.list.grid = grid_;
    composed_ = rev;
    composed_check_ = check_rev;
    ++compose_count_;
    if (!framed_) {
      frameAll(NamedView::Iso);
      framed_ = true;
    }
  }
}

// A mesh object at the view's centre, its file as written (a path or package:// URI).
void Editor::addMesh(const std::string& uri) {
  if (!doc_ || uri.empty()) return;
  try {
    Shape s;
    s.type = Shape::Type::Mesh;
    s.mesh_resource = uri;
    s.mesh_file = resolver_.resolve(uri, doc_->file().empty() ? fs::current_path() / "x" : doc_->file());
    s.mesh = loadMeshFile(s.mesh_file);
    Pose at = Pose::Identity();
    at.translation() = camera_.target;
    edit([&](EditorDocument& d) { selected_ = d.addObject(s, at, fs::path(s.mesh_file).stem().string()); });
    selected_is_link_ = false;
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void Editor::showProblem(int n) {
  try {
    problem_ = loadDatasetProblem(dataset_dir_, n, resolver_, model_, look_);
    dataset_problem_ = n;
    play_t_ = 0;
    playing_ = false;
    composed_ = UINT64_MAX;
    status_ = problem_->label + (problem_->path.empty() ? " (no stored path)" : "");
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void Editor::drawDatasetTab() {
  ImGui::TextWrapped("%s: %zu problems", dataset_dir_.filename().string().c_str(), dataset_numbers_.size());
  if (ImGui::RadioButton("edit the config", dataset_problem_ == 0)) {
    dataset_problem_ = 0;
    playing_ = false;
    composed_ = UINT64_MAX;
  }
  ImGui::BeginChild("problems", ImVec2(0, 180), true);
  for (int n : dataset_numbers_) {
    const std::string label = "problem " + std::to_string(n);
    if (ImGui::Selectable(label.c_str(), dataset_problem_ == n)) showProblem(n);
  }
  ImGui::EndChild();
  if (dataset_problem_ == 0 || !problem_) return;
  ImGui::TextUnformatted("start solid, goal as a teal ghost");
  if (problem_->path.empty()) {
    ImGui::TextDisabled("no stored path (pathNNNN.yaml)");
    return;
  }
  ImGui::Text("path: %zu waypoints", problem_->path.size());
  float t = static_cast<float>(play_t_);
  if (ImGui::SliderFloat("timeline", &t, 0.0f, 1.0f, "%.2f")) {
    play_t_ = t;
    playing_ = false;
  }
  if (ImGui::Button(playing_ ? "Pause" : "Play")) {
    if (!playing_ && play_t_ >= 1.0) play_t_ = 0;
    playing_ = !playing_;
  }
  ImGui::SameLine();
  float sp = static_cast<float>(speed_);
  ImGui::SetNextItemWidth(140);
  if (ImGui::SliderFloat("speed", &sp, 0.1f, 4.0f, "%.1fx")) speed_ = sp;
}

void Editor::drawViewport() {
  const Camera c = camera_.camera();
  std::vector<double> key{static_cast<double>(compose_count_), c.eye.x(), c.eye.y(), c.eye.z(), c.target.x(),
                          c.target.y(), c.target.z(), c.orthographic ? 1.0 : 0.0, static_cast<double>(vw_),
                          static_cast<double>(vh_), static_cast<double>(vx_), static_cast<double>(vy_),
                          static_cast<double>(fb_height_)};
  const auto now = std::chrono::steady_clock::now();
  const int gl_y = fb_height_ - vy_ - vh_;
  if (key != view_key_) {
    view_key_ = std::move(key);
    view_changed_ = now;
    view_smooth_ = false;
    renderer_->renderViewport(0, picture_.list, c, vw_, vh_, vx_, gl_y, 1);
  } else if (!view_smooth_ && now - view_changed_ > std::chrono::milliseconds(250)) {
    view_smooth_ = true;
    renderer_->renderViewport(0, picture_.list, c, vw_, vh_, vx_, gl_y, 4);
  } else {
    renderer_->presentViewport(0, vx_, gl_y);
  }
}

void Editor::frameAll(NamedView view) {
  camera_.frame(view, picture_.lo, picture_.hi, static_cast<double>(vw_) / vh_);
}

void Editor::frameSelection() {
  if (selected_.empty() || selected_is_link_) {
    frameAll(NamedView::Iso);
    return;
  }
  const int i = objectIndex(selected_);
  if (i < 0) return;
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  const CollisionObject& o = world_scene_.objects[static_cast<std::size_t>(i)];
  for (std::size_t s = 0; s < o.shapes.size(); ++s) {
    const Vec3 c = (o.pose * o.shape_poses[s]).translation();
    double r = 0.1;
    if (!o.shapes[s].dimensions.empty())
      r = *std::max_element(o.shapes[s].dimensions.begin(), o.shapes[s].dimensions.end());
    lo = lo.cwiseMin(c - Vec3::Constant(r));
    hi = hi.cwiseMax(c + Vec3::Constant(r));
  }
  camera_.frame(lo, hi, static_cast<double>(vw_) / vh_);
}

void Editor::drawMenu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New")) requestOpen("", model_ ? doc_->robot() : "panda");
    if (ImGui::MenuItem("Open...", "Ctrl+O")) open_popup_ = true;
    if (ImGui::BeginMenu("Open recent", !recent_.empty())) {
      for (const std::string& r : recent_)
        if (ImGui::MenuItem(r.c_str())) requestOpen(r);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, doc_.has_value())) save();
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S", false, doc_.has_value())) save_as_popup_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) {
      const std::string f = "mbm-screenshot-" + std::to_string(++shot_count_) + ".png";
      screenshot(f, shot_width_, shot_height_);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) want_quit_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = doc_ && doc_->canUndo() ? "Undo " + doc_->undoLabel() : "Undo";
    const std::string r = doc_ && doc_->canRedo() ? "Redo " + doc_->redoLabel() : "Redo";
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc_ && doc_->canUndo())) doc_->undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, doc_ && doc_->canRedo())) doc_->redo();
    ImGui::Separator();
    const bool obj = !selected_.empty() && !selected_is_link_;
    if (ImGui::MenuItem("Select all objects", "Ctrl+A", false, doc_ && !doc_->sceneIsUrdf())) selectAll();
    if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, obj))
      edit([&](EditorDocument& d) { selected_ = d.duplicateObject(selected_); });
    if (ImGui::MenuItem("Delete", "Del", false, obj)) {
      edit([&](EditorDocument& d) { d.deleteObject(selected_); });
      selected_.clear();
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(100);
    float snap_cm = static_cast<float>(snap_ * 100);
    if (ImGui::InputFloat("snap (cm)", &snap_cm, 0.5f, 1.0f, "%.1f")) snap_ = std::max(0.0f, snap_cm) / 100.0;
    ImGui::SetNextItemWidth(100);
    float snap_deg = static_cast<float>(snap_deg_);
    if (ImGui::InputFloat("snap (deg)", &snap_deg, 1.0f, 5.0f, "%.0f")) snap_deg_ = std::max(0.0f, snap_deg);
    ImGui::Checkbox("gizmo in the object's frame", &local_frame_);
    if (ImGui::MenuItem("Move gizmo", "W", !rotate_mode_)) rotate_mode_ = false;
    if (ImGui::MenuItem("Rotate gizmo", "R", rotate_mode_)) rotate_mode_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Iso", "1")) frameAll(NamedView::Iso);
    if (ImGui::MenuItem("Front", "2")) frameAll(NamedView::Front);
    if (ImGui::MenuItem("Side", "3")) frameAll(NamedView::Side);
    if (ImGui::MenuItem("Top", "4")) frameAll(NamedView::Top);
    if (ImGui::MenuItem("Frame selection", "F")) frameSelection();
    ImGui::Separator();
    ImGui::MenuItem("Orthographic", "5", &camera_.orthographic);
    if (ImGui::MenuItem("Collision geometry", nullptr, &collision_geometry_)) composed_ = UINT64_MAX;
    if (ImGui::MenuItem("Dark background", nullptr, &dark_)) composed_ = UINT64_MAX;
    if (ImGui::MenuItem("Floor grid", "G", &grid_)) composed_ = UINT64_MAX;
    ImGui::Separator();
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("screenshot width", &shot_width_, 0);
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("screenshot height", &shot_height_, 0);
    shot_width_ = std::clamp(shot_width_, 16, kMaxPictureSide);
    shot_height_ = std::clamp(shot_height_, 16, kMaxPictureSide);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::TextUnformatted("Viewport: left-drag orbits, right- or middle-drag pans, wheel zooms;");
    ImGui::TextUnformatted("click selects an object or a link; drag the arrows to move the selection.");
    ImGui::TextUnformatted("Keys: W move / R rotate gizmo, F frame selection, 1-4 views, 5 orthographic, arrows orbit, +/- zoom,");
    ImGui::TextUnformatted("Ctrl+Z undo, Ctrl+Shift+Z redo, Ctrl+S save, Ctrl+D duplicate, Del delete, F12 screenshot.");
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Editor::drawScenePanel() {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top));
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, static_cast<float>(fb_height_) - top - ImGui::GetFrameHeight()));
  ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (!doc_) {
    ImGui::TextUnformatted("No document: File > Open");
    ImGui::End();
    return;
  }
  const bool urdf = doc_->sceneIsUrdf();
  ImGui::TextDisabled("%s", doc_->file().empty() ? "(new)" : doc_->file().filename().string().c_str());
  if (urdf) ImGui::TextWrapped("A URDF scene: its links are shown; edit the URDF to change them.");
  if (!urdf) {
    const auto add = [&](Shape::Type type, std::vector<double> dims, const char* name) {
      Shape s;
      s.type = type;
      s.dimensions = std::move(dims);
      Pose at = Pose::Identity();
      at.translation() = camera_.target;
      edit([&](EditorDocument& d) {
        const int n = static_cast<int>(d.scene().objects.size());
        (void)n;
        selected_ = d.addObject(s, at, name);
        selected_is_link_ = false;
      });
    };
    if (ImGui::Button("+ box")) add(Shape::Type::Box, {0.1, 0.1, 0.1}, "box");
    ImGui::SameLine();
    if (ImGui::Button("+ sphere")) add(Shape::Type::Sphere, {0.05}, "sphere");
    ImGui::SameLine();
    if (ImGui::Button("+ cylinder")) add(Shape::Type::Cylinder, {0.12, 0.03}, "cylinder");
    ImGui::SameLine();
    if (ImGui::Button("+ mesh")) {
      mesh_popup_ = true;
      path_buffer_.clear();
    }
  }
  ImGui::Separator();
  ImGui::BeginChild("objects", ImVec2(0, ImGui::GetContentRegionAvail().y * 0.45f), true);
  for (const CollisionObject& o : doc_->scene().objects) {
    const bool hit = check_ && check_->colliding.count(o.id);
    if (hit) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.2f, 0.15f, 1));
    if (ImGui::Selectable(o.id.c_str(), isSelected(o.id) && !selected_is_link_)) {
      if (ImGui::GetIO().KeyShift || ImGui::GetIO().KeyCtrl) {
        selectAlso(o.id);
      } else {
        selected_ = o.id;
        also_selected_.clear();
        selected_is_link_ = false;
        composed_ = UINT64_MAX;
      }
    }
    if (hit) ImGui::PopStyleColor();
  }
  if (urdf)
    for (const CollisionObject& o : world_scene_.objects) ImGui::BulletText("%s", o.id.c_str());
  ImGui::EndChild();
  if (articulated_) {
    ImGui::TextUnformatted("Scene joints (doors, drawers)");
    const RobotModel& m = articulated_->model();
    for (int v = 0; v < m.variableCount(); ++v) {
      const JointModel& j = m.joint(m.variableJoint(v));
      double q = urdf_joints_[v], lo = j.lower, hi = j.upper;
      if (ImGui::SliderScalar(j.name.c_str(), ImGuiDataType_Double, &q, &lo, &hi, "%.2f")) {
        urdf_joints_[v] = q;
        submitted_ = UINT64_MAX;  // a new world scene and collision check
      }
    }
  }
  drawInspector();
  ImGui::End();
}

void Editor::drawInspector() {
  ImGui::TextUnformatted("Inspector");
  ImGui::Separator();
  if (selected_.empty()) {
    ImGui::TextDisabled("Click an object or a link to select it.");
    return;
  }
  if (selected_is_link_) {
    ImGui::Text("robot link %s", selected_.c_str());
    return;
  }
  const CollisionObject* o = doc_->scene().findObject(selected_);
  if (!o) {
    ImGui::TextDisabled("%s is not an object of the scene", selected_.c_str());
    return;
  }
  if (!also_selected_.empty())
    ImGui::TextColored(ImVec4(0.2f, 0.45f, 0.85f, 1), "%zu objects selected: the gizmo moves them together",
                       also_selected_.size() + 1);
  if (rename_buffer_.empty()) rename_buffer_ = o->id;
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputText("name", &rename_buffer_, ImGuiInputTextFlags_EnterReturnsTrue) && rename_buffer_ != o->id) {
    const std::string old = o->id, now = rename_buffer_;
    edit([&](EditorDocument& d) {
      d.renameObject(old, now);
      selected_ = now;
    });
    return;
  }
  if (!ImGui::IsItemActive()) rename_buffer_ = o->id;
  // Pose in the scene file's frame: xyz (m) and rpy (degrees).
  const Pose p = objectPose(*o);
  Vec3 xyz = p.translation();
  Vec3 rpy = rpyOf(p) / kDeg;
  bool changed = ImGui::DragScalarN("xyz (m)", ImGuiDataType_Double, xyz.data(), 3, 0.002f, nullptr, nullptr, "%.3f");
  changed |= ImGui::DragScalarN("rpy (deg)", ImGuiDataType_Double, rpy.data(), 3, 0.5f, nullptr, nullptr, "%.1f");
  if (changed) {
    const std::string id = o->id;
    edit([&](EditorDocument& d) { d.setObjectPose(id, poseOf(xyz, rpy * kDeg), "inspect " + id); });
    o = doc_->scene().findObject(selected_);
    if (!o) return;
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
  for (std::size_t s = 0; s < o->shapes.size(); ++s) {
    const Shape& sh = o->shapes[s];
    ImGui::PushID(static_cast<int>(s));
    ImGui::Text("shape %zu: %s", s + 1, to_string(sh.type).c_str());
    if (sh.type != Shape::Type::Mesh && sh.type != Shape::Type::Plane && !sh.dimensions.empty()) {
      std::vector<double> dims = sh.dimensions;
      const char* label = sh.type == Shape::Type::Box ? "size x y z" : sh.type == Shape::Type::Sphere ? "radius" : "height, radius";
      if (ImGui::DragScalarN(label, ImGuiDataType_Double, dims.data(), static_cast<int>(dims.size()), 0.002f, nullptr,
                             nullptr, "%.3f")) {
        for (double& d : dims) d = std::max(d, 0.001);
        const std::string id = o->id;
        edit([&](EditorDocument& d) { d.setShapeDimensions(id, s, dims, "size " + id); });
        o = doc_->scene().findObject(selected_);
      }
      if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
    } else if (sh.type == Shape::Type::Mesh) {
      ImGui::TextDisabled("%s", sh.mesh_file.empty() ? "(inline mesh)" : sh.mesh_file.filename().string().c_str());
    }
    ImGui::PopID();
    if (!o) return;
  }
  if (ImGui::Button("Duplicate")) edit([&](EditorDocument& d) { selected_ = d.duplicateObject(selected_); });
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    edit([&](EditorDocument& d) { d.deleteObject(selected_); });
    selected_.clear();
  }
}

void Editor::drawRightPanel() {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(fb_width_) - kRightWidth, top));
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, static_cast<float>(fb_height_) - top - ImGui::GetFrameHeight()));
  ImGui::Begin("Problem", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (doc_ && ImGui::BeginTabBar("tabs")) {
    const auto tab = [&](const char* name) {
      const bool select = want_tab_ == name;
      const bool open = ImGui::BeginTabItem(name, nullptr, select ? ImGuiTabItemFlags_SetSelected : 0);
      if (select) want_tab_.clear();
      return open;
    };
    if (!dataset_dir_.empty() && tab("Dataset")) {
      drawDatasetTab();
      ImGui::EndTabItem();
    }
    if (tab("Robot")) {
      drawRobotTab();
      ImGui::EndTabItem();
    }
    if (tab("Queries")) {
      drawQueriesTab();
      ImGui::EndTabItem();
    }
    if (tab("Variation")) {
      drawVariationTab();
      ImGui::EndTabItem();
    }
    if (tab("Run")) {
      drawRunTab();
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void Editor::drawRobotTab() {
  ImGui::Text("%s (%d joints)", model_->name().c_str(), static_cast<int>(model_->variableCount()));
  if (ImGui::BeginCombo("group", group_.c_str())) {
    for (const GroupModel& g : model_->groups())
      if (ImGui::Selectable(g.name.c_str(), g.name == group_)) group_ = g.name;
    ImGui::EndCombo();
  }
  const GroupModel* group = model_->findGroup(group_);
  // The scene's robot state, joint by joint (a scene edit: undo takes it back).
  KinematicState state(model_);
  if (!world_scene_.robot_state.empty()) {
    setWarningsEnabled(false);
    state.apply(world_scene_.robot_state, "scene robot_state");
    setWarningsEnabled(true);
  }
  if (doc_->sceneIsUrdf()) ImGui::TextDisabled("a URDF scene keeps no robot state: the joints are a view");
  if (group) {
    for (std::size_t k = 0; k < group->active_joints.size(); ++k) {
      const JointModel& j = model_->joint(group->active_joints[k]);
      const int v = group->variables[k];
      double q = state.position(v);
      double lo = j.wraps() ? -std::numbers::pi : j.lower, hi = j.wraps() ? std::numbers::pi : j.upper;
      if (ImGui::SliderScalar(j.name.c_str(), ImGuiDataType_Double, &q, &lo, &hi, "%.3f")) {
        const std::string name = j.name;
        setJoints({name}, {q}, "joint " + name);
      }
      if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
    }
    for (const GroupState& s : model_->groupStates()) {
      if (s.group != group_) continue;
      if (ImGui::Button(s.name.c_str())) {
        std::vector<std::string> names;
        std::vector<double> values;
        for (const auto& [n, val] : s.values) {
          names.push_back(n);
          values.push_back(val);
        }
        setJoints(names, values, "");
      }
      ImGui::SameLine();
    }
    ImGui::NewLine();
  }
  ImGui::Separator();
  ImGui::TextUnformatted("base_offset (moves the scene)");
  const Pose b = doc_->contents().base_offset;
  Vec3 xyz = b.translation(), rpy = rpyOf(b) / kDeg;
  bool changed = ImGui::DragScalarN("xyz##base", ImGuiDataType_Double, xyz.data(), 3, 0.002f, nullptr, nullptr, "%.3f");
  changed |= ImGui::DragScalarN("rpy##base", ImGuiDataType_Double, rpy.data(), 3, 0.5f, nullptr, nullptr, "%.1f");
  if (changed) edit([&](EditorDocument& d) { d.setBaseOffset(poseOf(xyz, rpy * kDeg), "base offset"); });
  if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
  ImGui::Separator();
  if (!checkCurrent()) ImGui::TextDisabled("checking collisions...");
  else if (check_->contacts.empty()) ImGui::TextColored(ImVec4(0.1f, 0.6f, 0.3f, 1), "no contacts (%.0f ms)", check_->seconds * 1e3);
  else ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "%zu contacts", check_->contacts.size());
  if (check_)
    for (const Contact& c : check_->contacts)
      ImGui::BulletText("%s - %s  %.1f mm", c.body_a.c_str(), c.body_b.c_str(), c.depth * 1e3);
}

void Editor::drawQueriesTab() {
  if (!doc_->config()) {
    ImGui::TextWrapped("Queries need a problem config (its planning group and end-effector offset): File > Save as.");
    return;
  }
  for (int list = 0; list < 2; ++list) {
    const bool goal = list == 0;
    const auto& qs = goal ? doc_->queries().goal : doc_->queries().start;
    ImGui::Text("%s queries (%zu)", goal ? "goal" : "start", qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const std::string label = qs[i].object + " / " + qs[i].tag + "##" + std::to_string(list) + "_" + std::to_string(i);
      if (ImGui::Selectable(label.c_str(), query_goal_ == goal && query_index_ == static_cast<int>(i))) {
        query_goal_ = goal;
        query_index_ = static_cast<int>(i);
        gizmo_on_query_ = true;
        probe_revision_ = UINT64_MAX;  // ask again
      }
    }
  }
  const auto& qs = query_goal_ ? doc_->queries().goal : doc_->queries().start;
  if (query_index_ < 0 || query_index_ >= static_cast<int>(qs.size())) {
    ImGui::TextDisabled("Select a query to place its grasp frame and see IK reach it.");
    return;
  }
  ImGui::Separator();
  const std::size_t i = static_cast<std::size_t>(query_index_);
  ObjectQuery q = qs[i];
  ImGui::Text("%s query %s", query_goal_ ? "goal" : "start", q.name().c_str());
  ImGui::Checkbox("gizmo moves the grasp frame", &gizmo_on_query_);
  ImGui::TextDisabled("offset: the grasp frame in %s's frame", q.object.c_str());
  Vec3 xyz = q.offset.translation(), rpy = rpyOf(q.offset) / kDeg;
  bool changed = ImGui::DragScalarN("offset xyz", ImGuiDataType_Double, xyz.data(), 3, 0.002f, nullptr, nullptr, "%.3f");
  changed |= ImGui::DragScalarN("offset rpy", ImGuiDataType_Double, rpy.data(), 3, 0.5f, nullptr, nullptr, "%.1f");
  changed |= ImGui::DragScalarN("position tol (m)", ImGuiDataType_Double, q.position_tolerance.data(), 3, 0.001f, nullptr,
                                nullptr, "%.3f");
  changed |= ImGui::DragScalarN("orientation tol (rad)", ImGuiDataType_Double, q.orientation_tolerance.data(), 3, 0.005f,
                                nullptr, nullptr, "%.3f");
  if (changed) {
    q.offset = poseOf(xyz, rpy * kDeg);
    q.position_tolerance = q.position_tolerance.cwiseMax(0.0);
    q.orientation_tolerance = q.orientation_tolerance.cwiseMax(0.0);
    edit([&](EditorDocument& d) { d.setQuery(query_goal_, i, q, "query " + q.name()); });
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
  const auto& ee = doc_->contents().ee_offsets;
  for (std::size_t k = 0; k < ee.size(); ++k) {
    // One per end-effector (several for multi-tip configs: each tip's own offset).
    EeOffset e = ee[k];
    ImGui::PushID(static_cast<int>(k) + 500);
    ImGui::TextDisabled("ee_offset%s%s", e.tip.empty() ? "" : " of ", e.tip.c_str());
    Vec3 ex = e.offset.translation(), er = rpyOf(e.offset) / kDeg;
    bool ec = ImGui::DragScalarN("xyz##ee", ImGuiDataType_Double, ex.data(), 3, 0.002f, nullptr, nullptr, "%.3f");
    ec |= ImGui::DragScalarN("rpy##ee", ImGuiDataType_Double, er.data(), 3, 0.5f, nullptr, nullptr, "%.1f");
    if (ec) {
      e.offset = poseOf(ex, er * kDeg);
      edit([&](EditorDocument& d) { d.setEeOffset(k, e, "ee_offset " + std::to_string(k)); });
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
    ImGui::PopID();
  }
  ImGui::Separator();
  if (!probe_result_ || probe_revision_ != doc_->revision() || probe_shown_ != probe_ticket_) {
    ImGui::TextDisabled("solving IK...");
  } else if (probe_result_->ok) {
    ImGui::TextColored(ImVec4(0.1f, 0.6f, 0.25f, 1), "IK: reached (%d restarts, %.0f ms)", probe_result_->attempts,
                       probe_latency_ * 1e3);
  } else {
    ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "IK: %s", probe_result_->reason.c_str());
  }
}

// Asks the probe for the selected query after every edit; takes its newest answer.
void Editor::updateProbe() {
  if (!doc_ || !doc_->config() || query_index_ < 0 || dataset_problem_ > 0) return;
  if (probe_revision_ != doc_->revision()) {
    try {
      if (auto problem = editorProblem(*doc_, resolver_, model_)) {
        QueryProbe::Request r;
        r.ticket = ++probe_ticket_;
        r.problem = std::move(*problem);
        r.goal = query_goal_;
        r.index = static_cast<std::size_t>(query_index_);
        // No seed state: IK starts from the robot's default state, as generation does (the
        // scene's own robot state may hold other finger positions).
        probe_.submit(std::move(r));
        probe_sent_ = std::chrono::steady_clock::now();
      }
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    probe_revision_ = doc_->revision();
  }
  if (auto r = probe_.take(probe_shown_ + 1)) {
    probe_shown_ = r->ticket;
    probe_result_ = std::move(r);
    if (probe_shown_ == probe_ticket_)
      probe_latency_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - probe_sent_).count();
    composed_ = UINT64_MAX;  // draw the answer
  }
}

Pose Editor::queryWorldPose() const {
  const auto& qs = query_goal_ ? doc_->queries().goal : doc_->queries().start;
  if (query_index_ < 0 || query_index_ >= static_cast<int>(qs.size())) return Pose::Identity();
  const ObjectQuery& q = qs[static_cast<std::size_t>(query_index_)];
  return objectWorldPose(q.object) * q.offset;
}

void Editor::setQueryWorldPose(const Pose& world, const std::string& merge) {
  const auto& qs = query_goal_ ? doc_->queries().goal : doc_->queries().start;
  if (query_index_ < 0 || query_index_ >= static_cast<int>(qs.size())) return;
  ObjectQuery q = qs[static_cast<std::size_t>(query_index_)];
  q.offset = objectWorldPose(q.object).inverse() * world;
  edit([&](EditorDocument& d) { d.setQuery(query_goal_, static_cast<std::size_t>(query_index_), q, merge); });
}

// The selected query on the picture: its grasp frame, the tolerance box, and the robot where
// IK put it (a green ghost when reached, red with the reason otherwise).
void Editor::addQueryItems() {
  const auto& qs = query_goal_ ? doc_->queries().goal : doc_->queries().start;
  if (query_index_ < 0 || query_index_ >= static_cast<int>(qs.size()) || dataset_problem_ > 0) return;
  const ObjectQuery& q = qs[static_cast<std::size_t>(query_index_)];
  const Pose T = queryWorldPose();
  const double L = 0.08;
  for (int a = 0; a < 3; ++a) {
    Shape cyl;
    cyl.type = Shape::Type::Cylinder;
    cyl.dimensions = {L, 0.004};
    Pose p = T;
    const Vec3 axis = T.linear().col(a);
    p.linear() = T.linear() * Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), Vec3::Unit(a)).toRotationMatrix();
    p.translation() = T.translation() + 0.5 * L * axis;
    std::array<float, 4> c{a == 0 ? 0.9f : 0.1f, a == 1 ? 0.75f : 0.1f, a == 2 ? 0.9f : 0.1f, 1.0f};
    picture_.list.items.push_back({meshForShape(cyl), p, Vec3::Ones(), c, false, 0, 0, true});
  }
  // The orientation tolerance: about each axis of the frame, a translucent cone around the
  // two other axes, as far as they may turn (the tolerance's angle, at least 2 degrees).
  for (int a = 0; a < 3; ++a) {
    const double tol = std::clamp(std::max(q.orientation_tolerance[(a + 1) % 3], q.orientation_tolerance[(a + 2) % 3]),
                                  2 * kDeg, 80 * kDeg);
    const double h = 0.06;
    Shape cone;
    cone.type = Shape::Type::Cone;
    cone.dimensions = {h, h * std::tan(tol)};
    Pose p = T;
    // A cone's apex is at +z/2 (shape_msgs): flip it so the apex sits on the frame's origin.
    p.linear() = T.linear() * Eigen::Quaterniond::FromTwoVectors(-Vec3::UnitZ(), Vec3::Unit(a)).toRotationMatrix();
    p.translation() = T.translation() + 0.5 * h * Vec3(T.linear().col(a));
    std::array<float, 4> c{a == 0 ? 0.9f : 0.2f, a == 1 ? 0.75f : 0.2f, a == 2 ? 0.9f : 0.2f, 0.22f};
    picture_.list.items.push_back({meshForShape(cone), p, Vec3::Ones(), c, false, 40 + a, 0, false});
  }
  Shape box;
  box.type = Shape::Type::Box;
  box.dimensions = {std::max(q.position_tolerance.x(), 0.004), std::max(q.position_tolerance.y(), 0.004),
                    std::max(q.position_tolerance.z(), 0.004)};
  Pose region = Pose::Identity();  // axis-aligned in the world, as the original's IK region
  region.translation() = T.translation();
  picture_.list.items.push_back({meshForShape(box), region, Vec3::Ones(), {0.98f, 0.82f, 0.1f, 0.45f}});
  if (!probe_result_ || probe_result_->joint_names.empty()) return;
  KinematicState s(model_);
  s.setNamedPositions(probe_result_->joint_names, probe_result_->joint_values, "IK");
  forwardKinematics(*model_, s);
  const std::array<float, 4> colour = probe_result_->ok ? std::array<float, 4>{0.15f, 0.8f, 0.3f, 0.45f}
                                                        : std::array<float, 4>{0.9f, 0.15f, 0.1f, 0.45f};
  const auto& pieces = collision_geometry_ ? look_->collision() : look_->visual();
  for (std::size_t l = 0; l < pieces.size(); ++l)
    for (const LinkPiece& piece : pieces[l])
      picture_.list.items.push_back(
          {piece.mesh, s.linkPose(static_cast<int>(l)) * piece.origin, Vec3::Ones(), colour, false, 7, 0, false});
}

void Editor::drawVariationTab() {
  const auto& vs = doc_->variations();
  for (std::size_t i = 0; i < vs.size(); ++i) {
    Variation v = vs[i];
    ImGui::PushID(static_cast<int>(i));
    std::string names;
    for (const auto& n : v.names) names += (names.empty() ? "" : ", ") + n;
    if (ImGui::TreeNode("v", "%s (%s)", names.c_str(), v.type == Variation::Type::Uniform ? "uniform" : "gaussian")) {
      bool changed = ImGui::DragScalarN("position (m)", ImGuiDataType_Double, v.position.data(), 3, 0.002f, nullptr,
                                        nullptr, "%.3f");
      changed |= ImGui::DragScalarN("rpy (rad)", ImGuiDataType_Double, v.orientation.data(), 3, 0.005f, nullptr, nullptr,
                                    "%.3f");
      int type = v.type == Variation::Type::Uniform ? 0 : 1;
      changed |= ImGui::Combo("type", &type, "uniform\0gaussian\0");
      if (changed) {
        v.type = type == 0 ? Variation::Type::Uniform : Variation::Type::Gaussian;
        v.position = v.position.cwiseMax(0.0);
        v.orientation = v.orientation.cwiseMax(0.0);
        edit([&](EditorDocument& d) { d.setVariation(i, v, "variation " + std::to_string(i)); });
      }
      if (ImGui::IsItemDeactivatedAfterEdit()) doc_->endMerge();
      if (ImGui::Button("remove")) edit([&](EditorDocument& d) { d.deleteVariation(i); });
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Preview: scenes drawn from the variation, as generation draws them");
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("samples", &preview_n_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::InputInt("seed", &preview_seed_);
  preview_n_ = std::clamp(preview_n_, 1, 200);
  const bool running = preview_.state() == JobState::Running;
  if (!running && ImGui::Button("Preview") && doc_->config()) {
    if (auto problem = editorProblem(*doc_, resolver_, model_))
      preview_.start(std::move(*problem), static_cast<std::size_t>(preview_n_), static_cast<std::uint64_t>(preview_seed_));
    preview_shown_ = 0;
  }
  if (running) {
    ImGui::ProgressBar(static_cast<float>(preview_.done()) / std::max<std::size_t>(1, preview_.total()), ImVec2(200, 0));
    ImGui::SameLine();
    if (ImGui::Button("Cancel##preview")) preview_.cancel();
  }
  if (ImGui::Checkbox("show the samples as ghosts", &preview_ghosts_)) composed_ = UINT64_MAX;
  const VariationPreview::Results pr = preview_.results();
  if (!pr.error.empty()) ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "%s", pr.error.c_str());
  if (!pr.samples.empty()) {
    ImGui::Text("IK success over %zu samples:", pr.samples.size());
    if (ImGui::BeginTable("ik", 2, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
      for (const auto& qc : pr.queries) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%s %s", qc.goal ? "goal" : "start", qc.name.c_str());
        ImGui::TableNextColumn();
        const double share = static_cast<double>(qc.successes) / pr.samples.size();
        ImGui::TextColored(share > 0.5 ? ImVec4(0.1f, 0.55f, 0.25f, 1) : ImVec4(0.8f, 0.3f, 0.1f, 1), "%zu / %zu",
                           qc.successes, pr.samples.size());
      }
      ImGui::EndTable();
    }
    if (ImGui::TreeNode("samples", "the %zu samples and their seeds", pr.samples.size())) {
      for (const auto& sm : pr.samples) {
        std::string marks;
        for (bool ok : sm.solved) marks += ok ? "+" : "-";
        ImGui::Text("%2d  seed %llu  %s", sm.index, static_cast<unsigned long long>(sm.seed),
                    sm.scene_ok ? marks.c_str() : "(no collision-free scene)");
      }
      ImGui::TreePop();
    }
  }
  if (!selected_.empty() && !selected_is_link_ && ImGui::Button("+ variation of the selection")) {
    Variation v;
    v.names = {selected_};
    v.position = Vec3(0.05, 0.05, 0);
    edit([&](EditorDocument& d) { d.addVariation(v); });
  }
}

void Editor::startGenerate() {
  if (!doc_ || doc_->file().empty() || !doc_->config()) {
    error_ = "generation needs a saved problem config: File > Save as";
    return;
  }
  if (doc_->dirty()) save();  // generation reads the files, as mbm generate does
  if (doc_->dirty()) return;  // the save failed: its error is shown
  GenerateJob::Request r;
  r.config = doc_->file();
  r.resolver = resolver_;
  r.generator.verify = gen_verify_;
  r.samples = gen_samples_;
  r.seed = static_cast<std::uint64_t>(std::max(gen_seed_, 0));
  r.threads = static_cast<unsigned>(std::max(gen_jobs_, 1));
  if (gen_out_.empty()) gen_out_ = (doc_->file().parent_path() / (doc_->file().stem().string() + "_dataset")).string();
  r.out_dir = gen_out_;
  generate_.start(std::move(r));
  status_ = "generating into " + gen_out_;
}

void Editor::startBenchmark() {
  if (bench_dir_.empty()) bench_dir_ = gen_out_;
  BenchmarkJob::Request r;
  r.dataset = bench_dir_;
  r.resolver = resolver_;
  r.planners = PlannerRegistry::splitSpecs(bench_planners_);  // as `mbm benchmark --planners`
  r.runs = std::max(bench_runs_, 1);
  r.timeout = std::max(bench_timeout_, 0.1);
  r.threads = static_cast<unsigned>(std::max(gen_jobs_, 1));
  benchmark_.start(std::move(r));
  status_ = "benchmarking " + bench_dir_;
}

void Editor::freePlotTextures() {
  if (renderer_)
    for (unsigned t : plot_textures_) renderer_->deleteTexture(t);
  plot_textures_.clear();
  plot_key_ = nullptr;
}

// Generation and benchmarks on background threads, through the engine calls the CLI makes.
void Editor::drawRunTab() {
  ImGui::TextUnformatted("Generate a dataset (mbm generate)");
  ImGui::SetNextItemWidth(100);
  ImGui::InputInt("problems", &gen_samples_);
  gen_samples_ = std::clamp(gen_samples_, 1, 100000);
  ImGui::SetNextItemWidth(100);
  ImGui::InputInt("seed##gen", &gen_seed_);
  ImGui::SetNextItemWidth(100);
  ImGui::InputInt("jobs", &gen_jobs_);
  gen_jobs_ = std::clamp(gen_jobs_, 1, 64);
  ImGui::Checkbox("verify with a planner", &gen_verify_);
  ImGui::SetNextItemWidth(260);
  ImGui::InputText("output folder", &gen_out_);
  const JobState gs = generate_.state();
  if (gs == JobState::Running) {
    const GenerateProgress p = generate_.progress();
    ImGui::ProgressBar(p.total ? static_cast<float>(p.done) / p.total : 0.0f, ImVec2(220, 0));
    ImGui::SameLine();
    if (ImGui::Button("Cancel##gen")) generate_.cancel();
    ImGui::Text("%zu of %zu problems, %zu given up", p.done, p.total, p.failed);
  } else {
    if (ImGui::Button("Generate")) startGenerate();
    if (gs == JobState::Failed) ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "%s", generate_.error().c_str());
    if (const auto sum = generate_.summary()) {
      ImGui::Text("%s: %zu problems in %.1f s%s", gs == JobState::Cancelled ? "cancelled" : "done", sum->progress.done,
                  sum->seconds, sum->failed.empty() ? "" : " (some given up)");
      if (ImGui::Button("Browse the dataset")) requestOpen(gen_out_);
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Benchmark planners on a dataset (mbm benchmark)");
  ImGui::SetNextItemWidth(260);
  ImGui::InputText("dataset", &bench_dir_);
  if (bench_dir_.empty() && !dataset_dir_.empty()) bench_dir_ = dataset_dir_.string();
  ImGui::SetNextItemWidth(260);
  ImGui::InputText("planners", &bench_planners_);
  ImGui::SetNextItemWidth(100);
  ImGui::InputInt("runs", &bench_runs_);
  ImGui::SetNextItemWidth(100);
  ImGui::InputDouble("timeout (s)", &bench_timeout_, 1.0, 5.0, "%.1f");
  const JobState bs = benchmark_.state();
  if (bs == JobState::Running) {
    const BenchmarkProgress p = benchmark_.progress();
    ImGui::ProgressBar(p.total ? static_cast<float>(p.done) / p.total : 0.0f, ImVec2(220, 0));
    ImGui::SameLine();
    if (ImGui::Button("Cancel##bench")) benchmark_.cancel();
  } else {
    if (ImGui::Button("Benchmark")) startBenchmark();
    if (bs == JobState::Failed) ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "%s", benchmark_.error().c_str());
    if (const auto out = benchmark_.outcome()) {
      // The status bar said "benchmarking ..." while it ran.
      if (status_.rfind("benchmarking ", 0) == 0)
        status_ = std::string(bs == JobState::Cancelled ? "benchmark cancelled: " : "benchmarked: ") + "results in " +
                  out->out_dir.string();
      ImGui::Text("%zu problems; results in %s", out->problems, out->out_dir.string().c_str());
      if (ImGui::BeginTable("results", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("planner");
        ImGui::TableSetupColumn("solved");
        ImGui::TableSetupColumn("median (solved)");
        ImGui::TableHeadersRow();
        for (const auto& row : out->table) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(row.planner.c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%zu / %zu", row.successes, row.runs);
          ImGui::TableNextColumn();
          if (std::isnan(row.median_time)) ImGui::TextDisabled("-");
          else if (row.median_time < 1.0) ImGui::Text("%.3g ms", row.median_time * 1e3);
          else ImGui::Text("%.3g s", row.median_time);
        }
        ImGui::EndTable();
      }
      // The same plots as `mbm report` (the report is written beside the results).
      if (!out->report_error.empty()) ImGui::TextColored(ImVec4(0.85f, 0.15f, 0.1f, 1), "no report: %s", out->report_error.c_str());
      const Image* key = out->plots.empty() ? nullptr : out->plots.front().image.get();
      if (key != plot_key_ && renderer_) {
        freePlotTextures();
        for (const auto& p : out->plots) plot_textures_.push_back(renderer_->createTexture(*p.image));
        plot_key_ = key;
      }
      if (!out->report.empty()) {
        ImGui::TextWrapped("report: %s", out->report.string().c_str());
        for (std::size_t i = 0; i < out->plots.size() && i < plot_textures_.size(); ++i) {
          const Image& img = *out->plots[i].image;
          // Open at first: the time box plots, what a benchmark is run for.
          const bool open = out->plots[i].title.find("planning time") != std::string::npos;
          if (!ImGui::CollapsingHeader(out->plots[i].title.c_str(), open ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
          const float w = std::max(ImGui::GetContentRegionAvail().x, 120.0f);
          ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(plot_textures_[i])),
                       ImVec2(w, w * static_cast<float>(img.height) / static_cast<float>(std::max(img.width, 1))));
        }
      }
    }
  }
}

void Editor::drawStatusBar() {
  const float h = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, static_cast<float>(fb_height_) - h));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(fb_width_), h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 2));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (doc_)
    ImGui::Text("%s%s   |   %s   |   %.0f fps", doc_->file().empty() ? "(new)" : doc_->file().string().c_str(),
                doc_->dirty() ? " *" : "", status_.c_str(), fps_);
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::drawModals() {
  if (!error_.empty()) ImGui::OpenPopup("Error");
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(600);
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK") || ImGui::IsKeyPressed(GLFW_KEY_ENTER)) {
      error_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (open_popup_) {
    ImGui::OpenPopup("Open");
    open_popup_ = false;
    path_buffer_.clear();
  }
  if (ImGui::BeginPopupModal("Open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("A problem config (configs/problems/*.yaml) or a dataset folder:");
    ImGui::SetNextItemWidth(520);
    const bool enter = ImGui::InputText("##path", &path_buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter || ImGui::Button("Open")) {
      requestOpen(path_buffer_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (save_as_popup_) {
    ImGui::OpenPopup("Save as");
    save_as_popup_ = false;
    path_buffer_ = doc_ && !doc_->file().empty() ? doc_->file().string() : "my_problem.yaml";
  }
  if (ImGui::BeginPopupModal("Save as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Problem config to write (its scene, queries and variation go beside it):");
    ImGui::SetNextItemWidth(520);
    const bool enter = ImGui::InputText("##path", &path_buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter || ImGui::Button("Save")) {
      saveAs(path_buffer_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (mesh_popup_) {
    ImGui::OpenPopup("Add a mesh");
    mesh_popup_ = false;
  }
  if (ImGui::BeginPopupModal("Add a mesh", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("A mesh file (STL, DAE, OBJ; a path or package://NAME/...):");
    ImGui::SetNextItemWidth(520);
    const bool enter = ImGui::InputText("##mesh", &path_buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter || ImGui::Button("Add")) {
      addMesh(path_buffer_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (pending_open_) ImGui::OpenPopup("Discard changes?");
  if (ImGui::BeginPopupModal("Discard changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The document has changes that are not saved.");
    const auto go = [&] {
      const auto p = *pending_open_;
      pending_open_.reset();
      ImGui::CloseCurrentPopup();
      open(p.first, p.second);
    };
    if (ImGui::Button("Save, then open")) {
      save();
      if (doc_ && !doc_->dirty()) go();
    }
    ImGui::SameLine();
    if (pending_open_ && ImGui::Button("Discard them")) go();
    ImGui::SameLine();
    if (pending_open_ && ImGui::Button("Cancel")) {
      pending_open_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (ask_quit_) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("The document has changes that are not saved.");
    if (ImGui::Button("Save and quit")) {
      save();
      if (doc_ && !doc_->dirty()) glfwSetWindowShouldClose(window_, GLFW_TRUE);
      ask_quit_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      force_quit_ = true;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
      ask_quit_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ask_quit_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

// The move gizmo of the selected object: three arrows (translate, W) or three rings (rotate,
// R) about the world axes or the object's own; a drag is one undo step, snapped to the steps
// of Edit > snap.
void Editor::drawGizmo() {
  const bool on_query = gizmo_on_query_ && query_index_ >= 0 && doc_ && dataset_problem_ == 0 &&
                        query_index_ < static_cast<int>((query_goal_ ? doc_->queries().goal : doc_->queries().start).size());
  if (!on_query && (selected_.empty() || selected_is_link_ || !doc_ || doc_->sceneIsUrdf() || objectIndex(selected_) < 0 ||
                    dataset_problem_ > 0))
    return;
  const int vw = vw_, vh = vh_;
  const double ox0 = vx_, oy0 = vy_;
  const Pose P = gizmo_.axis >= 0 ? gizmo_.start_world : on_query ? queryWorldPose() : objectWorldPose(selected_);
  const double L = 0.15 * camera_.distance;
  const auto screen = [&](const Vec3& p, double& x, double& y) {
    if (!camera_.project(p, vw, vh, x, y)) return false;
    x += ox0;
    y += oy0;
    return true;
  };
  double ox, oy;
  if (!screen(P.translation(), ox, oy)) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImU32 colours[3] = {IM_COL32(225, 50, 40, 255), IM_COL32(40, 170, 60, 255), IM_COL32(40, 90, 230, 255)};
  const ImU32 lit_colour = IM_COL32(255, 200, 40, 255);
  const ImGuiIO& io = ImGui::GetIO();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  const auto segmentDistance2 = [&](double x0, double y0, double x1, double y1, double& t) {
    const double sx = x1 - x0, sy = y1 - y0, len2 = sx * sx + sy * sy;
    t = len2 > 0 ? std::clamp(((mx - x0) * sx + (my - y0) * sy) / len2, 0.0, 1.0) : 0;
    const double dx = mx - (x0 + t * sx), dy = my - (y0 + t * sy);
    return dx * dx + dy * dy;
  };
  const auto axisOf = [&](const Pose& pose, int a) {
    return local_frame_ ? Vec3(pose.linear().col(a)) : Vec3(Vec3::Unit(a));
  };
  int hover = -1;
  for (int a = 0; a < 3; ++a) {
    const Vec3 axis = axisOf(P, a);
    const bool active = gizmo_.axis == a;
    if (!rotate_mode_) {
      double ex, ey, t;
      if (!screen(P.translation() + L * axis, ex, ey)) continue;
      if (gizmo_.axis < 0 && segmentDistance2(ox, oy, ex, ey, t) < 64 && t > 0.2) hover = a;
      const bool lit = active || hover == a;
      dl->AddLine(ImVec2(static_cast<float>(ox), static_cast<float>(oy)), ImVec2(static_cast<float>(ex), static_cast<float>(ey)),
                  lit ? lit_colour : colours[a], lit ? 5.0f : 3.0f);
      dl->AddCircleFilled(ImVec2(static_cast<float>(ex), static_cast<float>(ey)), lit ? 8.0f : 6.0f, lit ? lit_colour : colours[a]);
    } else {
      // A ring of radius L about the axis, as a polyline.
      const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
      std::vector<ImVec2> ring;
      bool near = false;
      double px = 0, py = 0;
      for (int k = 0; k <= 48; ++k) {
        const double th = 2 * std::numbers::pi * k / 48;
        double x, y, t;
        if (!screen(P.translation() + L * (std::cos(th) * u + std::sin(th) * v), x, y)) continue;
        if (k > 0 && segmentDistance2(px, py, x, y, t) < 49) near = true;
        px = x;
        py = y;
        ring.emplace_back(static_cast<float>(x), static_cast<float>(y));
      }
      if (gizmo_.axis < 0 && near) hover = a;
      const bool lit = active || hover == a;
      dl->AddPolyline(ring.data(), static_cast<int>(ring.size()), lit ? lit_colour : colours[a], 0, lit ? 4.0f : 2.5f);
    }
  }
  dl->AddCircleFilled(ImVec2(static_cast<float>(ox), static_cast<float>(oy)), 4.0f, IM_COL32(250, 250, 250, 255));
  if (io.WantCaptureMouse && gizmo_.axis < 0) return;
  if (hover >= 0 && ImGui::IsMouseClicked(0)) {
    gizmo_.axis = hover;
    gizmo_.start_x = mx;
    gizmo_.start_y = my;
    gizmo_.start_world = P;
    gizmo_.object = on_query ? std::string() : selected_;
    gizmo_.moving.clear();
    if (!on_query) {
      gizmo_.moving.emplace_back(selected_, P);
      for (const std::string& id : also_selected_)
        if (objectIndex(id) >= 0) gizmo_.moving.emplace_back(id, objectWorldPose(id));
    }
  }
  if (gizmo_.axis < 0) return;
  const int a = gizmo_.axis;
  const Pose& P0 = gizmo_.start_world;
  const Vec3 axis = axisOf(P0, a);
  Pose W = P0;
  if (!rotate_mode_) {
    double ex, ey;
    screen(P0.translation() + L * axis, ex, ey);
    const double ax = ex - ox, ay = ey - oy, len2 = std::max(ax * ax + ay * ay, 1.0);
    double metres = ((mx - gizmo_.start_x) * ax + (my - gizmo_.start_y) * ay) / len2 * L;
    if (snap_ > 0) metres = std::round(metres / snap_) * snap_;
    W.translation() += metres * axis;
    status_ = "move " + gizmo_.object + " " + std::to_string(metres).substr(0, 6) + " m";
  } else {
    // The angle the mouse turned about the object's centre on screen; its sign from whether
    // the axis faces the camera (screen y points down).
    double angle = std::atan2(my - oy, mx - ox) - std::atan2(gizmo_.start_y - oy, gizmo_.start_x - ox);
    angle = std::remainder(angle, 2 * std::numbers::pi);
    if (axis.dot(camera_.camera().eye - P0.translation()) > 0) angle = -angle;
    if (snap_deg_ > 0) angle = std::round(angle / (snap_deg_ * kDeg)) * snap_deg_ * kDeg;
    W.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * P0.linear();
    status_ = "turn " + gizmo_.object + " " + std::to_string(angle / kDeg).substr(0, 6) + " deg";
  }
  if (gizmo_.object.empty()) {
    setQueryWorldPose(W, "grasp frame");
  } else {
    // The selection moves as one: each object by the transform that takes the gizmo's object
    // from where it started to W (one undo step for all of them).
    const Pose delta = W * P0.inverse();
    const std::string label = (rotate_mode_ ? "turn " : "move ") + gizmo_.object + (gizmo_.moving.size() > 1 ? " and others" : "");
    for (const auto& [id, start] : gizmo_.moving) setObjectWorldPose(id, delta * start, label);
  }
  if (!ImGui::IsMouseDown(0)) {
    gizmo_.axis = -1;
    doc_->endMerge();
  }
}

void Editor::viewportInput() {
  ImGuiIO& io = ImGui::GetIO();
  const bool over_panels = io.WantCaptureMouse || io.MousePos.x < vx_ || io.MousePos.x >= vx_ + vw_ ||
                           io.MousePos.y < vy_ || io.MousePos.y >= vy_ + vh_;
  if (gizmo_.axis >= 0) return;
  if (!over_panels) {
    if (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)) {
      dragging_view_ = true;
      drag_moved_ = false;
      press_x_ = io.MousePos.x;
      press_y_ = io.MousePos.y;
    }
    if (io.MouseWheel != 0) camera_.zoom(std::pow(0.88, io.MouseWheel));
  }
  if (dragging_view_) {
    // The view moves once the mouse has left the press point by a few pixels (a click stays a
    // click), by the mouse's motion since the last frame.
    if (!drag_moved_ && std::hypot(io.MousePos.x - press_x_, io.MousePos.y - press_y_) > 3) {
      drag_moved_ = true;
      last_x_ = press_x_;
      last_y_ = press_y_;
    }
    if (drag_moved_) {
      const double dx = io.MousePos.x - last_x_, dy = io.MousePos.y - last_y_;
      last_x_ = io.MousePos.x;
      last_y_ = io.MousePos.y;
      if (io.MouseDown[0]) camera_.orbit(-dx * 0.008, dy * 0.008);
      else if (io.MouseDown[1] || io.MouseDown[2]) camera_.pan(dx / vh_, -dy / vh_);
    }
    if (ImGui::IsMouseReleased(0)) {
      // A click (no drag): select what is under the mouse, by the engine's ray query.
      if (!drag_moved_ && check_ && check_->world && check_->state) {
        Vec3 o, d;
        camera_.ray(io.MousePos.x - vx_, io.MousePos.y - vy_, vw_, vh_, o, d);
        const auto hit = castRay(*check_->world, *check_->state, o, d);
        if (std::getenv("MBM_DEBUG_PICK") && hit)
          std::fprintf(stderr, "pick at %.1f %.1f (view %d %d %d %d): o %.3f %.3f %.3f d %.3f %.3f %.3f -> %s at %.3f (%.3f %.3f %.3f)\n", io.MousePos.x, io.MousePos.y, vx_, vy_, vw_, vh_, o.x(), o.y(), o.z(),
                       d.x(), d.y(), d.z(), hit->body.c_str(), hit->distance, hit->point.x(), hit->point.y(), hit->point.z());
        const bool object_hit = hit && doc_->scene().findObject(hit->body);
        if (hit && io.KeyShift && object_hit) {
          selectAlso(hit->body);
        } else if (hit) {
          also_selected_.clear();
          selected_ = hit->body;
          selected_is_link_ = hit->robot && !doc_->scene().findObject(hit->body);
          status_ = "selected " + selected_ + (selected_is_link_ ? " (robot link)" : "");
        } else {
          selected_.clear();
          also_selected_.clear();
        }
        rename_buffer_.clear();
        composed_ = UINT64_MAX;
      }
    }
    if (!io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) dragging_view_ = false;
  }
}

void Editor::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  // key_taps_ holds this frame's presses (GLFW's callback ran in glfwPollEvents); cleared on return.
  struct Clear {
    std::vector<int>& v;
    ~Clear() { v.clear(); }
  } clear{key_taps_};
  if (io.WantTextInput) return;
  const bool ctrl = io.KeyCtrl || tap_ctrl_, shift = io.KeyShift || tap_shift_;
  tap_ctrl_ = tap_shift_ = false;
  // A key counts as pressed when ImGui saw it go down this frame, or when GLFW reported a press
  // since the last frame (a tap shorter than a frame, which ImGui 1.86 would miss).
  auto pressed = [&](int key) {
    return ImGui::IsKeyPressed(key, false) || std::find(key_taps_.begin(), key_taps_.end(), key) != key_taps_.end();
  };
  if (ctrl && pressed(GLFW_KEY_Z) && doc_) {
    if (shift && doc_->canRedo()) doc_->redo();
    else if (!shift && doc_->canUndo()) doc_->undo();
  }
  if (ctrl && pressed(GLFW_KEY_Y) && doc_ && doc_->canRedo()) doc_->redo();
  if (ctrl && pressed(GLFW_KEY_S)) {
    if (shift) save_as_popup_ = true;
    else save();
  }
  if (ctrl && pressed(GLFW_KEY_O)) open_popup_ = true;
  if (ctrl && pressed(GLFW_KEY_A) && doc_ && !doc_->sceneIsUrdf()) selectAll();
  if (ctrl && pressed(GLFW_KEY_Q)) want_quit_ = true;
  if (ctrl && pressed(GLFW_KEY_D) && !selected_.empty() && !selected_is_link_)
    edit([&](EditorDocument& d) { selected_ = d.duplicateObject(selected_); });
  if (!ctrl && pressed(GLFW_KEY_DELETE) && !selected_.empty() && !selected_is_link_) {
    edit([&](EditorDocument& d) { d.deleteObject(selected_); });
    selected_.clear();
  }
  if (!ctrl && pressed(GLFW_KEY_F)) frameSelection();
  if (!ctrl && pressed(GLFW_KEY_G)) {
    grid_ = !grid_;
    composed_ = UINT64_MAX;
  }
  if (!ctrl && pressed(GLFW_KEY_W)) rotate_mode_ = false;
  if (!ctrl && pressed(GLFW_KEY_R)) rotate_mode_ = true;
  if (!ctrl && pressed(GLFW_KEY_1)) frameAll(NamedView::Iso);
  if (!ctrl && pressed(GLFW_KEY_2)) frameAll(NamedView::Front);
  if (!ctrl && pressed(GLFW_KEY_3)) frameAll(NamedView::Side);
  if (!ctrl && pressed(GLFW_KEY_4)) frameAll(NamedView::Top);
  if (!ctrl && pressed(GLFW_KEY_5)) camera_.orthographic = !camera_.orthographic;
  if (ImGui::IsKeyDown(GLFW_KEY_LEFT)) camera_.orbit(0.03, 0);
  if (ImGui::IsKeyDown(GLFW_KEY_RIGHT)) camera_.orbit(-0.03, 0);
  if (ImGui::IsKeyDown(GLFW_KEY_UP)) camera_.orbit(0, 0.02);
  if (ImGui::IsKeyDown(GLFW_KEY_DOWN)) camera_.orbit(0, -0.02);
  if (ImGui::IsKeyDown(GLFW_KEY_EQUAL) || ImGui::IsKeyDown(GLFW_KEY_KP_ADD)) camera_.zoom(0.97);
  if (ImGui::IsKeyDown(GLFW_KEY_MINUS) || ImGui::IsKeyDown(GLFW_KEY_KP_SUBTRACT)) camera_.zoom(1.03);
  if (pressed(GLFW_KEY_F12)) screenshot("mbm-screenshot-" + std::to_string(++shot_count_) + ".png", shot_width_, shot_height_);
}

// One script line per call (waits count frames). Returns false when the script is done.
// Commands: docs/EDITOR.md ("Scripts").
bool Editor::stepScript() {
  if (std::chrono::steady_clock::now() < sleep_until_) return true;
  if (wait_frames_ > 0 || measure_left_ > 0) {
    if (wait_frames_ > 0) --wait_frames_;
    return true;
  }
  // Wait for the collision worker before each step, so steps see the scene they changed.
  if (worker_.busy() || (doc_ && !checkCurrent())) return true;
  while (script_line_ < script_.size()) {
    const std::string line = trim(script_[script_line_++]);
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string cmd;
    in >> cmd;
    const auto fail = [&](const std::string& why) {
      std::cerr << "mbm editor: script line " << script_line_ << ": " << line << ": " << why << "\n";
      script_status_ = 1;
    };
    try {
      if (cmd == "wait") {
        in >> wait_frames_;
      } else if (cmd == "sleep") {  // sleep SECONDS: wall-clock time (frames keep being drawn), e.g. for xdotool
        double sec = 0;
        in >> sec;
        sleep_until_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(sec * 1000));
        return true;
      } else if (cmd == "open") {
        std::string f;
        in >> f;
        if (!open(f)) fail(error_);
      } else if (cmd == "select") {
        also_selected_.clear();
        in >> selected_;
        selected_is_link_ = doc_ && !doc_->scene().findObject(selected_) && model_->linkIndex(selected_) >= 0;
        if (!selected_is_link_ && (!doc_ || !doc_->scene().findObject(selected_))) fail("no such object or link");
        composed_ = UINT64_MAX;
      } else if (cmd == "select-also") {  // select-also ID: as Shift+click
        std::string id;
        in >> id;
        if (!doc_->scene().findObject(id)) fail("no such object");
        selectAlso(id);
      } else if (cmd == "select-all") {
        selectAll();
      } else if (cmd == "move-selection") {  // move-selection DX DY DZ: the gizmo drag of every selected object
        Vec3 d;
        in >> d.x() >> d.y() >> d.z();
        std::vector<std::string> ids{selected_};
        ids.insert(ids.end(), also_selected_.begin(), also_selected_.end());
        for (const std::string& id : ids) {
          Pose w = objectWorldPose(id);
          w.translation() += d;
          setObjectWorldPose(id, w, "move selection");
        }
        doc_->endMerge();
      } else if (cmd == "move") {  // move ID DX DY DZ: as a gizmo drag, in the world frame
        std::string id;
        Vec3 d;
        in >> id >> d.x() >> d.y() >> d.z();
        Pose w = objectWorldPose(id);
        w.translation() += d;
        setObjectWorldPose(id, w, "move " + id);
        doc_->endMerge();
      } else if (cmd == "turn") {  // turn ID x|y|z DEGREES: as the rotate gizmo, about the world axis
        std::string id, ax;
        double deg = 0;
        in >> id >> ax >> deg;
        const int a = ax == "x" ? 0 : ax == "y" ? 1 : 2;
        Pose w = objectWorldPose(id);
        w.linear() = Eigen::AngleAxisd(deg * kDeg, Vec3::Unit(a)).toRotationMatrix() * w.linear();
        setObjectWorldPose(id, w, "turn " + id);
        doc_->endMerge();
      } else if (cmd == "add-mesh") {  // add-mesh FILE
        std::string f;
        in >> f;
        addMesh(f);
      } else if (cmd == "select-query") {  // select-query goal|start INDEX
        std::string which;
        int i = 0;
        in >> which >> i;
        query_goal_ = which != "start";
        query_index_ = i;
        gizmo_on_query_ = true;
        probe_revision_ = UINT64_MAX;
        want_tab_ = "Queries";
      } else if (cmd == "move-query") {  // move-query DX DY DZ: the grasp frame, as the gizmo (world frame)
        Vec3 d;
        in >> d.x() >> d.y() >> d.z();
        Pose w = queryWorldPose();
        w.translation() += d;
        setQueryWorldPose(w, "grasp frame");
        doc_->endMerge();
      } else if (cmd == "wait-ik") {  // until the probe has answered the current document
        if (probe_.busy() || probe_shown_ != probe_ticket_ || probe_revision_ != doc_->revision()) {
          --script_line_;
          return true;
        }
      } else if (cmd == "expect-ik") {  // expect-ik ok|fail [WORDS]: the answer, and words of its reason
        std::string want, words;
        in >> want;
        std::getline(in, words);
        words = trim(words);
        if (!probe_result_) fail("no IK answer");
        else if ((want == "ok") != probe_result_->ok) fail("IK " + std::string(probe_result_->ok ? "reached" : probe_result_->reason));
        else if (!words.empty() && probe_result_->reason.find(words) == std::string::npos)
          fail("IK reason: " + probe_result_->reason);
        std::printf("editor: IK %s in %.0f ms%s%s\n", probe_result_ && probe_result_->ok ? "reached" : "failed",
                    probe_latency_ * 1e3, probe_result_ && !probe_result_->ok ? ": " : "",
                    probe_result_ && !probe_result_->ok ? probe_result_->reason.c_str() : "");
      } else if (cmd == "preview") {  // preview N [SEED]
        int n = 10, seed = 1;
        in >> n >> seed;
        if (auto problem = editorProblem(*doc_, resolver_, model_))
          preview_.start(std::move(*problem), static_cast<std::size_t>(n), static_cast<std::uint64_t>(seed));
      } else if (cmd == "wait-preview") {
        if (preview_.state() == JobState::Running) {
          --script_line_;
          return true;
        }
      } else if (cmd == "generate") {  // generate N OUT_DIR [noverify]
        std::string outdir, flag;
        in >> gen_samples_ >> outdir >> flag;
        gen_out_ = outdir;
        gen_verify_ = flag != "noverify";
        startGenerate();
      } else if (cmd == "benchmark") {  // benchmark PLANNERS RUNS TIMEOUT [DATASET]
        std::string dir;
        in >> bench_planners_ >> bench_runs_ >> bench_timeout_ >> dir;
        bench_dir_ = dir.empty() ? gen_out_ : dir;
        startBenchmark();
      } else if (cmd == "wait-jobs") {
        if (generate_.state() == JobState::Running || benchmark_.state() == JobState::Running) {
          --script_line_;
          return true;
        }
        if (generate_.state() == JobState::Failed) fail("generation: " + generate_.error());
        if (benchmark_.state() == JobState::Failed) fail("benchmark: " + benchmark_.error());
      } else if (cmd == "tab") {  // tab Robot|Queries|Variation|Dataset|Run
        in >> want_tab_;
      } else if (cmd == "gizmo") {  // gizmo move|rotate
        std::string m;
        in >> m;
        rotate_mode_ = m == "rotate";
      } else if (cmd == "query-offset") {  // query-offset goal|start INDEX X Y Z
        std::string which;
        std::size_t i;
        Vec3 p;
        in >> which >> i >> p.x() >> p.y() >> p.z();
        const auto& list = which == "start" ? doc_->queries().start : doc_->queries().goal;
        if (i >= list.size()) throw std::runtime_error("no such query");
        ObjectQuery q = list[i];
        q.offset.translation() = p;
        doc_->setQuery(which != "start", i, q);
      } else if (cmd == "joint") {
        std::string name;
        double v;
        in >> name >> v;
        setJoints({name}, {v}, "");
      } else if (cmd == "undo") {
        doc_->undo();
      } else if (cmd == "redo") {
        doc_->redo();
      } else if (cmd == "save") {
        save();
      } else if (cmd == "save-as") {
        std::string f;
        in >> f;
        saveAs(f);
      } else if (cmd == "view") {
        std::string v;
        in >> v;
        frameAll(parseView(v, "view"));
      } else if (cmd == "orbit") {
        double a, b;
        in >> a >> b;
        camera_.orbit(a * kDeg, b * kDeg);
      } else if (cmd == "zoom") {
        double f;
        in >> f;
        camera_.zoom(f);
      } else if (cmd == "click") {  // click X Y: a real click, through ImGui's input queue
        double x, y;
        in >> x >> y;
        inject_ = true;
        inject_x_ = x;
        inject_y_ = y;
        inject_down_ = true;
        wait_frames_ = 1;
        script_.insert(script_.begin() + static_cast<long>(script_line_), "release");
        return true;
      } else if (cmd == "click-object") {  // click-object ID: a click where the object's centre is drawn
        std::string id;
        in >> id;
        double x, y;
        if (objectIndex(id) < 0 || !camera_.project(objectWorldPose(id).translation(), vw_, vh_, x, y))
          throw std::runtime_error("no object '" + id + "' in view");
        script_.insert(script_.begin() + static_cast<long>(script_line_),
                       "click " + std::to_string(x + vx_) + " " + std::to_string(y + vy_));
        if (std::getenv("MBM_DEBUG_PICK")) {
          Vec3 o, d;
          camera_.ray(x, y, vw_, vh_, o, d);
          const Vec3 p = objectWorldPose(id).translation();
          std::fprintf(stderr, "click-object %s at %.1f %.1f (view %d x %d); off the ray by %.4f m\n", id.c_str(), x + vx_,
                       y + vy_, vw_, vh_, ((p - o) - (p - o).dot(d) * d).norm());
        }
        return true;
      } else if (cmd == "release") {
        inject_down_ = false;
        wait_frames_ = 1;
        script_.insert(script_.begin() + static_cast<long>(script_line_), "end-inject");
        return true;
      } else if (cmd == "end-inject") {
        inject_ = false;
      } else if (cmd == "screenshot") {  // screenshot FILE [W H]: the viewport through mbm render's code
        std::string f;
        int w = shot_width_, h = shot_height_;
        in >> f;
        if (!(in >> w >> h)) {
          w = shot_width_;
          h = shot_height_;
        }
        screenshot(f, w, h);
      } else if (cmd == "capture") {  // capture FILE: the whole window, panels included
        in >> capture_request_;
        return true;
      } else if (cmd == "problem") {  // problem N: show problem N of the dataset
        int n = 0;
        in >> n;
        if (dataset_dir_.empty()) throw std::runtime_error("no dataset is open");
        showProblem(n);
      } else if (cmd == "seek") {  // seek T: the path at T in [0, 1]
        in >> play_t_;
        play_t_ = std::clamp(play_t_, 0.0, 1.0);
        playing_ = false;
        composed_ = UINT64_MAX;
      } else if (cmd == "play") {  // play: until the path's end
        play_t_ = 0;
        playing_ = true;
      } else if (cmd == "wait-played") {
        if (playing_) {
          --script_line_;
          return true;
        }
      } else if (cmd == "expect-selected") {
        std::string id;
        in >> id;
        if (selected_ != id) fail("selected is '" + selected_ + "'");
      } else if (cmd == "expect-contacts") {
        int n;
        in >> n;
        const int have = check_ ? static_cast<int>(check_->contacts.size()) : -1;
        if (have != n) fail("contacts: " + std::to_string(have));
      } else if (cmd == "expect-asking") {  // the unsaved-changes prompt is up (after Ctrl+Q or the close button)
        if (!ask_quit_) fail("no unsaved-changes prompt");
      } else if (cmd == "wait-asking") {  // wait-asking SECONDS: until that prompt is up; a failure after SECONDS
        double sec = 10;
        in >> sec;
        const auto now = std::chrono::steady_clock::now();
        if (wait_deadline_ == std::chrono::steady_clock::time_point{})
          wait_deadline_ = now + std::chrono::milliseconds(static_cast<long>(sec * 1000));
        if (!ask_quit_ && now < wait_deadline_) {
          --script_line_;
          return true;
        }
        wait_deadline_ = {};
        if (!ask_quit_) fail("no unsaved-changes prompt after " + std::to_string(sec) + " s");
      } else if (cmd == "touch") {  // touch FILE: writes an empty file (a sign for a program driving the window)
        std::string f;
        in >> f;
        std::ofstream(f).flush();
      } else if (cmd == "expect-clean") {
        if (doc_->dirty()) fail("the document has unsaved changes");
      } else if (cmd == "measure-fps" || cmd == "measure-orbit" || cmd == "measure-drag") {
        // measure-fps N: the mean frame time of the next N frames; measure-orbit N: the same
        // while the camera turns 1 degree a frame (every frame drawn anew).
        measure_orbit_ = cmd == "measure-orbit";
        measure_drag_ = cmd == "measure-drag";  // the selection moves 1 mm a frame: an edit every frame
        in >> measure_frames_;
        measure_frames_ = std::max(1, measure_frames_);
        measure_left_ = measure_frames_;
        measure_start_ = std::chrono::steady_clock::now();
        return true;
      } else if (cmd == "quit") {
        script_quit_ = true;
        return false;
      } else {
        fail("unknown command");
      }
    } catch (const std::exception& e) {
      fail(e.what());
    }
    if (!error_.empty()) {
      fail(error_);
      error_.clear();
    }
    wait_frames_ = 1;  // one frame between steps, so each step is drawn
    return true;
  }
  return false;
}

int Editor::run() {
  if (!options_.script.empty()) {
    std::ifstream in(options_.script);
    if (!in) {
      std::cerr << "mbm: error: " << options_.script << ": --script: cannot read the file\n";
      return 2;
    }
    for (std::string line; std::getline(in, line);) script_.push_back(line);
  }
  glfwSetErrorCallback([](int, const char* what) { std::cerr << "mbm editor: GLFW: " << what << "\n"; });
  if (!glfwInit()) {
    std::cerr << "mbm: error: cannot open a window: no display (is DISPLAY set? under ssh, use xvfb-run or mbm render)\n";
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the viewport is multisampled by the renderer when the view rests
  window_ = glfwCreateWindow(options_.width, options_.height, "mbm editor", nullptr, nullptr);
  if (!window_) {
    std::cerr << "mbm: error: cannot open a window with OpenGL 3.3\n";
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(script_.empty() ? 1 : 0);
  int status = 0;
  try {
    renderer_ = std::make_unique<Renderer>(reinterpret_cast<Renderer::ProcLoader>(&glfwGetProcAddress));
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed: no imgui.ini beside the user's files
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding = 0;
    // Our key callback first: ImGui's backend chains to it.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
      if (action != GLFW_PRESS) return;
      auto* self = static_cast<Editor*>(glfwGetWindowUserPointer(w));
      self->key_taps_.push_back(key);
      self->tap_ctrl_ = self->tap_ctrl_ || (mods & GLFW_MOD_CONTROL);
      self->tap_shift_ = self->tap_shift_ || (mods & GLFW_MOD_SHIFT);
    });
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    recent_ = loadRecent();
    if (!open(options_.file, options_.robot, options_.scene) && !doc_) open("", options_.robot.empty() ? "panda" : options_.robot);
    if (!error_.empty() && !script_.empty()) {
      std::cerr << "mbm: error: " << error_ << "\n";
      status = 2;
    }
    using ClearColor = void (*)(float, float, float, float);
    using Clear = void (*)(unsigned);
    const auto clear_colour = reinterpret_cast<ClearColor>(glfwGetProcAddress("glClearColor"));
    const auto clear = reinterpret_cast<Clear>(glfwGetProcAddress("glClear"));
    auto last = std::chrono::steady_clock::now();
    for (;;) {
      glfwPollEvents();
      if (glfwWindowShouldClose(window_) || status == 2) {
        // The window's close button asks first when there are unsaved changes (a script's
        // quit does not come here).
        if (status != 2 && doc_ && doc_->dirty() && !force_quit_) {
          glfwSetWindowShouldClose(window_, GLFW_FALSE);
          ask_quit_ = true;
        } else {
          break;
        }
      }
      glfwGetFramebufferSize(window_, &fb_width_, &fb_height_);
      fb_width_ = std::max(fb_width_, 1);
      fb_height_ = std::max(fb_height_, 1);
      refresh();
      if (measure_left_ > 0 && measure_orbit_) camera_.orbit(kDeg, 0);
      if (measure_left_ > 0 && measure_drag_ && objectIndex(selected_) >= 0) {
        Pose w = objectWorldPose(selected_);
        w.translation().x() += 0.001;
        setObjectWorldPose(selected_, w, "measure drag");
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      if (inject_) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(static_cast<float>(inject_x_), static_cast<float>(inject_y_));
        io.MouseDown[0] = inject_down_;
      }
      ImGui::NewFrame();
      const int bar = static_cast<int>(ImGui::GetFrameHeight());
      vx_ = static_cast<int>(kLeftWidth);
      vy_ = bar;
      vw_ = std::max(16, fb_width_ - static_cast<int>(kLeftWidth + kRightWidth));
      vh_ = std::max(16, fb_height_ - 2 * bar);
      drawMenu();
      drawScenePanel();
      drawRightPanel();
      drawStatusBar();
      drawModals();
      drawGizmo();
      viewportInput();
      shortcuts();
      if (want_quit_) {
        want_quit_ = false;
        if (doc_ && doc_->dirty()) ask_quit_ = true;
        else glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
      ImGui::Render();
      clear_colour(0.93f, 0.93f, 0.94f, 1.0f);
      clear(0x00004000 | 0x00000100);  // GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT: under the panels too
      drawViewport();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (!capture_request_.empty()) {
        captureWindow(capture_request_);
        capture_request_.clear();
      }
      glfwSwapBuffers(window_);
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      fps_ = fps_ * 0.9 + (dt > 0 ? 1.0 / dt : 0) * 0.1;
      if (playing_) {  // a path plays in 3 s at speed 1
        play_t_ = std::min(1.0, play_t_ + std::min(dt, 0.1) * speed_ / 3.0);
        if (play_t_ >= 1.0) playing_ = false;
      }
      if (measure_left_ > 0 && --measure_left_ == 0) {
        const double s = std::chrono::duration<double>(now - measure_start_).count();
        std::printf("editor: %d frames of %d x %d, %.1f ms a frame (%.1f fps)\n", measure_frames_, vw_, vh_,
                    1e3 * s / measure_frames_, measure_frames_ / s);
        std::fflush(stdout);
      }
      if (!script_.empty() && !stepScript()) {
        if (script_quit_) break;
        script_.clear();
      }
    }
    if (script_status_ != 0) status = script_status_;
  } catch (const std::exception& e) {
    std::cerr << "mbm: error: " << e.what() << "\n";
    status = 2;
  }
  freePlotTextures();
  renderer_.reset();
  if (ImGui::GetCurrentContext()) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window_);
  glfwTerminate();
  return status;
}

}  // namespace

int runEditor(const EditorOptions& options) {
  Editor editor(options);
  return editor.run();
}

}  // namespace mbm::ui
