#include "manava/core/yaml_input.h"

#include <cmath>

#include "manava/core/file_io.h"

namespace manava {

namespace {
std::string joinKeys(std::initializer_list<std::string_view> keys) {
  std::string out;
  for (auto k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}
}  // namespace

YamlValue::YamlValue(YAML::Node node, std::string key_path, std::shared_ptr<const std::string> file)
    : node_(std::move(node)), path_(std::move(key_path)), file_(std::move(file)) {}

SourceLocation YamlValue::location() const {
  SourceLocation loc{*file_, 0, 0};
  if (node_) {
    const YAML::Mark m = node_.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

InputIssue YamlValue::issue(const std::string& expected, const std::string& got) const {
  return InputIssue{location(), path_, expected, got};
}

void YamlValue::fail(const std::string& expected, const std::string& got) const {
  throw InputError(issue(expected, got));
}

std::string YamlValue::describe() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  return "'" + node_.Scalar() + "'";
}

YamlValue YamlValue::at(std::string_view key) const {
  if (!node_.IsMap()) fail("a mapping with key '" + std::string(key) + "'", describe());
  auto v = find(key);
  if (!v) {
    const std::string child = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
    throw InputError(InputIssue{location(), child, "a value (required key is missing)", ""});
  }
  return *v;
}

std::optional<YamlValue> YamlValue::find(std::string_view key) const {
  if (!node_.IsMap()) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) {
      if (it->second.IsNull()) return std::nullopt;
      const std::string child = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
      return YamlValue(it->second, child, file_);
    }
  }
  return std::nullopt;
}

YamlValue YamlValue::operator[](std::size_t i) const {
  if (!node_.IsSequence()) fail("a list", describe());
  return YamlValue(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
}

std::size_t YamlValue::size() const {
  if (!node_.IsSequence()) fail("a list", describe());
  return node_.size();
}

std::vector<std::string> YamlValue::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

void YamlValue::allowOnly(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) fail("a mapping (keys: " + joinKeys(allowed) + ")", describe());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool ok = false;
    for (auto a : allowed) ok = ok || (a == k);
    if (!ok) {
      const std::string child = path_.empty() ? k : path_ + "." + k;
      const YAML::Mark m = it->first.Mark();
      throw InputError(InputIssue{{*file_, m.line + 1, m.column + 1},
                                  child,
                                  "one of the keys " + joinKeys(allowed),
                                  "unknown key '" + k + "'"});
    }
  }
}

std::string YamlValue::asString() const {
  if (!node_.IsScalar()) fail("a string", describe());
  return node_.Scalar();
}

bool YamlValue::asBool() const {
  bool b = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, b)) fail("true or false", describe());
  return b;
}

double YamlValue::asDouble() const {
  if (!node_.IsScalar()) fail("a number", describe());
  const std::string& s = node_.Scalar();
  double v = 0.0;
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) fail("a number", describe());
  } catch (const std::logic_error&) {
    // yaml-cpp spells infinities and NaN .inf / .nan; std::stod rejects those, so check them here.
    if (s == ".inf" || s == "-.inf" || s == ".nan" || s == ".NaN" || s == ".Inf") fail("a finite number", describe());
    fail("a number", describe());
  }
  if (!std::isfinite(v)) fail("a finite number", describe());
  return v;
}

double YamlValue::asPositive() const {
  const double v = asDouble();
  if (!(v > 0.0)) fail("a number > 0", describe());
  return v;
}

double YamlValue::asNonNegative() const {
  const double v = asDouble();
  if (v < 0.0) fail("a number >= 0", describe());
  return v;
}

int YamlValue::asInt() const {
  const double v = asDouble();
  if (std::floor(v) != v || std::abs(v) > 2e9) fail("an integer", describe());
  return static_cast<int>(v);
}

std::vector<double> YamlValue::asNumbers(std::size_t n) const {
  if (!node_.IsSequence() || node_.size() != n) fail("a list of " + std::to_string(n) + " numbers", describe());
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back((*this)[i].asDouble());
  return out;
}

Vec3 YamlValue::asVec3() const {
  const auto v = asNumbers(3);
  return {v[0], v[1], v[2]};
}

std::string YamlValue::asEnum(std::initializer_list<std::string_view> choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  for (auto c : choices)
    if (c == s) return s;
  fail("one of " + joinKeys(choices), describe());
}

YamlValue parseYamlString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  try {
    return YamlValue(YAML::Load(text), "", file);
  } catch (const YAML::Exception& e) {
    throw InputError(InputIssue{{name, e.mark.line + 1, e.mark.column + 1}, "", "valid YAML", e.msg});
  }
}

YamlValue loadYamlFile(const std::filesystem::path& path) { return parseYamlString(readTextFile(path), path.string()); }

}  // namespace manava
