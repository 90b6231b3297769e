// The OpenGL 3.3 core renderer: a background gradient, a floor with a grid drawn in its
// fragment shader, opaque items, ghosts (one depth pre-pass per ghost, so that only the surface
// nearest the eye shows) and translucent items back to front, per-fragment shading with a key
// light that follows the camera, multisampled offscreen framebuffers.
#include "gl.h"

#include <mbm/error.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

namespace mbm {

void GlFunctions::load(Renderer::ProcLoader loader) {
#define MBM_GL_LOAD(type, name)                                                 \
  name = reinterpret_cast<type>(loader("gl" #name));                            \
  if (!name) throw RenderError("the OpenGL context lacks gl" #name " (OpenGL 3.3 core needed)");
  MBM_GL_FUNCTIONS(MBM_GL_LOAD)
#undef MBM_GL_LOAD
}

namespace {

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
uniform vec4 u_colour;
uniform int u_mesh_colours;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_colour = u_mesh_colours != 0 ? a_colour * u_colour : u_colour;
  gl_Position = u_view_projection * world;
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec4 v_colour;
uniform vec3 u_eye;
uniform vec3 u_key;     // towards the key light
uniform int u_unlit;
uniform int u_ids;
uniform uint u_id;
uniform int u_ortho;
uniform vec3 u_view_dir;  // eye to target, for orthographic views
out vec4 frag;
void main() {
  if (u_ids != 0) {
    frag = vec4(float(u_id & 255u), float((u_id >> 8) & 255u), float((u_id >> 16) & 255u), 255.0) / 255.0;
    return;
  }
  if (u_unlit != 0) { frag = v_colour; return; }
  vec3 n = normalize(v_normal);
  vec3 v = u_ortho != 0 ? -u_view_dir : normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open meshes and the insides of cut shapes
  vec3 base = v_colour.rgb;
  float hemi = 0.5 + 0.5 * n.z;
  vec3 ambient = mix(vec3(0.34, 0.33, 0.32), vec3(0.52, 0.54, 0.58), hemi);
  float diffuse = max(dot(n, u_key), 0.0);
  float fill = max(dot(n, v), 0.0);
  vec3 h = normalize(u_key + v);
  float specular = pow(max(dot(n, h), 0.0), 40.0) * 0.22;
  vec3 c = base * (ambient + 0.62 * diffuse + 0.18 * fill) + vec3(specular);
  frag = vec4(min(c, vec3(1.0)), v_colour.a);
}
)";

const char* kBackgroundVertex = R"(#version 330 core
out float v_t;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_t = 0.5 * (p.y + 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* kBackgroundFragment = R"(#version 330 core
in float v_t;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag;
void main() { frag = vec4(mix(u_bottom, u_top, clamp(v_t, 0.0, 1.0)), 1.0); }
)";

const char* kFloorVertex = R"(#version 330 core
uniform mat4 u_view_projection;
uniform vec3 u_centre;
uniform float u_extent;
out vec3 v_world;
void main() {
  vec2 corner = vec2((gl_VertexID == 1 || gl_VertexID == 2 || gl_VertexID == 4) ? 1.0 : -1.0,
                     (gl_VertexID == 2 || gl_VertexID == 4 || gl_VertexID == 5) ? 1.0 : -1.0);
  v_world = u_centre + vec3(corner * u_extent, 0.0);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
)";

const char* kFloorFragment = R"(#version 330 core
in vec3 v_world;
uniform vec3 u_centre;
uniform float u_extent;
uniform float u_step;
uniform vec3 u_floor;
uniform vec3 u_line;
out vec4 frag;
float gridLine(vec2 coord) {
  vec2 g = abs(fract(coord - 0.5) - 0.5) / max(fwidth(coord), vec2(1e-6));
  return 1.0 - min(min(g.x, g.y), 1.0);
}
void main() {
  vec2 p = v_world.xy;
  // Lines fade out where they would crowd closer than a few pixels (small pictures, far floor).
  vec2 coord = p / u_step;
  float minor_px = 1.0 / max(length(fwidth(coord)), 1e-6);
  float major_px = 1.0 / max(length(fwidth(p)), 1e-6);
  float minor = gridLine(coord) * clamp((minor_px - 4.0) / 10.0, 0.0, 1.0);
  float major = gridLine(p) * clamp((major_px - 3.0) / 6.0, 0.0, 1.0);
  float line = max(0.45 * minor, 0.9 * major);
  float r = length(p - u_centre.xy) / u_extent;
  float fade = 1.0 - smoothstep(0.55, 1.0, r);
  frag = vec4(mix(u_floor, u_line, line), 0.85 * fade);
}
)";

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  RenderMeshPtr keep;  // holds the mesh, so its address is not reused while cached
};

struct Framebuffer {
  GLuint fbo = 0, colour = 0, depth = 0;
  int width = 0, height = 0, samples = 0;
};

Eigen::Matrix4f itemMatrix(const DrawItem& item) {
  Eigen::Matrix4d m = item.pose.matrix();
  m.block<3, 3>(0, 0) = m.block<3, 3>(0, 0) * item.scale.asDiagonal();
  return m.cast<float>();
}

}  // namespace

struct Renderer::Impl {
  GlFunctions gl;
  GLuint mesh_program = 0, background_program = 0, floor_program = 0;
  GLuint empty_vao = 0;
  std::map<const RenderMesh*, GpuMesh> meshes;
  Framebuffer msaa, resolve, ids;
  Framebuffer view_msaa, view_single;  // a window's viewport (renderViewport)
  Framebuffer depth_camera;            // renderDepth: 32-bit float depth
  int max_samples = 1;
  std::size_t triangles_drawn = 0;
  std::map<std::pair<GLuint, std::string>, GLint> uniforms;

