#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/problem_config.h>
#include <mbm/robot_model.h>
#include <mbm/suite.h>

#include <algorithm>
#include <map>
#include <regex>

namespace mbm {

namespace fs = std::filesystem;

std::vector<SuiteEntry> listSuite(const fs::path& configs_dir, const ResourceResolver& resolver) {
  std::vector<SuiteEntry> out;
  std::error_code ec;
  if (!fs::is_directory(configs_dir, ec))
    throw InputError(configs_dir.string(), "", "not a folder of problem configs");
  std::map<std::string, RobotModelPtr> robots;
  for (const auto& e : fs::directory_iterator(configs_dir)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string name = e.path().stem().string();
    const auto cut = name.rfind('_');
    if (cut == std::string::npos) continue;
    const ProblemConfig c = loadProblemConfig(e.path(), resolver);
    SuiteEntry s;
    s.name = name;
    s.robot = name.substr(cut + 1);
    s.scene = name.substr(0, cut);
    s.config = e.path();
    s.samples = c.samples;
    const std::string robot = c.robot_file.empty() ? c.robot_description : c.robot_file.string();
    auto& model = robots[robot];
    if (!model) model = loadRobot(robot, resolver, false);
    if (const GroupModel* g = model->findGroup(c.planning_group)) s.dof = static_cast<int>(g->active_joints.size());
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(), [](const SuiteEntry& a, const SuiteEntry& b) { return a.name < b.name; });
  return out;
}

std::vector<SuiteEntry> selectSuite(const std::vector<SuiteEntry>& all, const std::vector<std::string>& robots,
                                    const std::vector<std::string>& scenes) {
  auto sceneMatches = [](const std::string& scene, const std::string& want) {
    return scene == want || scene.rfind(want + "_", 0) == 0;
  };
  for (const std::string& r : robots)
    if (std::none_of(all.begin(), all.end(), [&](const SuiteEntry& e) { return e.robot == r; })) {
      std::string known;
      for (const SuiteEntry& e : all)
        if (known.find(e.robot) == std::string::npos) known += (known.empty() ? "" : ", ") + e.robot;
      throw InputError("--robots", "", "no dataset for robot '" + r + "' (the suite has: " + known + ")");
    }
  for (const std::string& s : scenes)
    if (std::none_of(all.begin(), all.end(), [&](const SuiteEntry& e) { return sceneMatches(e.scene, s); })) {
      std::string known;
      for (const SuiteEntry& e : all)
        if (known.find(e.scene) == std::string::npos) known += (known.empty() ? "" : ", ") + e.scene;
      throw InputError("--scenes", "", "no dataset for scene '" + s + "' (the suite has: " + known + ")");
    }
  std::vector<SuiteEntry> out;
  for (const SuiteEntry& e : all) {
    const bool robot_ok = robots.empty() || std::find(robots.begin(), robots.end(), e.robot) != robots.end();
    const bool scene_ok = scenes.empty() || std::any_of(scenes.begin(), scenes.end(),
                                                        [&](const std::string& s) { return sceneMatches(e.scene, s); });
    if (robot_ok && scene_ok) out.push_back(e);
  }
  return out;
}

int datasetProblems(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  static const std::regex request_re(R"(request\d+\.yaml)");
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (std::regex_match(e.path().filename().string(), request_re)) ++n;
  return n;
}

}  // namespace mbm
