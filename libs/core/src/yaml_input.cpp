#include "manava/core/yaml_input.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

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
  // Quoted as a user would type it: control characters escaped, long text shortened.
  std::string out;
  for (const char c : node_.Scalar()) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      out += esc;
    } else {
      out += c;
    }
    if (out.size() > 80) {
      out += "...";
      break;
    }
  }
  return "'" + out + "'";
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
  const std::string& s = node_.Scalar();
  // Control characters (a NUL from "\0", an escape sequence) would corrupt ids, messages and the
  // terminal; tabs and line breaks are text.
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7f)
      fail("a string without control characters", "a string with character code " + std::to_string(u));
  }
  return s;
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

namespace {

/// Deepest nesting of mappings and lists accepted in an input document.
constexpr int kMaxYamlDepth = 64;
/// Most nodes of one document (aliases count each time they are used).
constexpr std::size_t kMaxYamlNodes = 2'000'000;

[[noreturn]] void refuseDocument(const std::string& name, int line, int column, const std::string& expected,
                                 const std::string& got) {
  throw InputError(InputIssue{{name, line, column}, "", expected, got});
}

/// Flow nesting (`[[[[...`) is counted before yaml-cpp sees the text: its recursive parser spends
/// seconds and hundreds of megabytes on a deeply nested document before it fails.
void checkFlowDepth(const std::string& text, const std::string& name) {
  int depth = 0, line = 1, column = 0;
  char quote = 0;
  bool comment = false;
  char prev = '\n';
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      comment = false;
      if (quote == 0) prev = c;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (c == quote && !(quote == '"' && prev == '\\')) quote = 0;
      prev = (prev == '\\' && c == '\\') ? ' ' : c;
      continue;
    }
    if (c == '#' && (prev == ' ' || prev == '\t' || prev == '\n')) {
      comment = true;
    } else if ((c == '"' || c == '\'') && (prev == ' ' || prev == '\t' || prev == '\n' || prev == '[' || prev == '{' ||
                                           prev == ',' || prev == ':' || prev == '-')) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxYamlDepth)
        refuseDocument(name, line, column, "YAML nested at most " + std::to_string(kMaxYamlDepth) + " levels deep",
                       "deeper nesting");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    prev = c;
  }
}

/// Walks the parsed tree once: depth, size (aliases can repeat a subtree exponentially) and
/// duplicate mapping keys, which yaml-cpp keeps silently (the first would win).
class DocumentChecker {
 public:
  explicit DocumentChecker(const std::string& name) : name_(name) {}

  void check(const YAML::Node& node, int depth) {
    if (++visited_ > kMaxYamlNodes) {
      const YAML::Mark m = node.Mark();
      refuseDocument(name_, m.line + 1, m.column + 1,
                     "a YAML document of at most " + std::to_string(kMaxYamlNodes) + " nodes (aliases included)",
                     "more");
    }
    if (depth > kMaxYamlDepth) {
      const YAML::Mark m = node.Mark();
      refuseDocument(name_, m.line + 1, m.column + 1,
                     "YAML nested at most " + std::to_string(kMaxYamlDepth) + " levels deep", "deeper nesting");
    }
    if (node.IsSequence()) {
      for (const auto& child : node) check(child, depth + 1);
    } else if (node.IsMap()) {
      std::set<std::string> keys;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar() && !keys.insert(it->first.Scalar()).second) {
          const YAML::Mark m = it->first.Mark();
          throw InputError(InputIssue{
              {name_, m.line + 1, m.column + 1}, it->first.Scalar(), "each key once per mapping", "a duplicate key"});
        }
        check(it->first, depth + 1);
        check(it->second, depth + 1);
      }
    }
  }

 private:
  const std::string& name_;
  std::size_t visited_ = 0;
};

}  // namespace

namespace {

/// Only notes where each document starts. The documents are counted with the event parser, up to
/// two, because yaml-cpp 0.7's LoadAll never returns on some malformed streams (a lone ",": its
/// parser reports an empty document forever, jbeder/yaml-cpp#1040; a fuzz finding of issue 10).
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YamlValue parseYamlString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  checkFlowDepth(text, name);
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts docs;
    int count = 0;
    while (count < 2 && parser.HandleNextDocument(docs)) ++count;
    if (count > 1) {
      const YAML::Mark m = docs.starts.size() > 1 ? docs.starts[1] : YAML::Mark::null_mark();
      refuseDocument(name, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, "one YAML document",
                     "2 documents (separated by '---')");
    }
    if (count == 1) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(InputIssue{{name, e.mark.line + 1, e.mark.column + 1}, "", "valid YAML", e.msg});
  }
  DocumentChecker(name).check(root, 0);
  return YamlValue(root, "", file);
}

YamlValue loadYamlFile(const std::filesystem::path& path) { return parseYamlString(readTextFile(path), path.string()); }

}  // namespace manava
