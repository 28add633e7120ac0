// Hand models as data: robot grippers from data/robots/<name>.yaml `gripper_geometry`, the human
// hand from data/affordance/human_hand.yaml. Strict readers: unknown keys and bad ranges are errors.
#include "manava/affordance/hand_model.h"

#include "manava/core/error.h"
#include "manava/core/yaml_input.h"

namespace manava::affordance {

const char* graspTypeName(GraspType t) {
  switch (t) {
    case GraspType::kParallel: return "parallel";
    case GraspType::kPower: return "power";
    case GraspType::kPrecision: return "precision";
  }
  return "parallel";
}

std::vector<std::string> handNames() { return {"pr2", "jido", "human"}; }

namespace {

double positiveAt(const YamlValue& v, std::string_view key, double fallback) {
  if (auto x = v.find(key)) return x->asPositive();
  return fallback;
}

// One grasp mode; `v` is a map with the gripper_geometry / modes[i] keys.
GraspMode readMode(const YamlValue& v, GraspMode m) {
  if (auto t = v.find("type")) {
    const std::string s = t->asEnum({"parallel", "power", "precision"});
    m.type = s == "power" ? GraspType::kPower : s == "precision" ? GraspType::kPrecision : GraspType::kParallel;
  }
  m.min_opening = positiveAt(v, "min_opening", m.min_opening);
  m.max_opening = positiveAt(v, "max_opening", m.max_opening);
  m.finger_depth = positiveAt(v, "finger_depth", m.finger_depth);
  m.finger_width = positiveAt(v, "finger_width", m.finger_width);
  m.finger_thickness = positiveAt(v, "finger_thickness", m.finger_thickness);
  m.friction = positiveAt(v, "friction", m.friction);
  m.palm_gap = positiveAt(v, "palm_gap", m.palm_gap);
  m.max_weight_kg = positiveAt(v, "max_weight_kg", m.max_weight_kg);
  if (auto p = v.find("palm")) {
    const auto n = p->asNumbers(3);
    for (double x : n)
      if (!(x > 0)) p->fail("three positive sizes [depth, across, width] in m", p->describe());
    m.palm = Vec3(n[0], n[1], n[2]);
  }
  if (auto d = v.find("depths")) {
    m.depths.clear();
    for (std::size_t i = 0; i < d->size(); ++i) {
      const double x = (*d)[i].asNonNegative();
      if (x > m.finger_depth) (*d)[i].fail("a depth within [0, finger_depth]", (*d)[i].describe());
      m.depths.push_back(x);
    }
    if (m.depths.empty()) d->fail("at least one contact depth", "an empty list");
  }
  if (auto b = v.find("breadth_lines")) {
    m.breadth_lines = b->asInt();
    if (m.breadth_lines < 1 || m.breadth_lines > 8) b->fail("an integer in [1, 8]", b->describe());
  }
  m.palm_contact = m.type == GraspType::kPower;
  if (m.min_opening >= m.max_opening) v.fail("min_opening < max_opening", "min_opening >= max_opening");
  return m;
}

void readHandCommon(const YamlValue& v, HandModel& h) {
  if (auto t = v.find("tool_offset")) h.tool_offset = t->asDouble();
  if (auto r = v.find("tool_rpy")) {
    const Vec3 rpy = r->asVec3();
    h.R_GH = rotationFromRpy(deg2rad(rpy.x()), deg2rad(rpy.y()), deg2rad(rpy.z()));
  }
  if (auto c = v.find("clearance")) h.clearance = c->asNonNegative();
  if (auto c = v.find("hand_clearance")) h.hand_clearance = c->asNonNegative();
}

}  // namespace

HandModel loadHandModel(const std::string& name, const std::filesystem::path& data_dir) {
  HandModel h;
  h.name = name;
  if (name == "human") {
    h.source = data_dir / "affordance" / "human_hand.yaml";
    const YamlValue root = loadYamlFile(h.source);
    root.allowOnly({"name", "tool_offset", "tool_rpy", "clearance", "hand_clearance", "modes"});
    readHandCommon(root, h);
    const YamlValue modes = root.at("modes");
    if (!modes.isSequence() || modes.size() == 0) modes.fail("a list of grasp modes", modes.describe());
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const YamlValue m = modes[i];
      m.allowOnly({"type", "min_opening", "max_opening", "finger_depth", "finger_width", "finger_thickness", "palm",
                   "friction", "depths", "palm_gap", "breadth_lines", "max_weight_kg"});
      h.modes.push_back(readMode(m, GraspMode{}));
    }
    return h;
  }
  if (name != "pr2" && name != "jido")
    throw InputError(InputIssue{{}, "--hand", "pr2, jido or human", "'" + name + "'"});
  h.source = data_dir / "robots" / (name + ".yaml");
  const YamlValue root = loadYamlFile(h.source);
  const auto g = root.find("gripper_geometry");
  if (!g) root.fail("a `gripper_geometry` map (opening, finger depth …) for grasp synthesis", "none");
  g->allowOnly({"min_opening", "max_opening", "finger_depth", "finger_width", "finger_thickness", "palm", "friction",
                "depths", "tool_offset", "tool_rpy", "clearance", "hand_clearance"});
  readHandCommon(*g, h);
  h.modes.push_back(readMode(*g, GraspMode{}));
  return h;
}

std::vector<HandBox> handBoxes(const HandModel& hand, const GraspMode& m, double opening, double depth) {
  std::vector<HandBox> out;
  const double pad_x = depth - 0.5 * m.finger_depth;
  const double pad_y = 0.5 * opening + hand.clearance + 0.5 * m.finger_thickness;
  const Vec3 pad(m.finger_depth, m.finger_thickness, m.finger_width);
  for (double side : {1.0, -1.0}) {
    HandBox b;
    b.X_GB.translation() = Vec3(pad_x, side * pad_y, 0.0);
    b.size = pad;
    out.push_back(b);
  }
  HandBox palm;
  palm.X_GB.translation() = Vec3(depth - m.finger_depth - 0.5 * m.palm.x() - hand.clearance, 0.0, 0.0);
  palm.size = m.palm;
  out.push_back(palm);
  return out;
}

}  // namespace manava::affordance
