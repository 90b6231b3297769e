// mbm editor: the desktop editor (ui/), when this mbm was built with it (MBM_BUILD_GUI).
#include "commands.h"

#include <mbm/error.h>

#ifdef MBM_HAVE_GUI
#include "editor.h"
#endif

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mbm::app {

namespace {

struct EditorArgs {
  std::string file, robot, scene, script;
  int width = 1600, height = 900;
};

}  // namespace

CommandRun addEditorCommand(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<EditorArgs>();
  CLI::App* cmd = app.add_subcommand("editor", "The editor: place objects, grasp offsets and variations, see collisions live");
  cmd->add_option("file", o->file, "A problem config (configs/problems/*.yaml) or a dataset folder");
  cmd->add_option("--robot", o->robot, "Robot (built-in name, description YAML or URDF), with --scene or for a new document");
  cmd->add_option("--scene", o->scene, "A scene YAML (MoveIt PlanningScene) to edit without a config");
  cmd->add_option("--script", o->script, "Run editor commands from FILE (docs/EDITOR.md), e.g. under xvfb-run");
  cmd->add_option("--width", o->width, "Window width (px)")->capture_default_str();
  cmd->add_option("--height", o->height, "Window height (px)")->capture_default_str();
  return [o, &global]() -> int {
    if (!o->file.empty() && !std::filesystem::exists(o->file))
      throw InputError(o->file, "", "no such file or folder (expected a problem config or a dataset folder)");
    if (!o->scene.empty() && o->robot.empty()) throw InputError("--scene", "", "needs --robot");
    if (o->width < 320 || o->height < 240 || o->width > 16384 || o->height > 16384)
      throw InputError("--width/--height", "", "expected 320 x 240 to 16384 x 16384 pixels");
#ifdef MBM_HAVE_GUI
    ui::EditorOptions e;
    e.file = o->file;
    e.robot = o->robot;
    e.scene = o->scene;
    e.script = o->script;
    e.width = o->width;
    e.height = o->height;
    e.resolver = makeResolver(global);
    return ui::runEditor(e);
#else
    (void)global;
    std::fprintf(stderr, "mbm: error: this mbm was built without the editor (configure with -DMBM_BUILD_GUI=ON)\n");
    return 2;
#endif
  };
}

}  // namespace mbm::app
