// Tests of the renderer's CPU half (an internal header).
#include "frame_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "swima/render/bitmap_font.h"
#include "test_scenes.h"

namespace swima::render::internal {
namespace {

TEST(FrameGeometry, NiceLengthsAndLabels) {
  EXPECT_DOUBLE_EQ(NiceLength(1.3), 1.0);
  EXPECT_DOUBLE_EQ(NiceLength(2.0), 2.0);
  EXPECT_DOUBLE_EQ(NiceLength(4.99), 2.0);
  EXPECT_DOUBLE_EQ(NiceLength(7.0), 5.0);
  EXPECT_NEAR(NiceLength(0.3), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(NiceLength(1500.0), 1000.0);
  EXPECT_EQ(ScaleLabel(1.0), "1 m");
  EXPECT_EQ(ScaleLabel(0.5), "50 cm");
  EXPECT_EQ(ScaleLabel(0.05), "5 cm");
  EXPECT_EQ(ScaleLabel(0.005), "5 mm");
  EXPECT_EQ(ScaleLabel(2000.0), "2 km");
  EXPECT_EQ(ScaleLabel(20.0), "20 m");
}

TEST(FrameGeometry, TextIsOneQuadPerVerticalRun) {
  std::vector<Vertex> quads;
  AppendText("1", 10.0F, 20.0F, 2, Rgba8{}, quads);
  // '1': column 1 has two runs (rows 1 and 6), column 2 one, column 3 one (row 6)
  EXPECT_EQ(quads.size(), 4U * 6U);
  float min_x = 1e9F;
  float max_y = -1e9F;
  for (const Vertex& v : quads) {
    min_x = std::min(min_x, v.x);
    max_y = std::max(max_y, v.y);
  }
  EXPECT_FLOAT_EQ(min_x, 12.0F);
  EXPECT_FLOAT_EQ(max_y, 20.0F + 14.0F);
}

TEST(FrameGeometry, OneBatchPerLayerScalesWithTheScene) {
  Scene scene = testing::GridScene(100, 10.0, 7.5);
  scene.lanes = {{{1, 1}, {9, 1}}, {{1, 2}, {9, 2}}};
  scene.paths = {{1, {{1, 1}, {2, 2}, {3, 1}}}};
  scene.obstacles = {{{4, 4}, {5, 4}, {5, 5}, {4, 5}}};
  RenderOptions options = MakeDefaultRenderOptions();
  options.polyline_min_segment_px = 0.0;  // every trail point
  const View view = FitView(scene, options.width_px, options.height_px, options.margins);
  PolygonCache cache;
  FrameGeometry geometry;
  BuildFrameGeometry(scene, view, options, cache, geometry);
  EXPECT_EQ(geometry.agents_drawn, 100U);
  EXPECT_EQ(geometry.agents.size(), 100U * 2U * 9U);  // outline and body, three triangles each
  EXPECT_EQ(geometry.tails_idle.size(), 100U * 2U * 2U);
  EXPECT_TRUE(geometry.tails_firing.empty());
  EXPECT_EQ(geometry.trails.size(), 100U * 9U * 2U);
  EXPECT_EQ(geometry.lanes.size(), 4U);
  EXPECT_EQ(geometry.paths.size(), 4U);
  EXPECT_EQ(geometry.pond.size(), 6U);
  EXPECT_EQ(geometry.obstacles.size(), 6U);
  EXPECT_EQ(geometry.obstacle_edges.size(), 8U);
  EXPECT_EQ(geometry.walls.size(), 8U);
  EXPECT_EQ(geometry.labels_drawn, 0U);
  EXPECT_FALSE(geometry.overlay.empty());  // scale bar
  EXPECT_FALSE(geometry.text.empty());     // time and agent count

  // trail points 0.87 px apart: a 3 px minimum keeps the ends and every fourth point or so
  options.polyline_min_segment_px = 3.0;
  BuildFrameGeometry(scene, view, options, cache, geometry);
  EXPECT_GE(geometry.trails.size(), 100U * 2U * 2U);
  EXPECT_LE(geometry.trails.size(), 100U * 4U * 2U);
  for (std::size_t i = 0; i < geometry.trails.size(); i += 2) {
    const Vertex& a = geometry.trails[i];
    const Vertex& b = geometry.trails[i + 1];
    EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 2.5F);  // (the last may be shorter: none here)
  }

  // a rebuild reuses the cached triangulation and gives the same geometry
  const std::size_t text = geometry.text.size();
  BuildFrameGeometry(scene, view, options, cache, geometry);
  EXPECT_EQ(geometry.pond.size(), 6U);
  EXPECT_EQ(geometry.text.size(), text);
}

TEST(FrameGeometry, FieldTexelsFollowTheColourMap) {
  Scene scene;
  scene.pond = testing::RectanglePond(2.0, 1.0);
  scene.field.spec.nx = 2;
  scene.field.spec.ny = 1;
  scene.field.values = {10.0F, 20.0F};  // auto range 10..20
  RenderOptions options;
  options.field_alpha = 1.0F;
  const View view = FitView(scene, 640, 480);
  PolygonCache cache;
  FrameGeometry geometry;
  BuildFrameGeometry(scene, view, options, cache, geometry);
  ASSERT_TRUE(geometry.field.visible);
  EXPECT_FLOAT_EQ(geometry.field.value_min, 10.0F);
  EXPECT_FLOAT_EQ(geometry.field.value_max, 20.0F);
  ASSERT_EQ(geometry.field.texels.size(), 8U);
  EXPECT_EQ(geometry.field.texels[0], Viridis(0.0).r);
  EXPECT_EQ(geometry.field.texels[4], Viridis(1.0).r);
  EXPECT_EQ(geometry.field.texels[7], 255);
}

TEST(FrameGeometry, TinyFramesDropTheOverlay) {
  RenderOptions options;
  options.width_px = 16;
  options.height_px = 16;
  EXPECT_FALSE(OverlayFits(options));
  EXPECT_EQ(EffectiveMargins(options).top_px, 2);
  EXPECT_TRUE(OverlayFits(MakeDefaultRenderOptions()));
}

}  // namespace
}  // namespace swima::render::internal
