// The bad-input corpus (docs/BAD_INPUT.md): malformed inputs of every format mbm reads, each
// run through the CLI under a time limit; each must end in exit status 2 and one line
// "mbm: error: FILE: FIELD: ..." naming the file and the field, never a crash, an internal
// error (3) or a hang. Small inputs live in tests/data/bad_input/FORMAT/ and are listed in
// tests/data/bad_input/cases.tsv; large or odd ones (100 MB files, symlink loops, thousands of
// nesting levels) are made here at run time.
#include "cli_runner.h"

#include <mbm/limits.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace mbm {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::quote;

// Per case: a hang is a failure, not a stuck test program.
const int kCaseSeconds = static_cast<int>(20 * test::kSlowdown);

fs::path corpusDir() { return test::dataDir() / "bad_input"; }

// One line of cases.tsv: NAME <TAB> MBM ARGUMENTS <TAB> PART | PART | ...
struct Case {
  std::string name;
  std::string args;
  std::vector<std::string> parts;
  int line = 0;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Case> readCases() {
  std::ifstream in(corpusDir() / "cases.tsv");
  std::vector<Case> cases;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (trim(text).empty() || trim(text)[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(text);
    for (std::string col; std::getline(ss, col, '\t');) cols.push_back(trim(col));
    Case c;
    c.line = line;
    if (cols.size() == 3) {
      c.name = cols[0];
      c.args = cols[1];
      std::stringstream ps(cols[2]);
      for (std::string p; std::getline(ps, p, '|');)
        if (!trim(p).empty()) c.parts.push_back(trim(p));
    }
    cases.push_back(c);  // a malformed line fails its case (no name or no parts)
  }
  return cases;
}

// Applies an SQL script to a database file; "" or sqlite's error.
std::string runSql(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  std::string error;
  if (sqlite3_open(db.c_str(), &h) != SQLITE_OK) error = "cannot open " + db.string();
  char* msg = nullptr;
  if (error.empty() && sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) error = msg ? msg : "sql";
  sqlite3_free(msg);
  sqlite3_close(h);
  return error;
}

class BadInputCorpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("mbm_bad_input_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    // A real results database to corrupt: one run of one planner on the built-in dataset.
    const CliRun r = test::mbmRun("benchmark " + quote(builtinDataset()) + " --planners RRTConnect --runs 1 --timeout 1 -j 1 --out " +
                                  quote(root_ / "bench"));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path builtinDataset() { return test::sourceDir() / "datasets/box_panda"; }

  // A fresh folder for one case.
  fs::path caseDir(const std::string& name) {
    const fs::path d = root_ / ("case" + std::to_string(++cases_) + "_" + fs::path(name).filename().string());
    fs::create_directories(d);
    return d;
  }

  // The arguments with their placeholders replaced (setting up what they name in `tmp`):
  //   {in} tests/data/bad_input   {box} datasets/box_panda   {src} the source tree   {tmp} tmp
  //   {boxcopy}        a copy of datasets/box_panda
  //   {box+NAME=FILE}  a copy of datasets/box_panda with NAME replaced by bad_input/FILE
  //   {bench:FILE.sql} a copy of a benchmark's output folder whose results.db ran FILE.sql
  std::string expand(std::string args, const fs::path& tmp) {
    static const std::regex box_with(R"(\{box\+([^=}]+)=([^}]+)\})"), bench(R"(\{bench:([^}]+)\})");
    std::smatch m;
    while (std::regex_search(args, m, box_with)) {
      const fs::path d = tmp / "box_panda";
      if (!fs::exists(d)) fs::copy(builtinDataset(), d, fs::copy_options::recursive);
      fs::copy_file(corpusDir() / m[2].str(), d / m[1].str(), fs::copy_options::overwrite_existing);
      args.replace(m.position(0), m.length(0), d.string());
    }
    for (std::size_t at; (at = args.find("{boxcopy}")) != std::string::npos;) {
      const fs::path d = tmp / "box_panda";
      if (!fs::exists(d)) fs::copy(builtinDataset(), d, fs::copy_options::recursive);
      args.replace(at, 9, d.string());
    }
    while (std::regex_search(args, m, bench)) {
      const fs::path d = tmp / "bench";
      fs::copy(root_ / "bench", d, fs::copy_options::recursive);
      const std::string error = runSql(d / "results.db", test::readFile(corpusDir() / m[1].str()));
      EXPECT_EQ(error, "") << m[1].str();
      args.replace(m.position(0), m.length(0), d.string());
    }
    for (const auto& [key, value] : std::map<std::string, std::string>{{"{in}", corpusDir().string()},
                                                                      {"{box}", builtinDataset().string()},
                                                                      {"{src}", test::sourceDir().string()},
                                                                      {"{tmp}", tmp.string()}})
      for (std::size_t at; (at = args.find(key)) != std::string::npos;) args.replace(at, key.size(), value);
    return args;
  }

  // Runs mbm under the time limit; a hang fails the case.
  CliRun run(const std::string& args, const std::string& env = "") {
    const CliRun r = test::shellRun(env + " timeout -s KILL " + std::to_string(kCaseSeconds) + " " +
                                    quote(test::cliPath()) + " " + args);
    EXPECT_NE(r.status, 137) << "took longer than " << kCaseSeconds << " s: mbm " << args;
    return r;
  }

  // Each of the manifest's cases whose name starts with `format` + "/".
  void runFormat(const std::string& format, std::size_t at_least) {
    std::size_t n = 0;
    for (const Case& c : readCases()) {
      if (c.name.rfind(format + "/", 0) != 0) continue;
      ++n;
      SCOPED_TRACE("cases.tsv:" + std::to_string(c.line) + " " + c.name);
      ASSERT_FALSE(c.parts.empty()) << "cases.tsv:" << c.line << ": expected NAME<TAB>ARGS<TAB>PART | PART";
      const std::string args = expand(c.args, caseDir(c.name));
      const CliRun r = run(args, "MBM_PACKAGE_PATH=" + quote(corpusDir() / "packages"));
      expectError(r, c.parts, args);
    }
    EXPECT_GE(n, at_least) << "cases of " << format << " in cases.tsv";
  }

  static void expectError(const CliRun& r, const std::vector<std::string>& parts, const std::string& args) {
    SCOPED_TRACE("mbm " + args);
    test::expectCliError(r, parts);
  }

  std::string request() const { return quote(builtinDataset() / "request0001.yaml"); }

  static fs::path root_;
  int cases_ = 0;
};

fs::path BadInputCorpus::root_;

TEST_F(BadInputCorpus, ManifestNamesExistingFormats) {
  const std::vector<Case> cases = readCases();
  EXPECT_GE(cases.size(), 100u);
  std::map<std::string, int> names;
  for (const Case& c : cases) {
    EXPECT_EQ(++names[c.name], 1) << "cases.tsv:" << c.line << ": " << c.name << " twice";
    EXPECT_TRUE(fs::is_directory(corpusDir() / fs::path(c.name).parent_path())) << "cases.tsv:" << c.line;
  }
}

TEST_F(BadInputCorpus, Scene) { runFormat("scene", 15); }
TEST_F(BadInputCorpus, Octomap) { runFormat("octomap", 6); }
TEST_F(BadInputCorpus, Request) { runFormat("request", 10); }
TEST_F(BadInputCorpus, Path) { runFormat("path", 5); }
TEST_F(BadInputCorpus, Problem) { runFormat("problem", 8); }
TEST_F(BadInputCorpus, VariationAndQueries) { runFormat("variation", 4); }
TEST_F(BadInputCorpus, Sensors) { runFormat("sensors", 5); }
TEST_F(BadInputCorpus, OmplPlanning) { runFormat("ompl", 4); }
TEST_F(BadInputCorpus, RobotDescription) { runFormat("robot", 5); }
TEST_F(BadInputCorpus, Urdf) { runFormat("urdf", 8); }
TEST_F(BadInputCorpus, Srdf) { runFormat("srdf", 4); }
TEST_F(BadInputCorpus, Mesh) { runFormat("mesh", 3); }
TEST_F(BadInputCorpus, Manifest) { runFormat("manifest", 4); }
TEST_F(BadInputCorpus, Results) { runFormat("results", 4); }
TEST_F(BadInputCorpus, Flags) { runFormat("flags", 12); }
TEST_F(BadInputCorpus, Cluster) { runFormat("cluster", 8); }

// ---- made at run time ---------------------------------------------------------------------

TEST_F(BadInputCorpus, HundredMegabyteFiles) {
  const fs::path dir = caseDir("huge");
  // A scene of 100 MB (a valid scene, then a comment that never ends), and the same as a
  // robot description and a URDF: refused by size before anything is parsed.
  const std::string mb(1 << 20, '#');
  auto huge = [&](const std::string& name, const std::string& head) {
    std::ofstream out(dir / name, std::ios::binary);
    out << head;
    for (int i = 0; i < 100; ++i) out << mb;
    return dir / name;
  };
  const fs::path scene = huge("scene.yaml", test::readFile(builtinDataset() / "scene0001.yaml") + "\n");
  expectError(run("check --robot panda --scene " + quote(scene) + " --request " + request()),
              {"scene.yaml", "bytes", "MBM_MAX_FILE_BYTES"}, "check");
  const fs::path urdf = huge("robot.urdf", "<robot name='r'><link name='a'/></robot>\n<!--");
  expectError(run("check --robot " + quote(urdf) + " --scene " + quote(builtinDataset() / "scene0001.yaml") + " --random 1"),
              {"robot.urdf", "MBM_MAX_FILE_BYTES"}, "urdf");
  const fs::path problem = huge("problem.yaml", "samples: 1\n");
  expectError(run("generate " + quote(problem) + " --out " + quote(dir / "out")), {"problem.yaml", "MBM_MAX_FILE_BYTES"},
              "problem");
  // A binary STL whose header claims 100 million triangles (the file itself is small).
  {
    std::ofstream stl(dir / "claims.stl", std::ios::binary);
    stl << std::string(80, ' ');
    const std::uint32_t n = 100'000'000;
    stl.write(reinterpret_cast<const char*>(&n), 4);
    stl << std::string(50 * 4, '\0');
  }
  std::string text = test::readFile(builtinDataset() / "scene0001.yaml");
  const std::string from = "      primitives:\n        - type: cylinder\n          dimensions: [0.12, 0.033]\n      primitive_poses:";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "      meshes:\n        - resource: " + (dir / "claims.stl").string() + "\n      mesh_poses:");
  std::ofstream(dir / "mesh_scene.yaml") << text;
  expectError(run("check --robot panda --scene " + quote(dir / "mesh_scene.yaml") + " --request " + request()),
              {"claims.stl", "100000000 triangles", "MBM_MAX_MESH_TRIANGLES"}, "stl");
}

TEST_F(BadInputCorpus, DeepNesting) {
  const fs::path dir = caseDir("deep");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const int n = 100000;
  const fs::path lists = write("lists.yaml", "name: " + std::string(n, '[') + std::string(n, ']') + "\n");
  const fs::path maps = write("maps.yaml", [&] {
    std::string s = "world: ";
    for (int i = 0; i < 5000; ++i) s += "{a: ";
    return s + "1" + std::string(5000, '}') + "\n";
  }());
  std::string block;
  for (int i = 0; i < 3000; ++i) block += std::string(i, ' ') + "- \n";
  const fs::path blocks = write("blocks.yaml", "world:\n" + block);
  for (const fs::path& f : {lists, maps, blocks})
    expectError(run("check --robot panda --scene " + quote(f) + " --request " + request()),
                {f.filename().string(), "nested"}, f.string());
  expectError(run("plan --robot panda --scene " + quote(builtinDataset() / "scene0001.yaml") + " --request " + quote(lists)),
              {"lists.yaml", "nested"}, "request");
}

TEST_F(BadInputCorpus, SymlinkLoops) {
  const fs::path dir = caseDir("loops");
  // A package folder that is a link to itself, and one whose robot file links in a circle.
  fs::create_directories(dir / "pkgs");
  fs::create_directory_symlink(dir / "pkgs/loop", dir / "pkgs/loop");
  fs::create_directories(dir / "pkgs/circle");
  fs::create_symlink(dir / "pkgs/circle/b.urdf", dir / "pkgs/circle/a.urdf");
  fs::create_symlink(dir / "pkgs/circle/a.urdf", dir / "pkgs/circle/b.urdf");
  std::ofstream(dir / "loop.yaml") << "urdf: package://loop/robot.urdf\nsrdf: package://loop/robot.srdf\n";
  std::ofstream(dir / "circle.yaml") << "urdf: package://circle/a.urdf\n";
  const std::string env = "MBM_PACKAGE_PATH=" + quote(dir / "pkgs") + ":" + quote(dir / "pkgs/loop");
  const std::string scene = " --scene " + quote(builtinDataset() / "scene0001.yaml") + " --random 1";
  expectError(run("check --robot " + quote(dir / "loop.yaml") + scene, env), {"loop.yaml", "package://loop/robot.urdf"},
              "loop");
  expectError(run("check --robot " + quote(dir / "circle.yaml") + scene, env), {"circle.yaml", "package://circle/a.urdf"},
              "circle");
  // The scene itself a link in a circle.
  fs::create_symlink(dir / "s2.yaml", dir / "s1.yaml");
  fs::create_symlink(dir / "s1.yaml", dir / "s2.yaml");
  expectError(run("check --robot panda --scene " + quote(dir / "s1.yaml") + " --request " + request(), env),
              {"s1.yaml", "cannot read"}, "scene loop");
  // A dataset folder that is a link to itself.
  fs::create_directory_symlink(dir / "ds", dir / "ds");
  expectError(run("benchmark " + quote(dir / "ds") + " --robot panda --planners RRTConnect --runs 1", env), {"ds"}, "dataset loop");
}

TEST_F(BadInputCorpus, DirectoryWhereAFileGoes) {
  const fs::path dir = caseDir("dir");
  fs::create_directories(dir / "scene.yaml");
  expectError(run("check --robot panda --scene " + quote(dir / "scene.yaml") + " --request " + request()),
              {"scene.yaml", "a folder"}, "dir");
}

}  // namespace
}  // namespace mbm
