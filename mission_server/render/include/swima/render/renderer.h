// The offscreen renderer: OpenGL through OSMesa (Mesa's llvmpipe on the CPU; no display, no
// GPU). One Renderer owns one OSMesa context and its frame buffer.
//
// Threading: a Renderer may be used from any thread, one thread at a time (Render makes its
// context current on the calling thread). Separate Renderers are independent.
// llvmpipe's rasteriser threads: the LP_NUM_THREADS environment variable, read when the
// first context is created (default: one per core).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "swima/render/colour.h"
#include "swima/render/image.h"
#include "swima/render/scene.h"
#include "swima/render/view.h"

namespace swima::render {

struct Palette {
  Rgba8 background{24, 28, 32, 255};  // outside the pond and the margins
  Rgba8 water{28, 70, 110, 255};      // inside the pond where no field is drawn
  Rgba8 wall{226, 208, 160, 255};
  Rgba8 obstacle{92, 84, 72, 255};
  Rgba8 obstacle_edge{160, 150, 130, 255};
  Rgba8 lane{200, 200, 200, 110};
  Rgba8 path{120, 220, 255, 200};
  Rgba8 trail{250, 250, 250, 150};  // alpha of the newest point; fades to a fifth at the oldest
  Rgba8 tail_idle{30, 30, 30, 255};
  Rgba8 tail_firing{255, 250, 120, 255};
  Rgba8 text{240, 240, 240, 255};
  Rgba8 text_shadow{0, 0, 0, 200};
};

struct RenderOptions {
  int width_px = 1280;  // 16..8192
  int height_px = 720;  // 16..8192
  ViewMargins margins;
  // Agents are drawn at their true size (40 mm x 16 mm) or at least this long on screen.
  int min_agent_length_px = 10;
  // Id labels are drawn when the scene has fewer agents than this.
  int label_agent_limit = 50;
  int text_scale = 2;         // screen pixels per font pixel for the title, time and scale bar
  int label_scale = 1;        // for agent id labels
  float field_alpha = 0.9F;   // opacity of the field over the water
  bool field_smooth = false;  // bilinear field texture instead of crisp cells
  // Trails and planned paths skip points closer than this on screen to the last point drawn
  // (llvmpipe's cost is per line; 0 draws every point).
  double polyline_min_segment_px = 3.0;
  bool draw_trails = true;
  bool draw_paths = true;
  bool draw_lanes = true;
  Palette palette;
  // Process-wide glibc malloc tuning, applied by the constructor: mallopt(M_TRIM_THRESHOLD,
  // 64 MiB) and mallopt(M_MMAP_THRESHOLD, 4 MiB). llvmpipe allocates and frees its bins and
  // vertex buffers every frame; with glibc's defaults that memory goes back to the kernel and
  // is page-faulted in again on the next frame, which was half of the frame time at 1000
  // agents here (36 -> 17 ms CPU per frame). The cost: up to 64 MiB of freed heap is kept by
  // the process. Set false to leave malloc alone (e.g. when main() tunes it itself).
  bool tune_malloc = true;
};

// The documented defaults (1280 x 720, 10 px minimum agent length, labels below 50 agents).
RenderOptions MakeDefaultRenderOptions();

// Physical hull size an agent is drawn at when the view is zoomed in far enough.
inline constexpr double kAgentLength_m = 0.040;
inline constexpr double kAgentWidth_m = 0.016;

// What the last Render drew, and what it had to leave out (per-frame faults, not errors).
struct RenderStats {
  std::uint64_t frames = 0;
  std::uint32_t agents_drawn = 0;
  std::uint32_t agents_skipped_non_finite = 0;  // NaN/Inf pose: not drawn
  std::uint32_t points_skipped_non_finite = 0;  // trail/path/lane/polygon points dropped
  std::uint32_t labels_drawn = 0;
  std::uint32_t draw_calls = 0;
  std::uint32_t vertices = 0;
};

class Renderer {
 public:
  // Creates the OSMesa context and frame buffer. Throws std::invalid_argument for bad
  // options (sizes outside 16..8192, non-positive scales) and std::runtime_error when
  // OSMesa cannot create or bind a context or lacks a GL function the renderer needs.
  explicit Renderer(const RenderOptions& options = MakeDefaultRenderOptions());
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `scene` and returns the frame: RGBA, row 0 at the top (max y). The image is owned
  // by the renderer and overwritten by the next Render; copy it to keep it. Throws
  // std::invalid_argument for a malformed scene (a field whose values do not match nx * ny,
  // a non-positive or non-finite cell size, a grid larger than the GL texture limit).
  const Image& Render(const Scene& scene);

  // The projection Render uses for `scene` (FitView with this renderer's size and margins).
  View ViewFor(const Scene& scene) const;

  const RenderOptions& options() const;
  const RenderStats& stats() const;
  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const;
  std::string gl_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swima::render
