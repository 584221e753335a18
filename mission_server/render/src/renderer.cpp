#include "swima/render/renderer.h"

#include <malloc.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "frame_geometry.h"
#include "gl_api.h"

namespace swima::render {

using internal::FrameGeometry;
using internal::GlApi;
using internal::Vertex;

RenderOptions MakeDefaultRenderOptions() {
  return RenderOptions{};
}

namespace {

void ValidateOptions(const RenderOptions& options) {
  ValidateFrameSize(options.width_px, options.height_px, "Renderer");
  const ViewMargins& m = options.margins;
  if (m.left_px < 0 || m.right_px < 0 || m.top_px < 0 || m.bottom_px < 0) {
    throw std::invalid_argument("Renderer: margins must not be negative");
  }
  if (options.min_agent_length_px < 1 || options.min_agent_length_px > 1000) {
    throw std::invalid_argument("Renderer: min_agent_length_px " +
                                std::to_string(options.min_agent_length_px) +
                                " is outside 1..1000");
  }
  if (options.text_scale < 1 || options.text_scale > 16 || options.label_scale < 1 ||
      options.label_scale > 16) {
    throw std::invalid_argument("Renderer: text_scale and label_scale must be in 1..16 (got " +
                                std::to_string(options.text_scale) + ", " +
                                std::to_string(options.label_scale) + ")");
  }
  if (!(options.polyline_min_segment_px >= 0.0 && options.polyline_min_segment_px <= 100.0)) {
    throw std::invalid_argument("Renderer: polyline_min_segment_px must be in 0..100");
  }
  if (!(options.field_alpha >= 0.0F && options.field_alpha <= 1.0F)) {
    throw std::invalid_argument("Renderer: field_alpha must be in 0..1");
  }
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  OSMesaContext context = nullptr;
  GlApi gl;
  Image frame;  // OSMesa's colour buffer: OSMesa copies into it on glFinish
  GLuint field_texture = 0;
  std::uint32_t texture_nx = 0;
  std::uint32_t texture_ny = 0;
  int max_texture_side = 0;
  std::string renderer_name;
  std::string version;
  RenderStats stats;
  internal::PolygonCache polygons;
  FrameGeometry geometry;

  explicit Impl(const RenderOptions& opts) : options(opts) {
    ValidateOptions(options);
    if (options.tune_malloc) {
      // see RenderOptions::tune_malloc
      mallopt(M_TRIM_THRESHOLD, 64 << 20);
      mallopt(M_MMAP_THRESHOLD, 4 << 20);
    }
    frame.width_px = options.width_px;
    frame.height_px = options.height_px;
    frame.channels = 4;
    frame.pixels.assign(frame.RowBytes() * static_cast<std::size_t>(frame.height_px), 0);
    // RGBA, no depth (layers are drawn in order), 8 stencil bits (the pond clips the field)
    context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 8, 0, nullptr);
    if (context == nullptr) throw std::runtime_error("Renderer: OSMesaCreateContextExt failed");
    try {
      MakeCurrent();
      gl = internal::LoadGlApi();
      renderer_name = String(GL_RENDERER);
      version = String(GL_VERSION);
      gl.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_side);
      gl.glGenTextures(1, &field_texture);
    } catch (...) {
      OSMesaDestroyContext(context);
      throw;
    }
  }

