// The renderer: one OpenGL 3.3 core renderer that draws a DrawList into whatever context it is
// handed, an OSMesa offscreen buffer (OffscreenContext: no display, no GPU) or a window's
// context (the editor's). It creates no windows.
//
//   auto ctx = OffscreenContext::create();            // throws RenderError without OSMesa
//   Renderer renderer(ctx->procLoader());             // the context must be current
//   DrawList list;  list.items.push_back({meshForShape(box), pose, colour});
//   Image picture = renderer.render(list, frameBox(NamedView::Iso, lo, hi, 16.0 / 9), {1280, 720});
//
// A Renderer and its context belong to the thread that made them current.
#pragma once

#include <mbm/geometry.h>
#include <mbm/image.h>
#include <mbm/math.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbm {

/// The machine cannot draw: no OSMesa library, no OpenGL 3.3, a framebuffer it refuses. The
/// CLI prints it on one line (exit status 2).
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

/// Triangles ready to draw: positions and normals (metres, the mesh's frame), a colour per
/// vertex (used when the draw item asks for the mesh's own colours). Immutable once made.
struct RenderMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;            // unit, same size as positions
  std::vector<std::array<float, 4>> colours;       // same size as positions
  std::vector<std::uint32_t> indices;              // three per triangle
  bool has_colours = false;                        // the file gave colours (materials)
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero();  // bounds

  /// Coarser versions of a large mesh (meshoptimizer's simplifier), finest first, each with
  /// about how far its surface strays from this one's, in metres (the simplifier's estimate). The renderer draws the coarsest
  /// whose error covers under half a pixel where the item is, so a fine CAD mesh seen whole
  /// costs what it shows, and a close-up (the editor) gets every triangle. Empty for small meshes.
  struct Detail {
    float error = 0;
    std::shared_ptr<const RenderMesh> mesh;
  };
  std::vector<Detail> coarser;
};
using RenderMeshPtr = std::shared_ptr<const RenderMesh>;

/// The version of `mesh` to draw when one metre at the item covers `pixels_per_metre` pixels
/// (the mesh itself, or one of its coarser versions whose error stays under half a pixel).
RenderMeshPtr meshDetailFor(const RenderMeshPtr& mesh, double pixels_per_metre);

/// How curved primitives are made into triangles.
enum class PrimitiveMeshes {
  Smooth,  ///< finely (48 segments around), as they look
  /// As MoveIt's geometric_shapes (0.6.1 and later, `shapes::createMeshFromShape`) makes them,
  /// which is what the original's depth cameras rendered: a cylinder of radius r as a prism of
  /// max(6, ceil(100 r)) sides, its first corner on local +x (a can of 3 cm radius is a
  /// hexagonal prism, its flat sides 4 mm inside the circle); a sphere of max(6, ⌊0.5 +
  /// 2πr / 1 cm⌋) segments and max(6, ⌊2r / 1 cm⌋) rings; a cone of ⌊100 r⌋ sides (at least 3).
  /// Boxes, planes and meshes are the same either way.
  MoveIt,
};

/// Triangles of a shape (box, sphere, cylinder, cone, mesh; a plane as a 10 m square), smooth
/// where the surface is curved (or as MoveIt makes them: PrimitiveMeshes). Shared per shape
/// parameters. Mesh shapes keep their triangles, with normals averaged across edges of less
/// than 30 degrees.
RenderMeshPtr meshForShape(const Shape& shape, PrimitiveMeshes style = PrimitiveMeshes::Smooth);
/// A capsule along local z: `length` between the two sphere centres, radius `radius`.
RenderMeshPtr capsuleMesh(double length, double radius);
/// A visual mesh file (STL, DAE, OBJ, ... through assimp) with its materials' diffuse colours,
/// scaled per axis. Cached per (file, scale); thread-safe. Throws InputError naming the file.
RenderMeshPtr loadVisualMesh(const std::filesystem::path& file, const Vec3& scale = Vec3::Ones());

