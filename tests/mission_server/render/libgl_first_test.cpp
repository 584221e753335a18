// The renderer must draw even when the program loads glvnd's libGL before libOSMesa. Both
// export the GL API; a direct gl* call then goes to glvnd, which has no current context and
// does nothing. This binary calls libGL directly (so it is linked, ahead of libOSMesa).
#include <GL/gl.h>
#include <gtest/gtest.h>
#include <link.h>

#include <string>
#include <vector>

#include "swima/render/renderer.h"
#include "test_scenes.h"

namespace swima::render {
namespace {

std::vector<std::string> LoadedObjects() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        static_cast<std::vector<std::string>*>(data)->emplace_back(info->dlpi_name);
        return 0;
      },
      &names);
  return names;
}

std::ptrdiff_t IndexOf(const std::vector<std::string>& names, const std::string& part) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].find(part) != std::string::npos) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

TEST(RendererWithLibGlFirst, StillDraws) {
  Scene scene;
  scene.pond = testing::RectanglePond(2.0, 1.0);
  scene.agents = {testing::MakeAgent(1, 0.5, 0.5, 0.0, 1.0)};
  Renderer renderer;
  const Image& image = renderer.Render(scene);

  const std::vector<std::string> loaded = LoadedObjects();
  const std::ptrdiff_t gl = IndexOf(loaded, "libGL.so");
  const std::ptrdiff_t osmesa = IndexOf(loaded, "libOSMesa.so");
  ASSERT_GE(gl, 0);
  ASSERT_GE(osmesa, 0);
  EXPECT_LT(gl, osmesa) << "libGL should be searched first for this test to mean anything";
  // a direct call lands in glvnd: no context there, so no answer, though OSMesa's is current
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);

  const PixelPoint centre = WorldToPixel(renderer.ViewFor(scene), 1.5, 0.5);
  const std::uint8_t* p = image.Pixel(static_cast<int>(centre.x_px), static_cast<int>(centre.y_px));
  EXPECT_EQ((Rgba8{p[0], p[1], p[2], p[3]}), renderer.options().palette.water);
  const PixelPoint agent = WorldToPixel(renderer.ViewFor(scene), 0.5, 0.5);
  const std::uint8_t* q = image.Pixel(static_cast<int>(agent.x_px), static_cast<int>(agent.y_px));
  EXPECT_EQ((Rgba8{q[0], q[1], q[2], q[3]}), BatteryColour(1.0));
}

}  // namespace
}  // namespace swima::render
