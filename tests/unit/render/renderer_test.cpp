// The renderer on OSMesa: golden pictures of fixed scenes, silhouettes against projections,
// framing, determinism, bad input.
#include "render_fixture.h"

#include <mbm/render.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace mbm {
namespace {

using test::renderer;

Shape box(double x, double y, double z) {
  Shape s;
  s.type = Shape::Type::Box;
  s.dimensions = {x, y, z};
  return s;
}

Shape primitive(Shape::Type type, std::vector<double> dims) {
  Shape s;
  s.type = type;
  s.dimensions = std::move(dims);
  return s;
}

Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  return p;
}

DrawList primitivesScene() {
  DrawList list;
  list.items.push_back({meshForShape(box(0.4, 0.3, 0.2)), at(0, 0, 0.1), Vec3::Ones(), {0.85f, 0.35f, 0.2f, 1}});
  list.items.push_back({meshForShape(primitive(Shape::Type::Sphere, {0.15})), at(0.5, 0.2, 0.15), Vec3::Ones(),
                        {0.2f, 0.6f, 0.85f, 1}});
  list.items.push_back({meshForShape(primitive(Shape::Type::Cylinder, {0.4, 0.1})), at(-0.4, 0.3, 0.2), Vec3::Ones(),
                        {0.3f, 0.75f, 0.3f, 1}});
  list.items.push_back({meshForShape(primitive(Shape::Type::Cone, {0.3, 0.12})), at(0.1, -0.45, 0.15), Vec3::Ones(),
                        {0.8f, 0.75f, 0.2f, 1}});
  // A translucent ghost over the box.
  list.items.push_back({meshForShape(box(0.3, 0.3, 0.3)), at(0.1, 0.1, 0.45), Vec3::Ones(), {0.1f, 0.7f, 0.6f, 0.4f},
                        false, 1});
  for (std::size_t i = 0; i < list.items.size(); ++i) list.items[i].id = static_cast<std::uint32_t>(i + 1);
  return list;
}

Camera fixedCamera() {
  Camera c;
  c.eye = Vec3(1.6, -1.3, 1.2);
  c.target = Vec3(0, 0, 0.15);
  return c;
}

TEST(Renderer, PrimitivesMatchTheGoldenPicture) {
  const Image img = renderer().render(primitivesScene(), fixedCamera(), {160, 120, 4});
  test::expectMatchesGolden(img, "primitives_light.png");
}

TEST(Renderer, DarkBackgroundMatchesTheGoldenPicture) {
  DrawList list = primitivesScene();
  list.background = DrawList::Background::Dark;
  const Image img = renderer().render(list, fixedCamera(), {160, 120, 4});
  test::expectMatchesGolden(img, "primitives_dark.png");
  // Dark means dark: the corner (background) is darker than a light picture's.
  const Image light = renderer().render(primitivesScene(), fixedCamera(), {160, 120, 4});
  EXPECT_LT(img.at(2, 2)[0] + 60, light.at(2, 2)[0]);
}

TEST(Renderer, SamePicturesGiveTheSameBytes) {
  const Image a = renderer().render(primitivesScene(), fixedCamera(), {320, 240, 4});
  const Image b = renderer().render(primitivesScene(), fixedCamera(), {320, 240, 4});
  EXPECT_EQ(encodePng(a), encodePng(b));
}