/// One thing to draw: a mesh at a world pose in a colour.
struct DrawItem {
  RenderMeshPtr mesh;
  Pose pose = Pose::Identity();   // mesh frame -> world
  Vec3 scale = Vec3::Ones();      // applied in the mesh frame before the pose
  std::array<float, 4> colour{0.7f, 0.7f, 0.7f, 1.0f};  // alpha < 1: translucent
  bool mesh_colours = false;      // use the mesh's per-vertex colours (times `colour`)
  /// Translucent items with the same ghost id (> 0) are drawn as one ghost: only the surface
  /// nearest the eye shows, so a robot ghost reads as one translucent shape.
  int ghost = 0;
  /// For renderIds(): the value written for this item's pixels (0 is the background).
  std::uint32_t id = 0;
  bool unlit = false;             // flat colour (frames, traces): no shading
};

/// What a picture holds besides the items: the floor grid and the background.
struct DrawList {
  std::vector<DrawItem> items;
  bool grid = true;                 // a floor grid on z = grid_height
  double grid_height = 0.0;
  double grid_extent = 3.0;         // half-width (m); lines every grid_step
  double grid_step = 0.25;
  Eigen::Vector2d grid_centre = Eigen::Vector2d::Zero();
  enum class Background { Light, Dark } background = Background::Light;
};

/// A pinhole (or orthographic) camera; z up unless `up` says otherwise.
struct Camera {
  Vec3 eye{2.5, -2.5, 2.0};
  Vec3 target{0.0, 0.0, 0.5};
  Vec3 up = Vec3::UnitZ();
  double fov_y_deg = 35.0;      // vertical field of view (perspective)
  bool orthographic = false;
  double ortho_height = 2.0;    // height of the view (m) when orthographic
};

/// The named views of `--view`: front (from +x, looking back at the robot), side (from -y),
/// top (from +z, x up in the picture) and iso (from behind the robot, above it and to its
/// right, looking at the scene in front of it).
enum class NamedView { Front, Side, Top, Iso };
/// Throws InputError("--view: expected front, side, top or iso, got ...") via `field`.
NamedView parseView(const std::string& name, const std::string& field = "--view");
std::string to_string(NamedView view);
/// "eye_x,eye_y,eye_z,target_x,target_y,target_z[,fov]" (metres, degrees). Throws InputError
/// naming `field` for anything else (6 or 7 numbers, fov in (0, 180), eye != target).
Camera parseCamera(const std::string& spec, const std::string& field = "--camera");
/// A camera from the named view that frames the box [lo, hi] (world, metres) in a picture of
/// aspect width / height, with a small margin.
Camera frameBox(NamedView view, const Vec3& lo, const Vec3& hi, double aspect, bool orthographic = false);

/// A pinhole depth camera (the original's camera config): its pose is the optical frame in the
/// world (x right, y down, z forward), the principal point the image centre.
struct DepthCamera {
  Pose pose = Pose::Identity();
  double fx = 550, fy = 550;  // focal lengths (pixels)
  int width = 640, height = 480;
  double z_near = 0.01, z_far = 10.0;  // m
};

/// Picture settings.
struct RenderSettings {
  int width = 1280;
  int height = 720;
  int samples = 4;  // multisampling; 1: none
};

/// The largest width or height mbm draws (both CLI checks and the renderer use it).
constexpr int kMaxPictureSide = 16384;

/// 4x4 projection x view matrix (column-major, OpenGL clip space) of a camera for an aspect.
Eigen::Matrix4d viewProjection(const Camera& camera, double aspect, double near_m, double far_m);

/// Where a world point lands in a picture of the camera: pixel x (left to right), y (top to
/// bottom) and depth along the view; nullopt when behind the eye.
std::optional<Eigen::Vector2d> projectToPixel(const Camera& camera, const Vec3& point, int width, int height);

