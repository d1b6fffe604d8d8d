// Occupancy grids: the real map_server maps of ../shared/datasets/maps (cell
// counts and known occupied and free coordinates, computed from the PGM pixels
// independently), JSON grids, the occupied boxes, and bad map files.
#include "collision/occupancy_map.h"

#include <gtest/gtest.h>

#include <fstream>

namespace tebvs {
namespace {

struct RealMap {
  const char* folder;
  int size;  // square, pixels
  double origin;
  int occupied, free, unknown;
  int occ_col, occ_row, free_col, free_row;  // image pixel (row 0 = top)
};

const RealMap kMaps[] = {
    {"mrpb_maze", 600, -15, 16170, 327668, 16162, 244, 318, 74, 298},
    {"mrpb_narrow_graph", 280, -7, 4300, 66160, 7940, 188, 128, 234, 133},
    {"mrpb_office01add", 280, -7, 3758, 70911, 3731, 249, 154, 84, 138},
    {"mrpb_room02", 360, -9, 4287, 121062, 4251, 343, 174, 122, 180},
    {"turtlebot3_world", 384, -10, 870, 7903, 138683, 180, 184, 242, 183},
};

class RealMapTest : public ::testing::TestWithParam<RealMap> {};

TEST_P(RealMapTest, LoadsWithTheRightCellsAndCoordinates) {
  const RealMap& m = GetParam();
  const std::string yaml = std::string(TEBVS_SHARED_DIR) + "/datasets/maps/" +
                           m.folder + "/map.yaml";
  if (!std::ifstream(yaml)) GTEST_SKIP() << "no " << yaml;
  StatusOr<OccupancyGrid> g = LoadRosMap(yaml);
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g->width, m.size);
  EXPECT_EQ(g->height, m.size);
  EXPECT_EQ(g->resolution, 0.05);
  EXPECT_EQ(g->origin.x, m.origin);
  int occ = 0, fr = 0, unk = 0;
  for (int8_t c : g->data) (c == 100 ? occ : c == 0 ? fr : unk)++;
  EXPECT_EQ(occ, m.occupied);
  EXPECT_EQ(fr, m.free);
  EXPECT_EQ(unk, m.unknown);
  // Pixel (col, row) with row 0 at the top covers x = origin + (col + 0.5) res
  // and y = origin + (size - 1 - row + 0.5) res.
  auto at = [&](int col, int row) {
    int c, r;
    const double x = m.origin + (col + 0.5) * 0.05,
                 y = m.origin + (m.size - 1 - row + 0.5) * 0.05;
    EXPECT_TRUE(g->CellOf(x, y, &c, &r));
    return g->At(c, r);
  };
  EXPECT_EQ(at(m.occ_col, m.occ_row), 100);
  EXPECT_EQ(at(m.free_col, m.free_row), 0);
  int c, r;
  EXPECT_FALSE(g->CellOf(m.origin - 0.01, 0, &c, &r));
  // Occupied boxes cover exactly the occupied cells.
  double area = 0;
  for (const ConvexShape& b : OccupiedBoxes(*g, false)) {
    area += (b.vertices[2].x - b.vertices[0].x) *
            (b.vertices[2].y - b.vertices[0].y);
  }
  EXPECT_NEAR(area, m.occupied * 0.05 * 0.05, 1e-9);
  EXPECT_LT(OccupiedBoxes(*g, false).size(),
            static_cast<size_t>(m.occupied));  // runs merged
  double with_unknown = 0;
  for (const ConvexShape& b : OccupiedBoxes(*g, true)) {
    with_unknown += (b.vertices[2].x - b.vertices[0].x) *
                    (b.vertices[2].y - b.vertices[0].y);
  }
  EXPECT_NEAR(with_unknown, (m.occupied + m.unknown) * 0.05 * 0.05, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(SharedDatasets, RealMapTest,
                         ::testing::ValuesIn(kMaps), [](const auto& info) {
                           return std::string(info.param.folder);
                         });

TEST(OccupiedBoxes, MergesRunsOfAJsonGrid) {
  MapSpec spec;
  spec.resolution = 0.5;
  spec.origin = {1.0, 2.0};
  spec.width = 4;
  spec.height = 2;
  spec.data = {0, 100, 100, 0, -1, 0, 0, 100};
  const OccupancyGrid g = GridFromSpec(spec);
  const auto boxes = OccupiedBoxes(g, false);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_EQ(boxes[0].vertices[0].x, 1.5);  // cells 1-2 of row 0
  EXPECT_EQ(boxes[0].vertices[2].x, 2.5);
  EXPECT_EQ(boxes[0].vertices[2].y, 2.5);
  EXPECT_EQ(boxes[1].vertices[0].y, 2.5);        // row 1
  EXPECT_EQ(OccupiedBoxes(g, true).size(), 3u);  // the unknown cell too
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LoadRosMap, BadFilesAreClearErrors) {
  const std::string pgm = Write("tebvs_ok.pgm", "P2\n2 1\n255\n0 254\n");
  auto msg = [](const std::string& path) {
    return LoadRosMap(path).status().message();
  };
  const std::string ok =
      Write("tebvs_ok.yaml",
            "image: tebvs_ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  StatusOr<OccupancyGrid> g = LoadRosMap(ok);
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g->data, (std::vector<int8_t>{100, 0}));
  EXPECT_EQ(msg("/nonexistent/map.yaml"),
            "/nonexistent/map.yaml: cannot open map file");
  // A map.yaml that names a folder (it aborted the program).
  EXPECT_NE(msg(::testing::TempDir()).find("is a directory"),
            std::string::npos);
  std::string y =
      Write("tebvs_nores.yaml", "image: tebvs_ok.pgm\norigin: [0, 0, 0]\n");
  EXPECT_EQ(msg(y), y + ": missing key 'resolution'");
  y = Write("tebvs_noimg.yaml",
            "image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(msg(y), ::testing::TempDir() + "/missing.pgm: cannot open image");
  y = Write("tebvs_yaw.yaml",
            "image: tebvs_ok.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n");
  EXPECT_EQ(msg(y), y + ": origin: a rotated map (yaw != 0) is not supported");
  y = Write("tebvs_bad.yaml", "image: [unclosed\n");
  EXPECT_EQ(msg(y).rfind(y + ": invalid YAML: ", 0), 0u) << msg(y);
  y = Write("tebvs_type.yaml",
            "image: tebvs_ok.pgm\nresolution: fine\norigin: [0, 0, 0]\n");
  EXPECT_EQ(msg(y).rfind(y + ": wrong type", 0), 0u) << msg(y);
  const std::string short_pgm = Write("tebvs_short.pgm", "P5\n4 4\n255\nab");
  y = Write("tebvs_short.yaml",
            "image: tebvs_short.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(msg(y), short_pgm + ": image data shorter than 4 x 4");
  Write("tebvs_txt.pgm", "hello");
  y = Write("tebvs_txt.yaml",
            "image: tebvs_txt.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(msg(y), ::testing::TempDir() +
                        "/tebvs_txt.pgm: expected a PGM image (P5 or P2)");
}

// ASCII pixels are whole numbers 0..maxval; binary ones at most maxval.
TEST(ParsePgm, RejectsBadPixelsAndCountsPixels) {
  int w = 0, h = 0;
  std::vector<int> px;
  ASSERT_TRUE(
      ParsePgm("P2\n# comment\n3 1\n10\n0 5 10\n", "m", &w, &h, &px).ok());
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 1);
  EXPECT_EQ(px, (std::vector<int>{0, 128, 255}));
  for (const char* bad : {"P2\n2 1\n255\n0 x\n", "P2\n2 1\n255\n0 -4\n",
                          "P2\n2 1\n255\n0 256\n", "P2\n2 1\n255\n0 12ab\n"}) {
    Status s = ParsePgm(bad, "m", &w, &h, &px);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("m: pixel 1: expected a whole number 0..255"),
              std::string::npos)
        << s.message();
  }
  Status above = ParsePgm(std::string("P5\n2 1\n100\n") + char(5) + char(200),
                          "m", &w, &h, &px);
  EXPECT_EQ(above.message(), "m: pixel 1 is 200, above maxval 100");
  Status huge = ParsePgm("P5\n5000 5000\n255\n", "m", &w, &h, &px);
  EXPECT_NE(huge.message().find("more than the 16777216 map cells"),
            std::string::npos);
}

}  // namespace
}  // namespace tebvs
