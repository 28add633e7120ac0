// Robots from a URDF plus the semantic YAML beside it (eye, field of view, arms, neck/torso joints,
// postures), with the built-in ones in data/robots. Models are cached by resolved path.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <system_error>

#include "agent_model_internal.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"
#include "manava/world/agent_model.h"
#include "manava/world/robot_loader.h"

namespace manava::world {

namespace fs = std::filesystem;

namespace {

/// Runs `f`, turning its InputError into collected issues so one load reports every problem.
void collect(IssueCollector& issues, const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    for (const InputIssue& i : e.issues()) issues.add(i);
  }
}

int requireLink(const KinematicModel& km, const YamlValue& v, const std::string& urdf_name) {
  const std::string name = v.asString();
  const int l = km.linkIndex(name);
  if (l < 0) v.fail("a link of " + urdf_name, "'" + name + "'");
  return l;
}

int requireMovableJoint(const KinematicModel& km, const YamlValue& v, const std::string& urdf_name) {
  const std::string name = v.asString();
  const int j = km.jointIndex(name);
  if (j < 0) v.fail("a joint of " + urdf_name, "'" + name + "'");
  if (km.joints[j].q_index < 0) v.fail("a movable joint of " + urdf_name, "fixed joint '" + name + "'");
  return j;
}

/// A joint value read from a file: degrees for revolute/continuous joints, metres for prismatic,
/// checked against the limits. Returns radians/metres.
double jointValue(const KinematicModel& km, int j, const YamlValue& v) {
  const Joint& joint = km.joints[j];
  const double raw = v.asDouble();
  const bool linear = joint.type == JointType::Prismatic;
  const double value = linear ? raw : deg2rad(raw);
  if (joint.type != JointType::Continuous && (value < joint.lower - 1e-9 || value > joint.upper + 1e-9)) {
    const double lo = linear ? joint.lower : rad2deg(joint.lower);
    const double hi = linear ? joint.upper : rad2deg(joint.upper);
    char range[96];
    std::snprintf(range, sizeof range, "a value within [%.4g, %.4g] %s", lo, hi, linear ? "m" : "deg");
    v.fail(range, v.describe());
  }
  return value;
}

void parseSemantics(const YamlValue& root, const KinematicModel& km, const std::string& urdf_name, AgentModel& model) {
  IssueCollector issues;
  AgentSemantics& sem = model.semantics;
  sem.kind = AgentKind::Robot;
  collect(issues, [&] {
    // gripper_geometry is read by the affordance layer (grasp synthesis), not here.
    root.allowOnly({"name", "eye", "fov", "arms", "neck", "torso", "mobile_base", "can_stand", "gripper",
                    "gripper_geometry", "upper_torso_links", "postures"});
  });
  collect(issues, [&] {
    if (auto n = root.find("name")) model.name = n->asString();
  });
  collect(issues, [&] {
    const YamlValue eye = root.at("eye");
    eye.allowOnly({"link", "xyz", "rpy"});
    sem.eye_link = requireLink(km, eye.at("link"), urdf_name);
    Vec3 xyz = Vec3::Zero(), rpy = Vec3::Zero();
    if (auto p = eye.find("xyz")) xyz = p->asVec3();
    if (auto r = eye.find("rpy")) rpy = r->asVec3() * (kPi / 180.0);
    sem.X_LE = makePose(xyz, rpy);
  });
  collect(issues, [&] {
    const YamlValue fov = root.at("fov");
    fov.allowOnly({"horizontal", "vertical"});
    for (const char* key : {"horizontal", "vertical"}) {
      const YamlValue v = fov.at(key);
      const double deg = v.asPositive();
      if (deg >= 180.0) v.fail("an angle in degrees within (0, 180)", v.describe());
      (std::string(key) == "horizontal" ? sem.fov_h : sem.fov_v) = deg2rad(deg);
    }
  });
  collect(issues, [&] {
    const YamlValue arms = root.at("arms");
    for (std::size_t i = 0; i < arms.size(); ++i) {
      collect(issues, [&] {
        const YamlValue a = arms[i];
        a.allowOnly({"side", "shoulder", "hand"});
        Arm arm;
        arm.side = a.at("side").asEnum({"right", "left"});
        for (const Arm& other : sem.arms) {
          if (other.side == arm.side) a.at("side").fail("one arm per side", "a second " + arm.side + " arm");
        }
        arm.shoulder_link = requireLink(km, a.at("shoulder"), urdf_name);
        arm.hand_link = requireLink(km, a.at("hand"), urdf_name);
        auto joints = detail::movableJointsBetween(km, arm.shoulder_link, arm.hand_link);
        if (!joints || joints->empty()) {
          a.at("hand").fail("a link below shoulder '" + km.links[arm.shoulder_link].name + "' through movable joints",
                            "'" + km.links[arm.hand_link].name + "'");
        }
        arm.joints = *joints;
        arm.reach_length = detail::stretchedReach(km, arm);
        sem.arms.push_back(std::move(arm));
      });
    }
  });
  collect(issues, [&] {
    if (auto neck = root.find("neck")) {
      neck->allowOnly({"pan", "tilt"});
      if (auto p = neck->find("pan")) sem.neck_pan = requireMovableJoint(km, *p, urdf_name);
      if (auto t = neck->find("tilt")) sem.neck_tilt = requireMovableJoint(km, *t, urdf_name);
    }
  });
  collect(issues, [&] {
    if (auto torso = root.find("torso")) {
      torso->allowOnly({"yaw", "lean"});
      if (auto y = torso->find("yaw")) sem.torso_yaw = requireMovableJoint(km, *y, urdf_name);
      if (auto l = torso->find("lean")) sem.torso_lean = requireMovableJoint(km, *l, urdf_name);
    }
  });
  collect(issues, [&] {
    if (auto m = root.find("mobile_base")) sem.mobile_base = m->asBool();
  });
  collect(issues, [&] {
    if (auto c = root.find("can_stand")) sem.can_stand = c->asBool();
  });
  collect(issues, [&] {
    if (auto g = root.find("gripper")) sem.gripper = g->asEnum({"none", "parallel", "hand", "suction"});
  });
  collect(issues, [&] {
    const YamlValue links = root.at("upper_torso_links");
    if (links.size() == 0) links.fail("at least one link", "an empty list");
    for (std::size_t i = 0; i < links.size(); ++i) {
      collect(issues, [&] { sem.upper_torso_links.push_back(requireLink(km, links[i], urdf_name)); });
    }
  });
  collect(issues, [&] {
    if (auto postures = root.find("postures")) {
      postures->allowOnly({"standing", "sitting", "crouching", "rest"});
      for (const std::string& name : postures->keys()) {
        const YamlValue preset = postures->at(name);
        if (!preset.isMap()) preset.fail("a mapping of joint name to value", preset.describe());
        std::map<std::string, double>& values = sem.postures[name];
        for (const std::string& joint : preset.keys()) {
          collect(issues, [&] {
            const YamlValue v = preset.at(joint);
            const int j = km.jointIndex(joint);
            if (j < 0 || km.joints[j].q_index < 0) v.fail("a movable joint of " + urdf_name, "'" + joint + "'");
            values[joint] = jointValue(km, j, v);
          });
        }
      }
    }
  });
  issues.throwIfAny();
}

std::shared_ptr<const AgentModel> loadFromFiles(const fs::path& urdf_path, const std::string& name) {
  const std::string urdf_text = readTextFile(urdf_path);
  auto model = std::make_shared<AgentModel>();
  model->name = name;
  model->kinematics = modelFromUrdf(urdf_text, urdf_path.string(), urdf_path.parent_path());
  fs::path yaml_path = urdf_path;
  yaml_path.replace_extension(".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(yaml_path, ec)) {
    throw InputError(
        InputIssue{{yaml_path.string(), 0, 0},
                   "",
                   "the semantic description (eye, fov, arms, ...) beside " + urdf_path.filename().string(),
                   "no such file"});
  }
  parseSemantics(loadYamlFile(yaml_path), model->kinematics, urdf_path.filename().string(), *model);
  return model;
}

}  // namespace

