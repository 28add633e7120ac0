// `manava facts` as a user runs it: JSON keys, a stream replay with its divergence, and bad input
// (exit 2, one line naming file, line and key, nothing on stdout).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "manava_build_paths.h"
#include "manava_testing/run_command.h"

namespace {

struct CliRun {
  int code = -1;
  std::string out, err;
};

CliRun facts(const std::string& args) {
  const std::string err_file = testing::TempDir() + "facts_cli_err.txt";
  const std::string cmd = std::string(MANAVA_EXE) + " facts " + args + " 2>" + err_file;
  const manava::testing::CommandRun c = manava::testing::runCommand(cmd);
  CliRun r{c.code, c.out, {}};
  std::array<char, 4096> buf{};
  if (FILE* e = std::fopen(err_file.c_str(), "r")) {
    while (std::fgets(buf.data(), buf.size(), e)) r.err += buf.data();
    std::fclose(e);
  }
  return r;
}

const std::string kData = MANAVA_DATA_DIR;
const std::string kBad = MANAVA_SOURCE_DIR "/libs/world/test/bad_streams/";

TEST(FactsCli, JsonHasTheIssuesKeys) {
  const CliRun r = facts(kData + "/scenes/s15-fig5.17-surprise-box.yaml --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"facts", "changes", "events", "divergences"}) EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_FALSE(j["facts"].empty());
  for (const char* k : {"subject", "predicate", "target", "value", "confidence", "owner", "since", "until"})
    EXPECT_TRUE(j["facts"][0].contains(k)) << k;
  int in = 0;
  for (const auto& f : j["facts"])
    if (f["predicate"] == "isIn" && f["owner"] == "robot") ++in;
  EXPECT_EQ(in, 3);
}

TEST(FactsCli, SallyAnneStreamReportsTheDivergenceAndAnswersAtT) {
  const std::string sa = kData + "/situation/sally-anne";
  const CliRun r = facts(sa + ".yaml --stream " + sa + ".jsonl --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["divergences"].size(), 1u);
  EXPECT_EQ(j["divergences"][0]["agent"], "human2");
  EXPECT_EQ(j["divergences"][0]["fact"], "isOn(grey_tape, table)");
  for (const char* k : {"agent", "fact", "believed", "actual", "last_seen"})
    EXPECT_TRUE(j["divergences"][0].contains(k));
  // At t = 0.2 the tape was on the table for everyone; human2's own view only.
  const CliRun at = facts(sa + ".yaml --stream " + sa + ".jsonl --json --at 0.2 --owner human2");
  ASSERT_EQ(at.code, 0) << at.err;
  const auto k = nlohmann::json::parse(at.out);
  bool on_table = false;
  for (const auto& f : k["facts"]) {
    EXPECT_EQ(f["owner"], "human2");
    on_table = on_table || (f["subject"] == "grey_tape" && f["predicate"] == "isOn" && f["target"] == "table");
  }
  EXPECT_TRUE(on_table);
}

/// --params: the file's values are used and echoed; a bad file exits 2 naming file, line and key.
TEST(FactsCli, ParamsFileIsUsedAndEchoed) {
  const std::string dir = testing::TempDir();
  const std::string good = dir + "facts_params_good.yaml", bad = dir + "facts_params_bad.yaml";
  if (FILE* f = std::fopen(good.c_str(), "w")) {
    std::fputs("motion:\n  t3: 0.5\nbeliefs:\n  learn_from_absence: false\n", f);
    std::fclose(f);
  }
  if (FILE* f = std::fopen(bad.c_str(), "w")) {
    std::fputs("motion:\n  t3: 0.5\nagents:\n  attention_foa_deg: 400\n", f);
    std::fclose(f);
  }
  const std::string mug = kData + "/situation/attention-mug";
  auto lookedAtMug = [](const nlohmann::json& j) {
    for (const auto& c : j["changes"])
      if (c["predicate"] == "isLookingAt" && c["target"] == "mug" && !c["new"].is_null()) return c["t"].get<double>();
    return -1.0;
  };
  const CliRun def = facts(mug + ".yaml --stream " + mug + ".jsonl --json");
  const CliRun fast = facts(mug + ".yaml --stream " + mug + ".jsonl --json --params " + good);
  ASSERT_EQ(def.code, 0) << def.err;
  ASSERT_EQ(fast.code, 0) << fast.err;
  const auto jd = nlohmann::json::parse(def.out), jf = nlohmann::json::parse(fast.out);
  EXPECT_DOUBLE_EQ(jd["params"]["motion"]["t3"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(jf["params"]["motion"]["t3"].get<double>(), 0.5);
  EXPECT_EQ(jf["params"]["beliefs"]["learn_from_absence"], false);
  EXPECT_EQ(jf["params"]["beliefs"]["predicates"], jd["params"]["beliefs"]["predicates"]);
  // With half the window the gaze on the mug is asserted half a second earlier.
  ASSERT_GT(lookedAtMug(jd), 0);
  EXPECT_NEAR(lookedAtMug(jd) - lookedAtMug(jf), 0.5, 1e-9);
  const CliRun r = facts(mug + ".yaml --json --params " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(bad + ":4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("agents.attention_foa_deg"), std::string::npos) << r.err;
}

TEST(FactsCli, BadStreamsExitTwoNamingFileLineAndKeyWithNothingOnStdout) {
  const std::string scene = kData + "/scenes/table-two-humans-pr2.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unknown_entity.jsonl", ":1: key 'poses.ghost'"},   {"time_backwards.jsonl", ":2: key 't'"},
      {"nan_value.jsonl", ":1: key 'poses.box.xyz'"},      {"unknown_joint.jsonl", ":2: key 'joints.human1.tail'"},
      {"truncated_line.jsonl", ":2: key 'poses.box.xyz'"}, {"infinite_value.jsonl", ":1: key 'poses.tape.xyz'"}};
  for (const auto& [file, where] : cases) {
    const CliRun r = facts(scene + " --stream " + kBad + file + " --json");
    EXPECT_EQ(r.code, 2) << file;
    EXPECT_TRUE(r.out.empty()) << file << ": " << r.out;
    EXPECT_NE(r.err.find(kBad + file + where), std::string::npos) << r.err;
  }
  const CliRun owner = facts(scene + " --owner nobody");
  EXPECT_EQ(owner.code, 2);
  EXPECT_NE(owner.err.find("--owner"), std::string::npos) << owner.err;
}

}  // namespace
