// The editor's background jobs on the built-in box problem for the built-in Panda: live IK
// for a query (the generator's targets and IK, named collisions, newest request wins), the
// variation preview (deterministic, the generator's scenes, cancel), generation and
// benchmarking as the CLI does them.
#include "fixture.h"

#include <cstdlib>
#include <mbm/benchmark.h>
#include <mbm/collision.h>
#include <mbm/editor_document.h>
#include <mbm/editor_jobs.h>
#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/problem_check.h>
#include <mbm/problem_config.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

namespace mbm {
namespace {

namespace fs = std::filesystem;

fs::path scratchRoot() { return fs::temp_directory_path() / ("mbm_editor_jobs_test_" + std::to_string(::getpid())); }

fs::path scratch(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

class JobsCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratchRoot(), ec);
  }
};
const auto* const g_cleanup = ::testing::AddGlobalTestEnvironment(new JobsCleanup);

fs::path boxConfig() { return test::sourceDir() / "configs/problems/box_panda.yaml"; }

const EditorDocument& boxDocument() {
  static const EditorDocument doc = EditorDocument::openConfig(boxConfig(), ResourceResolver());
  return doc;
}

EditorProblem boxProblem() {
  auto p = editorProblem(boxDocument(), ResourceResolver());
  MBM_ASSERT(p.has_value());
  return *p;
}

// The generator made from the same (unchanged) config: the reference the jobs must match.
const ProblemGenerator& boxGenerator() {
  static const auto g = [] {
    GeneratorOptions o;
    o.verify = false;
    return ProblemGenerator::create(loadProblemConfig(boxConfig(), ResourceResolver()), ResourceResolver(), o);
  }();
  return *g;
}

const Query& generatorQuery(const std::string& name) {
  for (const Query& q : boxGenerator().goalQueries())
    if (queryName(q) == name) return q;
  MBM_ASSERT(false);
  return boxGenerator().goalQueries().front();
}

QueryProbe::Result probeOnce(QueryProbe& probe, QueryProbe::Request r) {
  const std::uint64_t ticket = r.ticket;
  probe.submit(std::move(r));
  probe.wait();
  auto result = probe.take(ticket);
  EXPECT_TRUE(result.has_value());
  return result.value_or(QueryProbe::Result{});
}

QueryProbe::Request goalRequest(std::uint64_t ticket, const EditorProblem& p, std::size_t index = 0) {
  QueryProbe::Request r;
  r.ticket = ticket;
  r.problem = p;
  r.goal = true;
  r.index = index;
  return r;
}

KinematicState stateOf(const QueryProbe::Result& r) {
  KinematicState s(boxGenerator().model());
  s.setToDefault();
  s.setNamedPositions(r.joint_names, r.joint_values);
  forwardKinematics(*boxGenerator().model(), s);
  return s;
}

// ---- QueryProbe -------------------------------------------------------------------------------

