#include "gl_api.h"

#include <stdexcept>
#include <string>

namespace swima::render::internal {

GlApi LoadGlApi() {
  GlApi api;
#define SWIMA_RENDER_GL_LOAD(name)                                                           \
  api.name = reinterpret_cast<decltype(api.name)>(OSMesaGetProcAddress(#name));              \
  if (api.name == nullptr) {                                                                 \
    throw std::runtime_error(std::string("Renderer: OSMesaGetProcAddress has no ") + #name); \
  }
  SWIMA_RENDER_GL_FUNCTIONS(SWIMA_RENDER_GL_LOAD)
#undef SWIMA_RENDER_GL_LOAD
  return api;
}

}  // namespace swima::render::internal
