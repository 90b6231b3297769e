// mbm: the command-line front end. It parses arguments, calls the engine and maps errors to
// exit codes: 0 success, 1 a check found problems (where documented), 2 bad input.
#include <mbm/error.h>

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"mbm: generate motion-planning datasets and benchmark planners on them"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}