// Goal query 1 (can_FrontHigh) of box_panda solves in the nominal scene; query 0 (can_Front)
// puts the hand into the can: every IK solution collides, as `mbm generate` finds (its
// goal_ik_failures for box_panda are all can_Front's and all only colliding).
TEST(QueryProbe, NominalGoalReachesTheGeneratorsTargetCollisionFree) {
  const ProblemGenerator& gen = boxGenerator();
  const EditorProblem p = boxProblem();
  ASSERT_EQ(p.contents.queries.goal[1].name(), "can_FrontHigh");
  QueryProbe probe;
  const auto t0 = std::chrono::steady_clock::now();
  const QueryProbe::Result r = probeOnce(probe, goalRequest(1, p, 1));
  const double cold = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.status, IkStatus::Solved);
  EXPECT_EQ(r.reason, "");
  EXPECT_EQ(r.query_name, "can_FrontHigh");
  ASSERT_EQ(r.joint_names.size(), static_cast<std::size_t>(gen.model()->variableCount()));

  // Independently: the generator's targets for the query in its nominal scene.
  const PlanningScene nominal = gen.sampler().nominal();
  const std::vector<IkTarget> targets = gen.targets(generatorQuery("can_FrontHigh"), nominal);
  ASSERT_EQ(targets.size(), 1u);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_TRUE(r.targets[0].pose.isApprox(targets[0].pose, 1e-12));
  KinematicState s = stateOf(r);
  EXPECT_TRUE(withinTolerance(tipPose(s, targets[0]), targets[0]));
  PlanningScene checked = nominal;
  CollisionContext ctx(CollisionWorld::create(gen.model(), checked));
  EXPECT_TRUE(ctx.isValid(s));

  // The same attempts as one solveIk() call of the generator's options from the default state.
  KinematicState direct(gen.model());
  direct.setPositions(gen.defaultState());
  Rng rng(1);
  IkOptions ik;
  ik.timeout = 1e9;
  ik.max_attempts = gen.options().ik_attempts;
  const IkResult d = solveIk(*gen.model(), gen.group(), direct, targets, &ctx, rng, ik);
  ASSERT_TRUE(d.solved());
  EXPECT_EQ(d.attempts, r.attempts);
  for (int v = 0; v < gen.model()->variableCount(); ++v)
    EXPECT_EQ(direct.positions()[v], r.joint_values[static_cast<std::size_t>(v)]) << gen.model()->variableName(v);

  // Warm (robot and collision world kept): what a drag costs per frame.
  double warm = 0.0;
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    QueryProbe::Request q = goalRequest(2 + static_cast<std::uint64_t>(i), p, 1);
    q.seed = 100 + static_cast<std::uint64_t>(i);
    const QueryProbe::Result w = probeOnce(probe, q);
    EXPECT_TRUE(w.ok) << w.reason;
    warm += w.seconds;
  }
  std::printf("QueryProbe box_panda: first request %.1f ms (robot loaded, world built, %d attempts), "
              "then %.2f ms per solve (mean of %d)\n",
              1000 * cold, r.attempts, 1000 * warm / n, n);

  // can_Front: the hand in the can.
  const QueryProbe::Result front = probeOnce(probe, goalRequest(20, p, 0));
  EXPECT_FALSE(front.ok);
  EXPECT_EQ(front.status, IkStatus::OnlyColliding);
  EXPECT_EQ(front.reason, "collides with can");
  std::printf("QueryProbe box_panda: can_Front (every solution collides) %.1f ms, %d attempts\n", 1000 * front.seconds,
              front.attempts);
}

TEST(QueryProbe, SameRequestSameResult) {
  const EditorProblem p = boxProblem();
  QueryProbe a, b;
  QueryProbe::Request r = goalRequest(1, p, 1);
  r.seed = 7;
  r.seed_names = {"panda_joint1", "panda_joint4"};
  r.seed_values = {0.3, -2.0};
  const QueryProbe::Result ra = probeOnce(a, r);
  const QueryProbe::Result rb = probeOnce(b, r);
  ASSERT_TRUE(ra.ok) << ra.reason;
  EXPECT_EQ(ra.joint_values, rb.joint_values);
  EXPECT_EQ(ra.attempts, rb.attempts);
}

TEST(QueryProbe, FarAwayQueryHasNoSolution) {
  EditorProblem p = boxProblem();
  p.contents.queries.goal[0].offset.translation() += Vec3(3, 0, 0);
  QueryProbe probe;
  QueryProbe::Request req = goalRequest(1, p);
  req.seed_names = {"panda_joint1"};
  req.seed_values = {0.25};
  const QueryProbe::Result r = probeOnce(probe, req);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, IkStatus::NoSolution);
  EXPECT_EQ(r.reason, "no IK solution");
  EXPECT_EQ(r.attempts, 200);
  // The state shown is the seed.
  const KinematicState s = stateOf(r);
  EXPECT_EQ(s.position(boxGenerator().model()->variableIndex("panda_joint1")), 0.25);
  std::printf("QueryProbe box_panda: unreachable query %.1f ms (%d attempts)\n", 1000 * r.seconds, r.attempts);
}

