// The sphere layer (engine/collision/sphere_layer.h): its batched forward kinematics give
// forwardKinematics' bits in every double kernel (scalar, SSE2, AVX2), the kernels certify the
// same states, the float kernel stays well within its rounding margin and certifies only free
// states, and checks with the layer answer exactly as without it, for single states and for
// rows of states (firstCollision, validStates), with and without padding.
#include "fixture.h"

#include "sphere_layer.h"
#include "world_impl.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace mbm {
namespace {

// Random positions within every variable's limits; now and then an angle far outside them
// (forward kinematics reduces angles below 1e5 rad itself and leaves larger ones to libm).
std::vector<double> randomPositions(const RobotModel& m, Rng& rng, bool wild) {
  std::vector<double> q(static_cast<std::size_t>(m.variableCount()));
  for (int v = 0; v < m.variableCount(); ++v) {
    const JointModel& j = m.joint(m.variableJoint(v));
    q[static_cast<std::size_t>(v)] = rng.uniform(j.lower, j.upper);
    if (wild && rng.uniform01() < 0.1) q[static_cast<std::size_t>(v)] = rng.uniform(-3e5, 3e5);
  }
  return q;
}

// `lanes` rows of randomPositions and a kernel's row pointers to them.
struct RandomBatch {
  RandomBatch(const RobotModel& m, Rng& rng, int lanes, bool wild) {
    for (int j = 0; j < lanes; ++j) rows.push_back(randomPositions(m, rng, wild));
    for (int j = 0; j < lanes; ++j) q[j] = rows[static_cast<std::size_t>(j)].data();
  }
  std::vector<std::vector<double>> rows;
  const double* q[detail::kMaxSphereLanes] = {};
};

bool sameBits(const Pose& a, const Pose& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 16) == 0; }

std::vector<detail::SphereKernelInfo> kernels() {
  return {detail::sphereKernelScalar(), detail::sphereKernelSse2(), detail::sphereKernelAvx2()};
}

// A world of `model` with the sphere layer on (bounding spheres, on the fast path too).
CollisionWorldPtr layerWorld(const RobotModelPtr& model) {
  CollisionOptions options;
  options.spheres = std::make_shared<const SphereModel>(boundingSphereModel(*model));
  options.sphere_layer_on_fast_path = true;
  return CollisionWorld::create(model, PlanningScene{}, options);
}

// Every kernel's link poses at `trials` batches of random states (at root pose `root`) have
// forwardKinematics' bits; returns the poses compared.
std::size_t expectKernelPosesAreForwardKinematics(const RobotModelPtr& model, const Pose& root, int trials,
                                                  std::uint64_t seed, bool wild) {
  const auto world = layerWorld(model);
  const auto* layer = world->impl().sphere_layer.get();
  EXPECT_NE(layer, nullptr);
  if (!layer) return 0;
  KinematicState ref(model);
  ref.setRootPose(root);
  Rng rng(seed);
  std::size_t compared = 0;
  for (const auto& k : kernels()) {
    std::vector<double> scratch(layer->program().scratchDoubles(k.lanes));
    for (int trial = 0; trial < trials; ++trial) {
      const RandomBatch batch(*model, rng, k.lanes, wild && trial % 3 == 0);
      const double* const* q = batch.q;
      layer->certifyWith(k, q, k.lanes, root, scratch.data(), false);
      for (int j = 0; j < k.lanes; ++j) {
        ref.setPositions(Eigen::Map<const VecX>(q[j], model->variableCount()));
        forwardKinematics(*model, ref);
        for (std::size_t l = 0; l < model->links().size(); ++l) {
          const bool same = sameBits(layer->pose(scratch.data(), k.lanes, j, static_cast<int>(l)), ref.linkPose(static_cast<int>(l)));
          EXPECT_TRUE(same) << k.name << " lane " << j << " link " << model->link(static_cast<int>(l)).name;
          if (!same) return compared;
          ++compared;
        }
      }
    }
  }
  return compared;
}

