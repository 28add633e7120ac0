// The bad-input corpus, end to end: every case of bad_inputs/cases.txt and every bad scene of
// libs/world/test/bad_scenes runs the real binary, which must exit 2 with the expected message and
// write or replace nothing (the scratch folder is compared byte for byte before and after).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "manava/core/file_io.h"
#include "manava_build_paths.h"  // MANAVA_EXE and friends (generated)

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string err;  ///< stderr (stdout is dropped: errors must be on stderr)
};

/// Runs `shell_args` in `cwd`; stderr is captured, stdout discarded.
Outcome runIn(const fs::path& cwd, const std::string& shell_args) {
  const std::string cmd = "cd '" + cwd.string() + "' && " + MANAVA_EXE + " " + shell_args + " 2>&1 >/dev/null";
  Outcome o;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) o.err += buf.data();
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

/// Every entry under `dir` with its kind and content: what "nothing was written" is checked on.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_directory()) {
      out[rel] = "<dir>";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      out[rel] = std::string((std::istreambuf_iterator<char>(in)), {});
    }
  }
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

struct Case {
  std::string args, expected, origin;
};

class BadInputCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fs::temp_directory_path() / ("manava-bad-input-" + std::to_string(::getpid()));
    fs::remove_all(tmp_);
    fs::create_directories(tmp_ / "sub");
    std::ofstream(tmp_ / "existing.svg") << "<svg>keep me</svg>\n";
    std::ofstream(tmp_ / "a_file") << "not a directory\n";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  std::string expand(const std::string& s) const {
    std::string r = replaceAll(s, "@MAP@", MANAVA_DATA_DIR "/maps/corridor_door_hall.yaml");
    r = replaceAll(r, "@SCENE@", MANAVA_DATA_DIR "/scenes/table-two-humans-pr2.yaml");
    r = replaceAll(r, "@DATA@", MANAVA_DATA_DIR);
    r = replaceAll(r, "@BAD@", MANAVA_SOURCE_DIR "/libs/world/test/bad_scenes");
    r = replaceAll(r, "@IN@", MANAVA_SOURCE_DIR "/apps/manava/test/bad_inputs");
    return replaceAll(r, "@TMP@", tmp_.string());
  }

  /// Whether this build has the subcommand (layers can be left out: the sanitizer build of CI has
  /// core, world, navigation and guide only). Unknown words ("foo") are cases of their own.
  bool hasCommand(const std::string& args) {
    const std::string word = args.substr(0, args.find(' '));
    if (word == "foo" || word == "help") return true;
    std::string probe = word;
    if (word == "bench") probe = args.substr(0, args.find(' ', 6));
    if (probe == "bench bogus") return true;
    auto it = has_.find(probe);
    if (it == has_.end()) it = has_.emplace(probe, runIn(tmp_, probe + " --help").code == 0).first;
    return it->second;
  }

  fs::path tmp_;
  std::map<std::string, bool> has_;
};

std::vector<Case> tableCases() {
  std::vector<Case> out;
  std::ifstream in(MANAVA_SOURCE_DIR "/apps/manava/test/bad_inputs/cases.txt");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto sep = line.find(" ==> ");
    if (line.empty() || line[0] == '#' || sep == std::string::npos) continue;
    out.push_back({line.substr(0, sep), line.substr(sep + 5), "cases.txt:" + std::to_string(n)});
  }
  return out;
}

/// `scene check` on each bad scene; the message is the file's "# expect:" / "# expect-contains:".
std::vector<Case> sceneCases() {
  std::vector<Case> out;
  const fs::path dir = fs::path(MANAVA_SOURCE_DIR) / "libs/world/test/bad_scenes";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    const std::string exact = "# expect: ", contains = "# expect-contains: ";
    std::string expected;
    if (first.rfind(exact, 0) == 0) expected = e.path().string() + first.substr(exact.size());
    if (first.rfind(contains, 0) == 0) expected = first.substr(contains.size());
    out.push_back({"scene check " + e.path().string(), expected, e.path().filename().string()});
  }
  return out;
}

TEST_F(BadInputCorpus, EveryCaseExitsTwoWithItsMessageAndWritesNothing) {
  std::vector<Case> cases = tableCases();
  const std::vector<Case> scenes = sceneCases();
  cases.insert(cases.end(), scenes.begin(), scenes.end());
  ASSERT_GE(cases.size(), 80u);
  const auto before = snapshot(tmp_);
  int ran = 0;
  for (const Case& c : cases) {
    if (!hasCommand(c.args)) continue;
    const std::string args = expand(c.args);
    const Outcome o = runIn(tmp_, args);
    ++ran;
    EXPECT_EQ(o.code, 2) << c.origin << ": manava " << args << "\n" << o.err;
    EXPECT_NE(o.err.find(expand(c.expected)), std::string::npos)
        << c.origin << ": manava " << args << "\nexpected to contain: " << expand(c.expected) << "\ngot: " << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << c.origin;
    EXPECT_EQ(snapshot(tmp_), before) << c.origin << ": manava " << args << " wrote into the scratch folder";
  }
  EXPECT_GE(ran, 80) << "cases run (layers left out of the build skip theirs)";
}