TEST(QueryProbe, HandInsideAWallNamesTheWall) {
  EditorProblem p = boxProblem();
  // The grasp frame at the middle of the left wall (0.6, -0.31, 0.195); the can is at
  // (0.62, 0.08, 0.08), upright.
  const PlanningScene& scene = p.contents.scene;
  const Vec3 wall = objectPose(*scene.findObject("side_left")).translation();
  const Vec3 can = objectPose(*scene.findObject("can")).translation();
  p.contents.queries.goal[0].offset.translation() = wall - can;
  QueryProbe probe;
  const QueryProbe::Result r = probeOnce(probe, goalRequest(1, p));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, IkStatus::OnlyColliding);
  EXPECT_EQ(r.reason, "collides with side_left");
  // The state shown is the colliding solution: within tolerance, in collision.
  ASSERT_EQ(r.targets.size(), 1u);
  KinematicState s = stateOf(r);
  EXPECT_TRUE(withinTolerance(tipPose(s, r.targets[0]), r.targets[0]));
  std::printf("QueryProbe box_panda: query inside a wall %.1f ms\n", 1000 * r.seconds);
}

TEST(QueryProbe, BadQueriesGiveTheInputErrorText) {
  EditorProblem p = boxProblem();
  QueryProbe probe;
  const QueryProbe::Result out_of_range = probeOnce(probe, goalRequest(1, p, 5));
  EXPECT_FALSE(out_of_range.ok);
  EXPECT_THAT(out_of_range.reason, ::testing::HasSubstr("no query 5 (there are 2)"));
  p.contents.queries.goal[0].object = "mug";
  const QueryProbe::Result unknown = probeOnce(probe, goalRequest(2, p, 0));
  EXPECT_FALSE(unknown.ok);
  EXPECT_THAT(unknown.reason, ::testing::HasSubstr("unknown object 'mug'"));
  EXPECT_THAT(unknown.reason, ::testing::HasSubstr("side_left"));  // lists what the scene has
  // The other query still solves.
  const QueryProbe::Result other = probeOnce(probe, goalRequest(3, p, 1));
  EXPECT_TRUE(other.ok) << other.reason;
}

// The destructor's stop request used to be set outside the mutex: landing between the
// worker's test of its wait predicate and its sleep, it was lost, and the join hung (TSan's
// slower threads showed it in about 1 test run of 100).
TEST(QueryProbe, DestroyedAtOnceNeverHangs) {
  for (int i = 0; i < 3000; ++i) {
    QueryProbe probe;
    if (i % 2) std::this_thread::yield();
  }
}

TEST(QueryProbe, NewestRequestWins) {
  const EditorProblem p = boxProblem();
  EditorProblem far = p;
  far.contents.queries.goal[0].offset.translation() += Vec3(3, 0, 0);
  far.options.ik_attempts = 100000;  // tens of seconds unless abandoned
  QueryProbe probe;
  probe.submit(goalRequest(1, far));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker is solving it
  EXPECT_TRUE(probe.busy());
  probe.submit(goalRequest(2, far));  // replaces nothing waiting; abandons 1
  probe.submit(goalRequest(3, p, 1));  // replaces 2 (or abandons it)
  std::vector<std::uint64_t> seen;
  const auto t0 = std::chrono::steady_clock::now();
  while (probe.busy()) {
    if (auto r = probe.take(); r && (seen.empty() || seen.back() != r->ticket)) seen.push_back(r->ticket);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto r = probe.take();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->ticket, 3u);
  EXPECT_TRUE(r->ok) << r->reason;
  for (std::uint64_t t : seen) EXPECT_EQ(t, 3u) << "an abandoned request was reported";
  EXPECT_FALSE(probe.take(4).has_value());
  EXPECT_TRUE(probe.take(3).has_value());  // take() leaves the result
  std::printf("QueryProbe: two abandoned requests, newest answered after %.1f ms\n", 1000 * seconds);
}

