// Internal: the GL functions the renderer calls, fetched from OSMesa itself.
//
// libOSMesa exports the whole GL API, and so does libGL (glvnd). When both are linked into
// one executable and libGL comes first, a direct call such as glClear() lands in glvnd's
// dispatch, which has no current GLX context and silently does nothing (checked here with
// Mesa 22.3). Taking every entry point from OSMesaGetProcAddress makes the renderer work
// whatever else the program links.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

namespace swima::render::internal {

#define SWIMA_RENDER_GL_FUNCTIONS(X) \
  X(glBindTexture)                   \
  X(glBlendFunc)                     \
  X(glClear)                         \
  X(glClearColor)                    \
  X(glClearStencil)                  \
  X(glColor4ub)                      \
  X(glColorMask)                     \
  X(glColorPointer)                  \
  X(glDeleteTextures)                \
  X(glDisable)                       \
  X(glDisableClientState)            \
  X(glDrawArrays)                    \
  X(glEnable)                        \
  X(glEnableClientState)             \
  X(glFinish)                        \
  X(glGenTextures)                   \
  X(glGetError)                      \
  X(glGetIntegerv)                   \
  X(glGetString)                     \
  X(glLineWidth)                     \
  X(glLoadIdentity)                  \
  X(glMatrixMode)                    \
  X(glOrtho)                         \
  X(glPixelStorei)                   \
  X(glPointSize)                     \
  X(glStencilFunc)                   \
  X(glStencilMask)                   \
  X(glStencilOp)                     \
  X(glTexCoordPointer)               \
  X(glTexEnvi)                       \
  X(glTexImage2D)                    \
  X(glTexParameteri)                 \
  X(glTexSubImage2D)                 \
  X(glVertexPointer)                 \
  X(glViewport)

struct GlApi {
#define SWIMA_RENDER_GL_MEMBER(name) decltype(&::name) name = nullptr;
  SWIMA_RENDER_GL_FUNCTIONS(SWIMA_RENDER_GL_MEMBER)
#undef SWIMA_RENDER_GL_MEMBER
};

// Fills every entry; throws std::runtime_error naming the first function OSMesa lacks.
GlApi LoadGlApi();

}  // namespace swima::render::internal
