#include "manava/core/yaml_input.h"

#include <gtest/gtest.h>

namespace manava {
namespace {

std::string errorOf(const std::string& text, void (*f)(const YamlValue&)) {
  try {
    f(parseYamlString(text, "t.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlInput, MissingKeyNamesPathAndLine) {
  const auto msg = errorOf("a:\n  b: 1\n", [](const YamlValue& v) { v.at("a").at("c"); });
  EXPECT_EQ(msg, "t.yaml:2:3: key 'a.c': expected a value (required key is missing)");
}

TEST(YamlInput, UnknownKeyListsAllowed) {
  const auto msg = errorOf("x: 1\ny: 2\n", [](const YamlValue& v) { v.allowOnly({"x"}); });
  EXPECT_EQ(msg, "t.yaml:2:1: key 'y': expected one of the keys x, got unknown key 'y'");
}

TEST(YamlInput, NonFiniteRejected) {
  const auto msg = errorOf("v: .nan\n", [](const YamlValue& v) { v.at("v").asDouble(); });
  EXPECT_EQ(msg, "t.yaml:1:4: key 'v': expected a finite number, got '.nan'");
}

TEST(YamlInput, WrongLengthVector) {
  const auto msg = errorOf("v: [1, 2]\n", [](const YamlValue& v) { v.at("v").asVec3(); });
  EXPECT_EQ(msg, "t.yaml:1:4: key 'v': expected a list of 3 numbers, got a list of 2");
}

TEST(YamlInput, SequencePathsAreIndexed) {
  const auto msg = errorOf("l:\n  - 1\n  - abc\n", [](const YamlValue& v) { v.at("l")[1].asDouble(); });
  EXPECT_EQ(msg, "t.yaml:3:5: key 'l[1]': expected a number, got 'abc'");
}

TEST(YamlInput, SyntaxErrorHasLine) {
  const auto msg = errorOf("a: [1, 2\nb: 3\n", [](const YamlValue&) {});
  EXPECT_NE(msg.find("t.yaml:"), std::string::npos);
  EXPECT_NE(msg.find("expected valid YAML"), std::string::npos);
}

TEST(YamlInput, GoodValuesRead) {
  auto v = parseYamlString("p: 2.5\nn: -1\ns: hi\nb: true\n", "t.yaml");
  EXPECT_DOUBLE_EQ(v.at("p").asPositive(), 2.5);
  EXPECT_EQ(v.at("n").asInt(), -1);
  EXPECT_EQ(v.at("s").asString(), "hi");
  EXPECT_TRUE(v.at("b").asBool());
}

}  // namespace
}  // namespace manava