// Several end-effectors: the query is one object query per tip, grouped as the generator
// groups them (both of Baxter's arms on different objects; a hand's five fingertips on one);
// and a URDF scene (the kitchen), whose objects are its links at their default joints.
TEST(QueryProbe, MultiTipAndUrdfScenesGroundAsTheGenerator) {
  for (const char* name : {"bookshelf_tall_both_arms_easy_baxter", "box_shadowhand", "kitchen_panda"}) {
    SCOPED_TRACE(name);
    const fs::path file = test::sourceDir() / "configs/problems" / (std::string(name) + ".yaml");
    const EditorDocument doc = EditorDocument::openConfig(file, ResourceResolver());
    const auto p = editorProblem(doc, ResourceResolver());
    ASSERT_TRUE(p.has_value());
    GeneratorOptions o;
    o.verify = false;
    const auto gen = ProblemGenerator::create(*doc.config(), ResourceResolver(), o);
    const std::vector<Query> grouped =
        groupQueries(doc.queries().goal, gen->tips().size(), doc.config()->ee_dependency);
    ASSERT_EQ(grouped.size(), gen->goalQueries().size());
    for (std::size_t i = 0; i < grouped.size(); ++i) EXPECT_EQ(queryName(grouped[i]), queryName(gen->goalQueries()[i]));

    QueryProbe probe;
    const QueryProbe::Result r = probeOnce(probe, goalRequest(1, *p, 0));
    ASSERT_EQ(r.targets.size(), gen->tips().size());
    const auto it = std::find_if(gen->goalQueries().begin(), gen->goalQueries().end(),
                                 [&](const Query& q) { return queryName(q) == r.query_name; });
    ASSERT_NE(it, gen->goalQueries().end()) << r.query_name;
    EXPECT_EQ(it->front().name(), doc.queries().goal[0].name());
    const std::vector<IkTarget> targets = gen->targets(*it, gen->sampler().nominal());
    for (std::size_t k = 0; k < targets.size(); ++k) EXPECT_TRUE(r.targets[k].pose.isApprox(targets[k].pose, 1e-12)) << k;
    std::printf("QueryProbe %s: %s %s (%s) in %.1f ms, %d attempts\n", name, r.query_name.c_str(),
                r.ok ? "ok" : "failed", r.reason.c_str(), 1000 * r.seconds, r.attempts);
  }
}

// ---- VariationPreview -------------------------------------------------------------------------

void expectSameSamples(const VariationPreview::Results& a, const VariationPreview::Results& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const auto& x = a.samples[i];
    const auto& y = b.samples[i];
    EXPECT_EQ(x.seed, y.seed);
    EXPECT_EQ(x.solved, y.solved);
    ASSERT_EQ(x.scene.objects.size(), y.scene.objects.size());
    for (std::size_t k = 0; k < x.scene.objects.size(); ++k)
      EXPECT_TRUE(objectPose(x.scene.objects[k]).matrix() == objectPose(y.scene.objects[k]).matrix()) << i << " " << k;
  }
  ASSERT_EQ(a.queries.size(), b.queries.size());
  for (std::size_t j = 0; j < a.queries.size(); ++j) EXPECT_EQ(a.queries[j].successes, b.queries[j].successes);
}

