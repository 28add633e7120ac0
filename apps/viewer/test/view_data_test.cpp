// The view document: re-checked against the libraries by another route (bounds rebuilt from the
// JSON shapes and poses vs the world's AABBs; cloud levels vs the engine's map() per level; map
// cells vs the grid), and the refusal of documents that are not runs.
#include "manava/viewer/view_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/navigation/grid_map.h"
#include "manava/viewer/page.h"
#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"

namespace manava::viewer {
namespace {

/// World AABB of a box/cylinder/sphere body rebuilt from the JSON alone (corners of its local box).
Aabb boundsFromJson(const nlohmann::json& b) {
  const auto& s = b["shape"];
  Vec3 half;
  if (s["type"] == "box") {
    half = Vec3(s["size"][0], s["size"][1], s["size"][2]) / 2.0;
  } else if (s["type"] == "cylinder") {
    half = Vec3(s["radius"], s["radius"], s["height"].get<double>() / 2.0);
  } else {
    half = Vec3::Constant(s["radius"].get<double>());
  }
  const Quat q(b["q"][3].get<double>(), b["q"][0].get<double>(), b["q"][1].get<double>(), b["q"][2].get<double>());
  const Vec3 p(b["p"][0], b["p"][1], b["p"][2]);
  Aabb box;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(), (c & 4 ? 1 : -1) * half.z());
    const Vec3 w = p + q.normalized() * corner;
    box.min = box.min.cwiseMin(w);
    box.max = box.max.cwiseMax(w);
  }
  return box;
}

TEST(SceneView, BodiesRebuildTheWorldsBoundsOfEveryBoxAndCylinderEntity) {
  const world::Scene scene = world::loadScene(world::defaultScenePath());
  const nlohmann::json v = sceneView(scene);
  ASSERT_EQ(v["bodies"].size(), scene.bodies().size());
  int checked = 0;
  for (const auto& e : scene.entities()) {
    if (e.kind == world::EntityKind::Agent) continue;
    Aabb rebuilt;
    bool primitive = true;
    for (const auto& b : v["bodies"]) {
      if (b["entity"] != e.name) continue;
      if (b["shape"]["type"] == "mesh" || b["shape"]["type"] == "sphere") primitive = false;
      const Aabb one = boundsFromJson(b);
      rebuilt.min = rebuilt.min.cwiseMin(one.min);
      rebuilt.max = rebuilt.max.cwiseMax(one.max);
    }
    if (!primitive) continue;
    const Aabb truth = scene.entityAabb(*scene.findEntity(e.name));
    EXPECT_LT((rebuilt.min - truth.min).cwiseAbs().maxCoeff(), 2e-3) << e.name;
    EXPECT_LT((rebuilt.max - truth.max).cwiseAbs().maxCoeff(), 2e-3) << e.name;
    ++checked;
  }
  EXPECT_GE(checked, 2);
  // Agents come as links: every agent has bodies naming their link.
  for (const auto& a : scene.agents()) {
    int links = 0;
    for (const auto& b : v["bodies"])
      if (b["entity"] == a.name && b.contains("link")) ++links;
    EXPECT_GT(links, 3) << a.name;
  }
}

