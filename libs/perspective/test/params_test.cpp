// PerspectiveParams as data: data/perspective/params.yaml spells out exactly the defaults, and
// the reader rejects unknown keys and out-of-range values with file, line and key.
#include <gtest/gtest.h>

#include "manava/core/file_io.h"
#include "manava/perspective/perspective_params.h"

namespace manava::perspective {
namespace {

TEST(PerspectiveParamsFile, BundledFileIsTheDefaults) {
  const PerspectiveParams p = loadPerspectiveParams(dataDir() / "perspective" / "params.yaml");
  const PerspectiveParams d;
  EXPECT_EQ(params::toJson(p).dump(), params::toJson(d).dump());
  EXPECT_NEAR(p.lean_step_rad, deg2rad(5.0), 1e-12);
  EXPECT_NEAR(p.reach_windows.at("jido").back_rad, deg2rad(150.0), 1e-12);
  EXPECT_TRUE(p.validate().empty());
}

TEST(PerspectiveParamsFile, OverridesAndErrors) {
  PerspectiveParams p;
  params::readYaml(parseYamlString("max_view_distance_m: 2\nreach_windows: {pr2: {back_deg: 80}}\n", "p.yaml"), p);
  EXPECT_DOUBLE_EQ(p.max_view_distance, 2.0);
  EXPECT_NEAR(p.reach_windows.at("pr2").back_rad, deg2rad(80.0), 1e-12);
  EXPECT_EQ(p.reach_windows.count("human"), 1u);  // defaults kept
  const auto error = [](const std::string& text) {
    try {
      PerspectiveParams q;
      params::readYaml(parseYamlString(text, "p.yaml"), q);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("grid:\n  sample_fraction: 1.5\n"),
            "p.yaml:2:20: key 'grid.sample_fraction': expected a number in [0.05, 1], got 1.5");
  EXPECT_EQ(error("max_view_distance: 3\n")
                .rfind("p.yaml:1:1: key 'max_view_distance': expected one of the keys grid, max_view_distance_m", 0),
            0u);
  PerspectiveParams bad;
  bad.lean_step_rad = 0.0;
  ASSERT_EQ(bad.validate().size(), 1u);
  EXPECT_EQ(bad.validate()[0], "lean_step_deg: expected a number in (0, 45] deg, got 0 deg");
}

}  // namespace
}  // namespace manava::perspective