struct GlFunctions;  // the OpenGL entry points, loaded from the context (engine/render/gl.h)

/// Draws DrawLists with OpenGL 3.3 core into the current context. Keeps GPU copies of the
/// meshes it has drawn (keyed by RenderMesh), freed with the renderer.
class Renderer {
 public:
  /// Returns the address of an OpenGL function of the current context (OSMesaGetProcAddress,
  /// glfwGetProcAddress).
  using ProcLoader = void* (*)(const char* name);
  /// The context must be current. Throws RenderError when it lacks OpenGL 3.3.
  explicit Renderer(ProcLoader loader);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws into an offscreen framebuffer of the renderer's and reads the picture back.
  /// Throws InputError for sizes outside 1..kMaxPictureSide.
  Image render(const DrawList& list, const Camera& camera, const RenderSettings& settings);
  /// Draws into framebuffer `fbo` (0: the window's), into the width x height rectangle whose
  /// lower-left corner is (x, y) (GL's window coordinates), for a window's viewport. Nothing
  /// outside the rectangle is touched.
  void renderTo(unsigned fbo, const DrawList& list, const Camera& camera, int width, int height, int x = 0, int y = 0);
  /// A window's viewport: draws with `samples`-fold multisampling into the renderer's own
  /// framebuffer, keeps the result and copies it into `fbo` at (x, y) (GL's window
  /// coordinates). A window without a multisampled framebuffer gets smooth edges where it
  /// wants them (at rest) and fast frames where it does not (while dragging: samples 1).
  void renderViewport(unsigned fbo, const DrawList& list, const Camera& camera, int width, int height, int x, int y,
                      int samples);
  /// Copies the last renderViewport picture into `fbo` at (x, y) again, drawing nothing (an
  /// unchanged view). False when there is none.
  bool presentViewport(unsigned fbo, int x, int y);
  /// Each pixel's item id (DrawItem::id; 0 where nothing is drawn), no multisampling: which
  /// item covers which pixel, for tests and picking. Translucent items count too.
  std::vector<std::uint32_t> renderIds(const DrawList& list, const Camera& camera, int width, int height);

  /// A depth image from `camera`: per pixel (rows top to bottom) the distance along the optical
  /// axis to the nearest surface (m), 0 where nothing is within z_far. Every item is opaque
  /// to it (ghosts and translucency do not apply). 32-bit float depth.
  std::vector<float> renderDepth(const DrawList& list, const DepthCamera& camera);

  /// Triangles drawn by the last render, renderTo or renderIds (each pass counted; coarser
  /// versions of meshes where they were drawn).
  std::size_t trianglesDrawn() const;

  /// A 2D texture of `image` (RGBA, rows top to bottom as stored, linear filtering) for a GUI
  /// to show, e.g. ImGui::Image; its GL name. Free it with deleteTexture.
  unsigned createTexture(const Image& image);
  void deleteTexture(unsigned texture);

  /// The GL_RENDERER and GL_VERSION strings of the context.
  std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An OSMesa context (software rendering, llvmpipe) current on the calling thread, drawing
/// into framebuffers of the renderer's. libOSMesa is loaded when the first context is made, so
/// a machine without it fails here with a RenderError naming the package, not at start-up.
/// $MBM_OSMESA_LIBRARY, when set, names the library to load instead of Debian's libOSMesa.so.8.
class OffscreenContext {
 public:
  /// Throws RenderError when libOSMesa cannot be loaded or refuses an OpenGL 3.3 core context.
  static std::unique_ptr<OffscreenContext> create();
  ~OffscreenContext();
  /// Makes the context current on the calling thread again.
  void makeCurrent();
  Renderer::ProcLoader procLoader() const;

 private:
  OffscreenContext() = default;
  void* context_ = nullptr;
  std::vector<std::uint8_t> buffer_;  // the 1 x 1 default framebuffer OSMesa wants
};

}  // namespace mbm