TEST(VariationPreview, TenSamplesAreDeterministicAndTheGeneratorsScenes) {
  const EditorProblem p = boxProblem();
  VariationPreview a, b;
  a.start(p, 10, 1);
  b.start(p, 10, 1);
  a.wait();
  b.wait();
  const VariationPreview::Results ra = a.results(), rb = b.results();
  ASSERT_EQ(ra.state, JobState::Finished) << ra.error;
  EXPECT_EQ(a.state(), JobState::Finished);
  EXPECT_EQ(a.done(), 10u);
  ASSERT_EQ(ra.samples.size(), 10u);
  expectSameSamples(ra, rb);
  ASSERT_EQ(ra.queries.size(), 2u);  // no start queries; the goals in name order
  EXPECT_EQ(ra.queries[0].name, "can_Front");
  EXPECT_EQ(ra.queries[1].name, "can_FrontHigh");
  std::size_t total = 0;
  for (const auto& q : ra.queries) {
    EXPECT_TRUE(q.goal);
    EXPECT_LE(q.successes, 10u);
    total += q.successes;
  }
  EXPECT_GT(total, 0u);
  std::printf("VariationPreview box_panda: 10 samples in %.0f ms; can_Front %zu/10, can_FrontHigh %zu/10\n",
              1000 * ra.seconds, ra.queries[0].successes, ra.queries[1].successes);

  // Run again on the same object: the same results (nothing carried over).
  a.start(p, 10, 1);
  a.wait();
  expectSameSamples(a.results(), ra);
  // Another seed: other scenes.
  a.start(p, 3, 2);
  a.wait();
  EXPECT_NE(a.results().samples[0].seed, ra.samples[0].seed);

  // Sample i is the scene `mbm generate` draws first for problem i.
  const ProblemGenerator& gen = boxGenerator();
  int compared = 0;
  for (int i = 1; i <= 4; ++i) {
    const GeneratedProblem g = gen.generate(i, 1);
    if (!g.ok || g.stats.attempts != 1) continue;
    const PlanningScene& s = ra.samples[static_cast<std::size_t>(i - 1)].scene;
    ASSERT_EQ(g.scene.objects.size(), s.objects.size());
    for (std::size_t k = 0; k < s.objects.size(); ++k)
      EXPECT_TRUE(objectPose(g.scene.objects[k]).isApprox(objectPose(s.objects[k]), 1e-12)) << i;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(VariationPreview, CancelStopsEarlyAndKeepsFinishedSamples) {
  VariationPreview v;
  v.start(boxProblem(), 1000, 1);
  while (v.done() < 1 && v.state() == JobState::Running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  v.cancel();
  v.wait();
  const VariationPreview::Results r = v.results();
  EXPECT_EQ(r.state, JobState::Cancelled);
  EXPECT_EQ(v.state(), JobState::Cancelled);
  EXPECT_GE(r.samples.size(), 1u);
  EXPECT_LT(r.samples.size(), 1000u);
  EXPECT_EQ(r.samples.size(), v.done());
  EXPECT_EQ(v.total(), 1000u);
  // What was finished is what an uncancelled run makes.
  VariationPreview w;
  w.start(boxProblem(), r.samples.size(), 1);
  w.wait();
  expectSameSamples(w.results(), r);
}

TEST(VariationPreview, UnknownVariationObjectFails) {
  EditorProblem p = boxProblem();
  Variation bad;
  bad.names = {"mug"};
  p.contents.variations.push_back(bad);
  VariationPreview v;
  v.start(p, 5, 1);
  v.wait();
  EXPECT_EQ(v.state(), JobState::Failed);
  EXPECT_THAT(v.results().error, ::testing::HasSubstr("unknown object 'mug'"));
}

// ---- GenerateJob and BenchmarkJob -------------------------------------------------------------

class GenerateAndBenchmark : public ::testing::Test {
 protected:
  // Three verified problems of box_panda, made once for the tests of this suite.
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("generated"));
    job_ = new GenerateJob;
    GenerateJob::Request r;
    r.config = boxConfig();
    r.samples = 3;
    r.seed = 1;
    r.threads = 2;
    r.out_dir = *dir_;
    r.generator.verify = true;
    job_->start(r);
    job_->wait();
  }
  static void TearDownTestSuite() {
    delete job_;
    delete dir_;
  }
  static fs::path* dir_;
  static GenerateJob* job_;
};
fs::path* GenerateAndBenchmark::dir_ = nullptr;
GenerateJob* GenerateAndBenchmark::job_ = nullptr;

TEST_F(GenerateAndBenchmark, GenerateMakesTheFilesAndManifestAsTheCli) {
  ASSERT_EQ(job_->state(), JobState::Finished) << job_->error();
  const auto s = job_->summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->progress.done, 3u);
  EXPECT_EQ(s->progress.failed, 0u);
  EXPECT_EQ(job_->progress().done, 3u);
  EXPECT_EQ(job_->progress().total, 3u);
  EXPECT_EQ(s->stats.problems, 3u);
  const auto problems = listProblems(*dir_);
  ASSERT_EQ(problems.size(), 3u);
  for (const char* f : {"scene0001.yaml", "scene0002.yaml", "scene0003.yaml", "request0001.yaml", "request0002.yaml",
                        "request0003.yaml", "path0001.yaml", "path0003.yaml", "config.yaml"})
    EXPECT_TRUE(fs::exists(*dir_ / f)) << f;
  // The manifest's mbm: section as `mbm generate` writes it.
  const ProblemConfig m = loadProblemConfig(*dir_ / "config.yaml", ResourceResolver());
  ASSERT_TRUE(m.generation.present);
  EXPECT_EQ(m.generation.version, versionString());
  EXPECT_EQ(m.generation.robot, "package://mbm/assets/robots/panda/panda.yaml");
  EXPECT_EQ(m.generation.source_config, "package://mbm/configs/problems/box_panda.yaml");
  EXPECT_EQ(m.generation.robot_name, "panda");
  EXPECT_EQ(m.generation.samples, 3);
  EXPECT_TRUE(m.generation.verify);
  EXPECT_EQ(m.generation.planner, "RRTConnectkConfigDefault");
  // Problem 1 is the generator's problem 1 for seed 1.
  const GeneratedProblem g = boxGenerator().generate(1, 1);
  ASSERT_TRUE(g.ok);
  const PlanningScene written = loadPlanningScene(*dir_ / "scene0001.yaml", ResourceResolver());
  ASSERT_EQ(written.objects.size(), g.scene.objects.size());
  for (std::size_t k = 0; k < written.objects.size(); ++k)
    EXPECT_TRUE(objectPose(written.objects[k]).isApprox(objectPose(g.scene.objects[k]), 1e-9)) << k;
  std::printf("GenerateJob box_panda: 3 verified problems in %.2f s\n", s->seconds);
}