TEST(PerspectiveView, CloudLevelsMatchTheEnginesCumulativeMapsLevelByLevel) {
  const world::Scene scene = world::loadScene(world::defaultScenePath());
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  const nlohmann::json v = perspectiveView(engine);
  const auto& grid = engine.grid();
  EXPECT_EQ(v["grid"]["dims"][0], grid.dims()[0]);
  EXPECT_EQ(v["support_cells"].size(), grid.supportCells().count());
  for (const auto& ap : engine.agents()) {
    const auto& a = v["agents"][ap.agent.value()];
    const auto& arms = scene.agent(ap.agent).model->semantics.arms;
    auto check = [&](const nlohmann::json& cloud, perspective::Ability ability, int hand) {
      ASSERT_EQ(cloud["cells"].size(), cloud["level"].size());
      for (int l = 0; l < perspective::kMapLevels; ++l) {
        const Bitset& truth = engine.map(ap.agent, ability, static_cast<perspective::Effort>(l), hand);
        std::size_t n = 0;
        bool all_in = true;
        for (std::size_t i = 0; i < cloud["cells"].size(); ++i) {
          if (cloud["level"][i].get<int>() > l) continue;
          ++n;
          all_in = all_in && truth.test(cloud["cells"][i].get<std::size_t>());
        }
        EXPECT_EQ(n, truth.count()) << a["id"] << " level " << l;
        EXPECT_TRUE(all_in);
      }
    };
    check(a["clouds"]["see"], perspective::Ability::kSee, -1);
    for (std::size_t h = 0; h < arms.size(); ++h)
      check(a["clouds"]["reach"][arms[h].side], perspective::Ability::kReach, static_cast<int>(h));
    EXPECT_GT(a["clouds"]["see"]["cells"].size(), 1000u);
    EXPECT_FALSE(a.contains("states"));
    EXPECT_GT(a["objects"].size(), 0u);
  }
}

TEST(MapView, CellsAndVoronoiFollowTheGrid) {
  const auto map = navigation::loadRosMap(std::filesystem::path(MANAVA_DATA_DIR) / "maps/corridor_door_hall.yaml");
  const auto structure = navigation::buildStructure(map);
  const nlohmann::json v = mapView(map, structure);
  const std::string cells = v["cells"];
  ASSERT_EQ(cells.size(), map.size());
  int occupied = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    occupied += map.at(static_cast<int>(i)) == navigation::CellState::kOccupied;
    ASSERT_EQ(cells[i] - '0', static_cast<int>(map.at(static_cast<int>(i)))) << i;
  }
  EXPECT_GT(occupied, 0);
  std::size_t voronoi = 0;
  for (auto x : structure.voronoi) voronoi += x;
  EXPECT_EQ(v["voronoi"].size(), voronoi);
  EXPECT_EQ(v["ibls"].size(), structure.ibls.size());
}

TEST(RunViewFromJson, ReadsNavigateAndGuideRunsAndRefusesOthers) {
  const nlohmann::json nav =
      nlohmann::json::parse(R"({"planner":"social","path":[{"x":0,"y":0,"t":0},{"x":1,"y":1,"t":0.1}],
    "people":[{"id":3,"radius":0.3,"samples":[{"t":0,"x":2,"y":0,"active":true}]}],"events":[{"t":0.1,"type":"replan"}],
    "metrics":{"success":true}})");
  const nlohmann::json v = runViewFromJson(nav, "nav.json", "m");
  EXPECT_EQ(v["kind"], "navigation");
  ASSERT_EQ(v["robot"].size(), 2u);
  EXPECT_NEAR(v["robot"][0][3].get<double>(), std::atan2(1.0, 1.0), 1e-4);  // heading from the motion
  EXPECT_EQ(v["people"][0]["id"], 3);
  EXPECT_EQ(v["events"][0]["type"], "replan");
  const nlohmann::json guide =
      nlohmann::json::parse(R"({"controller":"guide","robot":[{"t":0,"x":1,"y":2,"heading":0.5,"active":true}],
    "person_trajectory":[{"t":0,"x":0,"y":2,"heading":0,"active":false}],"states":[{"t":0,"state":"guide"}],"route":[[1,2],[3,4]]})");
  const nlohmann::json g = runViewFromJson(guide, "guide.json", "m");
  EXPECT_EQ(g["kind"], "guide");
  EXPECT_DOUBLE_EQ(g["robot"][0][3].get<double>(), 0.5);
  EXPECT_EQ(g["people"][0]["samples"][0][4], 0);
  EXPECT_EQ(g["path"].size(), 2u);
  try {
    runViewFromJson(nlohmann::json::parse(R"({"facts":[]})"), "other.json", "m");
    FAIL() << "accepted a document that is not a run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other.json"), std::string::npos);
  }
}

