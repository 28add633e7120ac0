// `manava affordances` and `manava grasps` as a user runs them: JSON keys of the issue, exit codes
// (0 candidates, 1 infeasible, 2 bad input with a clear message).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "manava_build_paths.h"
#include "manava_testing/run_command.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args, bool merge_stderr = true) {
  const fs::path cache = fs::temp_directory_path() / ("manava-aff-cli-" + std::to_string(::getpid()));
  const std::string cmd = "MANAVA_CACHE_DIR=" + cache.string() + " " + std::string(MANAVA_EXE) + " " + args +
                          (merge_stderr ? " 2>&1" : " 2>/dev/null");
  const manava::testing::CommandRun c = manava::testing::runCommand(cmd);
  return {c.code, c.out};
}

const std::string kDefault = MANAVA_DATA_DIR "/scenes/table-two-humans-pr2.yaml";

TEST(AffordanceCli, GiveJsonHasTheIssuesKeys) {
  const CliRun r = run("affordances " + kDefault +
                           " --task give --performer pr2 --target human1 --object bottle --max-effort human1=Arm_Torso "
                           "--criterion balance --json",
                       false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["task"], "give");
  EXPECT_EQ(j["performer"], "pr2");
  EXPECT_EQ(j["target"], "human1");
  EXPECT_EQ(j["object"], "bottle");
  for (const char* who : {"performer", "target"})
    for (const char* ab : {"see", "reach"}) EXPECT_TRUE(j["efforts"][who][ab].is_string()) << who << ab;
  EXPECT_NE(j["efforts"]["target"]["reach"], "Whole_Body");  // capped at Arm_Torso
  ASSERT_GT(j["count"].get<int>(), 0);
  EXPECT_EQ(j["count"].get<std::size_t>(), j["candidates"].size());
  const auto& c0 = j["candidates"][0];
  EXPECT_EQ(c0["xyz"].size(), 3u);
  EXPECT_TRUE(c0["weight"].is_number());
  EXPECT_TRUE(c0.contains("support"));
  ASSERT_GE(j["reduction"].size(), 5u);  // domain + four constraints
  EXPECT_EQ(j["reduction"].back()["cells"], j["count"]);
}

TEST(AffordanceCli, HideOnTheTableNamesTheSupport) {
  const CliRun r = run("affordances " + kDefault + " --task hide --performer pr2 --target human1 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GT(j["count"].get<int>(), 0);
  for (const auto& c : j["candidates"]) EXPECT_TRUE(c["support"].is_string());
}

TEST(AffordanceCli, AgentListing) {
  const CliRun r = run("affordances " + kDefault + " --agent human1 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["agent"], "human1");
  EXPECT_FALSE(j["objects"].empty());
  EXPECT_FALSE(j["places"].empty());
  // Its facts: a canTake per object it can take (value = the reach effort), task facts toward the others.
  ASSERT_TRUE(j["facts"].is_array());
  std::set<std::string> take, facts_take, predicates;
  for (const auto& o : j["objects"])
    if (o["take"].get<bool>()) take.insert(o["id"].get<std::string>() + "=" + o["efforts"]["reach"].get<std::string>());
  for (const auto& f : j["facts"]) {
    EXPECT_EQ(f["subject"], "human1");
    EXPECT_EQ(f["owner"], "robot");
    predicates.insert(f["predicate"].get<std::string>());
    if (f["predicate"] == "canTake")
      facts_take.insert(f["target"].get<std::string>() + "=" + f["value"].get<std::string>());
  }
  EXPECT_EQ(facts_take, take);
  EXPECT_TRUE(predicates.count("canPutOnto")) << j["facts"].dump();
}

TEST(AffordanceCli, FactsOfEveryAgent) {
  const CliRun r = run("affordances " + kDefault + " --facts --object bottle --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  std::set<std::string> subjects;
  bool give = false;
  for (const auto& f : j["facts"]) {
    subjects.insert(f["subject"].get<std::string>());
    if (f["predicate"] == "canGive") {
      give = true;
      EXPECT_TRUE(f["value"].is_string());
      EXPECT_FALSE(f["details"].empty());
    }
  }
  EXPECT_EQ(subjects, (std::set<std::string>{"human1", "human2", "pr2"}));
  EXPECT_TRUE(give);
  EXPECT_EQ(run("affordances " + kDefault + " --facts --agent pr2").code, 2);
}

TEST(AffordanceCli, GraspsJson) {
  const CliRun r = run("grasps " + kDefault + " --object bottle --hand pr2 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hand"], "pr2");
  EXPECT_FALSE(j["grasps"].empty());
  EXPECT_FALSE(j["placements"].empty());
  EXPECT_EQ(j["yaws_deg"].size(), 10u);
  const CliRun again = run("grasps " + kDefault + " --object bottle --hand pr2 --json", false);
  EXPECT_EQ(nlohmann::json::parse(again.out)["cache"], "hit");
}

TEST(AffordanceCli, ParamsFileIsReadAndEchoed) {
  const std::string file = (fs::temp_directory_path() / ("manava-aff-params-" + std::to_string(::getpid()) + ".yaml"));
  manava::testing::runCommand("printf 'tasks: {max_candidates: 5}\\n' > " + file);
  const std::string task =
      "affordances " + kDefault + " --task give --performer pr2 --target human1 --object bottle --json";
  const CliRun base = run(task, false), capped = run(task + " --params " + file, false);
  ASSERT_EQ(base.code, 0) << base.out;
  ASSERT_EQ(capped.code, 0) << capped.out;
  const auto a = nlohmann::json::parse(base.out), b = nlohmann::json::parse(capped.out);
  EXPECT_EQ(a["params"]["tasks"]["max_candidates"], 0);
  EXPECT_EQ(b["params"]["tasks"]["max_candidates"], 5);
  EXPECT_EQ(b["params"]["tasks"]["grow_factor"], 2.0);  // the data file's value, kept
  EXPECT_EQ(a["params"]["grasps"]["max_grasps"], 80);
  EXPECT_GT(a["count"].get<int>(), 5);
  EXPECT_EQ(b["count"].get<int>(), 5);  // the parameter took effect
  manava::testing::runCommand("printf 'grasps:\\n  max_grasp: 10\\n' > " + file);
  const CliRun bad = run(task + " --params " + file);
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("max_grasp"), std::string::npos) << bad.out;
  fs::remove(file);
}

TEST(AffordanceCli, BadInputExitsTwoWithAClearMessage) {
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"affordances " + kDefault + " --task juggle --performer pr2 --target human1", "--task"},
      {"affordances " + kDefault + " --task give --performer r2d2 --target human1", "--performer"},
      {"affordances " + kDefault + " --task give --performer pr2 --target human1 --max-effort human1=Lazy_Effort",
       "--max-effort"},
      {"affordances " + kDefault + " --task give --performer pr2 --target human1 --criterion fair", "--criterion"},
      {"grasps " + kDefault + " --object human1 --hand pr2", "--object"},
      {"grasps " + kDefault + " --object bottle --hand tentacle", "--hand"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << r.out;
  }
}

}  // namespace
