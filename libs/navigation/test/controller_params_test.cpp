// SafetyParams, ControllerParams, CrowdPlannerParams (and the tracker, DWA, social-force robot
// settings) are data: read from YAML strictly, echoed as JSON, the echo reads back the same.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/navigation/controllers.h"

namespace manava::navigation {
namespace {

namespace fs = std::filesystem;

/// Equal up to rounding of the degree conversion (numbers within 1e-12 relative).
void expectSameJson(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json fa = a.flatten(), fb = b.flatten();
  ASSERT_EQ(fa.size(), fb.size());
  for (auto it = fa.begin(); it != fa.end(); ++it) {
    ASSERT_TRUE(fb.contains(it.key())) << it.key();
    const nlohmann::json& y = fb[it.key()];
    if (it->is_number() && y.is_number()) {
      const double x = it->get<double>(), z = y.get<double>();
      EXPECT_NEAR(x, z, 1e-12 * std::max(1.0, std::abs(x))) << it.key();
    } else {
      EXPECT_EQ(*it, y) << it.key();
    }
  }
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("manava_ctl_params_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(ControllerParams, AFileOverridesNestedFieldsAndKeepsTheRest) {
  const fs::path p = write("ok.yaml",
                           "check_period_s: 0.3\n"
                           "safety:\n  comfort_gap_m: 0.8\n  social: false\n"
                           "crowd:\n  planner:\n    max_expansions: 1234\n    max_turn_deg: 90\n"
                           "tracker:\n  lookahead_m: 0.7\n");
  const ControllerParams c = loadControllerParams(p);
  EXPECT_DOUBLE_EQ(c.check_period_s, 0.3);
  EXPECT_DOUBLE_EQ(c.safety.comfort_gap_m, 0.8);
  EXPECT_FALSE(c.safety.social);
  EXPECT_EQ(c.crowd.planner.max_expansions, 1234);
  EXPECT_NEAR(c.crowd.planner.max_turn_rad, kPi / 2, 1e-12);  // degrees in files, radians in code
  EXPECT_DOUBLE_EQ(c.tracker.lookahead_m, 0.7);
  const ControllerParams d;
  EXPECT_DOUBLE_EQ(c.safety.horizon_s, d.safety.horizon_s);  // untouched keys keep the defaults
  EXPECT_DOUBLE_EQ(c.dwa.horizon_s, d.dwa.horizon_s);
  fs::remove(p);
}

TEST(ControllerParams, UnknownKeysAndOutOfRangeValuesNameFileLineAndKey) {
  const fs::path unknown = write("unknown.yaml", "safety:\n  comfort_gap: 0.8\n");
  try {
    loadControllerParams(unknown);
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const InputError& e) {
    const std::string m = e.formatAll();
    EXPECT_NE(m.find("unknown.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("comfort_gap"), std::string::npos) << m;
  }
  const fs::path bad = write("bad.yaml", "plan_deadline_s: -1\ncrowd:\n  planner:\n    step_s: 0\n");
  try {
    loadControllerParams(bad);
    ADD_FAILURE() << "out-of-range values were accepted";
  } catch (const InputError& e) {
    const std::string m = e.formatAll();
    EXPECT_NE(m.find("plan_deadline_s"), std::string::npos) << m;
    EXPECT_NE(m.find("crowd.planner.step_s"), std::string::npos) << m;
  }
  fs::remove(unknown);
  fs::remove(bad);
}

TEST(ControllerParams, TheJsonEchoReadsBackAsTheSameParameters) {
  ControllerParams c;
  c.safety.gap_weight = 4.5;
  c.crowd.planner.max_turn_rad = 1.0;
  const fs::path p = write("echo.yaml", params::toJson(c).dump(2));
  const ControllerParams back = loadControllerParams(p);
  EXPECT_DOUBLE_EQ(back.safety.gap_weight, 4.5);
  EXPECT_NEAR(back.crowd.planner.max_turn_rad, 1.0, 1e-12);
  expectSameJson(params::toJson(back), params::toJson(c));
  fs::remove(p);
}

// The bundled file lists every key at its default (so `--params` users see them all).
TEST(ControllerParams, BundledFileHoldsTheDefaults) {
  const fs::path bundled = dataDir() / "navigation" / "controller.yaml";
  ASSERT_TRUE(fs::exists(bundled));
  expectSameJson(params::toJson(loadControllerParams(bundled)), params::toJson(ControllerParams{}));
  std::vector<std::string> keys = params::keys<ControllerParams>();
  EXPECT_GT(keys.size(), 60u);
}

}  // namespace
}  // namespace manava::navigation
