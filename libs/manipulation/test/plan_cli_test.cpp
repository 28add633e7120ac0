// `manava plan` as a user runs it: exit codes, one-line errors for bad input, the deadline, --out.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "manava/core/file_io.h"
#include "manava_build_paths.h"
#include "manava_testing/run_command.h"

namespace {

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(MANAVA_EXE) + " plan " + args + " 2>&1";
  const manava::testing::CommandRun c = manava::testing::runCommand(cmd);
  return {c.code, c.out};
}

const std::string kScene = MANAVA_DATA_DIR "/scenes/table-two-humans-pr2.yaml";
const std::string kGive = kScene + " --task give --object bottle --performer pr2 --target human1";

TEST(PlanCli, BadInputExitsTwoWithTheOptionNamed) {
  struct Case {
    std::string args, key;
  };
  const std::vector<Case> cases = {
      {kScene + " --task fetch --object bottle --performer pr2 --target human1", "--task"},
      {kScene + " --task give --object unicorn --performer pr2 --target human1", "--object"},
      {kScene + " --task give --object table --performer pr2 --target human1", "--object"},
      {kScene + " --task give --object bottle --performer human2 --target human1", "--performer"},
      {kScene + " --task give --object bottle --performer pr2 --target pr2", "--target"},
      {kGive + " --deadline-ms 0", "--deadline-ms"},
      {kGive + " --deadline-ms -5", "--deadline-ms"},
      {kGive + " --max-human-effort Jump", "--max-human-effort"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.key), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("terminate"), std::string::npos) << r.out;
  }
}

TEST(PlanCli, TinyDeadlineFailsAsDeadlineWithExitOne) {
  const CliRun r = run(kGive + " --deadline-ms 1 --json");
  EXPECT_EQ(r.code, 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["failure"]["stage"], "deadline");
}

TEST(PlanCli, JsonKeysAndAtomicOut) {
  const auto out = std::filesystem::temp_directory_path() / ("manava-plan-" + std::to_string(::getpid()) + ".json");
  const CliRun r = run(kGive + " --json --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"status", "human_effort", "arm", "grasp", "place", "support", "robot_configs", "trajectories",
                        "visibility", "stages"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["human_effort"].contains("see"));
  EXPECT_TRUE(j["place"].contains("xyz"));
  EXPECT_TRUE(j["robot_configs"].contains("grasp"));
  EXPECT_GE(j["trajectories"].size(), 5u);
  const auto written = nlohmann::json::parse(manava::readTextFile(out));
  EXPECT_EQ(written["place"], j["place"]);
  std::filesystem::remove(out);
}

// KDL's LMA IK once aborted in an Eigen SVD assertion in this binary only: libompl came first in
// its load order and served KDL's Eigen::JacobiSVD<MatrixXd>::allocate with an older-Eigen copy.
// The plan below runs the LMA IK (grasp, pre-grasp, lift, place, retreat) inside the full binary.
TEST(PlanCli, LmaIkRunsInsideTheFullBinary) {
  for (const std::string& args :
       {kGive, kScene + " --task make-accessible --object bottle --performer pr2 --target human1"}) {
    const CliRun r = run(args + " --json");
    ASSERT_EQ(r.code, 0) << args << "\n" << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["ik_solver"], "kdl-lma") << "LMA fell back: its Eigen SVD would bind to a foreign copy";
    EXPECT_FALSE(j["robot_configs"]["place"].empty());
  }
}

TEST(PlanCli, ParamsFileOverridesAndIsEchoed) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto good = dir / ("manava-plan-params-" + std::to_string(::getpid()) + ".yaml");
  manava::writeFileAtomic(good, "ik: {solver: nr-jl}\nsearch: {max_places: 50}\n");
  const CliRun r =
      run(kScene + " --task make-accessible --object bottle --performer pr2 --target human1 --json --params " +
          good.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ik_solver"], "kdl-nr-jl");
  EXPECT_EQ(j["params"]["ik"]["solver"], "nr-jl");
  EXPECT_EQ(j["params"]["search"]["max_places"], 50);
  EXPECT_EQ(j["params"]["motion"]["lift"], 0.15);  // untouched keys keep planner.yaml's values
  const auto bad = dir / ("manava-plan-badparams-" + std::to_string(::getpid()) + ".yaml");
  manava::writeFileAtomic(bad, "motion:\n  lift: -1\n");
  const CliRun b = run(kGive + " --params " + bad.string());
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(b.out.find("lift"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find(":2"), std::string::npos) << b.out;
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
