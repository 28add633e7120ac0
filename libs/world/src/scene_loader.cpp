// Scene YAML -> Scene. Parse and validate every entry, collecting all problems, then build.
#include "manava/world/scene_loader.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"
#include "manava/world/limits.h"

namespace manava::world {

namespace {

/// A length (m) in (0, kMaxCoordinate_m]: sizes beyond a kilometre are typing or unit errors and
/// would make grids and samplers do unbounded work.
double readSize(const YamlValue& v) {
  const double x = v.asPositive();
  if (x > kMaxCoordinate_m) v.fail(fmt::format("a size in (0, {:g}] m", kMaxCoordinate_m), v.describe());
  return x;
}

/// A point (m) with every coordinate within +-kMaxCoordinate_m.
Vec3 readPoint(const YamlValue& v) {
  const Vec3 p = v.asVec3();
  for (std::size_t i = 0; i < 3; ++i)
    if (std::abs(p[static_cast<int>(i)]) > kMaxCoordinate_m)
      v[i].fail(fmt::format("a coordinate within [-{0:g}, {0:g}] m", kMaxCoordinate_m), v[i].describe());
  return p;
}

Pose readPose(const YamlValue& v) {
  v.allowOnly({"xyz", "rpy"});
  const Vec3 xyz = readPoint(v.at("xyz"));
  Vec3 rpy = Vec3::Zero();
  if (auto r = v.find("rpy")) {
    rpy = r->asVec3();
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(rpy[static_cast<int>(i)]) > 3600.0)
        (*r)[i].fail("an angle within [-3600, 3600] deg", (*r)[i].describe());
  }
  return makePose(xyz, rpy * (kPi / 180.0));
}

Shape readShape(const YamlValue& v, const std::filesystem::path& base_dir) {
  v.allowOnly({"box", "cylinder", "sphere", "mesh"});
  const auto keys = v.keys();
  if (keys.size() != 1)
    v.fail("exactly one of box, cylinder, sphere, mesh", std::to_string(keys.size()) + " shape kinds");
  if (auto b = v.find("box")) {
    b->asNumbers(3);
    return Box{Vec3(readSize((*b)[0]), readSize((*b)[1]), readSize((*b)[2]))};
  }
  if (auto c = v.find("cylinder")) {
    c->allowOnly({"radius", "height"});
    return Cylinder{readSize(c->at("radius")), readSize(c->at("height"))};
  }
  if (auto s = v.find("sphere")) {
    s->allowOnly({"radius"});
    return Sphere{readSize(s->at("radius"))};
  }
  const YamlValue m = v.at("mesh");
  m.allowOnly({"file", "scale"});
  Vec3 scale = Vec3::Ones();
  if (auto s = m.find("scale")) {
    if (s->isScalar()) {
      scale = Vec3::Constant(readSize(*s));
    } else {
      s->asVec3();
      scale = Vec3(readSize((*s)[0]), readSize((*s)[1]), readSize((*s)[2]));
    }
  }
  const YamlValue f = m.at("file");
  const std::string name = f.asString();
  if (name.empty()) f.fail("a mesh file name", "an empty string");
  const std::filesystem::path path = base_dir / name;
  const std::string kind = describeFileKind(path);
  if (kind != "a regular file") f.fail("a readable mesh file", "'" + name + "' (" + kind + ")");
  try {
    return MeshShape{loadMesh(path, scale), path.string()};
  } catch (const InputError& e) {
    const InputIssue& inner = e.issues().front();
    f.fail(inner.expected, "'" + name + "': " + inner.got);
  }
}

Entity readObject(const YamlValue& v, const std::filesystem::path& base_dir) {
  v.allowOnly({"id", "type", "shape", "pose", "weight", "graspable", "support", "container", "color"});
  Entity e;
  e.where = v.location();
  e.name = v.at("id").asString();
  if (e.name.empty()) v.at("id").fail("a non-empty id", "an empty string");
  const std::string type = v.at("type").asEnum({"object", "furniture"});
  e.kind = type == "furniture" ? EntityKind::Furniture : EntityKind::Object;
  e.shape = readShape(v.at("shape"), base_dir);
  e.X_WE = readPose(v.at("pose"));
  e.props.graspable = e.kind == EntityKind::Object;
  if (auto w = v.find("weight")) e.props.weight_kg = w->asNonNegative();
  if (auto g = v.find("graspable")) e.props.graspable = g->asBool();
  if (auto s = v.find("support")) e.props.is_support = s->asBool();
  if (auto c = v.find("container")) e.props.is_container = c->asBool();
  if (auto c = v.find("color")) c->asVec3();
  return e;
}

struct AgentEntry {
  Agent agent;
  SourceLocation where;
};

/// Applies the `joints:` block: revolute/continuous values are degrees in the file, prismatic metres.
void applyJoints(const YamlValue& joints, Agent& a) {
  if (!joints.isMap()) joints.fail("a mapping of joint name to value", joints.describe());
  const auto& kin = a.model->kinematics;
  for (const auto& name : joints.keys()) {
    const YamlValue jv = joints.at(name);
    const int j = kin.jointIndex(name);
    if (j < 0 || kin.joints[j].q_index < 0) {
      std::string known;
      for (const auto& jt : kin.joints)
        if (jt.q_index >= 0) known += (known.empty() ? "" : ", ") + jt.name;
      jv.fail("a movable joint of " + a.model->name + " (" + known + ")", "'" + name + "'");
    }
    const Joint& jt = kin.joints[j];
    double value = jv.asDouble();
    if (jt.type != JointType::Prismatic) value = deg2rad(value);
    if (jt.type != JointType::Continuous && (value < jt.lower - 1e-9 || value > jt.upper + 1e-9)) {
      const bool deg = jt.type != JointType::Prismatic;
      const double k = deg ? 180.0 / kPi : 1.0;
      jv.fail(
          fmt::format("a value within the joint limits [{:g}, {:g}] {}", jt.lower * k, jt.upper * k, deg ? "deg" : "m"),
          jv.describe());
    }
    a.q[jt.q_index] = value;
  }
}

AgentEntry readAgent(const YamlValue& v, const std::filesystem::path& base_dir,
                     std::map<long, std::shared_ptr<const AgentModel>>& humans) {
  v.allowOnly({"id", "type", "model", "posture", "height", "pose", "joints", "max_effort"});
  AgentEntry out;
  out.where = v.location();
  Agent& a = out.agent;
  a.name = v.at("id").asString();
  if (a.name.empty()) v.at("id").fail("a non-empty id", "an empty string");
  const std::string type = v.at("type").asEnum({"human", "robot"});
  if (type == "human") {
    if (v.has("model"))
      v.at("model").fail("no model for a human (the human is built in; use height)", v.at("model").describe());
    a.height = 1.75;
    if (auto h = v.find("height")) {
      a.height = h->asPositive();
      if (a.height < 1.0 || a.height > 2.3) h->fail("a stature between 1.0 and 2.3 m", h->describe());
    }
    const long key = std::lround(a.height * 1000.0);
    auto& model = humans[key];
    if (!model) model = makeHumanModel(HumanParams{a.height});
    a.model = model;
  } else {
    if (v.has("height"))
      v.at("height").fail("no height for a robot (it comes from its model)", v.at("height").describe());
    const YamlValue m = v.at("model");
    try {
      a.model = loadRobotModel(m.asString(), base_dir);
    } catch (const InputError& e) {
      const InputIssue& inner = e.issues().front();
      // A malformed URDF/YAML is reported where it is broken (its own file and line); an unknown
      // name or a missing file is reported at the scene key that named it.
      const bool in_model_file = inner.key != "model";
      if (in_model_file) throw;
      std::string names;
      for (const auto& n : builtinRobotNames()) names += (names.empty() ? "" : ", ") + n;
      // A path that is no regular file says what it is ("no such file", "a directory").
      const bool file_kind = !inner.got.empty() && inner.got.front() != '\'';
      m.fail("a built-in robot (" + names + ") or a readable URDF path",
             "'" + m.asString() + "'" + (file_kind ? " (" + inner.got + ")" : ""));
    }
  }
  a.q = a.model->kinematics.neutral();
  if (auto p = v.find("posture")) {
    a.posture = p->asString();
    if (!applyPosture(*a.model, a.posture, a.q)) {
      std::string known;
      for (const auto& [name, preset] : a.model->semantics.postures) known += (known.empty() ? "" : ", ") + name;
      p->fail("a posture of " + a.model->name + " (" + (known.empty() ? "none defined" : known) + ")", p->describe());
    }
  } else if (applyPosture(*a.model, "standing", a.q)) {
    a.posture = "standing";
  }
  a.X_WB = readPose(v.at("pose"));
  if (auto j = v.find("joints")) applyJoints(*j, a);
  if (auto me = v.find("max_effort")) {
    me->allowOnly({"see", "reach"});
    a.max_effort.where = me->location();
    if (auto s = me->find("see")) a.max_effort.see = s->asString();
    if (auto r = me->find("reach")) a.max_effort.reach = r->asString();
  }
  return out;
}

Workspace readWorkspace(const YamlValue& v) {
  v.allowOnly({"min", "max", "cell"});
  Workspace w;
  w.min = readPoint(v.at("min"));
  w.max = readPoint(v.at("max"));
  if (auto c = v.find("cell")) {
    w.cell = c->asPositive();
    if (w.cell < kMinCell_m || w.cell > kMaxCell_m)
      c->fail(fmt::format("a cell size in [{:g}, {:g}] m", kMinCell_m, kMaxCell_m), c->describe());
  }
  for (int i = 0; i < 3; ++i)
    if (!(w.max[i] > w.min[i]))
      v.at("max").fail(
          fmt::format("max > min on every axis (min is [{:g}, {:g}, {:g}])", w.min.x(), w.min.y(), w.min.z()),
          fmt::format("[{:g}, {:g}, {:g}]", w.max.x(), w.max.y(), w.max.z()));
  // Counted in double: Workspace::dims() is int per axis and would overflow first.
  double cells = 1.0;
  for (int i = 0; i < 3; ++i) cells *= std::max(1.0, std::ceil((w.max[i] - w.min[i]) / w.cell - 1e-9));
  if (cells > double(kMaxWorkspaceCells)) {
    v.fail("a workspace of at most " + std::to_string(kMaxWorkspaceCells) + " cells (enlarge cell or shrink the box)",
           fmt::format("{:.0f} cells", cells));
  }
  return w;
}

/// Runs `f`, turning an InputError into collected issues so one bad entry does not hide the next.
template <class F>
void collect(IssueCollector& issues, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    for (const auto& i : e.issues()) issues.add(i);
  }
}

}  // namespace