  GLint uniform(GLuint program, const char* name) {
    auto key = std::make_pair(program, std::string(name));
    auto it = uniforms.find(key);
    if (it != uniforms.end()) return it->second;
    return uniforms[key] = gl.GetUniformLocation(program, name);
  }

  GLuint compile(GLenum type, const char* source) {
    const GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &source, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw RenderError(std::string("shader does not compile: ") + log);
    }
    return s;
  }

  GLuint program(const char* vs, const char* fs) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    const GLuint p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw RenderError(std::string("shader program does not link: ") + log);
    }
    return p;
  }

  const GpuMesh& upload(const RenderMeshPtr& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) return it->second;
    GpuMesh g;
    g.keep = mesh;
    std::vector<float> data;
    data.reserve(mesh->positions.size() * 10);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
      const auto& p = mesh->positions[i];
      const auto& n = mesh->normals[i];
      const auto& c = mesh->colours[i];
      data.insert(data.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), c[0], c[1], c[2], c[3]});
    }
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &g.ibo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
                  mesh->indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = 10 * sizeof(float);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    gl.BindVertexArray(0);
    g.count = static_cast<GLsizei>(mesh->indices.size());
    return meshes.emplace(mesh.get(), std::move(g)).first->second;
  }

  void destroyFramebuffer(Framebuffer& f) {
    if (f.fbo) gl.DeleteFramebuffers(1, &f.fbo);
    if (f.colour) gl.DeleteRenderbuffers(1, &f.colour);
    if (f.depth) gl.DeleteRenderbuffers(1, &f.depth);
    f = Framebuffer{};
  }

  void ensureFramebuffer(Framebuffer& f, int width, int height, int samples, GLenum colour_format, bool depth,
                         GLenum depth_format = GL_DEPTH_COMPONENT24) {
    if (f.fbo && f.width == width && f.height == height && f.samples == samples) return;
    destroyFramebuffer(f);
    f.width = width;
    f.height = height;
    f.samples = samples;
    gl.GenFramebuffers(1, &f.fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, f.fbo);
    auto storage = [&](GLuint rb, GLenum format) {
      gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
      if (samples > 1) gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
      else gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    };
    gl.GenRenderbuffers(1, &f.colour);
    storage(f.colour, colour_format);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.colour);
    if (depth) {
      gl.GenRenderbuffers(1, &f.depth);
      storage(f.depth, depth_format);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
    }
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("the OpenGL context refuses a " + std::to_string(width) + " x " + std::to_string(height) +
                        " framebuffer (status " + std::to_string(status) + ")");
  }

  struct Frame {
    Eigen::Matrix4f view_projection;
    Vec3 eye, forward, right, up;
    bool ortho = false;
    double near_m = 0.01;
    double pixels_per_metre = 1000;  // at 1 m from the eye (perspective), or anywhere (orthographic)
  };

  Frame setupFrame(const DrawList& list, const Camera& camera, int width, int height) {
    // Near and far planes from the items' bounds, so depth precision follows the scene.
    Vec3 forward = (camera.target - camera.eye).normalized();
    double near_m = 1e30, far_m = 0;
    auto extend = [&](const Vec3& p) {
      const double d = (p - camera.eye).dot(forward);
      near_m = std::min(near_m, d);
      far_m = std::max(far_m, d);
    };
    for (const DrawItem& item : list.items) {
      if (!item.mesh) continue;
      const auto& lo = item.mesh->lo;
      const auto& hi = item.mesh->hi;
      for (int k = 0; k < 8; ++k) {
        const Vec3 c(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
        extend(item.pose * c.cwiseProduct(item.scale));
      }
    }
    if (list.grid) {
      for (int k = 0; k < 4; ++k)
        extend(Vec3(list.grid_centre.x() + (k & 1 ? 1 : -1) * list.grid_extent,
                    list.grid_centre.y() + (k & 2 ? 1 : -1) * list.grid_extent, list.grid_height));
    }
    if (far_m <= 0) far_m = 10;
    far_m = far_m * 1.05 + 0.05;
    near_m = camera.orthographic ? near_m - 0.05 - 0.05 * std::abs(near_m) : std::max({near_m * 0.9, far_m / 2000.0, 0.005});
    if (near_m >= far_m) near_m = far_m / 1000;
    Frame f;
    f.view_projection = viewProjection(camera, static_cast<double>(width) / height, near_m, far_m).cast<float>();
    f.eye = camera.eye;
    f.forward = forward;
    Vec3 up = camera.up;
    if (std::abs(forward.dot(up.normalized())) > 0.999) up = forward.unitOrthogonal();
    f.right = forward.cross(up).normalized();
    f.up = f.right.cross(forward);
    f.ortho = camera.orthographic;
    f.near_m = std::max(near_m, 1e-3);
    f.pixels_per_metre = camera.orthographic
                             ? height / std::max(camera.ortho_height, 1e-6)
                             : height / (2.0 * std::tan(camera.fov_y_deg * std::numbers::pi / 360.0));
    return f;
  }

  // The item's mesh at the detail its size on screen needs (its nearest point's distance).
  RenderMeshPtr meshToDraw(const DrawItem& item, const Frame& f) const {
    if (item.mesh->coarser.empty()) return item.mesh;
    const Vec3 lo = item.mesh->lo.cast<double>().cwiseProduct(item.scale);
    const Vec3 hi = item.mesh->hi.cast<double>().cwiseProduct(item.scale);
    const Vec3 centre = item.pose * (0.5 * (lo + hi));
    double ppm = f.pixels_per_metre;
    if (!f.ortho) ppm /= std::max((centre - f.eye).dot(f.forward) - 0.5 * (hi - lo).norm(), f.near_m);
    return meshDetailFor(item.mesh, ppm * item.scale.cwiseAbs().maxCoeff());
  }

  void drawItem(const DrawItem& item, const Frame& f, bool ids) {
    const RenderMeshPtr mesh = meshToDraw(item, f);
    const GpuMesh& g = upload(mesh);
    const Eigen::Matrix4f model = itemMatrix(item);
    const Eigen::Matrix3f normal = model.block<3, 3>(0, 0).inverse().transpose();
    gl.UniformMatrix4fv(uniform(mesh_program, "u_model"), 1, GL_FALSE, model.data());
    gl.UniformMatrix3fv(uniform(mesh_program, "u_normal_matrix"), 1, GL_FALSE, normal.data());
    gl.Uniform4fv(uniform(mesh_program, "u_colour"), 1, item.colour.data());
    gl.Uniform1i(uniform(mesh_program, "u_mesh_colours"), item.mesh_colours && item.mesh->has_colours ? 1 : 0);
    gl.Uniform1i(uniform(mesh_program, "u_unlit"), item.unlit ? 1 : 0);
    if (ids) gl.Uniform1ui(uniform(mesh_program, "u_id"), item.id);
    gl.BindVertexArray(g.vao);
    gl.DrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    triangles_drawn += static_cast<std::size_t>(g.count) / 3;
  }

  void useMeshProgram(const Frame& f, bool ids) {
    gl.UseProgram(mesh_program);
    gl.UniformMatrix4fv(uniform(mesh_program, "u_view_projection"), 1, GL_FALSE, f.view_projection.data());
    const Eigen::Vector3f eye = f.eye.cast<float>();
    gl.Uniform3fv(uniform(mesh_program, "u_eye"), 1, eye.data());
    // The key light comes from above the camera and a little to its left.
    const Eigen::Vector3f key = (0.55 * f.up - 0.35 * f.right - 0.75 * f.forward + 0.35 * Vec3::UnitZ())
                                    .normalized()
                                    .cast<float>();
    gl.Uniform3fv(uniform(mesh_program, "u_key"), 1, key.data());
    gl.Uniform1i(uniform(mesh_program, "u_ids"), ids ? 1 : 0);
    gl.Uniform1i(uniform(mesh_program, "u_ortho"), f.ortho ? 1 : 0);
    const Eigen::Vector3f dir = f.forward.cast<float>();
    gl.Uniform3fv(uniform(mesh_program, "u_view_dir"), 1, dir.data());
  }

  void draw(const DrawList& list, const Camera& camera, int width, int height, int x = 0, int y = 0) {
    const Frame f = setupFrame(list, camera, width, height);
    triangles_drawn = 0;
    gl.Viewport(x, y, width, height);
    gl.Enable(GL_SCISSOR_TEST);  // the clear stays inside the viewport (a window's panels)
    gl.Scissor(x, y, width, height);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.ClearColor(0, 0, 0, 1);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const bool dark = list.background == DrawList::Background::Dark;
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(background_program);
    const float top_light[3] = {0.97f, 0.975f, 0.985f}, bottom_light[3] = {0.83f, 0.85f, 0.88f};
    const float top_dark[3] = {0.19f, 0.20f, 0.23f}, bottom_dark[3] = {0.07f, 0.075f, 0.09f};
    gl.Uniform3fv(uniform(background_program, "u_top"), 1, dark ? top_dark : top_light);
    gl.Uniform3fv(uniform(background_program, "u_bottom"), 1, dark ? bottom_dark : bottom_light);
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    if (list.grid) {
      gl.Enable(GL_BLEND);
      gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      gl.UseProgram(floor_program);
      gl.UniformMatrix4fv(uniform(floor_program, "u_view_projection"), 1, GL_FALSE, f.view_projection.data());
      const float centre[3] = {static_cast<float>(list.grid_centre.x()), static_cast<float>(list.grid_centre.y()),
                               static_cast<float>(list.grid_height)};
      gl.Uniform3fv(uniform(floor_program, "u_centre"), 1, centre);
      gl.Uniform1f(uniform(floor_program, "u_extent"), static_cast<float>(list.grid_extent));
      gl.Uniform1f(uniform(floor_program, "u_step"), static_cast<float>(list.grid_step));
      const float floor_light[3] = {0.90f, 0.91f, 0.92f}, line_light[3] = {0.55f, 0.57f, 0.60f};
      const float floor_dark[3] = {0.16f, 0.17f, 0.19f}, line_dark[3] = {0.36f, 0.38f, 0.42f};
      gl.Uniform3fv(uniform(floor_program, "u_floor"), 1, dark ? floor_dark : floor_light);
      gl.Uniform3fv(uniform(floor_program, "u_line"), 1, dark ? line_dark : line_light);
      // The floor takes no depth: objects resting on it or reaching below it stay whole.
      gl.DepthMask(GL_FALSE);
      gl.BindVertexArray(empty_vao);
      gl.DrawArrays(GL_TRIANGLES, 0, 6);
      gl.DepthMask(GL_TRUE);
      gl.Disable(GL_BLEND);
    }

    useMeshProgram(f, false);
    std::vector<const DrawItem*> translucent;
    std::map<int, std::vector<const DrawItem*>> ghosts;
    for (const DrawItem& item : list.items) {
      if (!item.mesh || item.mesh->indices.empty()) continue;
      if (item.ghost > 0) ghosts[item.ghost].push_back(&item);
      else if (item.colour[3] < 1.0f) translucent.push_back(&item);
      else drawItem(item, f, false);
    }
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (const auto& [id, items] : ghosts) {
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      gl.DepthFunc(GL_LESS);
      gl.DepthMask(GL_TRUE);
      for (const DrawItem* item : items) drawItem(*item, f, false);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl.DepthFunc(GL_LEQUAL);
      gl.DepthMask(GL_FALSE);
      for (const DrawItem* item : items) drawItem(*item, f, false);
    }
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_FALSE);
    std::stable_sort(translucent.begin(), translucent.end(), [&](const DrawItem* a, const DrawItem* b) {
      return (a->pose.translation() - f.eye).dot(f.forward) > (b->pose.translation() - f.eye).dot(f.forward);
    });
    for (const DrawItem* item : translucent) drawItem(*item, f, false);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindVertexArray(0);
  }

  void checkSize(int width, int height) {
    if (width < 1 || height < 1 || width > kMaxPictureSide || height > kMaxPictureSide)
      throw InputError("picture size", "", "expected 1 to " + std::to_string(kMaxPictureSide) + " pixels a side, got " +
                                              std::to_string(width) + " x " + std::to_string(height));
  }

  Image readBack(GLuint fbo, int width, int height) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    Image out(width, height);
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * height * 4);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)  // GL's rows run bottom to top
      std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * row, row, out.at(0, y));
    for (std::size_t i = 3; i < out.pixels.size(); i += 4) out.pixels[i] = 255;
    return out;
  }
};

