// ROS map loader: good maps round-trip; bad input names the file, the line and the key.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "manava/core/error.h"
#include "manava/navigation/grid_map.h"

namespace manava::navigation {
namespace {

namespace fs = std::filesystem;

class MapLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("manava_map_loader_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write("map.pgm", std::string("P5\n3 2\n255\n") + std::string("\xfe\x00\xcd\xfe\xfe\xfe", 6));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  /// The message of the InputError thrown by loading `yaml`, or "" when it loads.
  std::string errorOf(const std::string& yaml) {
    const fs::path p = write("map.yaml", yaml);
    try {
      loadRosMap(p);
    } catch (const InputError& e) {
      return e.formatAll();
    }
    return "";
  }
  fs::path dir_;
};

constexpr const char* kGood =
    "image: map.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: "
    "0.196\n";

TEST_F(MapLoader, GoodMapReadsCellsRowFlipped) {
  const fs::path p = write("map.yaml", kGood);
  const OccupancyGrid g = loadRosMap(p);
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(g.origin().x(), -1.0);
  // Image row 0 (254, 0, 205) is the top row y = 1: free, occupied, unknown.
  EXPECT_EQ(g.at(Cell{0, 1}), CellState::kFree);
  EXPECT_EQ(g.at(Cell{1, 1}), CellState::kOccupied);
  EXPECT_EQ(g.at(Cell{2, 1}), CellState::kUnknown);
  EXPECT_EQ(g.at(Cell{1, 0}), CellState::kFree);
}

TEST_F(MapLoader, MissingKeyNamesFileAndKey) {
  const std::string msg = errorOf("image: map.pgm\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(msg.find("map.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("resolution"), std::string::npos) << msg;
}

TEST_F(MapLoader, BadValueNamesItsLine) {
  const std::string msg =
      errorOf("image: map.pgm\norigin: [0, 0, 0]\nresolution: -0.05\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(msg.find("map.yaml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("resolution"), std::string::npos) << msg;
}

TEST_F(MapLoader, ThresholdsOutOfOrderAndUnknownKeysAreErrors) {
  const std::string thresh =
      errorOf("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.3\nfree_thresh: 0.5\n");
  EXPECT_NE(thresh.find("map.yaml:5"), std::string::npos) << thresh;
  EXPECT_NE(thresh.find("free_thresh"), std::string::npos) << thresh;
  const std::string unknown = errorOf(std::string(kGood) + "resolutoin: 0.1\n");
  EXPECT_NE(unknown.find("resolutoin"), std::string::npos) << unknown;
  const std::string yaw =
      errorOf("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(yaw.find("origin"), std::string::npos) << yaw;
}

TEST_F(MapLoader, MissingOrBrokenImageNamesTheImage) {
  const std::string missing =
      errorOf("image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(missing.find("nowhere.pgm"), std::string::npos) << missing;
  EXPECT_NE(missing.find("map.yaml:1"), std::string::npos) << missing;           // the `image` key's line
  write("map.pgm", std::string("P5\n3 2\n255\n") + std::string("\xfe\x00", 2));  // 2 of 6 pixel bytes
  const std::string truncated = errorOf(kGood);
  EXPECT_NE(truncated.find("map.pgm"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("6 bytes of pixel data"), std::string::npos) << truncated;
  write("map.pgm", "JPEG");
  const std::string magic = errorOf(kGood);
  EXPECT_NE(magic.find("P2 or P5"), std::string::npos) << magic;
}

// A PGM header is checked against the file's size before the raster is allocated: a header of
// 2147483647 x 2147483647 or 50000 x 50000 over 1 KB of data is an InputError at once (it was a
// bad_alloc, or 13 s and 2.4 GB before the right error).
TEST_F(MapLoader, PgmHeaderLargerThanTheFileFailsBeforeAllocating) {
  const std::string kb(1024, '\x7f');
  const auto started = std::chrono::steady_clock::now();
  write("map.pgm", "P5\n2147483647 2147483647\n255\n" + kb);
  const std::string huge = errorOf(kGood);
  EXPECT_NE(huge.find("map.pgm"), std::string::npos) << huge;
  EXPECT_NE(huge.find("below 10^9"), std::string::npos) << huge;
  write("map.pgm", "P5\n50000 50000\n255\n" + kb);
  const std::string big = errorOf(kGood);
  EXPECT_NE(big.find("2500000000 bytes of pixel data"), std::string::npos) << big;
  EXPECT_NE(big.find("got 1024 bytes"), std::string::npos) << big;
  write("map.pgm", "P2\n50000 50000\n255\n0 0 0 0\n");
  const std::string ascii = errorOf(kGood);
  EXPECT_NE(ascii.find("50000x50000 pixels"), std::string::npos) << ascii;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_LT(seconds, 1.0) << "the header must be rejected before the raster is allocated or read";
}

TEST_F(MapLoader, WriteThenReadRoundTrips) {
  OccupancyGrid g(7, 5, 0.1, Vec2(1.0, -2.0));
  g.set({2, 3}, CellState::kOccupied);
  g.set({6, 0}, CellState::kUnknown);
  writeRosMap(g, dir_ / "out.yaml");
  const OccupancyGrid r = loadRosMap(dir_ / "out.yaml");
  ASSERT_EQ(r.width(), 7);
  ASSERT_EQ(r.height(), 5);
  for (int i = 0; i < static_cast<int>(g.size()); ++i) EXPECT_EQ(r.at(i), g.at(i)) << i;
  EXPECT_NEAR(r.origin().y(), -2.0, 1e-12);
}

}  // namespace
}  // namespace manava::navigation