nlohmann::json linkPose(const nlohmann::json& frame, const std::string& link) {
  for (const auto& b : frame)
    if (b["link"] == link) return b["p"];
  return nullptr;
}

TEST(PlanView, PosesTheRobotAlongItsWaypointsAndSaysWhyATrajectoryIsSkipped) {
  world::Scene scene = world::loadScene(world::defaultScenePath());
  const nlohmann::json plan = nlohmann::json::parse(R"({"trajectories": [
    {"name": "swing", "agent": "pr2", "joint_names": ["r_shoulder_pan"],
     "waypoints": [{"t": 0.0, "q": [-0.5]}, {"t": 1.5, "q": [0.5]}]},
    {"name": "ghost", "agent": "nobody", "joint_names": ["x"], "waypoints": []},
    {"name": "bad joint", "agent": "pr2", "joint_names": ["no_such_joint"], "waypoints": [{"t": 0, "q": [1]}]}]})");
  const nlohmann::json v = planView(scene, plan);
  ASSERT_EQ(v["trajectories"].size(), 1u);
  const auto& t = v["trajectories"][0];
  EXPECT_EQ(t["times"], nlohmann::json::parse("[0.0, 1.5]"));
  ASSERT_EQ(t["frames"].size(), 2u);
  // The base does not move; the right palm swings (1 rad about the shoulder): its distance to the
  // shoulder-pan axis is kept while its position changes.
  const auto base0 = linkPose(t["frames"][0], "base_link");
  ASSERT_FALSE(base0.is_null());
  EXPECT_EQ(base0, linkPose(t["frames"][1], "base_link"));
  const auto a = linkPose(t["frames"][0], "r_gripper_palm_link");
  const auto b = linkPose(t["frames"][1], "r_gripper_palm_link");
  const auto s = linkPose(t["frames"][0], "r_shoulder_pan_link");
  ASSERT_FALSE(a.is_null());
  const Vec3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]), ps(s[0], s[1], s[2]);
  EXPECT_GT((pa - pb).norm(), 0.2);
  EXPECT_NEAR((pa - ps).head<2>().norm(), (pb - ps).head<2>().norm(), 0.02);
  ASSERT_EQ(v["skipped"].size(), 2u);
  EXPECT_NE(v["skipped"][0]["reason"].get<std::string>().find("nobody"), std::string::npos);
  EXPECT_NE(v["skipped"][1]["reason"].get<std::string>().find("no_such_joint"), std::string::npos);
}

TEST(ReadJsonFile, NamesTheFileOfABadDocument) {
  const auto file = std::filesystem::temp_directory_path() / "manava_viewer_bad.json";
  writeFileAtomic(file, "{\"a\": [1, 2,");
  try {
    readJsonFile(file);
    FAIL() << "accepted bad JSON";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("manava_viewer_bad.json"), std::string::npos);
  }
  std::filesystem::remove(file);
}

TEST(SelfContainedHtml, InlinesCodeAndDataAndCannotBeClosedByTheData) {
  const nlohmann::json view{{"title", "t"}, {"note", "</script><script>alert(1)</script>"}};
  const std::string html = selfContainedHtml(view, "a <title>");
  EXPECT_NE(html.find("id=\"manava-view\""), std::string::npos);
  EXPECT_EQ(html.find("</script><script>alert(1)"), std::string::npos);
  EXPECT_NE(html.find("<\\/script>"), std::string::npos);
  EXPECT_NE(html.find("<title>a &lt;title&gt;</title>"), std::string::npos);
  EXPECT_EQ(html.find("src=\"viewer.js\""), std::string::npos);  // nothing fetched
  if (pageAssets().bundled) {
    EXPECT_GT(pageAssets().viewer_js.size(), 100000u);  // three.js is inside
  }
}

}  // namespace
}  // namespace manava::viewer