Renderer::Renderer(ProcLoader loader) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  // glGetString first: a context without GL 3.3 fails to load later names.
  r.gl.GetString = reinterpret_cast<PFNGLGETSTRINGPROC>(loader("glGetString"));
  if (!r.gl.GetString || !r.gl.GetString(GL_VERSION)) throw RenderError("no OpenGL context is current");
  r.gl.load(loader);
  GLint major = 0, minor = 0;
  r.gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  r.gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33)
    throw RenderError("OpenGL 3.3 needed, the context has " + std::to_string(major) + "." + std::to_string(minor));
  r.gl.GetIntegerv(GL_MAX_SAMPLES, &r.max_samples);
  r.mesh_program = r.program(kMeshVertex, kMeshFragment);
  r.background_program = r.program(kBackgroundVertex, kBackgroundFragment);
  r.floor_program = r.program(kFloorVertex, kFloorFragment);
  r.gl.GenVertexArrays(1, &r.empty_vao);
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  for (auto& [key, g] : r.meshes) {
    r.gl.DeleteVertexArrays(1, &g.vao);
    r.gl.DeleteBuffers(1, &g.vbo);
    r.gl.DeleteBuffers(1, &g.ibo);
  }
  r.destroyFramebuffer(r.msaa);
  r.destroyFramebuffer(r.resolve);
  r.destroyFramebuffer(r.ids);
  r.destroyFramebuffer(r.view_msaa);
  r.destroyFramebuffer(r.view_single);
  r.destroyFramebuffer(r.depth_camera);
  r.gl.DeleteVertexArrays(1, &r.empty_vao);
  r.gl.DeleteProgram(r.mesh_program);
  r.gl.DeleteProgram(r.background_program);
  r.gl.DeleteProgram(r.floor_program);
}

