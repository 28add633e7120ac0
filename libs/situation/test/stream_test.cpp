// Streams: incremental updates equal a from-scratch recomputation frame by frame, recompute less,
// and a repeated frame changes nothing (the change set comes from the scene's revisions).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "manava/situation/scenarios.h"
#include "test_util.h"

namespace manava::situation {
namespace {

/// Robot and belief facts as "owner predicate(subject.part, target)=value" per time.
std::map<double, std::multiset<std::string>> changeLog(const FactStore& s) {
  std::map<double, std::multiset<std::string>> out;
  for (const Change& c : s.changes())
    out[c.t].insert(c.key.owner + " " + c.key.text() + " " + (c.had_old ? valueText(c.old_value) : "-") + "->" +
                    (c.has_new ? valueText(c.new_value) : "-"));
  return out;
}

TEST(Stream, IncrementalEqualsFromScratchEveryFrame) {
  const Scenario s = benchScenario(2.5, 10.0, 3);  // the first pick-and-place, all three moving
  world::Scene a = testing::sceneFromText(s.scene_yaml), b = testing::sceneFromText(s.scene_yaml);
  const auto frames = world::parseWorldStream(s.stream_jsonl, "bench.jsonl");
  SituationAssessor inc(a, defaultSituationParams(), {true, false});
  SituationAssessor ref(b, defaultSituationParams(), {true, true});
  inc.start(0.0);
  ref.start(0.0);
  long inc_groups = 0, ref_groups = 0;
  for (const auto& f : frames) {
    inc_groups += inc.step(f, "bench.jsonl").groups_recomputed;
    ref_groups += ref.step(f, "bench.jsonl").groups_recomputed;
    std::set<std::string> x, y, only_inc, only_ref;
    for (const auto& [k, v] : inc.store().current()) x.insert(k.owner + " " + k.text() + "=" + valueText(v.value));
    for (const auto& [k, v] : ref.store().current()) y.insert(k.owner + " " + k.text() + "=" + valueText(v.value));
    std::set_difference(x.begin(), x.end(), y.begin(), y.end(), std::inserter(only_inc, only_inc.end()));
    std::set_difference(y.begin(), y.end(), x.begin(), x.end(), std::inserter(only_ref, only_ref.end()));
    ASSERT_TRUE(only_inc.empty() && only_ref.empty())
        << "at t = " << f.t << "\nincremental only: " << ::testing::PrintToString(only_inc)
        << "\nfrom scratch only: " << ::testing::PrintToString(only_ref);
  }
  EXPECT_EQ(changeLog(inc.store()), changeLog(ref.store()));
  // Fewer groups recomputed even here, where all three people move in most frames (the agent-relative
  // directions and the ability facts of every object depend on every agent); a single moved object
  // in a still scene recomputes only its own groups (ObjectStates.FloatingAndMovedObjects…).
  EXPECT_LT(inc_groups * 10, ref_groups * 8);
}

TEST(Stream, RepeatedFrameIsNoChange) {
  const Scenario s = s14Scenario();
  world::Scene scene = testing::sceneFromText(s.scene_yaml);
  SituationAssessor sa(scene, defaultSituationParams(), {true, false});
  sa.start(0.0);
  // Every entity at the pose it already has: revisions stay, nothing reaches the engine or the facts.
  const auto frames = world::parseWorldStream(world::frameLine(scene, 0.1), "same.jsonl");
  const FrameStats st = sa.step(frames.at(0), "same.jsonl");
  EXPECT_EQ(st.changed_entities, 0);
  EXPECT_EQ(st.fact_changes, 0);
  // One joint moved: one changed entity.
  world::WorldFrame f;
  f.t = 0.2;
  f.joints["human1"]["r_elbow"] = 40;
  EXPECT_EQ(sa.step(f, "one.jsonl").changed_entities, 1);
}

TEST(Stream, TimeGoingBackIsAnInputError) {
  const Scenario s = s14Scenario();
  world::Scene scene = testing::sceneFromText(s.scene_yaml);
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(1.0);
  world::WorldFrame f;
  f.t = 0.5;
  f.line = 7;
  try {
    sa.step(f, "s.jsonl");
    FAIL() << "accepted a frame before the start";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.jsonl:7: key 't': expected a time not before 1.000000, got 0.500000");
  }
}

TEST(Params, StrictReaderNamesKeyAndLine) {
  auto msg = [](const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "manava_situation_params";
    std::filesystem::create_directories(dir);
    const auto file = dir / "p.yaml";
    std::ofstream(file) << text;
    try {
      loadSituationParams(file);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find("p.yaml"));
    }
    return std::string("accepted");
  };
  EXPECT_NE(msg("motion:\n  t4: 1\n").find("p.yaml:2"), std::string::npos);
  EXPECT_NE(msg("motion:\n  t4: 1\n").find("t4"), std::string::npos);
  EXPECT_NE(msg("motion:\n  t2: -1\n").find("motion.t2"), std::string::npos);
  EXPECT_NE(msg("detectors: [objectStates, telepathy]\n").find("telepathy"), std::string::npos);
  EXPECT_EQ(msg("motion:\n  t2: 0.5\n"), "accepted");
  EXPECT_DOUBLE_EQ(defaultSituationParams().motion.t3, 1.0);
  EXPECT_NE(msg("agents:\n  proxemics: {intimate: 2, personal: 1}\n").find("intimate <= personal"), std::string::npos);
  EXPECT_NE(msg("beliefs:\n  absence_view_fraction: 0\n").find("beliefs.absence_view_fraction"), std::string::npos);
  EXPECT_NE(msg("beliefs:\n  predicates: isOn\n").find("a list"), std::string::npos);
}

/// The JSON echo (file units: degrees) read back as a params file gives the same parameters, and
/// the defaults file holds exactly the defaults of the structs (the file cites the sources).
TEST(Params, EchoReadsBackAsTheSameParams) {
  SituationParams p = defaultSituationParams();
  p.motion.t3 = 0.7;
  p.motion.thresholds.head_orientation = deg2rad(0.5);
  p.agents.proxemics.social = 3.0;
  p.beliefs.predicates = {"isOn"};
  p.detectors = {"objectStates", "attention"};
  const auto file = std::filesystem::temp_directory_path() / "manava_situation_echo.yaml";
  std::ofstream(file) << situationParamsJson(p).dump(2);
  const SituationParams q = loadSituationParams(file);
  EXPECT_EQ(situationParamsJson(q), situationParamsJson(p));
  EXPECT_NEAR(q.motion.thresholds.head_orientation, deg2rad(0.5), 1e-12);
  EXPECT_TRUE(q.validate().empty());
  EXPECT_EQ(situationParamsJson(defaultSituationParams()), situationParamsJson(SituationParams{}));
  SituationParams bad;
  bad.agents.proxemics.intimate = 5.0;
  bad.motion.t2 = -1;
  const auto v = bad.validate();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NE(v[0].find("motion.t2"), std::string::npos) << v[0];
  EXPECT_NE(v[1].find("agents.proxemics"), std::string::npos) << v[1];
}

}  // namespace
}  // namespace manava::situation