Scene parseScene(const std::string& yaml_text, const std::string& name, const std::filesystem::path& base_dir) {
  const YamlValue root = parseYamlString(yaml_text, name);
  if (!root.isMap()) root.fail("a scene mapping (name, workspace, objects, agents)", root.describe());
  root.allowOnly({"name", "description", "workspace", "objects", "agents", "source"});
  Scene scene;
  scene.name = root.at("name").asString();
  IssueCollector issues;
  collect(issues, [&] {
    if (auto w = root.find("workspace")) scene.workspace = readWorkspace(*w);
  });
  std::vector<Entity> objects;
  std::vector<AgentEntry> agents;
  std::map<std::string, SourceLocation> seen;
  auto checkUnique = [&](const YamlValue& idv) {
    const std::string id = idv.asString();
    if (auto it = seen.find(id); it != seen.end()) {
      idv.fail("a unique id (first used at line " + std::to_string(it->second.line) + ")", "duplicate '" + id + "'");
    }
    seen[id] = idv.location();
  };
  if (auto objs = root.find("objects")) {
    const std::size_t n = objs->size();
    if (n > kMaxSceneObjects) objs->fail("at most " + std::to_string(kMaxSceneObjects) + " objects", objs->describe());
    for (std::size_t i = 0; i < n; ++i)
      collect(issues, [&] {
        const YamlValue ov = (*objs)[i];
        objects.push_back(readObject(ov, base_dir));
        checkUnique(ov.at("id"));
      });
  }
  std::map<long, std::shared_ptr<const AgentModel>> humans;
  if (auto ags = root.find("agents")) {
    const std::size_t n = ags->size();
    if (n > kMaxSceneAgents) ags->fail("at most " + std::to_string(kMaxSceneAgents) + " agents", ags->describe());
    for (std::size_t i = 0; i < n; ++i)
      collect(issues, [&] {
        const YamlValue av = (*ags)[i];
        agents.push_back(readAgent(av, base_dir, humans));
        checkUnique(av.at("id"));
      });
  }
  issues.throwIfAny();
  for (auto& e : objects) scene.addEntity(std::move(e));
  for (auto& a : agents) scene.addAgent(std::move(a.agent), a.where);
  return scene;
}

Scene loadScene(const std::filesystem::path& file) {
  Scene s = parseScene(readTextFile(file), file.string(), file.parent_path());
  s.source = file;
  return s;
}

std::filesystem::path defaultScenePath() { return dataDir() / "scenes" / "table-two-humans-pr2.yaml"; }

}  // namespace manava::world