TEST(SphereLayer, BatchedForwardKinematicsHasTheScalarBitsOnEveryBuiltinRobot) {
  ResourceResolver resolver;
  for (const std::string& name : builtinRobots()) {
    SCOPED_TRACE(name);
    Pose root = Pose::Identity();
    root.translate(Vec3(0.3, -0.2, 0.1));
    root.rotate(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
    EXPECT_GT(expectKernelPosesAreForwardKinematics(loadRobot(name, resolver, false), root, 300, 7, true), 0u);
  }
}

TEST(SphereLayer, ForwardKinematicsOfATurnedAxisAndAMimicJoint) {
  // An axis off the frame axes (computed outside the kernel) and a mimic joint.
  const std::string urdf = R"(<robot name="odd">
    <link name="base"/><link name="a"><collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
    <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
    <link name="c"><collision><geometry><cylinder length="0.2" radius="0.03"/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0.1 0 0.2" rpy="0.3 0.1 0"/>
      <axis xyz="0.3 0.4 0.866"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="0 0.2 0" rpy="0 0.5 0"/>
      <axis xyz="1 0 0"/><limit lower="-0.2" upper="0.2" effort="1" velocity="1"/></joint>
    <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 0.1"/>
      <axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/><mimic joint="j1" multiplier="-0.5" offset="0.2"/></joint>
  </robot>)";
  ResourceResolver resolver;
  const RobotModelPtr model = RobotModel::fromStrings(urdf, "", resolver);
  EXPECT_GT(expectKernelPosesAreForwardKinematics(model, Pose::Identity(), 200, 3, false), 0u);
}

// The layer's verdicts against the exact checker's, one state at a time and in rows; every
// kernel certifies the same states.
struct Agreement {
  std::size_t states = 0, valid = 0, certified = 0, disagreements = 0, kernel_differences = 0;
};

// Random states of `group`'s variables (the others at the scene's state).
Agreement compare(const RobotModelPtr& model, const PlanningScene& scene, const std::string& group, double pad,
                  std::size_t states, std::uint64_t seed, SphereModelPtr spheres) {
  CollisionOptions with, without;
  with.padding = without.padding = pad;
  with.spheres = std::move(spheres);
  with.sphere_layer_on_fast_path = true;
  without.sphere_layer = false;
  const auto w_with = CollisionWorld::create(model, scene, with);
  const auto w_without = CollisionWorld::create(model, scene, without);
  EXPECT_TRUE(w_with->usesSphereLayer());
  EXPECT_FALSE(w_without->usesSphereLayer());
  CollisionContext a(w_with), b(w_without);
  KinematicState s(model), t(model);
  if (!scene.robot_state.empty()) {
    s.apply(scene.robot_state);
    t.apply(scene.robot_state);
  }
  const auto* layer = w_with->impl().sphere_layer.get();
  Rng rng(seed);
  Agreement out;
  std::vector<double> rows;
  std::vector<char> exact;
  const std::size_t n = static_cast<std::size_t>(model->variableCount());
  const GroupModel& g = model->group(group);
  std::vector<double> gq(g.variables.size());
  for (std::size_t i = 0; i < states; ++i) {
    for (std::size_t d = 0; d < gq.size(); ++d) {
      const JointModel& j = model->joint(g.active_joints[d]);
      gq[d] = rng.uniform(j.lower, j.upper);
    }
    s.setGroupPositions(g, gq.data());
    t.setPositions(s.positions());
    rows.insert(rows.end(), s.positions().data(), s.positions().data() + n);
    const bool va = a.isValid(s), vb = b.isValid(t);
    exact.push_back(vb ? 1 : 0);
    out.valid += vb;
    out.disagreements += va != vb;
    ++out.states;
  }
  // Rows: the first collision of every window of 11 states, from each start.
  for (std::size_t first = 0; first + 11 <= states; first += 11) {
    std::size_t expected = 11;
    for (std::size_t k = 0; k < 11 && expected == 11; ++k)
      if (!exact[first + k]) expected = k;
    EXPECT_EQ(a.firstCollision(s, rows.data() + first * n, 11, n), expected) << "rows from " << first;
  }
  // Independent states in one batch: the same verdicts.
  std::vector<std::uint8_t> batch(states, 2);
  const std::size_t certified0 = a.certifiedCount();
  const std::size_t batch_valid = a.validStates(s, rows.data(), states, n, batch.data());
  out.certified = a.certifiedCount() - certified0;  // of the batch's states
  EXPECT_EQ(batch_valid, out.valid);
  for (std::size_t i = 0; i < states; ++i) EXPECT_EQ(batch[i], exact[i]) << "state " << i;
  // Every kernel certifies the same states.
  std::vector<std::vector<std::uint32_t>> masks;
  for (const auto& k : kernels()) {
    std::vector<double> scratch(layer->program().scratchDoubles(k.lanes));
    std::vector<std::uint32_t> m;
    for (std::size_t first = 0; first + 4 <= std::min<std::size_t>(states, 2000); first += 4) {
      std::uint32_t bits = 0;
      for (int j = 0; j < 4; j += k.lanes) {
        const double* q[detail::kMaxSphereLanes];
        for (int l = 0; l < k.lanes; ++l) q[l] = rows.data() + (first + static_cast<std::size_t>(j + l)) * n;
        bits |= layer->certifyWith(k, q, k.lanes, s.rootPose(), scratch.data(), false) << j;
      }
      m.push_back(bits);
    }
    masks.push_back(std::move(m));
  }
  for (std::size_t k = 1; k < masks.size(); ++k) out.kernel_differences += masks[k] != masks[0];
  return out;
}