// Pixels whose centre lies more than a pixel inside a box's projected outline belong to the
// box; those more than a pixel outside do not.
TEST(Renderer, BoxSilhouetteCoversItsProjection) {
  const int w = 200, h = 150;
  for (const Camera& camera : {fixedCamera(), Camera{Vec3(0.3, -2.0, 0.6), Vec3(0, 0, 0.2)},
                               Camera{Vec3(0.5, 0.4, 2.5), Vec3(0, 0, 0)}}) {
    DrawList list;
    list.grid = false;
    Pose pose = at(0.05, -0.02, 0.2);
    pose.linear() = rotationFromRPY(0.3, -0.2, 0.7);
    const Vec3 size(0.5, 0.3, 0.25);
    list.items.push_back({meshForShape(box(size.x(), size.y(), size.z())), pose, Vec3::Ones(), {1, 1, 1, 1}});
    list.items.back().id = 7;
    const std::vector<std::uint32_t> ids = renderer().renderIds(list, camera, w, h);
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < 8; ++k) {
      const Vec3 c(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
      pts.push_back(*projectToPixel(camera, pose * c.cwiseProduct(size), w, h));
    }
    // Convex hull (monotone chain), counter-clockwise in pixel coordinates.
    std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> hull(16);
    int k = 0;
    for (int i = 0; i < 8; ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    for (int i = 6, t = k + 1; i >= 0; --i) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
      hull[k++] = pts[i];
    }
    hull.resize(k - 1);
    int inside = 0, checked = 0, wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        double signed_distance = 1e9;  // > 0 inside
        for (std::size_t e = 0; e < hull.size(); ++e) {
          const Eigen::Vector2d a = hull[e], b = hull[(e + 1) % hull.size()];
          const Eigen::Vector2d d = (b - a).normalized();
          signed_distance = std::min(signed_distance, d.x() * (p - a).y() - d.y() * (p - a).x());
        }
        if (std::abs(signed_distance) <= 1.0) continue;
        ++checked;
        const bool covered = ids[static_cast<std::size_t>(y) * w + x] == 7;
        if (signed_distance > 0) ++inside;
        if (covered != (signed_distance > 0)) ++wrong;
      }
    EXPECT_GT(inside, 500);
    EXPECT_EQ(wrong, 0) << "of " << checked << " pixels";
  }
}