TEST_F(GenerateAndBenchmark, BenchmarkTableHasOneRowPerPlanner) {
  ASSERT_EQ(job_->state(), JobState::Finished) << job_->error();
  BenchmarkJob bench;
  BenchmarkJob::Request r;
  r.dataset = *dir_;
  r.planners = {"RRTConnect"};
  r.runs = 2;
  r.timeout = 5;
  r.threads = 2;
  r.out_dir = scratch("bench");
  bench.start(r);
  bench.wait();
  ASSERT_EQ(bench.state(), JobState::Finished) << bench.error();
  const auto o = bench.outcome();
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->problems, 3u);
  ASSERT_EQ(o->table.size(), 1u);
  const BenchmarkJob::PlannerRow& row = o->table[0];
  EXPECT_EQ(row.planner, "RRTConnect");
  EXPECT_EQ(row.runs, 2u * o->problems);  // 2 runs per problem
  EXPECT_LE(row.successes, row.runs);
  EXPECT_GT(row.successes, 0u);  // verified problems: RRTConnect solves them
  EXPECT_TRUE(row.median_time > 0 && row.median_time < 5) << row.median_time;
  EXPECT_EQ(bench.progress().done, 6u);
  EXPECT_TRUE(fs::exists(o->summary.database));
  EXPECT_TRUE(fs::exists(o->summary.csv));
  // The report of the results, its plots decoded for the run panel (gnuplot installed by
  // scripts/install-deps.sh; without it report_error says so).
  if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(o->report_error.empty()) << o->report_error;
    EXPECT_TRUE(fs::exists(o->report));
    ASSERT_GE(o->plots.size(), 2u);
    for (const auto& p : o->plots) {
      ASSERT_TRUE(p.image);
      EXPECT_GT(p.image->width, 300);
      EXPECT_GT(p.image->height, 200);
    }
    bool time_plot = false;
    for (const auto& p : o->plots) time_plot = time_plot || p.title.find("planning time") != std::string::npos;
    EXPECT_TRUE(time_plot);
  } else {
    EXPECT_THAT(o->report_error, ::testing::HasSubstr("gnuplot"));
  }
  std::printf("BenchmarkJob: %s %zu/%zu solved, median %.3f s\n", row.planner.c_str(), row.successes, row.runs,
              row.median_time);

  // The default output folder: DATASET/benchmark-N; a dataset without a manifest needs a robot.
  const fs::path bare = scratch("bare");
  fs::copy_file(*dir_ / "scene0001.yaml", bare / "scene0001.yaml");
  fs::copy_file(*dir_ / "request0001.yaml", bare / "request0001.yaml");
  BenchmarkJob::Request b;
  b.dataset = bare;
  b.runs = 1;
  bench.start(b);
  bench.wait();
  EXPECT_EQ(bench.state(), JobState::Failed);
  EXPECT_THAT(bench.error(), ::testing::HasSubstr("has no config.yaml naming its robot"));
  b.robot = "panda";
  b.timeout = 5;
  bench.start(b);
  bench.wait();
  ASSERT_EQ(bench.state(), JobState::Finished) << bench.error();
  EXPECT_EQ(bench.outcome()->out_dir, bare / "benchmark-1");
  EXPECT_EQ(bench.outcome()->table.at(0).planner, "RRTConnect");
  EXPECT_EQ(bench.outcome()->table.at(0).runs, 1u);
}

