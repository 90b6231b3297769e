// The project's layering, checked on the sources: OpenGL, GLFW and Dear ImGui appear only in
// ui/ and engine/render; engine/ includes no GUI header.
#include "fixture.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;

TEST(Layering, GlAndGuiOnlyInUiAndEngineRender) {
  const fs::path root = test::sourceDir();
  // GL calls (glClear, glfwInit, ...), GL/GLFW/ImGui/OSMesa headers.
  const std::regex gui(R"((#\s*include\s*[<"](GL/|GLFW/|imgui|backends/|OSMesa|GL/osmesa))|\b(gl[A-Z][A-Za-z0-9]+|glfw[A-Z][A-Za-z]+|ImGui::)\s*\()");
  std::vector<std::string> offenders;
  std::size_t files = 0;
  for (const char* dir : {"engine", "app", "bench", "examples"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      const fs::path p = e.path();
      if (!e.is_regular_file() || (p.extension() != ".cpp" && p.extension() != ".h")) continue;
      const std::string rel = fs::relative(p, root).string();
      if (rel.rfind("engine/render/", 0) == 0) continue;
      ++files;
      std::ifstream in(p);
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        if (std::regex_search(line, gui)) offenders.push_back(rel + ":" + std::to_string(n) + ": " + line);
    }
  }
  EXPECT_GT(files, 50u);
  std::ostringstream all;
  for (const auto& o : offenders) all << o << "\n";
  EXPECT_TRUE(offenders.empty()) << all.str();
}

}  // namespace
}  // namespace mbm