TEST(SphereLayer, BuiltinPandaInTheBuiltinBoxAnswersAsTheExactCheck) {
  ResourceResolver resolver;
  const RobotModelPtr model = loadRobot("panda", resolver, false);
  const PlanningScene scene = loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver);
  for (double pad : {0.0, 0.002}) {
    const Agreement r = compare(model, scene, "panda_arm", pad, 6000, 11, nullptr);
    EXPECT_EQ(r.disagreements, 0u) << "padding " << pad;
    EXPECT_EQ(r.kernel_differences, 0u);
    EXPECT_GT(r.valid, r.states / 10);
    EXPECT_LT(r.valid, r.states * 9 / 10);
    EXPECT_LE(r.certified, r.valid);
    EXPECT_GT(r.certified, r.valid / 2);  // link5 and link7 (spheres always touching): their exact table
  }
}

// The float kernel's link poses against forwardKinematics' over `trials` batches of random
// states at `root`: the largest error (m; rotation entries count per metre of lever) as a
// share of the batch's rounding margin; `least_margin`: the least margin of a batch.
double floatKernelPoseError(const RobotModelPtr& model, const Pose& root, int trials, std::uint64_t seed, bool wild,
                            double* least_margin) {
  const auto world = layerWorld(model);
  const auto* layer = world->impl().sphere_layer.get();
  const detail::SphereKernelInfo k = detail::sphereKernelAvx2Float();
  if (!layer || k.exact_poses) return -1.0;
  std::vector<double> scratch(layer->program().scratchDoubles(k.lanes));
  const float* f = reinterpret_cast<const float*>(scratch.data());
  KinematicState ref(model);
  ref.setRootPose(root);
  Rng rng(seed);
  double worst = 0.0;
  *least_margin = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < trials; ++trial) {
    const RandomBatch batch(*model, rng, k.lanes, wild && trial % 3 == 0);
    const double* const* q = batch.q;
    layer->certifyWith(k, q, k.lanes, root, scratch.data(), false);
    const double margin = layer->roundingMargin(root, q, k.lanes);  // wild prismatic positions widen it
    *least_margin = std::min(*least_margin, margin);
    for (int j = 0; j < k.lanes; ++j) {
      ref.setPositions(Eigen::Map<const VecX>(q[j], model->variableCount()));
      forwardKinematics(*model, ref);
      for (std::size_t l = 0; l < model->links().size(); ++l) {
        const std::size_t at = (layer->program().posesOffset() + 12 * l) * static_cast<std::size_t>(k.lanes);
        const Pose& P = ref.linkPose(static_cast<int>(l));
        for (int e = 0; e < 12; ++e) {
          const double expected = e < 9 ? P.matrix()(e % 3, e / 3) : P.translation()[e - 9];
          const double got = f[at + static_cast<std::size_t>(e * k.lanes + j)];
          worst = std::max(worst, std::abs(got - expected) / margin);
        }
      }
    }
  }
  return worst;
}