TEST(GenerateJob, CancelMidwayKeepsOnlyFinishedProblems) {
  const fs::path dir = scratch("cancelled");
  GenerateJob job;
  GenerateJob::Request r;
  r.config = boxConfig();
  r.samples = 40;
  r.threads = 1;
  r.out_dir = dir;
  r.generator.verify = true;
  job.start(r);
  while (job.progress().done < 1 && job.state() == JobState::Running)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  job.cancel();
  job.wait();
  ASSERT_EQ(job.state(), JobState::Cancelled) << job.error();
  const auto s = job.summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->interrupted);
  EXPECT_GE(s->progress.done, 1u);
  EXPECT_LT(s->progress.done, 40u);
  // Every problem in the folder is complete (scene, path, request), and only those finished.
  const auto problems = listProblems(dir);
  EXPECT_EQ(problems.size(), s->progress.done - s->progress.failed);
  for (const ProblemFiles& f : problems) {
    EXPECT_TRUE(fs::exists(f.scene)) << f.name;
    EXPECT_TRUE(fs::exists(dir / ("path" + f.name + ".yaml"))) << f.name;
  }
  std::size_t scenes = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("scene", 0) == 0) ++scenes;
  EXPECT_EQ(scenes, problems.size());
}

TEST(GenerateJob, BadConfigFails) {
  GenerateJob job;
  GenerateJob::Request r;
  r.config = scratch("bad") / "missing.yaml";
  r.out_dir = scratch("bad_out");
  job.start(r);
  job.wait();
  EXPECT_EQ(job.state(), JobState::Failed);
  EXPECT_THAT(job.error(), ::testing::HasSubstr("missing.yaml"));
  EXPECT_FALSE(job.summary().has_value());
}

}  // namespace
}  // namespace mbm
