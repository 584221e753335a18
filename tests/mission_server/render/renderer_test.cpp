#include "swima/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "swima/render/colour.h"
#include "swima/render/png_codec.h"
#include "test_scenes.h"

namespace swima::render {
namespace {

using testing::GridScene;
using testing::MakeAgent;
using testing::RectanglePond;

Rgba8 PixelAt(const Image& image, int col, int row) {
  const std::uint8_t* p = image.Pixel(col, row);
  return {p[0], p[1], p[2], image.channels == 4 ? p[3] : std::uint8_t{255}};
}

// Whether a pixel of exactly `colour` lies within `radius` pixels of (x_px, y_px).
bool ColourNear(const Image& image, PixelPoint p, Rgba8 colour, int radius) {
  const int cx = static_cast<int>(std::floor(p.x_px));
  const int cy = static_cast<int>(std::floor(p.y_px));
  for (int row = cy - radius; row <= cy + radius; ++row) {
    for (int col = cx - radius; col <= cx + radius; ++col) {
      if (col < 0 || row < 0 || col >= image.width_px || row >= image.height_px) continue;
      if (PixelAt(image, col, row) == colour) return true;
    }
  }
  return false;
}

int CountColour(const Image& image, Rgba8 colour) {
  int count = 0;
  for (int row = 0; row < image.height_px; ++row) {
    for (int col = 0; col < image.width_px; ++col) count += PixelAt(image, col, row) == colour;
  }
  return count;
}

TEST(Renderer, ReportsLlvmpipeOrSoftpipe) {
  Renderer renderer;
  // OSMesa in Debian is gallium: llvmpipe unless GALLIUM_DRIVER=softpipe
  EXPECT_TRUE(renderer.gl_renderer().find("llvmpipe") != std::string::npos ||
              renderer.gl_renderer().find("softpipe") != std::string::npos)
      << renderer.gl_renderer();
  EXPECT_FALSE(renderer.gl_version().empty());
}

TEST(Renderer, AgentsAppearAtTheirProjectedPosesAndWaterElsewhere) {
  Scene scene;
  scene.pond = RectanglePond(10.0, 7.5);
  scene.agents = {MakeAgent(1, 1.0, 1.0, 0.0, 1.0), MakeAgent(2, 9.0, 6.5, 1.0, 1.0),
                  MakeAgent(3, 2.5, 6.0, -2.0, 0.0), MakeAgent(4, 8.0, 1.5, 3.0, 0.5)};
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  ASSERT_EQ(image.width_px, 1280);
  ASSERT_EQ(image.height_px, 720);
  ASSERT_EQ(image.channels, 4);
  EXPECT_EQ(renderer.stats().agents_drawn, 4U);

  const View view = renderer.ViewFor(scene);
  for (const AgentView& agent : scene.agents) {
    const PixelPoint p = WorldToPixel(view, agent.x_m, agent.y_m);
    EXPECT_TRUE(ColourNear(image, p, BatteryColour(agent.battery_soc), 2))
        << "agent " << agent.id << " at pixel " << p.x_px << ", " << p.y_px;
  }
  // the battery colours of the other agents are not near agent 1
  const PixelPoint p1 = WorldToPixel(view, 1.0, 1.0);
  EXPECT_FALSE(ColourNear(image, p1, BatteryColour(0.0), 20));

  // far from every agent: plain water
  const Rgba8 water = renderer.options().palette.water;
  for (const geom::Vec2& far :
       {geom::Vec2{5.0, 3.75}, geom::Vec2{5.0, 0.5}, geom::Vec2{0.5, 4.0}}) {
    const PixelPoint p = WorldToPixel(view, far.x, far.y);
    EXPECT_EQ(PixelAt(image, static_cast<int>(p.x_px), static_cast<int>(p.y_px)), water)
        << far.x << ", " << far.y;
  }
  // outside the pond (the margin band): background
  EXPECT_EQ(PixelAt(image, 2, 360), renderer.options().palette.background);
}

TEST(Renderer, TopRowIsMaxY) {
  // a field whose lowest row is the low end of the colour map and whose top row the high end
  Scene scene;
  scene.pond = RectanglePond(4.0, 3.0);
  scene.field.spec.origin.x = 0.0;
  scene.field.spec.origin.y = 0.0;
  scene.field.spec.cell_m = 1.0;
  scene.field.spec.nx = 4;
  scene.field.spec.ny = 3;
  scene.field.values = {0, 0, 0, 0, 0.5F, 0.5F, 0.5F, 0.5F, 1, 1, 1, 1};
  scene.field_min = 0.0F;
  scene.field_max = 1.0F;
  // and one agent near the top of the pond
  scene.agents = {MakeAgent(7, 2.0, 2.8, 0.0, 0.0)};
  RenderOptions options;
  options.field_alpha = 1.0F;
  Renderer renderer(options);
  const Image& image = renderer.Render(scene);
  const View view = renderer.ViewFor(scene);

  const PixelPoint top = WorldToPixel(view, 0.5, 2.5);
  const PixelPoint bottom = WorldToPixel(view, 0.5, 0.5);
  ASSERT_LT(top.y_px, bottom.y_px);
  ASSERT_LT(top.y_px, image.height_px / 2.0);
  EXPECT_EQ(PixelAt(image, static_cast<int>(top.x_px), static_cast<int>(top.y_px)),
            FieldColour(1.0));
  EXPECT_EQ(PixelAt(image, static_cast<int>(bottom.x_px), static_cast<int>(bottom.y_px)),
            FieldColour(0.0));
  const PixelPoint agent = WorldToPixel(view, 2.0, 2.8);
  EXPECT_TRUE(ColourNear(image, agent, BatteryColour(0.0), 2));
  EXPECT_LT(agent.y_px, image.height_px / 2.0);
}

TEST(Renderer, FieldIsClippedToThePond) {
  // an L-shaped pond inside a square grid: the missing quadrant shows background, not field
  Scene scene;
  scene.pond = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  scene.field.spec.cell_m = 0.5;
  scene.field.spec.nx = 4;
  scene.field.spec.ny = 4;
  scene.field.values.assign(16, 0.75F);
  scene.field_min = 0.0F;
  scene.field_max = 1.0F;
  RenderOptions options;
  options.field_alpha = 1.0F;
  Renderer renderer(options);
  const Image& image = renderer.Render(scene);
  const View view = renderer.ViewFor(scene);
  const PixelPoint inside = WorldToPixel(view, 0.5, 1.5);
  const PixelPoint notch = WorldToPixel(view, 1.5, 1.5);
  EXPECT_EQ(PixelAt(image, static_cast<int>(inside.x_px), static_cast<int>(inside.y_px)),
            FieldColour(0.75));
  EXPECT_EQ(PixelAt(image, static_cast<int>(notch.x_px), static_cast<int>(notch.y_px)),
            renderer.options().palette.background);
}

TEST(Renderer, UnknownFieldCellsShowWater) {
  Scene scene;
  scene.pond = RectanglePond(2.0, 1.0);
  scene.field.spec.cell_m = 1.0;
  scene.field.spec.nx = 2;
  scene.field.spec.ny = 1;
  scene.field.values = {std::nanf(""), 0.25F};
  scene.field_min = 0.0F;
  scene.field_max = 1.0F;
  RenderOptions options;
  options.field_alpha = 1.0F;
  Renderer renderer(options);
  const Image& image = renderer.Render(scene);
  const View view = renderer.ViewFor(scene);
  const PixelPoint unknown = WorldToPixel(view, 0.5, 0.5);
  const PixelPoint known = WorldToPixel(view, 1.5, 0.5);
  EXPECT_EQ(PixelAt(image, static_cast<int>(unknown.x_px), static_cast<int>(unknown.y_px)),
            renderer.options().palette.water);
  EXPECT_EQ(PixelAt(image, static_cast<int>(known.x_px), static_cast<int>(known.y_px)),
            FieldColour(0.25));
}

TEST(Renderer, ShowTruthDrawsTheTruthGrid) {
  Scene scene;
  scene.pond = RectanglePond(1.0, 1.0);
  scene.field.spec.nx = scene.field.spec.ny = 1;
  scene.field.values = {0.0F};
  scene.truth.spec.nx = scene.truth.spec.ny = 1;
  scene.truth.values = {1.0F};
  scene.field_min = 0.0F;
  scene.field_max = 1.0F;
  RenderOptions options;
  options.field_alpha = 1.0F;
  Renderer renderer(options);
  const View view = renderer.ViewFor(scene);
  const PixelPoint centre = WorldToPixel(view, 0.5, 0.5);
  const int cx = static_cast<int>(centre.x_px);
  const int cy = static_cast<int>(centre.y_px);
  EXPECT_EQ(PixelAt(renderer.Render(scene), cx, cy), FieldColour(0.0));
  scene.show_truth = true;
  EXPECT_EQ(PixelAt(renderer.Render(scene), cx, cy), FieldColour(1.0));
}

TEST(Renderer, FiringTailIsHighlightedOnTheRightSide) {
  // zoomed in: a 0.2 m pond in 400 x 400 px makes the 40 mm hull about 50 px long
  Scene scene;
  scene.pond = RectanglePond(0.2, 0.2);
  AgentView agent = MakeAgent(1, 0.1, 0.1, 0.0, 1.0);  // heading +x: right side is -y
  agent.firing_tail = FiringTail::kRight;
  scene.agents = {agent};
  RenderOptions options;
  options.width_px = 400;
  options.height_px = 400;
  Renderer renderer(options);
  const Image& image = renderer.Render(scene);
  const View view = renderer.ViewFor(scene);
  const double len_m = kAgentLength_m;
  ASSERT_GT(len_m * view.px_per_m, 30.0);
  // tail midpoints: 0.725 L behind the centre, 0.45 W to the side
  const PixelPoint right = WorldToPixel(view, 0.1 - 0.725 * len_m, 0.1 - 0.45 * kAgentWidth_m);
  const PixelPoint left = WorldToPixel(view, 0.1 - 0.725 * len_m, 0.1 + 0.45 * kAgentWidth_m);
  const Rgba8 firing = renderer.options().palette.tail_firing;
  EXPECT_TRUE(ColourNear(image, right, firing, 1));
  EXPECT_FALSE(ColourNear(image, left, firing, 2));
  EXPECT_TRUE(ColourNear(image, left, renderer.options().palette.tail_idle, 1));

  scene.agents[0].firing_tail = FiringTail::kLeft;
  const Image& image2 = renderer.Render(scene);
  EXPECT_TRUE(ColourNear(image2, left, firing, 1));
  EXPECT_FALSE(ColourNear(image2, right, firing, 2));
}

TEST(Renderer, AgentsKeepAMinimumSizeOnALargePond) {
  // 200 m pond: the true hull would be a fifth of a pixel
  Scene scene;
  scene.pond = RectanglePond(200.0, 100.0);
  scene.agents = {MakeAgent(1, 100.0, 50.0, 0.0, 1.0)};
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  const int body = CountColour(image, BatteryColour(1.0));
  // a 10 x 4 px hull less its pointed nose: at least a couple of dozen pixels
  EXPECT_GE(body, 20);
  EXPECT_LE(body, 80);
}

TEST(Renderer, AgentOffDrawsAGreyBody) {
  Scene scene;
  scene.pond = RectanglePond(2.0, 2.0);
  AgentView agent = MakeAgent(1, 1.0, 1.0, 0.5, 1.0);
  agent.firmware_state = AgentHealth::kOff;
  scene.agents = {agent};
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  const PixelPoint p = WorldToPixel(renderer.ViewFor(scene), 1.0, 1.0);
  EXPECT_TRUE(ColourNear(image, p, AgentHealthColour(AgentHealth::kOff), 1));
  EXPECT_EQ(CountColour(image, BatteryColour(1.0)), 0);
}

TEST(Renderer, ZeroAgentsRenders) {
  Scene scene;
  scene.pond = RectanglePond(10.0, 7.5);
  scene.title = "empty pond";
  scene.time_s = 12.34;
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  EXPECT_EQ(renderer.stats().agents_drawn, 0U);
  EXPECT_GT(CountColour(image, renderer.options().palette.water), 1280 * 720 / 2);
  // the header text is drawn in the top margin
  int text_pixels = 0;
  for (int row = 0; row < 34; ++row) {
    for (int col = 0; col < 1280; ++col) {
      text_pixels += PixelAt(image, col, row) == renderer.options().palette.text;
    }
  }
  EXPECT_GT(text_pixels, 50);
}

TEST(Renderer, EmptySceneRenders) {
  Renderer renderer;
  const Image& image = renderer.Render(Scene{});
  EXPECT_EQ(image.pixels.size(), 1280U * 720U * 4U);
}

TEST(Renderer, TwoThousandAgentsRender) {
  const Scene scene = GridScene(2000, 10.0, 7.5);
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  EXPECT_EQ(renderer.stats().agents_drawn, 2000U);
  EXPECT_EQ(renderer.stats().labels_drawn, 0U);  // too many to label
  const View view = renderer.ViewFor(scene);
  int found = 0;
  for (const AgentView& agent : scene.agents) {
    found += ColourNear(image, WorldToPixel(view, agent.x_m, agent.y_m),
                        BatteryColour(agent.battery_soc), 2);
  }
  // neighbours may overlap a little at this density, but nearly all are visible
  EXPECT_GE(found, 1990);
}

TEST(Renderer, LabelsOnlyForFewAgents) {
  Renderer renderer;
  renderer.Render(GridScene(49, 10.0, 7.5));
  EXPECT_EQ(renderer.stats().labels_drawn, 49U);
  renderer.Render(GridScene(50, 10.0, 7.5));
  EXPECT_EQ(renderer.stats().labels_drawn, 0U);
}

TEST(Renderer, NonFiniteAgentsAreCountedNotDrawn) {
  Scene scene;
  scene.pond = RectanglePond(1.0, 1.0);
  scene.agents = {MakeAgent(1, 0.5, 0.5, 0.0), MakeAgent(2, std::nan(""), 0.5, 0.0),
                  MakeAgent(3, 0.5, 0.5, INFINITY)};
  scene.agents[0].trail = {{0.1, 0.1}, {NAN, 0.2}, {0.3, 0.3}};
  Renderer renderer;
  renderer.Render(scene);
  EXPECT_EQ(renderer.stats().agents_drawn, 1U);
  EXPECT_EQ(renderer.stats().agents_skipped_non_finite, 2U);
  EXPECT_EQ(renderer.stats().points_skipped_non_finite, 1U);
}

TEST(Renderer, BadSizesThrow) {
  for (auto [w, h] : {std::pair{15, 720}, std::pair{1280, 15}, std::pair{0, 0}, std::pair{-5, 100},
                      std::pair{8193, 100}, std::pair{100, 9000}}) {
    RenderOptions options;
    options.width_px = w;
    options.height_px = h;
    EXPECT_THROW(Renderer{options}, std::invalid_argument) << w << " x " << h;
  }
  RenderOptions options;
  options.text_scale = 0;
  EXPECT_THROW(Renderer{options}, std::invalid_argument);
}

TEST(Renderer, SmallestAndOddSizesRender) {
  for (auto [w, h] : {std::pair{16, 16}, std::pair{17, 333}, std::pair{641, 480}}) {
    RenderOptions options;
    options.width_px = w;
    options.height_px = h;
    Renderer renderer(options);
    Scene scene;
    scene.pond = RectanglePond(2.0, 1.0);
    const Image& image = renderer.Render(scene);
    ASSERT_EQ(image.width_px, w);
    ASSERT_EQ(image.height_px, h);
    const View view = renderer.ViewFor(scene);
    const PixelPoint centre = WorldToPixel(view, 1.0, 0.5);
    EXPECT_EQ(PixelAt(image, static_cast<int>(centre.x_px), static_cast<int>(centre.y_px)),
              renderer.options().palette.water)
        << w << " x " << h;
    // agents still draw (at their minimum size they may cover a tiny pond)
    renderer.Render(GridScene(3, 2.0, 1.0));
    EXPECT_EQ(renderer.stats().agents_drawn, 3U);
  }
}

TEST(Renderer, MalformedFieldThrows) {
  Scene scene;
  scene.pond = RectanglePond(1.0, 1.0);
  scene.field.spec.nx = 3;
  scene.field.spec.ny = 2;
  scene.field.values.assign(5, 0.0F);
  Renderer renderer;
  EXPECT_THROW(renderer.Render(scene), std::invalid_argument);
  scene.field.values.assign(6, 0.0F);
  scene.field.spec.cell_m = 0.0;
  EXPECT_THROW(renderer.Render(scene), std::invalid_argument);
  scene.field.spec.cell_m = 0.1;
  EXPECT_NO_THROW(renderer.Render(scene));
}

TEST(Renderer, RendersAreRepeatableAndIndependent) {
  const Scene scene = GridScene(30, 3.0, 2.0);
  Renderer a;
  Renderer b;
  const Image first = a.Render(scene);
  b.Render(GridScene(5, 1.0, 1.0));
  const Image& second = b.Render(scene);
  EXPECT_EQ(first.pixels, second.pixels);
  Renderer moved = std::move(a);
  EXPECT_EQ(moved.Render(scene).pixels, first.pixels);
}

TEST(Renderer, RendersFromAnotherThread) {
  const Scene scene = GridScene(10, 2.0, 1.0);
  Renderer renderer;
  const Image here = renderer.Render(scene);
  Image there;
  std::thread worker([&] { there = renderer.Render(scene); });
  worker.join();
  EXPECT_EQ(there.pixels, here.pixels);
  EXPECT_EQ(renderer.Render(scene).pixels, here.pixels);  // and back on this thread
}

TEST(Renderer, PngRoundTripOfARenderedFrame) {
  Scene scene = GridScene(20, 4.0, 3.0);
  scene.title = "png round trip";
  Renderer renderer;
  const Image& image = renderer.Render(scene);
  const std::vector<std::uint8_t> png = EncodePng(image);
  ASSERT_GT(png.size(), 8U);
  EXPECT_EQ(png[1], 'P');
  const Image decoded = DecodePng(png);
  ASSERT_EQ(decoded.width_px, image.width_px);
  ASSERT_EQ(decoded.height_px, image.height_px);
  ASSERT_EQ(decoded.channels, 4);
  EXPECT_EQ(decoded.pixels, image.pixels);
}

}  // namespace
}  // namespace swima::render
