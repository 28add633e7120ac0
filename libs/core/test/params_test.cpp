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

// A flat struct whose file groups fields in sections, with an alias key and a list spelling.
struct Flat {
  double nominal_mps = 0.7;
  double fetch_mps = 0.45;
  double left_m = 1.0;
  double right_m = 1.0;
  Inner inner;
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("speeds", p, params::section([](auto& p, auto&& v) {
        v("nominal_mps", p.nominal_mps, params::positive());
        v("fetch_mps", p.fetch_mps, params::positive());
      }));
    // side_m sets both sides; left_m / right_m after it override one.
    v("side_m", p, params::alias([](const YamlValue& y, auto& p, IssueCollector& issues) {
        params::detail::readAny(y, p.left_m, issues, params::positive());
        p.right_m = p.left_m;
      }));
    v("left_m", p.left_m, params::positive());
    v("right_m", p.right_m, params::positive());
    // [cell, layers] or the mapping.
    v("inner", p.inner, params::custom([](const YamlValue& y, Inner& in, IssueCollector& issues) {
        if (!y.isSequence()) return params::detail::readFields(y, in, issues);
        const auto n = y.asNumbers(2);
        in.cell = n[0];
        in.layers = static_cast<int>(n[1]);
      }));
  }
};

TEST(Params, SectionsAliasesAndCustomReaders) {
  Flat f;
  params::readYaml(parseYamlString("speeds: {fetch_mps: 0.5}\nside_m: 2\nright_m: 3\ninner: [0.1, 4]\n", "f.yaml"), f);
  EXPECT_DOUBLE_EQ(f.nominal_mps, 0.7);
  EXPECT_DOUBLE_EQ(f.fetch_mps, 0.5);
  EXPECT_DOUBLE_EQ(f.left_m, 2.0);
  EXPECT_DOUBLE_EQ(f.right_m, 3.0);
  EXPECT_DOUBLE_EQ(f.inner.cell, 0.1);
  EXPECT_EQ(f.inner.layers, 4);
  // The echo has the sections and the real fields, not the alias; it reads back to the same.
  const nlohmann::json j = params::toJson(f);
  EXPECT_DOUBLE_EQ(j.at("speeds").at("fetch_mps").get<double>(), 0.5);
  EXPECT_FALSE(j.contains("side_m"));
  EXPECT_EQ(j.at("inner").at("layers"), 4);
  Flat back;
  params::readYaml(parseYamlString(j.dump(), "echo.json"), back);
  EXPECT_EQ(params::toJson(back), j);
  const std::vector<std::string> keys = {"speeds.nominal_mps", "speeds.fetch_mps", "side_m", "left_m", "right_m",
                                         "inner.cell",         "inner.layers"};
  EXPECT_EQ(params::keys<Flat>(), keys);
  f.fetch_mps = 0;
  const auto bad = params::validate(f);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0], "speeds.fetch_mps: expected a number > 0, got 0");
  // Errors inside a section name the dotted key and the line.
  try {
    Flat g;
    params::readYaml(parseYamlString("speeds:\n  nominal_mps: -1\n  walk: 2\n", "f.yaml"), g);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatAll(),
              "f.yaml:3:3: key 'speeds.walk': expected one of the keys nominal_mps, fetch_mps, got unknown key 'walk'");
  }
  try {
    Flat g;
    params::readYaml(parseYamlString("speeds:\n  nominal_mps: -1\nside_m: 0\n", "f.yaml"), g);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string all = e.formatAll();
    EXPECT_NE(all.find("f.yaml:2:16: key 'speeds.nominal_mps': expected a number > 0, got -1"), std::string::npos)
        << all;
    EXPECT_NE(all.find("f.yaml:3:9: key 'side_m': expected a number > 0, got 0"), std::string::npos) << all;
  }
}

}  // namespace
}  // namespace manava
