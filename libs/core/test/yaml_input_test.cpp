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

TEST(YamlInput, DuplicateKeysAreRefusedAtTheSecond) {
  const auto msg = errorOf("a: 1\nb: 2\na: 3\n", [](const YamlValue&) {});
  EXPECT_EQ(msg, "t.yaml:3:1: key 'a': expected each key once per mapping, got a duplicate key");
  EXPECT_NE(errorOf("o:\n  - {id: x, id: y}\n", [](const YamlValue&) {}).find("key 'id'"), std::string::npos);
}

TEST(YamlInput, ASecondDocumentIsRefused) {
  const auto msg = errorOf("a: 1\n---\nb: 2\n", [](const YamlValue&) {});
  EXPECT_NE(msg.find("expected one YAML document, got 2 documents"), std::string::npos) << msg;
  EXPECT_EQ(errorOf("---\na: 1\n", [](const YamlValue&) {}), "");
}

TEST(YamlInput, DeepNestingIsRefusedQuickly) {
  const std::string flow = "a: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_NE(errorOf(flow, [](const YamlValue&) {}).find("nested at most 64 levels"), std::string::npos);
  std::string block = "a:\n";
  for (int i = 1; i < 80; ++i) block += std::string(static_cast<std::size_t>(2 * i), ' ') + "b:\n";
  EXPECT_NE(errorOf(block, [](const YamlValue&) {}).find("nested at most 64 levels"), std::string::npos);
  // Quoted brackets are text, not nesting.
  EXPECT_EQ(errorOf("a: '" + std::string(100, '[') + "'\n", [](const YamlValue&) {}), "");
}

TEST(YamlInput, AliasBombIsBounded) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i)
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + std::string("*a") + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + "]\n";
  EXPECT_NE(errorOf(text, [](const YamlValue&) {}).find("nodes (aliases included)"), std::string::npos);
}

TEST(YamlInput, ControlCharactersInStringsAreRefused) {
  const auto msg = errorOf("id: \"ab\\0c\"\n", [](const YamlValue& v) { v.at("id").asString(); });
  EXPECT_EQ(msg,
            "t.yaml:1:5: key 'id': expected a string without control characters, got a string with character "
            "code 0");
  EXPECT_EQ(errorOf("id: \"tab\\there\"\n", [](const YamlValue& v) { v.at("id").asString(); }), "");
}

}  // namespace
}  // namespace manava
