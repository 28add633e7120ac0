// Runs the `manava` binary as a user would and checks exit codes and written files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "manava/core/file_io.h"
#include "manava_build_paths.h"
#include "manava_testing/run_command.h"  // MANAVA_DATA_DIR and friends (generated)

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

CliRun run(const std::string& args) {
  const std::string cmd = std::string(MANAVA_EXE) + " " + args + " 2>&1";
  const manava::testing::CommandRun c = manava::testing::runCommand(cmd);
  return {c.code, c.out};
}

fs::path tempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("manava-cli-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const std::string kScenes = MANAVA_DATA_DIR "/scenes/";
const std::string kBad = MANAVA_SOURCE_DIR "/libs/world/test/bad_scenes/";

TEST(Cli, VersionAndHelp) {
  const CliRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("manava 0."), std::string::npos);
  const CliRun h = run("scene --help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("check"), std::string::npos);
}

TEST(Cli, SceneCheckGoodAndBad) {
  const CliRun good = run("scene check " + kScenes + "table-two-humans-pr2.yaml");
  EXPECT_EQ(good.code, 0) << good.out;
  EXPECT_NE(good.out.find("180000 cells"), std::string::npos) << good.out;
  EXPECT_NE(good.out.find("pr2"), std::string::npos);
  const CliRun bad = run("scene check " + kBad + "box_zero_size.yaml");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("key 'objects[0].shape.box[1]': expected a number > 0, got '0'"), std::string::npos)
      << bad.out;
  const CliRun missing = run("scene check /no/such/scene.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("/no/such/scene.yaml"), std::string::npos);
}

TEST(Cli, UnknownOptionIsBadInput) {
  EXPECT_EQ(run("scene check --frobnicate x.yaml").code, 2);
  EXPECT_EQ(run("no-such-command").code, 2);
}

TEST(Cli, SceneShowJsonHasStableKeys) {
  const CliRun r = run("scene show --json " + kScenes + "table-two-humans-pr2.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["name"], "table-two-humans-pr2");
  EXPECT_EQ(j["workspace"]["cells"], 180000);
  ASSERT_EQ(j["agents"].size(), 3u);
  const auto& h1 = j["agents"][0];
  EXPECT_EQ(h1["id"], "human1");
  ASSERT_TRUE(h1["frames"].contains("eye"));
  ASSERT_TRUE(h1["frames"].contains("right_hand"));
  // A seated 1.75 m human's eyes are clearly above the 0.73 m table and below standing height.
  const double eye_z = h1["frames"]["eye"]["xyz"][2];
  EXPECT_GT(eye_z, 1.0);
  EXPECT_LT(eye_z, 1.4);
  const auto& box = j["entities"][1];
  EXPECT_EQ(box["id"], "box");
  EXPECT_NEAR(box["aabb"]["max"][2].get<double>(), 0.98, 1e-9);
}

TEST(Cli, DemoWritesJsonAndReport) {
  const fs::path out = tempDir("demo");
  const CliRun r = run("demo --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(out / "demo.json"));
  ASSERT_TRUE(fs::exists(out / "report.md"));
#ifdef MANAVA_HAS_VIEWER_TEST
  ASSERT_TRUE(fs::exists(out / "report.html"));
#endif
  const auto j = nlohmann::json::parse(manava::readTextFile(out / "demo.json"));
  EXPECT_EQ(j["sections"]["scene"]["name"], "table-two-humans-pr2");
  if (j["sections"].contains("perspective")) {
    // Least efforts for every object of the default scene, for each of its three agents.
    ASSERT_EQ(j["sections"]["perspective"]["agents"].size(), 3u);
    for (const auto& a : j["sections"]["perspective"]["agents"]) EXPECT_EQ(a["objects"].size(), 3u) << a["id"];
  }
  if (j["sections"].contains("navigation")) {
    for (const auto& r : j["sections"]["navigation"]["runs"]) {
      if (r["planner"] != "social") continue;
      EXPECT_TRUE(r["success"].get<bool>()) << r["scenario"];
      EXPECT_EQ(r["collisions"], 0) << r["scenario"];
      EXPECT_TRUE(fs::exists(out / r["svg"].get<std::string>()));
    }
  }
  fs::remove_all(out);
}

TEST(Cli, DemoOnBadSceneWritesNothing) {
  const fs::path out = tempDir("demo-bad");
  const CliRun r = run("demo --out " + out.string() + " --scene " + kBad + "pose_nan.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(out / "demo.json"));
  EXPECT_FALSE(fs::exists(out / "report.md"));
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

}  // namespace

namespace {

/// Subcommands of a layer left out of the build (MANAVA_SKIP_LAYERS) are absent from the binary.
#define MANAVA_REQUIRE_COMMAND(name) \
  if (run(std::string(name) + " --help").code != 0) GTEST_SKIP() << "this build has no '" name "' command"

TEST(Cli, PerspectiveJsonHasTheDocumentedKeys) {
  MANAVA_REQUIRE_COMMAND("perspective");
  const CliRun r = run("perspective --json " + kScenes + "s7-fig4.13-two-humans-pr2-tapes.yaml");
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 400);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"grid", "maps", "total"}) EXPECT_TRUE(j["timing_ms"].contains(k)) << k;
  ASSERT_EQ(j["agents"].size(), 3u);
  const auto& right = j["agents"][0];
  EXPECT_EQ(right["id"], "human_right");
  bool found = false;
  for (const auto& o : right["objects"]) {
    for (const char* k : {"effort", "actions", "score", "occluders"}) EXPECT_TRUE(o["see"].contains(k)) << k;
    for (const char* k : {"effort", "hand", "actions", "obstructors"}) EXPECT_TRUE(o["reach"].contains(k)) << k;
    if (o["id"] == "small_tape") {
      found = true;
      EXPECT_EQ(o["see"]["effort"], "Whole_Body");  // thesis S7 (Fig. 4.14)
    }
  }
  EXPECT_TRUE(found);
}

TEST(Cli, PerspectiveRejectsAnUnknownEffortCap) {
  MANAVA_REQUIRE_COMMAND("perspective");
  const fs::path dir = tempDir("caps");
  fs::create_directories(dir);
  const fs::path scene = dir / "caps.yaml";
  manava::writeFileAtomic(
      scene, "name: caps\nagents:\n  - {id: h, type: human, pose: {xyz: [0, 0, 0]}, max_effort: {see: Squint}}\n");
  const CliRun r = run("perspective " + scene.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("caps.yaml:3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Squint"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(Cli, NavigateOnTheBundledMap) {
  MANAVA_REQUIRE_COMMAND("navigate");
  const CliRun r =
      run("navigate " + std::string(MANAVA_DATA_DIR) + "/maps/corridor_door_hall.yaml --from 1,1 --to 5,5 --json");
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 400);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["metrics"]["success"].get<bool>());
  EXPECT_EQ(j["metrics"]["collisions"].get<double>(), 0.0);
  EXPECT_GE(j["metrics"]["path_length_m"].get<double>(), j["metrics"]["shortest_length_m"].get<double>() - 1e-6);
  ASSERT_FALSE(j["path"].empty());
  for (const char* k : {"x", "y", "t"}) EXPECT_TRUE(j["path"][0].contains(k)) << k;
}

TEST(Cli, NavigateBadInput) {
  MANAVA_REQUIRE_COMMAND("navigate");
  EXPECT_EQ(run("navigate /no/such/map.yaml --from 1,1 --to 2,2").code, 2);
  const CliRun r =
      run("navigate " + std::string(MANAVA_DATA_DIR) + "/maps/corridor_door_hall.yaml --from 1,x --to 5,5");
  EXPECT_EQ(r.code, 2) << r.out;
}

TEST(Cli, GuideLeaveForGoodEndsInABreak) {
  MANAVA_REQUIRE_COMMAND("guide");
  const CliRun r = run("guide " + std::string(MANAVA_DATA_DIR) +
                       "/guide/hall/map.yaml --from 2,4 --to 26,4 --person leave_for_good --json");
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 400);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["states"].empty());
  EXPECT_EQ(j["states"].back()["state"], "break");
  for (const char* k : {"goal_reached", "unnecessary_deviations", "deviations", "time_to_reengage_s", "total_time_s"})
    EXPECT_TRUE(j["metrics"].contains(k)) << k;
  EXPECT_FALSE(j["metrics"]["goal_reached"].get<bool>());
}

TEST(Cli, GuideRejectsAnUnknownBehaviour) {
  MANAVA_REQUIRE_COMMAND("guide");
  const CliRun r =
      run("guide " + std::string(MANAVA_DATA_DIR) + "/guide/hall/map.yaml --from 2,4 --to 26,4 --person dance");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("expected a behaviour"), std::string::npos) << r.out;
}

}  // namespace
