// `manava perspective --params FILE`: parameters read as data, echoed in the JSON, bad files
// rejected with file, line and key (exit 2) before any output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "manava_build_paths.h"
#include "manava_testing/run_command.h"  // MANAVA_EXE, MANAVA_DATA_DIR (generated)

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  const manava::testing::CommandRun c = manava::testing::runCommand((std::string(MANAVA_EXE) + " " + args + " 2>&1"));
  return {c.code, c.out};
}

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("manava-cli-params-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

const std::string kScene = MANAVA_DATA_DIR "/scenes/s1-fig4.2-human-hrp2-table.yaml";

TEST(CliParams, PerspectiveEchoesTheParametersItUsed) {
  if (run("perspective --help").code != 0) GTEST_SKIP() << "no perspective command";
  const fs::path file = writeFile("ok.yaml", "max_view_distance_m: 2.5\nlean_step_deg: 10\n");
  const CliRun r = run("perspective --json --params " + file.string() + " " + kScene);
  fs::remove(file);
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 400);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["params"]["max_view_distance_m"].get<double>(), 2.5);
  EXPECT_NEAR(j["params"]["lean_step_deg"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(j["params"]["turn_step_deg"].get<double>(), 5.0, 1e-9);  // a default, echoed too
  // The echo is itself a valid --params file that reproduces the run's parameters.
  const fs::path echo = writeFile("echo.json", j["params"].dump());
  const CliRun again = run("perspective --json --params " + echo.string() + " " + kScene);
  fs::remove(echo);
  ASSERT_EQ(again.code, 0) << again.out.substr(0, 400);
  EXPECT_EQ(nlohmann::json::parse(again.out)["params"], j["params"]);
}

TEST(CliParams, BadParametersExitTwoNamingFileLineAndKey) {
  if (run("perspective --help").code != 0) GTEST_SKIP() << "no perspective command";
  const fs::path file = writeFile("bad.yaml", "max_view_distance_m: 3\nlean_step_deg: -5\n");
  const CliRun r = run("perspective --json --params " + file.string() + " " + kScene);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(file.string() + ":2:16: key 'lean_step_deg': expected a number in (0, 45] deg, got -5 deg"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("\"agents\""), std::string::npos) << "no partial output";
  fs::remove(file);
  const fs::path unknown = writeFile("unknown.yaml", "max_view: 3\n");
  const CliRun u = run("perspective --params " + unknown.string() + " " + kScene);
  fs::remove(unknown);
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.out.find(":1:1: key 'max_view': expected one of the keys grid, max_view_distance_m"), std::string::npos)
      << u.out;
}

}  // namespace