Image Renderer::render(const DrawList& list, const Camera& camera, const RenderSettings& settings) {
  Impl& r = *impl_;
  r.checkSize(settings.width, settings.height);
  const int samples = std::clamp(settings.samples, 1, std::max(1, r.max_samples));
  r.ensureFramebuffer(r.resolve, settings.width, settings.height, 1, GL_RGBA8, true);
  if (samples > 1) {
    r.ensureFramebuffer(r.msaa, settings.width, settings.height, samples, GL_RGBA8, true);
    r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.msaa.fbo);
  } else {
    r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.resolve.fbo);
  }
  r.draw(list, camera, settings.width, settings.height);
  if (samples > 1) {
    r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.msaa.fbo);
    r.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, r.resolve.fbo);
    r.gl.BlitFramebuffer(0, 0, settings.width, settings.height, 0, 0, settings.width, settings.height,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  Image out = r.readBack(r.resolve.fbo, settings.width, settings.height);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

void Renderer::renderTo(unsigned fbo, const DrawList& list, const Camera& camera, int width, int height, int x,
                        int y) {
  Impl& r = *impl_;
  r.checkSize(width, height);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  r.draw(list, camera, width, height, x, y);
}

void Renderer::renderViewport(unsigned fbo, const DrawList& list, const Camera& camera, int width, int height, int x,
                              int y, int samples) {
  Impl& r = *impl_;
  r.checkSize(width, height);
  samples = std::clamp(samples, 1, std::max(1, r.max_samples));
  r.ensureFramebuffer(r.view_single, width, height, 1, GL_RGBA8, true);
  if (samples > 1) {
    r.ensureFramebuffer(r.view_msaa, width, height, samples, GL_RGBA8, true);
    r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.view_msaa.fbo);
  } else {
    r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.view_single.fbo);
  }
  r.draw(list, camera, width, height);
  if (samples > 1) {  // resolve into the single-sample copy that presentViewport shows again
    r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.view_msaa.fbo);
    r.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, r.view_single.fbo);
    r.gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  presentViewport(fbo, x, y);
}

