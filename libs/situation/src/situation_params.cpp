// Strict reader of data/situation/situation.yaml (every key optional; defaults in the header).
#include "manava/situation/situation_params.h"

#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"
#include "manava/situation/detector.h"

namespace manava::situation {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void number(const YamlValue& m, std::string_view key, double& out, double lo, double hi, double scale = 1.0) {
  if (auto v = m.find(key)) {
    const double x = v->asDouble();
    if (x < lo || x > hi)
      v->fail("a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v->describe());
    out = x * scale;
  }
}

void readMotion(const YamlValue& m, MotionParams& p) {
  m.allowOnly({"t2", "t3", "smoothing_frames", "thresholds"});
  number(m, "t2", p.t2, 0.0, 60.0);
  number(m, "t3", p.t3, 0.0, 60.0);
  if (auto v = m.find("smoothing_frames")) {
    p.smoothing_frames = v->asInt();
    if (p.smoothing_frames < 1 || p.smoothing_frames > 50) v->fail("an integer in [1, 50]", v->describe());
  }
  if (auto t = m.find("thresholds")) {
    t->allowOnly({"whole_body_position", "whole_body_orientation_deg", "torso_orientation_deg", "head_orientation_deg",
                  "hand_position", "object_position", "object_orientation_deg"});
    auto& th = p.thresholds;
    number(*t, "whole_body_position", th.whole_body_position, 0.0, 1.0);
    number(*t, "whole_body_orientation_deg", th.whole_body_orientation, 0.0, 90.0, kDeg);
    number(*t, "torso_orientation_deg", th.torso_orientation, 0.0, 90.0, kDeg);
    number(*t, "head_orientation_deg", th.head_orientation, 0.0, 90.0, kDeg);
    number(*t, "hand_position", th.hand_position, 0.0, 1.0);
    number(*t, "object_position", th.object_position, 0.0, 1.0);
    number(*t, "object_orientation_deg", th.object_orientation, 0.0, 90.0, kDeg);
  }
}

void readObjects(const YamlValue& m, ObjectStateParams& p) {
  m.allowOnly({"on_gap", "inside_tolerance", "sweep_samples", "floor_height", "next_to_factor"});
  number(m, "on_gap", p.on_gap, 0.0, 0.5);
  number(m, "inside_tolerance", p.inside_tolerance, 0.0, 0.1);
  number(m, "floor_height", p.floor_height, -10.0, 10.0);
  number(m, "next_to_factor", p.next_to_factor, 0.0, 10.0);
  if (auto v = m.find("sweep_samples")) {
    p.sweep_samples = v->asInt();
    if (p.sweep_samples < 1 || p.sweep_samples > 32) v->fail("an integer in [1, 32]", v->describe());
  }
}

void readDirections(const YamlValue& m, DirectionParams& p) {
  m.allowOnly({"front_deg", "behind_deg", "side_min_deg", "side_max_deg", "near_distance", "far_distance"});
  number(m, "front_deg", p.front_deg, 0.0, 180.0);
  number(m, "behind_deg", p.behind_deg, 0.0, 180.0);
  number(m, "side_min_deg", p.side_min_deg, 0.0, 180.0);
  number(m, "side_max_deg", p.side_max_deg, 0.0, 180.0);
  number(m, "near_distance", p.near_distance, 0.0, 100.0);
  number(m, "far_distance", p.far_distance, 0.0, 1000.0);
}

void readAgents(const YamlValue& m, AgentStateParams& p) {
  m.allowOnly({"hand_contact_distance", "sitting_fraction", "rest_arm_angle_deg", "rest_arm_stretch",
               "attention_foa_deg", "attention_range", "pointing_tolerance_deg", "pointing_stretch", "proxemics"});
  number(m, "hand_contact_distance", p.hand_contact_distance, 0.0, 0.2);
  number(m, "sitting_fraction", p.sitting_fraction, 0.0, 1.0);
  number(m, "rest_arm_angle_deg", p.rest_arm_angle_deg, 0.0, 90.0);
  number(m, "rest_arm_stretch", p.rest_arm_stretch, 0.0, 1.0);
  number(m, "attention_foa_deg", p.attention_foa_deg, 0.1, 180.0);
  number(m, "attention_range", p.attention_range, 0.0, 100.0);
  number(m, "pointing_tolerance_deg", p.pointing_tolerance_deg, 0.1, 90.0);
  number(m, "pointing_stretch", p.pointing_stretch, 0.0, 1.0);
  if (auto z = m.find("proxemics")) {
    z->allowOnly({"intimate", "personal", "social"});
    number(*z, "intimate", p.intimate, 0.0, 100.0);
    number(*z, "personal", p.personal, 0.0, 100.0);
    number(*z, "social", p.social, 0.0, 100.0);
    if (!(p.intimate <= p.personal && p.personal <= p.social))
      z->fail("intimate <= personal <= social",
              std::to_string(p.intimate) + ", " + std::to_string(p.personal) + ", " + std::to_string(p.social));
  }
}

std::vector<std::string> strings(const YamlValue& v) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(v[i].asString());
  return out;
}

}  // namespace

SituationParams loadSituationParams(const std::filesystem::path& file) {
  const YamlValue root = loadYamlFile(file);
  SituationParams p;
  if (root.isNull()) return p;
  root.allowOnly({"motion", "objects", "directions", "agents", "beliefs", "detectors"});
  if (auto m = root.find("motion")) readMotion(*m, p.motion);
  if (auto m = root.find("objects")) readObjects(*m, p.objects);
  if (auto m = root.find("directions")) readDirections(*m, p.directions);
  if (auto m = root.find("agents")) readAgents(*m, p.agents);
  if (auto b = root.find("beliefs")) {
    b->allowOnly({"predicates"});
    if (auto pr = b->find("predicates")) p.belief_predicates = strings(*pr);
  }
  if (auto d = root.find("detectors")) {
    for (std::size_t i = 0; i < d->size(); ++i) {
      const std::string name = (*d)[i].asString();
      if (!findDetector(name)) (*d)[i].fail("a registered detector (" + detectorNames() + ")", "'" + name + "'");
      p.detectors.push_back(name);
    }
  }
  return p;
}

const SituationParams& defaultSituationParams() {
  static const SituationParams p = loadSituationParams(dataDir() / "situation" / "situation.yaml");
  return p;
}

}  // namespace manava::situation