std::shared_ptr<const AgentModel> parseRobotModel(const std::string& urdf_xml, const std::string& semantic_yaml,
                                                  const std::string& urdf_source, const fs::path& mesh_base) {
  auto model = std::make_shared<AgentModel>();
  model->name = urdf_source;
  model->kinematics = modelFromUrdf(urdf_xml, urdf_source, mesh_base);
  parseSemantics(parseYamlString(semantic_yaml, urdf_source + " (semantics)"), model->kinematics, urdf_source, *model);
  return model;
}

std::vector<std::string> builtinRobotNames() { return {"pr2", "jido", "hrp2"}; }

std::shared_ptr<const AgentModel> loadRobotModel(const std::string& model_or_path, const fs::path& base_dir) {
  const std::vector<std::string> builtin = builtinRobotNames();
  fs::path path;
  std::string name;
  if (std::find(builtin.begin(), builtin.end(), model_or_path) != builtin.end()) {
    path = dataDir() / "robots" / (model_or_path + ".urdf");
    name = model_or_path;
  } else {
    const fs::path p(model_or_path);
    const bool looks_like_path = model_or_path.find('/') != std::string::npos || p.extension() == ".urdf";
    std::string names;
    for (const std::string& b : builtin) names += (names.empty() ? "" : ", ") + b;
    if (!looks_like_path) {
      throw InputError(InputIssue{
          {}, "model", "a built-in robot (" + names + ") or a path to a .urdf file", "'" + model_or_path + "'"});
    }
    path = p.is_absolute() ? p : base_dir / p;
    const std::string kind = describeFileKind(path);
    if (kind != "a regular file")
      throw InputError(InputIssue{{path.string(), 0, 0}, "model", "a readable URDF file", kind});
    name = model_or_path;
  }
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(path, ec);
  const std::string key = ec ? path.lexically_normal().string() : resolved.string();

  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const AgentModel>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  // Loaded outside the lock: two threads may load the same file once each; the first one stays.
  std::shared_ptr<const AgentModel> model = loadFromFiles(ec ? path : resolved, name);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(model)).first->second;
}

}  // namespace manava::world
