// The bad-stream corpus: each file in bad_streams/ must fail with the message in expected.txt
// (after the file name), read against the default scene — the checks `manava facts --stream` runs
// before printing anything.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"
#include "manava_build_paths.h"

namespace manava::world {
namespace {

namespace fs = std::filesystem;

TEST(BadStreamCorpus, EveryFileFailsWithItsMessage) {
  const fs::path dir = fs::path(MANAVA_SOURCE_DIR) / "libs/world/test/bad_streams";
  std::map<std::string, std::string> expected;
  std::ifstream in(dir / "expected.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar = line.find('|');
    ASSERT_NE(bar, std::string::npos) << line;
    expected[line.substr(0, bar)] = line.substr(bar + 1);
  }
  const Scene scene = loadScene(defaultScenePath());
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".jsonl") continue;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << name << " has no line in expected.txt";
    try {
      validateWorldStream(scene, loadWorldStream(entry.path()), entry.path().string());
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), entry.path().string() + expected[name]) << name;
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(expected.size()));
  EXPECT_GE(checked, 8);
}

}  // namespace
}  // namespace manava::world
