#include "swima/render/view.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_scenes.h"

namespace swima::render {
namespace {

TEST(View, FitsThePondInsideTheMarginsCentred) {
  Scene scene;
  scene.pond = testing::RectanglePond(10.0, 5.0);
  const ViewMargins margins;  // 16, 16, 34, 34
  const View view = FitView(scene, 1280, 720, margins);
  // width-limited: 1248 px for 10 m
  EXPECT_DOUBLE_EQ(view.px_per_m, 124.8);
  const PixelPoint lower_left = WorldToPixel(view, 0.0, 0.0);
  const PixelPoint upper_right = WorldToPixel(view, 10.0, 5.0);
  EXPECT_DOUBLE_EQ(lower_left.x_px, 16.0);
  EXPECT_DOUBLE_EQ(upper_right.x_px, 1264.0);
  // y up: the top of the pond has the smaller row; centred vertically at row 360
  EXPECT_LT(upper_right.y_px, lower_left.y_px);
  EXPECT_DOUBLE_EQ((upper_right.y_px + lower_left.y_px) / 2.0, 360.0);
  EXPECT_GE(upper_right.y_px, margins.top_px);
  EXPECT_LE(lower_left.y_px, 720 - margins.bottom_px);
}

TEST(View, HeightLimitedPondKeepsEqualScale) {
  Scene scene;
  scene.pond = testing::RectanglePond(2.0, 4.0);
  const View view = FitView(scene, 800, 600, ViewMargins{0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(view.px_per_m, 150.0);
  const PixelPoint a = WorldToPixel(view, 0.0, 0.0);
  const PixelPoint b = WorldToPixel(view, 2.0, 4.0);
  EXPECT_DOUBLE_EQ(b.x_px - a.x_px, 300.0);
  EXPECT_DOUBLE_EQ(a.y_px - b.y_px, 600.0);
  EXPECT_DOUBLE_EQ(a.x_px, 250.0);
}

TEST(View, PixelToWorldInvertsWorldToPixel) {
  Scene scene;
  scene.pond = {{-3.0, 1.0}, {4.0, -2.0}, {5.0, 6.0}};
  const View view = FitView(scene, 640, 480);
  for (const geom::Vec2& p : {geom::Vec2{0.0, 0.0}, geom::Vec2{-3.0, 1.0}, geom::Vec2{4.5, 5.5}}) {
    const PixelPoint px = WorldToPixel(view, p.x, p.y);
    const geom::Vec2 back = PixelToWorld(view, px.x_px, px.y_px);
    EXPECT_NEAR(back.x, p.x, 1e-9);
    EXPECT_NEAR(back.y, p.y, 1e-9);
  }
}

TEST(View, BoundsFallBackWhenThereIsNoPond) {
  Scene scene;
  EXPECT_DOUBLE_EQ(SceneBounds(scene).max_x_m, 1.0);
  scene.agents = {testing::MakeAgent(1, 3.0, 4.0, 0.0)};
  WorldBounds one = SceneBounds(scene);
  EXPECT_DOUBLE_EQ(one.min_x_m, 2.5);
  EXPECT_DOUBLE_EQ(one.max_y_m, 4.5);
  scene.field.spec.origin.x = -1.0;
  scene.field.spec.cell_m = 0.5;
  scene.field.spec.nx = 4;
  scene.field.spec.ny = 2;
  WorldBounds with_field = SceneBounds(scene);
  EXPECT_DOUBLE_EQ(with_field.min_x_m, -1.0);
  EXPECT_DOUBLE_EQ(with_field.max_x_m, 3.0);
  EXPECT_DOUBLE_EQ(with_field.min_y_m, 0.0);
}

TEST(View, BadFrameOrMarginsThrow) {
  const WorldBounds bounds;
  EXPECT_THROW(FitView(bounds, 15, 100), std::invalid_argument);
  EXPECT_THROW(FitView(bounds, 100, 8193), std::invalid_argument);
  EXPECT_THROW(FitView(bounds, 100, 100, ViewMargins{50, 50, 0, 0}), std::invalid_argument);
  EXPECT_THROW(FitView(bounds, 100, 100, ViewMargins{-1, 0, 0, 0}), std::invalid_argument);
  EXPECT_NO_THROW(FitView(bounds, 16, 8192, ViewMargins{0, 0, 0, 0}));
}

}  // namespace
}  // namespace swima::render