  ~Impl() {
    if (context == nullptr) return;
    if (OSMesaMakeCurrent(context, frame.pixels.data(), GL_UNSIGNED_BYTE, frame.width_px,
                          frame.height_px) &&
        field_texture != 0) {
      gl.glDeleteTextures(1, &field_texture);
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
  }

  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  std::string String(GLenum name) const {
    const GLubyte* s = gl.glGetString(name);
    return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
  }

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, frame.pixels.data(), GL_UNSIGNED_BYTE, frame.width_px,
                           frame.height_px)) {
      throw std::runtime_error("Renderer: OSMesaMakeCurrent failed for a " +
                               std::to_string(frame.width_px) + " x " +
                               std::to_string(frame.height_px) + " buffer");
    }
    // row 0 of our buffer is the top of the image (OSMesa flips while copying out)
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }

  void Draw(GLenum mode, const std::vector<Vertex>& vertices) {
    if (vertices.empty()) return;
    gl.glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vertices[0].x);
    gl.glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &vertices[0].colour);
    gl.glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
    ++stats.draw_calls;
    stats.vertices += static_cast<std::uint32_t>(vertices.size());
  }

  void DrawField(const internal::FieldLayer& field, bool clip_to_pond) {
    if (!field.visible) return;
    const auto nx = static_cast<GLsizei>(field.nx);
    const auto ny = static_cast<GLsizei>(field.ny);
    gl.glBindTexture(GL_TEXTURE_2D, field_texture);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (field.nx != texture_nx || field.ny != texture_ny) {
      gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, nx, ny, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      field.texels.data());
      texture_nx = field.nx;
      texture_ny = field.ny;
    } else {
      gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, nx, ny, GL_RGBA, GL_UNSIGNED_BYTE,
                         field.texels.data());
    }
    const GLint filter = options.field_smooth ? GL_LINEAR : GL_NEAREST;
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    if (clip_to_pond) {
      gl.glEnable(GL_STENCIL_TEST);
      gl.glStencilFunc(GL_EQUAL, 1, 0xFF);
      gl.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    // texel row 0 is the grid's lowest row, at the bottom of the rectangle
    const auto& r = field.rect_px;
    const GLfloat xy[] = {r[0], r[3], r[2], r[3], r[2], r[1], r[0], r[1]};
    const GLfloat st[] = {0.0F, 0.0F, 1.0F, 0.0F, 1.0F, 1.0F, 0.0F, 1.0F};
    gl.glEnable(GL_TEXTURE_2D);
    gl.glDisableClientState(GL_COLOR_ARRAY);
    gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glVertexPointer(2, GL_FLOAT, 0, xy);
    gl.glTexCoordPointer(2, GL_FLOAT, 0, st);
    gl.glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    ++stats.draw_calls;
    stats.vertices += 4;
    gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glEnableClientState(GL_COLOR_ARRAY);
    gl.glDisable(GL_TEXTURE_2D);
    if (clip_to_pond) gl.glDisable(GL_STENCIL_TEST);
  }

  const Image& Render(const Scene& scene) {
    internal::ValidateScene(scene, max_texture_side);
    const View view =
        FitView(scene, options.width_px, options.height_px, internal::EffectiveMargins(options));
    internal::BuildFrameGeometry(scene, view, options, polygons, geometry);

    MakeCurrent();
    stats.draw_calls = 0;
    stats.vertices = 0;
    const Palette& pal = options.palette;

    // fixed-function state: pixel coordinates, y down, blending, no depth
    gl.glViewport(0, 0, options.width_px, options.height_px);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    gl.glOrtho(0.0, options.width_px, options.height_px, 0.0, -1.0, 1.0);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_CULL_FACE);
    gl.glDisable(GL_LINE_SMOOTH);

    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.glStencilMask(0xFF);
    gl.glClearColor(pal.background.r / 255.0F, pal.background.g / 255.0F, pal.background.b / 255.0F,
                    1.0F);
    gl.glClearStencil(0);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // alpha stays 255 everywhere: blending touches colour only
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glEnableClientState(GL_COLOR_ARRAY);

    // water, marking the pond in the stencil buffer
    const bool has_pond = !geometry.pond.empty();
    if (has_pond) {
      gl.glEnable(GL_STENCIL_TEST);
      gl.glStencilFunc(GL_ALWAYS, 1, 0xFF);
      gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      Draw(GL_TRIANGLES, geometry.pond);
      gl.glDisable(GL_STENCIL_TEST);
    }
    DrawField(geometry.field, has_pond);
    Draw(GL_TRIANGLES, geometry.obstacles);
    gl.glLineWidth(1.0F);
    Draw(GL_LINES, geometry.obstacle_edges);
    Draw(GL_LINES, geometry.lanes);
    Draw(GL_LINES, geometry.paths);
    Draw(GL_LINES, geometry.trails);
    gl.glLineWidth(3.0F);
    Draw(GL_LINES, geometry.walls);
    gl.glPointSize(3.0F);
    Draw(GL_POINTS, geometry.wall_joints);
    gl.glLineWidth(1.0F);
    Draw(GL_LINES, geometry.tails_idle);
    gl.glLineWidth(2.0F);
    Draw(GL_LINES, geometry.tails_firing);
    gl.glLineWidth(1.0F);
    Draw(GL_TRIANGLES, geometry.agents);
    Draw(GL_TRIANGLES, geometry.overlay);
    Draw(GL_TRIANGLES, geometry.text);

    gl.glDisableClientState(GL_COLOR_ARRAY);
    gl.glDisableClientState(GL_VERTEX_ARRAY);
    // glFinish makes OSMesa copy the colour buffer into frame.pixels
    gl.glFinish();
    const GLenum error = gl.glGetError();
    if (error != GL_NO_ERROR) {
      throw std::runtime_error("Renderer::Render: GL error " + std::to_string(error));
    }

    ++stats.frames;
    stats.agents_drawn = geometry.agents_drawn;
    stats.agents_skipped_non_finite = geometry.agents_skipped_non_finite;
    stats.points_skipped_non_finite = geometry.points_skipped_non_finite;
    stats.labels_drawn = geometry.labels_drawn;
    return frame;
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Image& Renderer::Render(const Scene& scene) {
  return impl_->Render(scene);
}

View Renderer::ViewFor(const Scene& scene) const {
  return FitView(scene, impl_->options.width_px, impl_->options.height_px,
                 internal::EffectiveMargins(impl_->options));
}

const RenderOptions& Renderer::options() const {
  return impl_->options;
}
const RenderStats& Renderer::stats() const {
  return impl_->stats;
}
std::string Renderer::gl_renderer() const {
  return impl_->renderer_name;
}
std::string Renderer::gl_version() const {
  return impl_->version;
}

}  // namespace swima::render
