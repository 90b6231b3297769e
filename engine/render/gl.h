// The OpenGL 3.3 core entry points the renderer uses, loaded through the current context's
// GetProcAddress (OSMesa's or GLFW's), so that one process can hold an OSMesa context and a
// window's context without their libraries' exported symbols clashing. Only engine/render and
// ui/ call GL.
#pragma once

#include <GL/glcorearb.h>

#include <mbm/render.h>

namespace mbm {

// X(type, name): one entry point glName, held as member Name.
#define MBM_GL_FUNCTIONS(X)                                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                            \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                        \
  X(PFNGLGETERRORPROC, GetError)                                              \
  X(PFNGLVIEWPORTPROC, Viewport)                                              \
  X(PFNGLSCISSORPROC, Scissor)                                                \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                          \
  X(PFNGLCLEARPROC, Clear)                                                    \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                          \
  X(PFNGLENABLEPROC, Enable)                                                  \
  X(PFNGLDISABLEPROC, Disable)                                                \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                            \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                            \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                            \
  X(PFNGLCOLORMASKPROC, ColorMask)                                            \
  X(PFNGLCULLFACEPROC, CullFace)                                              \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                    \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                          \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                        \
  X(PFNGLFINISHPROC, Finish)                                                  \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                          \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                          \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                          \
  X(PFNGLBUFFERDATAPROC, BufferData)                                          \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                    \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                        \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                      \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                          \
  X(PFNGLCREATESHADERPROC, CreateShader)                                      \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                      \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                    \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                        \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                              \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                    \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                      \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                          \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                        \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                      \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                            \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                      \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                    \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                          \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                          \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                              \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                              \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                          \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                          \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                            \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                            \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                          \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                          \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                              \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                              \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)  \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                        \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                  \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                        \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                        \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                        \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                        \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                          \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                    \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)

struct GlFunctions {
#define MBM_GL_MEMBER(type, name) type name = nullptr;
  MBM_GL_FUNCTIONS(MBM_GL_MEMBER)
#undef MBM_GL_MEMBER

  /// Loads every entry point; throws RenderError naming the first one missing.
  void load(Renderer::ProcLoader loader);
};

}  // namespace mbm
