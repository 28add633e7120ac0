#include "manava/core/params.h"

#include <gtest/gtest.h>

#include "manava/core/math.h"

namespace manava {
namespace {

enum class Mode { kFast, kCareful };

struct Window {
  double back_rad = deg2rad(90);
  double front_rad = deg2rad(60);
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("back_deg", p.back_rad, params::degrees(params::between(0, 180)));
    v("front_deg", p.front_rad, params::degrees(params::between(0, 180)));
  }
};

struct Inner {
  double cell = 0.05;
  int layers = 3;
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("cell", p.cell, params::positive());
    v("layers", p.layers, params::atLeast(1));
  }
};

struct Sample {
  double radius_m = 0.5;
  double fraction = 0.25;
  double offset = -1.0;
  bool enabled = true;
  std::string label = "default";
  Mode mode = Mode::kFast;
  Inner inner;
  std::map<std::string, Window> windows = {{"human", {deg2rad(120), deg2rad(60)}}};
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("radius_m", p.radius_m, params::positive());
    v("fraction", p.fraction, params::halfOpen(params::fraction()));
    v("offset", p.offset);
    v("enabled", p.enabled);
    v("label", p.label);
    v("mode", p.mode, params::names<Mode>({{"fast", Mode::kFast}, {"careful", Mode::kCareful}}));
    v("inner", p.inner);
    v("windows", p.windows);
  }
};

std::string readError(const std::string& text) {
  try {
    Sample s;
    params::readYaml(parseYamlString(text, "p.yaml"), s);
  } catch (const InputError& e) {
    return e.formatAll();
  }
  return "";
}

TEST(Params, AbsentKeysKeepDefaultsPresentOnesOverride) {
  Sample s;
  params::readYaml(parseYamlString("radius_m: 2\ninner:\n  layers: 7\nmode: careful\n", "p.yaml"), s);
  EXPECT_DOUBLE_EQ(s.radius_m, 2.0);
  EXPECT_EQ(s.inner.layers, 7);
  EXPECT_DOUBLE_EQ(s.inner.cell, 0.05);
  EXPECT_EQ(s.mode, Mode::kCareful);
  EXPECT_EQ(s.label, "default");
}

TEST(Params, DegreesInFilesRadiansInCode) {
  Sample s;
  params::readYaml(parseYamlString("windows:\n  human: {back_deg: 90}\n  jido: {front_deg: 45}\n", "p.yaml"), s);
  EXPECT_NEAR(s.windows.at("human").back_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(s.windows.at("human").front_rad, deg2rad(60), 1e-12);  // kept
  EXPECT_NEAR(s.windows.at("jido").front_rad, std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(s.windows.at("jido").back_rad, deg2rad(90), 1e-12);  // the struct's default
}

TEST(Params, UnknownKeyNamesLineAndAllowedKeys) {
  EXPECT_EQ(readError("radius_m: 1\ninner:\n  cells: 2\n"),
            "p.yaml:3:3: key 'inner.cells': expected one of the keys cell, layers, got unknown key 'cells'");
}

TEST(Params, EveryOutOfRangeValueIsReportedWithItsLine) {
  const std::string all =
      readError("radius_m: 0\nfraction: 1\ninner:\n  layers: 0\nwindows:\n  human: {back_deg: 200}\n");
  EXPECT_NE(all.find("p.yaml:1:11: key 'radius_m': expected a number > 0, got 0"), std::string::npos) << all;
  EXPECT_NE(all.find("p.yaml:2:11: key 'fraction': expected a number in [0, 1), got 1"), std::string::npos) << all;
  EXPECT_NE(all.find("p.yaml:4:11: key 'inner.layers': expected an integer >= 1, got 0"), std::string::npos) << all;
  EXPECT_NE(all.find("key 'windows.human.back_deg': expected a number in [0, 180] deg, got 200 deg"), std::string::npos)
      << all;
}

TEST(Params, WrongTypesAndEnumSpellings) {
  EXPECT_EQ(readError("inner:\n  layers: 2.5\n"), "p.yaml:2:11: key 'inner.layers': expected an integer, got '2.5'");
  EXPECT_EQ(readError("mode: slow\n"), "p.yaml:1:7: key 'mode': expected one of fast, careful, got 'slow'");
  EXPECT_EQ(readError("enabled: maybe\n"), "p.yaml:1:10: key 'enabled': expected true or false, got 'maybe'");
  EXPECT_EQ(readError("inner: 3\n"), "p.yaml:1:8: key 'inner': expected a mapping of parameters, got '3'");
}

TEST(Params, JsonEchoUsesFileKeysAndUnitsAndReadsBack) {
  Sample s;
  s.radius_m = 1.5;
  s.mode = Mode::kCareful;
  s.windows["pr2"] = {deg2rad(30), deg2rad(10)};
  const nlohmann::json j = params::toJson(s);
  EXPECT_DOUBLE_EQ(j.at("radius_m").get<double>(), 1.5);
  EXPECT_EQ(j.at("mode"), "careful");
  EXPECT_NEAR(j.at("windows").at("human").at("back_deg").get<double>(), 120.0, 1e-9);
  EXPECT_EQ(j.at("inner").at("layers"), 3);
  EXPECT_EQ(j.at("enabled"), true);
  // JSON is YAML: the echo read into a default struct reproduces every field.
  Sample back;
  back.windows.clear();
  params::readYaml(parseYamlString(j.dump(), "echo.json"), back);
  EXPECT_EQ(params::toJson(back), j);
  EXPECT_NEAR(back.windows.at("pr2").back_rad, deg2rad(30), 1e-12);
}

TEST(Params, ValidateListsEveryBadFieldByDottedKey) {
  Sample s;
  EXPECT_TRUE(params::validate(s).empty());
  s.radius_m = -1;
  s.inner.cell = 0;
  s.windows["human"].front_rad = deg2rad(270);
  s.offset = std::numeric_limits<double>::quiet_NaN();
  const auto bad = params::validate(s);
  ASSERT_EQ(bad.size(), 4u);
  EXPECT_EQ(bad[0], "radius_m: expected a number > 0, got -1");
  EXPECT_EQ(bad[1], "offset: expected a finite number, got nan");
  EXPECT_EQ(bad[2], "inner.cell: expected a number > 0, got 0");
  EXPECT_EQ(bad[3], "windows.human.front_deg: expected a number in [0, 180] deg, got 270 deg");
}

TEST(Params, KeysListsDottedFieldsInOrder) {
  const auto k = params::keys<Sample>();
  const std::vector<std::string> expected = {"radius_m", "fraction",   "offset",       "enabled", "label",
                                             "mode",     "inner.cell", "inner.layers", "windows"};
  EXPECT_EQ(k, expected);
}

}  // namespace
}  // namespace manava