bool Renderer::presentViewport(unsigned fbo, int x, int y) {
  Impl& r = *impl_;
  if (!r.view_single.fbo) return false;
  r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.view_single.fbo);
  r.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  r.gl.BlitFramebuffer(0, 0, r.view_single.width, r.view_single.height, x, y, x + r.view_single.width,
                       y + r.view_single.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  return true;
}

std::vector<float> Renderer::renderDepth(const DrawList& list, const DepthCamera& camera) {
  Impl& r = *impl_;
  r.checkSize(camera.width, camera.height);
  const int w = camera.width, h = camera.height;
  const double n = camera.z_near, f = camera.z_far;
  if (!(n > 0) || !(f > n) || !(camera.fx > 0) || !(camera.fy > 0))
    throw InputError("depth camera", "", "expected focal lengths > 0 and 0 < z_near < z_far");
  r.ensureFramebuffer(r.depth_camera, w, h, 1, GL_R8, true, GL_DEPTH_COMPONENT32F);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.depth_camera.fbo);
  // The optical frame (x right, y down, z forward) as GL's eye frame (y up, looking down -z),
  // and a projection from the intrinsics with the principal point at the image centre.
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1;
  flip(2, 2) = -1;
  const Eigen::Matrix4d view = flip * camera.pose.inverse().matrix();
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2 * camera.fx / w;
  proj(1, 1) = 2 * camera.fy / h;
  proj(2, 2) = -(f + n) / (f - n);
  proj(2, 3) = -2 * f * n / (f - n);
  proj(3, 2) = -1;
  Impl::Frame frame;
  frame.view_projection = (proj * view).cast<float>();
  frame.eye = camera.pose.translation();
  frame.forward = camera.pose.linear().col(2);
  frame.right = camera.pose.linear().col(0);
  frame.up = -camera.pose.linear().col(1);
  frame.near_m = n;
  frame.pixels_per_metre = camera.fy;  // the meshes' detail as the camera resolves it
  r.gl.Viewport(0, 0, w, h);
  r.gl.Disable(GL_BLEND);
  r.gl.Disable(GL_CULL_FACE);
  r.gl.Disable(GL_SCISSOR_TEST);
  r.gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  r.gl.DepthMask(GL_TRUE);
  r.gl.Enable(GL_DEPTH_TEST);
  r.gl.DepthFunc(GL_LESS);
  r.gl.ClearDepth(1.0);
  r.gl.Clear(GL_DEPTH_BUFFER_BIT);
  r.useMeshProgram(frame, false);
  r.triangles_drawn = 0;
  for (const DrawItem& item : list.items)
    if (item.mesh && !item.mesh->indices.empty()) r.drawItem(item, frame, false);
  r.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  std::vector<float> raw(static_cast<std::size_t>(w) * h);
  r.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  r.gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, raw.data());
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  // Window depth d in [0, 1] back to the distance along the optical axis; rows top to bottom.
  std::vector<float> out(raw.size(), 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = raw[static_cast<std::size_t>(h - 1 - y) * w + x];
      if (d >= 1.0) continue;
      const double zn = 2 * d - 1;
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(2 * f * n / (f + n - zn * (f - n)));
    }
  return out;
}