TEST(Renderer, FramedBoxFillsThePicture) {
  const Vec3 lo(-0.3, -0.8, 0.0), hi(1.2, 0.5, 1.6);
  for (NamedView view : {NamedView::Front, NamedView::Side, NamedView::Top, NamedView::Iso}) {
    for (bool ortho : {false, true}) {
      const Camera c = frameBox(view, lo, hi, 16.0 / 9.0, ortho);
      double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
      for (int k = 0; k < 8; ++k) {
        const Vec3 p(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
        const auto px = projectToPixel(c, p, 1600, 900);
        ASSERT_TRUE(px.has_value());
        x0 = std::min(x0, px->x());
        x1 = std::max(x1, px->x());
        y0 = std::min(y0, px->y());
        y1 = std::max(y1, px->y());
      }
      SCOPED_TRACE(to_string(view) + (ortho ? " ortho" : ""));
      EXPECT_GE(x0, -1);
      EXPECT_LE(x1, 1601);
      EXPECT_GE(y0, -1);
      EXPECT_LE(y1, 901);
      // Tight in one direction at least, and centred.
      EXPECT_GT(std::max((x1 - x0) / 1600, (y1 - y0) / 900), 0.85);
      EXPECT_NEAR(0.5 * (x0 + x1), 800, 40);
      EXPECT_NEAR(0.5 * (y0 + y1), 450, 40);
    }
  }
}

TEST(Renderer, GhostShowsOnlyItsNearestSurface) {
  // Two overlapping boxes of one ghost: where they overlap the colour is that of one layer.
  DrawList list;
  list.grid = false;
  const Camera c{Vec3(0, -3, 0), Vec3(0, 0, 0)};
  const std::array<float, 4> ghost{0.1f, 0.7f, 0.6f, 0.4f};
  list.items.push_back({meshForShape(box(0.6, 0.6, 0.6)), at(-0.15, 0, 0), Vec3::Ones(), ghost, false, 1});
  list.items.push_back({meshForShape(box(0.6, 0.6, 0.6)), at(0.15, 0.3, 0), Vec3::Ones(), ghost, false, 1});
  const Image img = renderer().render(list, c, {200, 200, 1});
  test::keepPicture(img, "ghost.png");
  const std::uint8_t* only_first = img.at(62, 100);  // left of the overlap: one box
  const std::uint8_t* overlap = img.at(100, 100);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(only_first[ch], overlap[ch], 6) << "channel " << ch;
}

TEST(Renderer, RejectsSizesOutOfRange) {
  EXPECT_INPUT_ERROR(renderer().render(primitivesScene(), fixedCamera(), {0, 120, 4}), "picture size", "0 x 120");
  EXPECT_INPUT_ERROR(renderer().render(primitivesScene(), fixedCamera(), {100, 20000, 4}), "16384");
}

TEST(Camera, ParsesSpecsAndRejectsBadOnes) {
  const Camera c = parseCamera("1,2,3,0,0,0.5,50");
  EXPECT_EQ(c.eye, Vec3(1, 2, 3));
  EXPECT_EQ(c.target, Vec3(0, 0, 0.5));
  EXPECT_DOUBLE_EQ(c.fov_y_deg, 50);
  EXPECT_DOUBLE_EQ(parseCamera("1,2,3,0,0,0").fov_y_deg, Camera{}.fov_y_deg);
  EXPECT_INPUT_ERROR(parseCamera("1,2,3"), "--camera", "eye_x,eye_y,eye_z", "got '1,2,3'");
  EXPECT_INPUT_ERROR(parseCamera("1,2,x,0,0,0"), "--camera", "got '1,2,x,0,0,0'");
  EXPECT_INPUT_ERROR(parseCamera("1,1,1,1,1,1"), "--camera", "same point");
  EXPECT_INPUT_ERROR(parseCamera("1,2,3,0,0,0,190"), "--camera", "field of view");
  EXPECT_EQ(parseView("top"), NamedView::Top);
  EXPECT_INPUT_ERROR(parseView("diagonal"), "--view", "front, side, top or iso", "got 'diagonal'");
}

TEST(Meshes, ShapesAreClosedAndSized) {
  const RenderMeshPtr b = meshForShape(box(0.4, 0.2, 0.1));
  EXPECT_TRUE(b->lo.isApprox(Eigen::Vector3f(-0.2f, -0.1f, -0.05f)));
  EXPECT_TRUE(b->hi.isApprox(Eigen::Vector3f(0.2f, 0.1f, 0.05f)));
  EXPECT_EQ(meshForShape(box(0.4, 0.2, 0.1)), b) << "shared per parameters";
  const RenderMeshPtr s = meshForShape(primitive(Shape::Type::Sphere, {0.3}));
  for (std::size_t i = 0; i < s->positions.size(); ++i) {
    EXPECT_NEAR(s->positions[i].norm(), 0.3f, 1e-5f);
    EXPECT_GT(s->normals[i].dot(s->positions[i].normalized()), 0.999f);
  }
  const RenderMeshPtr cyl = meshForShape(primitive(Shape::Type::Cylinder, {0.5, 0.1}));
  EXPECT_NEAR(cyl->hi.z(), 0.25f, 1e-6f);
  EXPECT_NEAR(cyl->hi.x(), 0.1f, 1e-6f);
  EXPECT_EQ(b->indices.size() % 3, 0u);
}

// The angles around z of a mesh's vertices off its axis, rounded to 0.01 degree: its sides.
std::set<long> sideAngles(const RenderMesh& m) {
  std::set<long> out;
  for (const auto& p : m.positions)
    if (std::hypot(p.x(), p.y()) > 1e-4f)
      out.insert(std::lround(std::fmod(std::atan2(p.y(), p.x()) * 180.0 / M_PI + 360.0, 360.0) * 100) % 36000);
  return out;
}

// PrimitiveMeshes::MoveIt: the counts of MoveIt's geometric_shapes, in its double arithmetic
// (ceil(100 * 0.07) is 8), first corner on +x; the smooth meshes keep their 48 segments.
TEST(Meshes, MoveItPrimitivesHaveGeometricShapesCounts) {
  const Shape can = primitive(Shape::Type::Cylinder, {0.12, 0.03});
  EXPECT_EQ(sideAngles(*meshForShape(can)).size(), 48u);
  const auto hex = sideAngles(*meshForShape(can, PrimitiveMeshes::MoveIt));
  EXPECT_EQ(hex, (std::set<long>{0, 6000, 12000, 18000, 24000, 30000})) << "a can of 3 cm: a hexagonal prism";
  EXPECT_NE(meshForShape(can, PrimitiveMeshes::MoveIt), meshForShape(can)) << "cached apart";
  EXPECT_EQ(sideAngles(*meshForShape(primitive(Shape::Type::Cylinder, {0.3, 0.07}), PrimitiveMeshes::MoveIt)).size(), 8u);
  EXPECT_EQ(sideAngles(*meshForShape(primitive(Shape::Type::Cylinder, {0.3, 0.2}), PrimitiveMeshes::MoveIt)).size(), 20u);
  // A sphere of 5 cm: floor(0.5 + 2 pi 0.05 / 0.01) = 31 segments, max(6, 10) rings and two poles.
  const RenderMeshPtr ball = meshForShape(primitive(Shape::Type::Sphere, {0.05}), PrimitiveMeshes::MoveIt);
  EXPECT_EQ(sideAngles(*ball).size(), 31u);
  std::set<long> heights;
  for (const auto& p : ball->positions) {
    EXPECT_NEAR(p.norm(), 0.05f, 1e-6f);
    heights.insert(std::lround(p.z() * 1e6));
  }
  EXPECT_EQ(heights.size(), 12u);
  EXPECT_EQ(sideAngles(*meshForShape(primitive(Shape::Type::Cone, {0.2, 0.05}), PrimitiveMeshes::MoveIt)).size(), 5u);
  const Shape b = box(0.4, 0.2, 0.1);
  EXPECT_EQ(meshForShape(b, PrimitiveMeshes::MoveIt), meshForShape(b)) << "boxes are the same either way";
}

// A finely tessellated sphere (40,000 triangles) as a mesh shape.
Shape fineSphere(double r) {
  auto mesh = std::make_shared<Mesh>();
  const int rings = 100, segments = 200;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      mesh->vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  auto v = [&](int i, int j) { return static_cast<std::uint32_t>(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) mesh->triangles.push_back({v(i, j), v(i + 1, j), v(i, j + 1)});
      if (i < rings - 1) mesh->triangles.push_back({v(i, j + 1), v(i + 1, j), v(i + 1, j + 1)});
    }
  Shape s;
  s.type = Shape::Type::Mesh;
  s.mesh = mesh;
  return s;
}

// Large meshes get coarser versions whose surface stays within their stated error, and the
// renderer draws them only where that error is under half a pixel: the picture barely changes.
TEST(Meshes, FineMeshesGetCoarserVersionsWithinTheirError) {
  const double r = 0.1;
  const RenderMeshPtr fine = meshForShape(fineSphere(r));
  ASSERT_GE(fine->coarser.size(), 2u);
  std::size_t previous = fine->indices.size();
  for (const auto& d : fine->coarser) {
    EXPECT_LE(d.mesh->indices.size(), previous * 6 / 10);
    previous = d.mesh->indices.size();
    // Triangle centres lie near the sphere: within twice the error (meshoptimizer's estimate,
    // not a strict bound; the fine mesh's own sag is < 0.1 mm).
    for (std::size_t i = 0; i < d.mesh->indices.size(); i += 3) {
      const Eigen::Vector3f c = (d.mesh->positions[d.mesh->indices[i]] + d.mesh->positions[d.mesh->indices[i + 1]] +
                                 d.mesh->positions[d.mesh->indices[i + 2]]) / 3.0f;
      ASSERT_LE(std::abs(c.norm() - r), d.error * 2 + 1e-4) << "error " << d.error;
    }
  }
  EXPECT_EQ(meshDetailFor(fine, 1e6), fine) << "a close-up draws every triangle";
  EXPECT_EQ(meshDetailFor(fine, 1.0), fine->coarser.back().mesh);
  EXPECT_TRUE(meshForShape(box(0.1, 0.1, 0.1))->coarser.empty()) << "small meshes stay as they are";
}

TEST(Renderer, CoarserMeshesLookTheSameAndCostLess) {
  const RenderMeshPtr fine = meshForShape(fineSphere(0.1));
  auto full_only = std::make_shared<RenderMesh>(*fine);
  full_only->coarser.clear();
  DrawList with, without;
  for (int k = 0; k < 3; ++k) {
    with.items.push_back({fine, at(0.25 * k, 0, 0.1), Vec3::Ones(), {0.7f, 0.7f, 0.75f, 1}});
    without.items.push_back({full_only, at(0.25 * k, 0, 0.1), Vec3::Ones(), {0.7f, 0.7f, 0.75f, 1}});
  }
  Camera far;
  far.eye = Vec3(2.5, -2.5, 1.8);
  far.target = Vec3(0.25, 0, 0.1);
  const Image a = renderer().render(with, far, {640, 360, 4});
  const std::size_t drawn = renderer().trianglesDrawn();
  const Image b = renderer().render(without, far, {640, 360, 4});
  const std::size_t all = renderer().trianglesDrawn();
  test::keepPicture(a, "coarser_spheres.png");
  EXPECT_LT(drawn * 4, all) << "far away, coarser versions are drawn";
  const ImageDifference d = compareImages(a, b, 24);
  EXPECT_LT(d.differing_fraction, 0.002) << "max delta " << d.max_delta;
  Camera close;
  close.eye = Vec3(0.25, -0.2, 0.1);
  close.target = Vec3(0, 0, 0.1);
  renderer().render(with, close, {640, 360, 4});
  EXPECT_GT(renderer().trianglesDrawn(), fine->indices.size() / 3) << "a close-up draws the nearest sphere whole";
}

}  // namespace
}  // namespace mbm
