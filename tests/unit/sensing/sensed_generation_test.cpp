// Generation in sensed scenes as the original's `generate sensed:=true` does it (--compat
// original): each attempt's queries are solved once, in the scene with its OctoMap, and a scene
// is sensed only when the map can change an answer, with the same bytes as sensing every scene.
#include "fixture.h"

#include <mbm/generator.h>
#include <mbm/log.h>
#include <mbm/sensing.h>

#include <atomic>
#include <memory>

namespace mbm {
namespace {

struct Counted {
  SceneSensor sensor;
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
};

// The config's own sensors through the real renderer (smaller images, two cameras per object,
// for time), counting the
// scenes it senses; `resolution` 0 hides the map's cell size from the generator (it then
// senses every scene).
Counted countingSensor(const ProblemConfig& config, const ResourceResolver& r, bool tell_resolution) {
  SensorsConfig sensors = loadSensorsConfig(config.sensors_file, r);
  sensors.camera.width /= 4;
  sensors.camera.height /= 4;
  sensors.camera.focal_length_x /= 4;
  sensors.camera.focal_length_y /= 4;
  if (sensors.cam_points.size() > 2) sensors.cam_points.resize(2);
  const SceneSensor real = makeSceneSensor(sensors, false);
  Counted c;
  auto calls = c.calls;
  c.sensor.sense = [real, calls](const PlanningScene& scene) {
    ++*calls;
    return real(scene);
  };
  c.sensor.resolution = tell_resolution ? real.resolution : 0.0;
  return c;
}

std::string sensedYaml(const GeneratedProblem& p) {
  return p.sensed ? planningSceneToYaml(p.sensed->scene) : std::string();
}

TEST(SensedGeneration, CompatSolvesOnceInTheSceneWithItsMapAndSensesOnlyWhatItMustSense) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  for (const char* name : {"box_panda", "table_under_pick_panda"}) {
    SCOPED_TRACE(name);
    const ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems" / (std::string(name) + ".yaml"), r);
    ASSERT_FALSE(config.sensors_file.empty());
    GeneratorOptions o;
    o.verify = false;
    o.compat = "original";
    const auto g = ProblemGenerator::create(config, r, o);
    Counted lazy = countingSensor(config, r, true), every = countingSensor(config, r, false);
    EXPECT_GT(lazy.sensor.resolution, 0.0);
    GenerationStats lazy_stats, every_stats;
    for (int i = 1; i <= 2; ++i) {
      const GeneratedProblem a = g->generate(i, 7, nullptr, &lazy.sensor);
      const GeneratedProblem b = g->generate(i, 7, nullptr, &every.sensor);
      ASSERT_TRUE(a.ok && b.ok) << i;
      // The same problem, whether or not the scenes whose answers the map cannot change were sensed.
      EXPECT_EQ(motionPlanRequestToYaml(a.request), motionPlanRequestToYaml(b.request)) << i;
      EXPECT_EQ(planningSceneToYaml(a.scene), planningSceneToYaml(b.scene)) << i;
      EXPECT_EQ(sensedYaml(a), sensedYaml(b)) << i;
      ASSERT_FALSE(sensedYaml(a).empty());
      EXPECT_EQ(a.stats.attempts, b.stats.attempts);
      EXPECT_EQ(a.stats.ik_solves, b.stats.ik_solves);
      lazy_stats.add(a.stats);
      every_stats.add(b.stats);
    }
    const GenerationStats& s = every_stats;
    // Every attempt sensed once, its queries solved once (the start's IK, or a check of the
    // default start, then the goal's whether or not the start's succeeded): no geometric pass first.
    EXPECT_EQ(static_cast<std::size_t>(*every.calls), s.attempts - s.scene_failures);
    if (!g->startQueries().empty())
      EXPECT_EQ(s.ik_solves, 2 * (s.attempts - s.scene_failures));
    else
      EXPECT_EQ(s.ik_solves, s.attempts - s.scene_failures - s.start_collisions);
    std::printf("%s: %zu attempts, %d scenes sensed of %d\n", name, s.attempts, lazy.calls->load(), every.calls->load());
    EXPECT_GE(*lazy.calls, 2);  // every problem's scene at least
    // Most of table_under_pick's attempts fail at an IK that made no collision check. (Box's
    // default start stands within a cell diagonal of the table, so its scenes are all sensed.)
    if (!g->startQueries().empty()) {
      EXPECT_LT(*lazy.calls, *every.calls);
    }
  }
  setWarningsEnabled(true);
}

// mbm's own mode solves in the geometric scene first and senses only scenes that pass there.
TEST(SensedGeneration, MbmModeSensesOnlyScenesWhoseQueriesHaveSolutions) {
  setWarningsEnabled(false);
  const ResourceResolver r;
  const ProblemConfig config = loadProblemConfig(test::sourceDir() / "configs/problems/box_panda.yaml", r);
  GeneratorOptions o;
  o.verify = false;
  const auto g = ProblemGenerator::create(config, r, o);
  Counted c = countingSensor(config, r, true);
  GenerationStats s;
  for (int i = 1; i <= 3; ++i) {
    const GeneratedProblem p = g->generate(i, 7, nullptr, &c.sensor);
    ASSERT_TRUE(p.ok);
    s.add(p.stats);
  }
  // Two solves for each sensed attempt, one for the others.
  EXPECT_EQ(s.ik_solves, s.attempts - s.scene_failures + static_cast<std::size_t>(*c.calls) - s.start_collisions);
  EXPECT_LE(static_cast<std::size_t>(*c.calls), s.attempts - s.scene_failures);
  setWarningsEnabled(true);
}

}  // namespace
}  // namespace mbm