std::size_t Renderer::trianglesDrawn() const { return impl_->triangles_drawn; }

std::vector<std::uint32_t> Renderer::renderIds(const DrawList& list, const Camera& camera, int width, int height) {
  Impl& r = *impl_;
  r.checkSize(width, height);
  r.ensureFramebuffer(r.ids, width, height, 1, GL_RGBA8, true);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, r.ids.fbo);
  const Impl::Frame f = r.setupFrame(list, camera, width, height);
  r.gl.Viewport(0, 0, width, height);
  r.gl.Disable(GL_BLEND);
  r.gl.Disable(GL_CULL_FACE);
  r.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  r.gl.DepthMask(GL_TRUE);
  r.gl.Enable(GL_DEPTH_TEST);
  r.gl.DepthFunc(GL_LESS);
  r.gl.ClearColor(0, 0, 0, 0);
  r.gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  r.useMeshProgram(f, true);
  r.triangles_drawn = 0;
  for (const DrawItem& item : list.items)
    if (item.mesh && !item.mesh->indices.empty()) r.drawItem(item, f, true);
  const Image img = r.readBack(r.ids.fbo, width, height);
  r.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<std::uint32_t> out(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = img.pixels[4 * i] | (img.pixels[4 * i + 1] << 8) | (img.pixels[4 * i + 2] << 16);
  return out;
}

unsigned Renderer::createTexture(const Image& image) {
  const GlFunctions& gl = impl_->gl;
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                image.pixels.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return t;
}

void Renderer::deleteTexture(unsigned texture) {
  const GLuint t = texture;
  if (t) impl_->gl.DeleteTextures(1, &t);
}

std::string Renderer::describe() const {
  const auto* renderer = reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace mbm
