// map.png reads map_estimate.csv on the grid the server wrote it on (issue #17 item 3: it
// assumed 0.05 m cells, so a pond wider than 25 m, whose map has coarser cells, was drawn at
// the wrong scale). Real parts: the mission loader, the server's map writer, the reader.
#include "cli/map_png.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mission/load_mission.h"
#include "mission_server/mapping_output.h"
#include "mission_server/sample_store.h"

namespace swima::cli {
namespace {

// A 60 m x 30 m tank, a 58 m x 28 m region: the map's cells are max(0.05, 58 / 500) = 0.116 m.
constexpr const char* kWidePond = R"(name: wide_pond
seed: 1
pond:
  boundary:
    - [0.0, 0.0]
    - [60.0, 0.0]
    - [60.0, 30.0]
    - [0.0, 30.0]
agents:
  placement:
    rule: explicit
    poses:
      - [1.0, 1.0, 0]
pollution:
  sources:
    - name: dye
      position: [20.0, 10.0]
      strength: 1.0
      spread_m: 2.0
survey:
  region:
    rectangle:
      min: [1.0, 1.0]
      max: [59.0, 29.0]
  swath_m: 0.5
end:
  max_time_s: 60
)";

class MapPngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("swima_map_png_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }  // made by SetUp
  std::filesystem::path dir_;
};

TEST_F(MapPngTest, WidePondIsReadOnTheGridTheServerWrote) {
  const mission::Mission m = mission::ParseMission(kWidePond, "wide_pond.yaml");
  server::WriteMapOutputs(m, server::SampleStore(1), dir_.string());  // no samples: the prior
  const auto fields = ReadMapFields(m, dir_.string(), m.end.max_time_s);
  ASSERT_TRUE(fields.has_value());
  const geom::GridSpec& spec = (*fields)[0].spec;
  EXPECT_DOUBLE_EQ(spec.cell_m, 58.0 / 500.0);  // 0.05 before the fix
  EXPECT_EQ(spec.nx, 500);
  EXPECT_EQ(spec.ny, 242);  // ceil(28 / 0.116)
  // every in-region row of the file lands on the cell whose centre it names
  std::ifstream f(dir_ / "map_estimate.csv");
  std::string line;
  std::getline(f, line);
  size_t rows = 0;
  while (std::getline(f, line)) {
    int ix = 0, iy = 0, in = 0;
    double x = 0, y = 0, mean = 0, var = 0;
    ASSERT_EQ(
        std::sscanf(line.c_str(), "%d,%d,%lf,%lf,%d,%lf,%lf", &ix, &iy, &x, &y, &in, &mean, &var),
        7);
    const geom::Vec2 c = spec.CellCentre(ix, iy);
    ASSERT_NEAR(c.x, x, 1e-4) << line;  // the file prints 4 decimals
    ASSERT_NEAR(c.y, y, 1e-4) << line;
    if (in) {
      ASSERT_FLOAT_EQ((*fields)[0].values[spec.Index(ix, iy)], static_cast<float>(mean)) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, spec.size());
  // the panels span the region's box, not a 0.05 m-cell corner of it
  EXPECT_NEAR(spec.origin.x + spec.nx * spec.cell_m, 59.0, spec.cell_m);
  EXPECT_NEAR(spec.origin.y + spec.ny * spec.cell_m, 29.0, spec.cell_m);
}

TEST_F(MapPngTest, WritesTheThreePanels) {
  const mission::Mission m = mission::ParseMission(kWidePond, "wide_pond.yaml");
  server::WriteMapOutputs(m, server::SampleStore(1), dir_.string());
  WriteMapPng(m, dir_.string(), m.end.max_time_s);
  EXPECT_GT(std::filesystem::file_size(dir_ / "map.png"), 1000u);
}

TEST_F(MapPngTest, NoFileNoFields) {
  const mission::Mission m = mission::ParseMission(kWidePond, "wide_pond.yaml");
  EXPECT_FALSE(ReadMapFields(m, dir_.string(), m.end.max_time_s).has_value());
}

}  // namespace
}  // namespace swima::cli
