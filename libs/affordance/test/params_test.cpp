// The affordance layer's parameters through the core params facility: the data files read back,
// a JSON echo read again as YAML gives the same values, a partial document overrides only its
// keys, and unknown keys or out-of-range values name file, line and key.
#include <gtest/gtest.h>

#include "manava/affordance/affordance_params.h"
#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava_build_paths.h"

namespace manava::affordance {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  writeFileAtomic(path, text);
  return path;
}

TEST(AffordanceParams, DataFilesEchoAndReadBack) {
  const AffordanceLayerParams p = dataLayerParams(MANAVA_DATA_DIR);
  EXPECT_EQ(p.grasps.max_grasps, 80);
  EXPECT_DOUBLE_EQ(p.agent.carry_limit_kg.at("pr2"), 1.8);
  EXPECT_NEAR(p.agent.hold_match_angle, deg2rad(45), 1e-12);
  EXPECT_DOUBLE_EQ(p.tasks.grow_factor, 2.0);
  const nlohmann::json echo = params::toJson(p);
  EXPECT_DOUBLE_EQ(echo["agent"]["hold_match_angle_deg"].get<double>(), 45.0);  // file units
  EXPECT_TRUE(params::validate(p).empty());
  // The echo is YAML too: reading it over the built-in defaults gives the same document.
  const AffordanceLayerParams back = loadLayerParams(write("echo.yaml", echo.dump()), AffordanceLayerParams{});
  EXPECT_EQ(params::toJson(back), echo);
}

TEST(AffordanceParams, PartialDocumentOverridesItsKeysOnly) {
  const AffordanceLayerParams base = dataLayerParams(MANAVA_DATA_DIR);
  const AffordanceLayerParams p =
      loadLayerParams(write("partial.yaml", "tasks: {grow_factor: 1.0}\nagent: {carry_limit_kg: {pr2: 2.5}}\n"), base);
  EXPECT_DOUBLE_EQ(p.tasks.grow_factor, 1.0);
  EXPECT_DOUBLE_EQ(p.tasks.shrink_factor, base.tasks.shrink_factor);
  EXPECT_DOUBLE_EQ(p.agent.carry_limit_kg.at("pr2"), 2.5);
  EXPECT_DOUBLE_EQ(p.agent.carry_limit_kg.at("human"), base.agent.carry_limit_kg.at("human"));
  EXPECT_EQ(p.grasps.max_grasps, base.grasps.max_grasps);
}

TEST(AffordanceParams, BadDocumentsNameLineAndKey) {
  const AffordanceLayerParams base;
  auto message = [&](const std::string& text) {
    try {
      loadLayerParams(write("bad.yaml", text), base);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = message("grasps:\n  max_grasp: 10\n");
  EXPECT_NE(unknown.find("max_grasp"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(":2:"), std::string::npos) << unknown;
  const std::string range = message("agent:\n  hold_match_angle_deg: 200\n");
  EXPECT_NE(range.find("hold_match_angle_deg"), std::string::npos) << range;
  const std::string negative = message("agent: {carry_limit_kg: {human: -1}}\n");
  EXPECT_NE(negative.find("human"), std::string::npos) << negative;
  EXPECT_NE(message("tasks: {grow_factor: -2}\n").find("grow_factor"), std::string::npos);
}

}  // namespace
}  // namespace manava::affordance
