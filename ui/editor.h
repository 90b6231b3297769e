// `mbm editor`: a window (GLFW + Dear ImGui) on the engine's document, renderer and collision
// checks. The only entry point app/ needs.
#pragma once

#include <mbm/paths.h>

#include <string>

namespace mbm::ui {

struct EditorOptions {
  std::string file;           // a problem config, or empty
  std::string robot, scene;   // loose files (no config)
  std::string script;         // a script of editor commands to run (docs/EDITOR.md), then stay or quit
  int width = 1600, height = 900;
  ResourceResolver resolver = ResourceResolver::fromEnvironment();  // package:// lookups
};

/// Opens the window and runs until it is closed (or the script says quit). Returns the exit
/// status: 0, or 1 when a script step failed, 2 when the window cannot open.
int runEditor(const EditorOptions& options);

}  // namespace mbm::ui
