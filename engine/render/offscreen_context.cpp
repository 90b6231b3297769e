// OSMesa, loaded with dlopen: software OpenGL (llvmpipe) with no display and no GPU. Loading
// it at run time keeps every other mbm command working on a machine without it, and keeps its
// GL symbols out of a process that also draws in a window (RTLD_LOCAL).
#include "gl.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <vector>
#include <string>

namespace mbm {

namespace {

struct OsMesaApi {
  using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
  using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using GetProcAddress = OSMESAproc (*)(const char*);
  using DestroyContext = void (*)(OSMesaContext);
  CreateContextAttribs create = nullptr;
  MakeCurrent make_current = nullptr;
  GetProcAddress get_proc = nullptr;
  DestroyContext destroy = nullptr;
  std::string error;  // why it could not be loaded; empty when loaded
};

const OsMesaApi& osmesa() {
  static OsMesaApi api;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = nullptr;
    std::string tried;
    // $MBM_OSMESA_LIBRARY names another build (a newer Mesa) instead of Debian's.
    std::vector<std::string> names = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
    if (const char* env = std::getenv("MBM_OSMESA_LIBRARY"); env && *env) names = {env};
    for (const std::string& name : names) {
      lib = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (lib) break;
      const char* e = dlerror();
      tried += (tried.empty() ? "" : "; ") + (e ? std::string(e) : name);
    }
    if (!lib) {
      api.error = "cannot load OSMesa, the offscreen OpenGL library (install Debian's libosmesa6): " + tried;
      return;
    }
    api.create = reinterpret_cast<OsMesaApi::CreateContextAttribs>(dlsym(lib, "OSMesaCreateContextAttribs"));
    api.make_current = reinterpret_cast<OsMesaApi::MakeCurrent>(dlsym(lib, "OSMesaMakeCurrent"));
    api.get_proc = reinterpret_cast<OsMesaApi::GetProcAddress>(dlsym(lib, "OSMesaGetProcAddress"));
    api.destroy = reinterpret_cast<OsMesaApi::DestroyContext>(dlsym(lib, "OSMesaDestroyContext"));
    if (!api.create || !api.make_current || !api.get_proc || !api.destroy)
      api.error = "the OSMesa library lacks OSMesaCreateContextAttribs (it needs Mesa 11 or newer)";
  });
  return api;
}

void* osmesaProc(const char* name) {
  return reinterpret_cast<void*>(osmesa().get_proc(name));
}

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create() {
  const OsMesaApi& api = osmesa();
  if (!api.error.empty()) throw RenderError(api.error);
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  OSMesaContext ctx = api.create(attributes, nullptr);
  if (!ctx) throw RenderError("OSMesa refused an OpenGL 3.3 core context");
  std::unique_ptr<OffscreenContext> out(new OffscreenContext());
  out->context_ = ctx;
  out->buffer_.assign(4, 0);
  out->makeCurrent();
  return out;
}

OffscreenContext::~OffscreenContext() {
  if (context_) osmesa().destroy(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::makeCurrent() {
  if (!osmesa().make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw RenderError("OSMesa could not make its context current");
}

Renderer::ProcLoader OffscreenContext::procLoader() const { return &osmesaProc; }

}  // namespace mbm
