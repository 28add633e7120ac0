// Runs the `manava` binary as a user would and checks exit codes and written files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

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

// Every subcommand's --help, nested ones included, shows an example of that subcommand
// (docs/cli.md, "Help"): the tree is walked from `manava --help`.
TEST(Cli, EveryHelpShowsAnExample) {
  std::vector<std::string> pending{""};  // command paths whose help is still to read
  int checked = 0;
  while (!pending.empty()) {
    const std::string path = pending.back();
    pending.pop_back();
    const CliRun h = run(path + " --help");
    ASSERT_EQ(h.code, 0) << path << "\n" << h.out;
    if (!path.empty()) {
      EXPECT_NE(h.out.find("Example: manava " + path + " "), std::string::npos) << "manava " << path << " --help:\n"
                                                                                << h.out;
      ++checked;
    }
    const auto section = h.out.find("\nSubcommands:\n");
    if (section == std::string::npos) continue;
    std::istringstream lines(h.out.substr(section + 14));
    for (std::string line; std::getline(lines, line) && line.rfind("  ", 0) == 0;) {
      const std::string name = line.substr(2, line.find(' ', 2) - 2);
      pending.push_back(path.empty() ? name : path + " " + name);
    }
  }
  EXPECT_GE(checked, 4);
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

bool commandAvailable(const std::string& name) { return run(name + " --help").code == 0; }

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

// `map info` on the bundled map, re-checked against the PGM itself (pixels thresholded here as the
// map_server rule says) and the endpoint check of `navigate` for every suggested pair.
TEST(Cli, MapInfoCountsCellsAndSuggestsUsablePairs) {
  MANAVA_REQUIRE_COMMAND("navigate");
  const std::string map = std::string(MANAVA_DATA_DIR) + "/maps/corridor_door_hall.yaml";
  const CliRun r = run("map info " + map + " --json");
  ASSERT_EQ(r.code, 0) << r.out.substr(0, 400);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "manava.map-info/1");
  EXPECT_EQ(j["resolution_m"].get<double>(), 0.05);

  // The image: P5, one comment line, width height, maxval 255; occupancy p = (255 - v) / 255.
  std::ifstream pgm(std::string(MANAVA_DATA_DIR) + "/maps/corridor_door_hall.pgm", std::ios::binary);
  std::string magic, comment;
  int w = 0, h = 0, maxval = 0;
  pgm >> magic >> std::ws;
  while (pgm.peek() == '#') std::getline(pgm, comment);
  pgm >> w >> h >> maxval;
  pgm.get();
  ASSERT_EQ(magic, "P5");
  ASSERT_EQ(maxval, 255);
  long long free = 0, occupied = 0, unknown = 0;
  for (int i = 0; i < w * h; ++i) {
    const double p = (255.0 - static_cast<unsigned char>(pgm.get())) / 255.0;
    (p > 0.65 ? occupied : p < 0.196 ? free : unknown)++;
  }
  ASSERT_TRUE(pgm.good());
  EXPECT_EQ(j["size_cells"]["width"].get<int>(), w);
  EXPECT_EQ(j["size_cells"]["height"].get<int>(), h);
  EXPECT_EQ(j["cell_counts"]["free"].get<long long>(), free);
  EXPECT_EQ(j["cell_counts"]["occupied"].get<long long>(), occupied);
  EXPECT_EQ(j["cell_counts"]["unknown"].get<long long>(), unknown);
  EXPECT_NEAR(j["free_area_m2"].get<double>(), free * 0.0025, 1e-6);
  EXPECT_LE(j["largest_free_region"]["cell_count"].get<long long>(), free);
  EXPECT_EQ(j["bounds_m"]["max"][0].get<double>(), w * 0.05);

  // Each pair passes navigate's own endpoint check (free, known, one region): with a 0.1 s budget
  // the run then ends "not reached" (1), never "invalid start/goal" (2).
  ASSERT_GE(j["suggested_pairs"].size(), 1u);
  for (const auto& p : j["suggested_pairs"]) {
    const auto pt = [](const nlohmann::json& v) { return v[0].dump() + "," + v[1].dump(); };
    const CliRun n =
        run("navigate " + map + " --from " + pt(p["from_m"]) + " --to " + pt(p["to_m"]) + " --max-time 0.1");
    EXPECT_EQ(n.code, 1) << n.out;
    EXPECT_GE(p["step_count"].get<int>(), 100) << "pairs should be far apart";
  }
  EXPECT_EQ(run("map info " + map + " --clearance -1").code, 2);
  EXPECT_EQ(run("map info /no/such/map.yaml").code, 2);
}

// `--no-timings`: two runs with one seed print the same bytes (docs/cli.md, "JSON documents").
TEST(Cli, NoTimingsRunsAreByteIdentical) {
  std::vector<std::string> commands;
  if (commandAvailable("navigate"))
    commands.push_back("navigate " + std::string(MANAVA_DATA_DIR) +
                       "/maps/corridor_door_hall.yaml --from 1,1 --to 5,5");
  if (commandAvailable("guide"))
    commands.push_back("guide " + std::string(MANAVA_DATA_DIR) +
                       "/guide/hall/map.yaml --from 2,4 --to 26,4 --person leave_for_good");
  if (commandAvailable("perspective")) commands.push_back("perspective " + kScenes + "table-two-humans-pr2.yaml");
  if (commands.empty()) GTEST_SKIP() << "no navigate, guide or perspective in this build";
  for (const std::string& c : commands) {
    const std::string cmd = std::string(MANAVA_EXE) + " " + c + " --json --no-timings";
    const auto a = manava::testing::runCommand(cmd);
    const auto b = manava::testing::runCommand(cmd);
    ASSERT_EQ(a.code, 0) << c;
    EXPECT_EQ(a.out, b.out) << c;
    const auto j = nlohmann::json::parse(a.out);
    EXPECT_EQ(j["manava_version"].get<std::string>().rfind("0.", 0), 0u) << c;
    EXPECT_EQ(j["schema"].get<std::string>().rfind("manava.", 0), 0u) << c;
    EXPECT_EQ(a.out.find("_ms\""), std::string::npos) << c << ": a timing is left";
    EXPECT_EQ(a.out.find("-0.0,"), std::string::npos) << c;
  }
}

TEST(Cli, GuideRejectsAnUnknownBehaviour) {
  MANAVA_REQUIRE_COMMAND("guide");
  const CliRun r =
      run("guide " + std::string(MANAVA_DATA_DIR) + "/guide/hall/map.yaml --from 2,4 --to 26,4 --person dance");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("expected a behaviour"), std::string::npos) << r.out;
}

}  // namespace
