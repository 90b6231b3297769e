// mbm: the command-line front end. It parses arguments, calls the engine and maps errors to
// exit codes: 0 success, 1 a check found problems (where documented), 2 bad input.
#include "commands.h"

#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/render.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"mbm: generate motion-planning datasets and benchmark planners on them"};
  app.require_subcommand(1);
  mbm::app::GlobalOptions global;
  app.add_option("--packages", global.packages,
                 "Folder holding package folders, for package://NAME/... (repeatable; searched "
                 "before $MBM_PACKAGE_PATH)")
      ->type_name("DIR");
  bool no_spheres = false;
  app.add_flag("--no-spheres", no_spheres,
               "Check every state exactly, without the enclosing-sphere layer that certifies free "
               "states first (the same answers, slower; for comparison)");
  app.fallthrough();  // global options may follow the command too
  std::vector<std::pair<CLI::App*, mbm::app::CommandRun>> commands;
  auto add = [&](auto adder) {
    const std::size_t before = app.get_subcommands({}).size();
    mbm::app::CommandRun run = adder(app, global);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(mbm::app::addCheckCommand);
  add(mbm::app::addPlanCommand);
  add(mbm::app::addGenerateCommand);
  add(mbm::app::addBenchmarkCommand);
  add(mbm::app::addRobotCommand);
  add(mbm::app::addSuiteCommand);
  add(mbm::app::addDemoCommand);
  add(mbm::app::addRenderCommand);
  add(mbm::app::addEditorCommand);
  add(mbm::app::addSenseCommand);
  add(mbm::app::addReportCommand);
  add(mbm::app::addProfileCommand);
  add(mbm::app::addMergeCommand);
  add(mbm::app::addSlurmCommand);
  add(mbm::app::addExportCommand);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and succeeds; a bad flag is bad input, one line like the others.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::fprintf(stderr, "mbm: error: %s (see mbm --help)\n", what.c_str());
    return 2;
  }
  if (no_spheres) mbm::setSphereLayerDefault(false);
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) return run();
  } catch (const mbm::InputError& e) {
    std::fprintf(stderr, "mbm: error: %s\n", e.what());
    return 2;
  } catch (const mbm::RenderError& e) {
    std::fprintf(stderr, "mbm: error: cannot draw: %s\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The environment, not mbm: a folder that cannot be made, a file that cannot be moved
    // (read-only, full, missing). Named, exit 2, like bad input.
    std::string what = e.what();
    if (what.rfind("filesystem error: ", 0) == 0) what = what.substr(18);
    if (const auto bracket = what.find(" ["); bracket != std::string::npos) what = what.substr(0, bracket);
    std::fprintf(stderr, "mbm: error: %s: %s\n", e.path1().string().c_str(), what.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mbm: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
