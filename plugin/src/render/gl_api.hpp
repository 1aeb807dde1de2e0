#pragma once
// The OpenGL entry points the renderer uses, fetched by name from the context's library (EGL or
// OSMesa, gl_context.hpp). Going through its GetProcAddress (instead of calling the gl* symbols
// directly) keeps the renderer working in a program that also links libGL: its gl* symbols would
// dispatch to a GLX context that does not exist.

#define GL_GLEXT_PROTOTYPES 1  // declarations only: decltype() below takes the function types
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace castor::render::detail {

// The list by hand: clang-format would indent it deeper on every line.
// clang-format off
#define CASTOR_GL_FUNCTIONS(X)                                                                        \
  X(GetString) X(GetStringi) X(GetError) X(GetIntegerv) X(Viewport) X(ClearColor) X(ClearDepth) X(Clear) X(Enable) \
  X(Disable) X(DepthFunc) X(DepthMask) X(ColorMask) X(BlendFuncSeparate) X(PolygonOffset)           \
  X(CullFace) X(Finish) X(PixelStorei) X(ReadPixels) X(CreateShader) X(ShaderSource)               \
  X(CompileShader) X(GetShaderiv) X(GetShaderInfoLog) X(DeleteShader) X(CreateProgram)             \
  X(AttachShader) X(LinkProgram) X(GetProgramiv) X(GetProgramInfoLog) X(DeleteProgram)             \
  X(UseProgram) X(GetUniformLocation) X(Uniform1i) X(Uniform1f) X(Uniform3f) X(Uniform4f)          \
  X(Uniform2f) X(UniformMatrix4fv) X(UniformMatrix3fv) X(GenVertexArrays) X(BindVertexArray)        \
  X(DeleteVertexArrays) X(GenBuffers) X(BindBuffer) X(BufferData) X(BufferSubData)                  \
  X(DeleteBuffers) X(VertexAttribPointer) X(EnableVertexAttribArray) X(DrawArrays) X(DrawElements) X(GenTextures)   \
  X(BindTexture) X(TexImage2D) X(TexParameteri) X(DeleteTextures) X(ActiveTexture)                  \
  X(GenFramebuffers) X(BindFramebuffer) X(FramebufferRenderbuffer) X(GenRenderbuffers)              \
  X(BindRenderbuffer) X(RenderbufferStorageMultisample) X(RenderbufferStorage) X(CheckFramebufferStatus)                   \
  X(BlitFramebuffer) X(DeleteFramebuffers) X(DeleteRenderbuffers) X(MapBufferRange)     \
  X(UnmapBuffer) X(FenceSync) X(ClientWaitSync) X(DeleteSync) X(Flush)
// OpenGL 4.3's, looked up only where GL_MESA_framebuffer_flip_y is offered (renderer.cpp).
#define CASTOR_GL_OPTIONAL_FUNCTIONS(X) X(FramebufferParameteri)
// clang-format on

struct GlApi {
#define CASTOR_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  CASTOR_GL_FUNCTIONS(CASTOR_GL_MEMBER)
  CASTOR_GL_OPTIONAL_FUNCTIONS(CASTOR_GL_MEMBER)
#undef CASTOR_GL_MEMBER

  /// Needs a current context; `proc` looks an entry point up by name.
  template <class Proc>
  void load(const Proc& proc, const char* library) {
#define CASTOR_GL_LOAD(name)                                 \
  name = reinterpret_cast<decltype(name)>(proc("gl" #name)); \
  if (!name) throw std::runtime_error(std::string(library) + " does not provide gl" #name);
    CASTOR_GL_FUNCTIONS(CASTOR_GL_LOAD)
#undef CASTOR_GL_LOAD
#define CASTOR_GL_LOAD_OPTIONAL(name) name = reinterpret_cast<decltype(name)>(proc("gl" #name));
    CASTOR_GL_OPTIONAL_FUNCTIONS(CASTOR_GL_LOAD_OPTIONAL)
#undef CASTOR_GL_LOAD_OPTIONAL
  }
};

}  // namespace castor::render::detail