TEST_F(BadInputCorpus, MultiIssueReportsPrefixEveryLine) {
  const fs::path scene = tmp_ / "two.yaml";
  std::ofstream(scene) << "name: x\nobjects:\n  - {id: a, type: object, shape: {box: [0,1,1]}, pose: {xyz: "
                          "[0,0,0]}}\n  - {id: b, type: object, shape: {box: [1,-1,1]}, pose: {xyz: [0,0,0]}}\n";
  const Outcome o = runIn(tmp_, "scene check " + scene.string());
  EXPECT_EQ(o.code, 2);
  int lines = 0;
  for (std::size_t at = 0; at < o.err.size(); at = o.err.find('\n', at) + 1) {
    EXPECT_EQ(o.err.compare(at, 8, "manava: "), 0) << o.err;
    ++lines;
  }
  EXPECT_EQ(lines, 2) << o.err;
}

TEST_F(BadInputCorpus, LostStandardOutputIsAFailure) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string cmd = std::string(MANAVA_EXE) + " scene show " MANAVA_DATA_DIR
                                                    "/scenes/table-two-humans-pr2.yaml >/dev/full 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0) << "a run whose output was lost must not report success";
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(BadInputCorpus, HelpAndHelpSubcommandsWork) {
  EXPECT_EQ(runIn(tmp_, "help").code, 0);
  EXPECT_EQ(runIn(tmp_, "help scene").code, 0);
  const Outcome o = runIn(tmp_, "help nope");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("unknown subcommand 'nope'"), std::string::npos) << o.err;
}

/// Runs `args` in `cwd` and returns its stdout (stderr dropped).
std::string stdoutOf(const fs::path& cwd, const std::string& args) {
  const std::string cmd = "cd '" + cwd.string() + "' && " + MANAVA_EXE + " " + args + " 2>/dev/null";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  pclose(p);
  return out;
}

TEST_F(BadInputCorpus, JsonDocumentsCarryVersionAndSchemaAndIntegerCounts) {
  const std::string scene = MANAVA_DATA_DIR "/scenes/table-two-humans-pr2.yaml";
  const auto check = nlohmann::json::parse(stdoutOf(tmp_, "scene check --json " + scene));
  EXPECT_EQ(check["schema"], "manava.scene-check/1");
  EXPECT_TRUE(check["manava_version"].is_string());
  EXPECT_TRUE(check["entity_count"].is_number_integer());
  const auto show = nlohmann::json::parse(stdoutOf(tmp_, "scene show --json " + scene));
  EXPECT_EQ(show["schema"], "manava.scene/1");
  EXPECT_EQ(show["file"], scene);
  // No float noise: every number prints in at most 9 decimals, and no -0.
  const std::string text = show.dump();
  EXPECT_EQ(text.find("-0.0,"), std::string::npos);
  EXPECT_EQ(text.find("0000000001"), std::string::npos);
  EXPECT_EQ(text.find("9999999999"), std::string::npos);
}

// Which top-level demo sections differ, with the first differing line of each (so a failure says
// where the runs diverged instead of printing two long documents).
std::string differingSections(const std::string& a, const std::string& b) {
  const auto ja = nlohmann::json::parse(a, nullptr, false);
  const auto jb = nlohmann::json::parse(b, nullptr, false);
  if (ja.is_discarded() || jb.is_discarded() || !ja.contains("sections") || !jb.contains("sections"))
    return "(not both demo documents)";
  std::string out;
  for (const auto& [name, sa] : ja["sections"].items()) {
    const nlohmann::json sb = jb["sections"].value(name, nlohmann::json());
    if (sa == sb) continue;
    std::istringstream la(sa.dump(1)), lb(sb.dump(1));
    std::string x, y;
    while (std::getline(la, x) && std::getline(lb, y) && x == y) {
    }
    out += "[" + name + ": " + x + " vs " + y + "] ";
  }
  return out.empty() ? "(same sections, different bytes)" : out;
}

TEST_F(BadInputCorpus, DemoWithoutTimingsIsByteIdenticalAcrossRuns) {
  if (!hasCommand("demo")) GTEST_SKIP() << "this build has no demo (layers left out)";
  const std::string a = stdoutOf(tmp_, "demo --json --no-timings --out " + (tmp_ / "d1").string());
  const std::string b = stdoutOf(tmp_, "demo --json --no-timings --out " + (tmp_ / "d2").string());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the demo sections that differ between the two runs: " << differingSections(a, b);
  const auto j = nlohmann::json::parse(a);
  EXPECT_EQ(j["schema"], "manava.demo/1");
  EXPECT_EQ(a.find("_ms\""), std::string::npos) << "a measured duration is left";
}

}  // namespace