TEST(SphereLayer, FloatKernelPosesStayWellWithinItsRoundingMargin) {
  if (detail::sphereKernelAvx2Float().exact_poses) GTEST_SKIP() << "no float kernel on this CPU or build";
  ResourceResolver resolver;
  for (const std::string& name : builtinRobots()) {
    SCOPED_TRACE(name);
    for (const Vec3& at : {Vec3(0.3, -0.2, 0.1), Vec3(40, -25, 3)}) {
      Pose root = Pose::Identity();
      root.translate(at);
      root.rotate(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
      const RobotModelPtr model = loadRobot(name, resolver, false);
      double margin = 0.0;
      const double share = floatKernelPoseError(model, root, 300, 5, true, &margin);
      EXPECT_GE(share, 0.0);
      // Measured (2026-12-25): at most 4 % of the margin near the origin, 10 % at 47 m.
      EXPECT_LT(share, 0.25) << "root at " << at.transpose();
      EXPECT_GT(share, 0.0);  // single precision does round: the test would notice a double kernel
      EXPECT_LT(margin, 1e-4 + 4e-6 * at.norm());  // and the margin stays small
    }
  }
}

TEST(SphereLayer, FloatKernelCertifiesOnlyFreeStatesAndNearlyAllTheDoubleOnesDo) {
  if (detail::sphereKernelAvx2Float().exact_poses) GTEST_SKIP() << "no float kernel on this CPU or build";
  ResourceResolver resolver;
  const RobotModelPtr model = loadRobot("panda", resolver, false);
  const PlanningScene scene = loadPlanningScene(test::sourceDir() / "assets/scenes/box.yaml", resolver);
  CollisionOptions options;
  options.sphere_layer_on_fast_path = true;
  const auto world = CollisionWorld::create(model, scene, options);
  const auto* layer = world->impl().sphere_layer.get();
  ASSERT_NE(layer, nullptr);
  const detail::SphereKernelInfo fk = detail::sphereKernelAvx2Float(), dk = detail::bestSphereKernel();
  CollisionOptions exact_options;
  exact_options.sphere_layer = false;
  CollisionContext exact(CollisionWorld::create(model, scene, exact_options));
  KinematicState s(model);
  if (!scene.robot_state.empty()) s.apply(scene.robot_state);
  const GroupModel& g = model->group("panda_arm");
  const std::size_t n = static_cast<std::size_t>(model->variableCount());
  Rng rng(17);
  std::vector<double> scratch(layer->scratchDoubles());
  std::size_t by_float = 0, by_double = 0, free = 0;
  for (int batch = 0; batch < 2500; ++batch) {
    std::vector<double> rows;
    std::vector<char> valid;
    for (int j = 0; j < fk.lanes; ++j) {
      std::vector<double> gq(g.variables.size());
      for (std::size_t d = 0; d < gq.size(); ++d) {
        const JointModel& jm = model->joint(g.active_joints[d]);
        gq[d] = rng.uniform(jm.lower, jm.upper);
      }
      s.setGroupPositions(g, gq.data());
      rows.insert(rows.end(), s.positions().data(), s.positions().data() + n);
      valid.push_back(exact.isValid(s) ? 1 : 0);
      free += static_cast<std::size_t>(valid.back());
    }
    const double* q[detail::kMaxSphereLanes];
    for (int j = 0; j < fk.lanes; ++j) q[j] = rows.data() + static_cast<std::size_t>(j) * n;
    const std::uint32_t f = layer->certifyWith(fk, q, fk.lanes, s.rootPose(), scratch.data(), false);
    std::uint32_t d = 0;
    for (int j = 0; j < fk.lanes; j += dk.lanes)
      d |= layer->certifyWith(dk, q + j, dk.lanes, s.rootPose(), scratch.data(), false) << j;
    for (int j = 0; j < fk.lanes; ++j) {
      if (f >> j & 1u) {
        EXPECT_TRUE(valid[static_cast<std::size_t>(j)]) << "batch " << batch << " lane " << j;
      }
      by_float += f >> j & 1u;
      by_double += d >> j & 1u;
    }
  }
  EXPECT_GT(free, 2500u);
  EXPECT_GT(by_double, free / 2);
  EXPECT_LE(by_float, by_double);
  EXPECT_GE(static_cast<double>(by_float), 0.995 * static_cast<double>(by_double));
}

// The real Panda in box_panda/scene0001 at padding `pad`: its world (with the sphere layer)
// and what the directions' tests below read.
struct RealPandaBox {
  RealPandaBox(const RobotModelPtr& m, const PlanningScene& scene, double pad) : model(m), state(m) {
    CollisionOptions options;
    options.padding = pad;
    world = CollisionWorld::create(model, scene, options);
    layer = world->impl().sphere_layer.get();
    ctx = std::make_unique<CollisionContext>(world);
    state.apply(scene.robot_state);
  }
  // The self pairs that `before` holds open in lane bit `bit` and `after` cleared (at `state`,
  // forwardKinematics done): each must be absent from the exact check's contacts. Returns how
  // many there were.
  std::size_t expectClearedApart(const detail::SphereHits& before, const detail::SphereHits& after, std::uint32_t bit,
                                 const std::string& where) {
    const detail::SphereProgram& P = layer->program();
    auto name = [&](int b) {
      return world->impl().bodies[static_cast<std::size_t>(world->impl().robot_bodies[static_cast<std::size_t>(b)].body)].name;
    };
    contacts.clear();
    ctx->contacts(state, contacts);
    std::size_t cleared = 0;
    for (int k = 0; k < P.npairs; ++k) {
      const std::size_t at = static_cast<std::size_t>(k);
      if (!(before.kernel[at] & bit) || (after.kernel[at] & bit)) continue;
      ++cleared;
      const std::string a = name(P.pair_a[k]), b = name(P.pair_b[k]);
      for (const Contact& c : contacts)
        EXPECT_FALSE((c.body_a == a && c.body_b == b) || (c.body_a == b && c.body_b == a))
            << a << " - " << b << " cleared in collision, " << where;
    }
    return cleared;
  }
  RobotModelPtr model;
  CollisionWorldPtr world;
  const detail::SphereLayer* layer = nullptr;
  std::unique_ptr<CollisionContext> ctx;
  KinematicState state;
  std::vector<Contact> contacts;
};

// Runs `body` on the real Panda's box world at padding 0 and 3 mm.
template <class Body>
void onRealPandaBox(Body&& body) {
  const ResourceResolver resolver = test::sharedResolver();
  const RobotModelPtr model = test::loadRealPanda();
  const PlanningScene scene = loadPlanningScene(test::sharedDir() / "problems/box_panda/scene0001.yaml", resolver);
  for (double pad : {0.0, 0.003}) {
    SCOPED_TRACE(pad);
    RealPandaBox box(model, scene, pad);
    ASSERT_NE(box.layer, nullptr);
    body(box);
  }
}

// The tables' separating directions (SelfTable::axis) clear a pair only where its geometries
// are apart: on random states of the real Panda in its box, every pair clearAlongAxes clears is
// absent from the exact check's contacts, and it clears many (link5 against link7 and the hand
// sit within millimetres of each other over part of their joints' range, where the tables'
// cells cannot be safe).
TEST(SphereLayer, TableDirectionsClearOnlyPairsThatAreApart) {
  MBM_REQUIRE_SHARED();
  onRealPandaBox([](RealPandaBox& box) {
    const RobotModelPtr& model = box.model;
    KinematicState& s = box.state;
    const GroupModel& g = model->group("panda_arm");
    Rng rng(31);
    detail::SphereHits all, hits;
    box.layer->initHits(all);
    std::fill(all.kernel.begin(), all.kernel.end(), 1u);  // every pair open in lane 0
    std::size_t cleared = 0;
    for (int i = 0; i < 20000; ++i) {
      std::vector<double> gq(g.variables.size());
      for (std::size_t d = 0; d < gq.size(); ++d) {
        const JointModel& jm = model->joint(g.active_joints[d]);
        gq[d] = rng.uniform(jm.lower, jm.upper);
      }
      s.setGroupPositions(g, gq.data());
      forwardKinematics(*model, s);
      hits = all;
      EXPECT_FALSE(box.layer->clearAlongAxes(hits, 0, s));  // the world's pairs stay open
      cleared += box.expectClearedApart(all, hits, 1u, "state " + std::to_string(i));
    }
    EXPECT_GT(cleared, 3000u);  // measured: about 6 700 (directions exist only in cells not safe)
  });
}

// The same directions at the float kernel's poses (clearAlongAxesNear, before any
// forwardKinematics): a pair is cleared only where its geometries are apart at the exact poses,
// and nearly every pair the exact poses clear is cleared so (the float poses need the margin
// twice more).
TEST(SphereLayer, TableDirectionsAtFloatPosesClearOnlyPairsThatAreApart) {
  MBM_REQUIRE_SHARED();
  const detail::SphereKernelInfo fk = detail::sphereKernelAvx2Float();
  if (fk.exact_poses) GTEST_SKIP() << "no float kernel on this CPU or build";
  onRealPandaBox([&fk](RealPandaBox& box) {
    const RobotModelPtr& model = box.model;
    const detail::SphereLayer& layer = *box.layer;
    KinematicState& s = box.state;
    Rng rng(37);
    detail::SphereHits hits, near, exact;
    layer.initHits(hits);
    std::vector<double> scratch(layer.scratchDoubles());
    std::size_t by_near = 0, by_exact = 0;
    for (int trial = 0; trial < 2500; ++trial) {
      const RandomBatch batch(*model, rng, fk.lanes, false);
      const double* const* q = batch.q;
      const std::uint32_t free = layer.certifyWith(fk, q, fk.lanes, s.rootPose(), scratch.data(), false, nullptr, &hits);
      const double margin = layer.roundingMargin(s.rootPose(), q, fk.lanes);
      for (int j = 0; j < fk.lanes; ++j) {
        if (free >> j & 1u) continue;
        near = hits;
        exact = hits;
        layer.clearAlongAxesNear(near, j, q[j], scratch.data(), fk, margin);
        s.setPositions(Eigen::Map<const VecX>(q[j], model->variableCount()));
        forwardKinematics(*model, s);
        layer.clearAlongAxes(exact, j, s);
        const std::string where = "trial " + std::to_string(trial) + " lane " + std::to_string(j);
        by_near += box.expectClearedApart(hits, near, 1u << j, where);
        for (std::size_t k = 0; k < static_cast<std::size_t>(layer.program().npairs); ++k)
          by_exact += (hits.kernel[k] >> j & 1u) && !(exact.kernel[k] >> j & 1u);
      }
    }
    EXPECT_GT(by_exact, 300u);
    EXPECT_GE(static_cast<double>(by_near), 0.97 * static_cast<double>(by_exact)) << by_near << " of " << by_exact;
  });
}

TEST(SphereLayer, BoundingSpheresEncloseEveryVertexAndPrimitive) {
  // boundingSphereModel: the baseline model's spheres hold each geometry (points sampled on
  // boxes' corners and cylinders' rims; mesh vertices).
  ResourceResolver resolver;
  for (const std::string& name : builtinRobots()) {
    const RobotModelPtr model = loadRobot(name, resolver, false);
    const SphereModel sm = boundingSphereModel(*model);
    ASSERT_EQ(sm.links.size(), model->links().size());
    for (std::size_t l = 0; l < model->links().size(); ++l) {
      const auto& geoms = model->links()[l].collision;
      std::size_t k = 0;
      for (const LinkGeometry& g : geoms) {
        if (g.shape.type == Shape::Type::Plane) continue;
        const CollisionSphere& s = sm.links[l].spheres[k++];
        std::vector<Vec3> pts;
        const auto& d = g.shape.dimensions;
        if (g.shape.type == Shape::Type::Box)
          for (int c = 0; c < 8; ++c)
            pts.push_back(0.5 * Vec3(c & 1 ? d[0] : -d[0], c & 2 ? d[1] : -d[1], c & 4 ? d[2] : -d[2]));
        if (g.shape.type == Shape::Type::Cylinder)
          for (int c = 0; c < 16; ++c)
            pts.push_back(Vec3(d[1] * std::cos(c * 0.4), d[1] * std::sin(c * 0.4), c % 2 ? d[0] / 2 : -d[0] / 2));
        if (g.shape.type == Shape::Type::Sphere) pts.push_back(Vec3(d[0], 0, 0));
        if (g.shape.type == Shape::Type::Mesh) pts = g.shape.mesh->vertices;
        for (const Vec3& p : pts) EXPECT_LE((g.origin * p - s.centre).norm(), s.radius) << name << " link " << l;
      }
    }
  }
}

}  // namespace
}  // namespace mbm
