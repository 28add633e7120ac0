// Scripted scenes and streams (see scenarios.h). Scenes are built as YAML text; where an object
// must sit exactly under a hand, the hand is placed first by forward kinematics and the object is
// sized or placed to meet it, so no inverse kinematics is needed.
#include "manava/situation/scenarios.h"

#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/math.h"
#include "manava/core/random.h"
#include "manava/world/scene_loader.h"

namespace manava::situation {
namespace {

using nlohmann::json;
using JointMap = std::map<std::string, double>;  ///< degrees (revolute) or metres (base_z)

/// Piecewise-linear keyframes; constant before the first and after the last.
struct Track {
  std::vector<std::pair<double, double>> keys;
  Track& key(double t, double v) {
    keys.emplace_back(t, v);
    return *this;
  }
  double at(double t) const {
    if (t <= keys.front().first) return keys.front().second;
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (t <= keys[i].first) {
        const double a = (t - keys[i - 1].first) / (keys[i].first - keys[i - 1].first);
        return keys[i - 1].second + a * (keys[i].second - keys[i - 1].second);
      }
    return keys.back().second;
  }
};

struct Script {
  std::map<std::string, std::map<std::string, Track>> joints;  ///< agent -> joint -> track
  std::map<std::string, std::function<Pose(double)>> bases;    ///< agent base poses
  std::map<std::string, std::function<Pose(double, const world::Scene&)>> objects;
  /// Hold the configuration `q` over [t0, t1] and move from the previous key at t0 (a step).
  void hold(const std::string& agent, double t, const JointMap& q) {
    for (const auto& [j, v] : q) joints[agent][j].key(t, v);
  }
};

world::Scene parse(const std::string& text, const std::string& name) {
  return world::parseScene(text, name + ".yaml", dataDir() / "scenes");
}

void setJoints(world::Scene& s, const std::string& agent, const JointMap& q) {
  const AgentId a = *s.findAgent(agent);
  for (const auto& [j, v] : q) {
    const auto& kin = s.agent(a).model->kinematics;
    const auto& jt = kin.joints[kin.jointIndex(j)];
    s.setAgentJoint(a, j, jt.type == world::JointType::Prismatic ? v : deg2rad(v));
  }
}

Pose handPose(const world::Scene& s, const std::string& agent, int arm = 0) {
  const world::Agent& a = s.agent(*s.findAgent(agent));
  return a.X_WL[a.model->semantics.arms[arm].hand_link];
}

/// Lowest point of the hand's box.
double handBottom(const world::Scene& s, const std::string& agent, int arm = 0) {
  const world::Agent& a = s.agent(*s.findAgent(agent));
  const int link = a.model->semantics.arms[arm].hand_link;
  const auto& g = a.model->kinematics.links[link].geometry.front();
  const Vec3 half = 0.5 * std::get<world::Box>(g.shape).size;
  double z = 1e9;
  for (int i = -1; i <= 1; i += 2)
    for (int j = -1; j <= 1; j += 2)
      for (int k = -1; k <= 1; k += 2)
        z = std::min(z, (a.X_WL[link] * g.X_LG * Vec3(i * half.x(), j * half.y(), k * half.z())).z());
  return z;
}

std::string poseYaml(const Pose& X) {
  const Vec3 p = X.translation(), r = rpyFromRotation(X.linear()) * (180.0 / kPi);
  std::ostringstream o;
  o.precision(6);
  o << std::fixed << "{xyz: [" << p.x() << ", " << p.y() << ", " << p.z() << "], rpy: [" << r.x() << ", " << r.y()
    << ", " << r.z() << "]}";
  return o.str();
}

std::string boxLine(const std::string& id, const std::string& type, const Vec3& size, const Pose& X) {
  std::ostringstream o;
  o << "  - {id: " << id << ", type: " << type << ", shape: {box: [" << size.x() << ", " << size.y() << ", " << size.z()
    << "]}, pose: " << poseYaml(X) << "}\n";
  return o.str();
}

std::string cylinderLine(const std::string& id, double r, double h, const Pose& X) {
  std::ostringstream o;
  o << "  - {id: " << id << ", type: object, shape: {cylinder: {radius: " << r << ", height: " << h
    << "}}, pose: " << poseYaml(X) << "}\n";
  return o.str();
}

json poseJson(const Pose& X) {
  const Vec3 p = X.translation(), r = rpyFromRotation(X.linear()) * (180.0 / kPi);
  auto round6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  return {{"xyz", {round6(p.x()), round6(p.y()), round6(p.z())}},
          {"rpy", {round6(r.x()), round6(r.y()), round6(r.z())}}};
}

/// Renders the script at `hz` into JSON Lines; each line carries only what changed since the last.
std::string render(const std::string& scene_text, const std::string& name, const Script& sc, double seconds,
                   double hz) {
  world::Scene w = parse(scene_text, name);
  std::string out;
  json last_joints, last_poses;
  const int n = static_cast<int>(std::lround(seconds * hz));
  for (int i = 0; i <= n; ++i) {
    const double t = i / hz;
    json line = {{"t", std::round(t * 1e6) / 1e6}};
    for (const auto& [agent, tracks] : sc.joints) {
      JointMap q;
      for (const auto& [j, tr] : tracks) q[j] = tr.at(t);
      setJoints(w, agent, q);
      for (const auto& [j, v] : q) {
        const double r = std::round(v * 1e6) / 1e6;
        if (!last_joints.contains(agent) || !last_joints[agent].contains(j) || last_joints[agent][j] != r) {
          line["joints"][agent][j] = r;
          last_joints[agent][j] = r;
        }
      }
    }
    for (const auto& [agent, f] : sc.bases) {
      w.setAgentBase(*w.findAgent(agent), f(t));
      const json p = poseJson(f(t));
      if (last_poses[agent] != p) line["poses"][agent] = last_poses[agent] = p;
    }
    for (const auto& [obj, f] : sc.objects) {
      const Pose X = f(t, w);
      w.setEntityPose(*w.findEntity(obj), X);
      const json p = poseJson(X);
      if (last_poses[obj] != p) line["poses"][obj] = last_poses[obj] = p;
    }
    out += line.dump() + "\n";
  }
  return out;
}

/// The object rests at X0 until `grab`, then moves with the hand until `release`, then stays.
std::function<Pose(double, const world::Scene&)> carried(const std::string& agent, Pose X0, double grab,
                                                         double release) {
  struct State {
    bool init = false;
    Pose X_HO, X_end;
    bool ended = false;
  };
  auto st = std::make_shared<State>();
  return [=](double t, const world::Scene& w) {
    if (t < grab) return X0;
    if (!st->init) {
      st->X_HO = handPose(w, agent).inverse() * X0;
      st->init = true;
    }
    if (t <= release) {
      st->X_end = handPose(w, agent) * st->X_HO;
      return st->X_end;
    }
    return st->X_end;
  };
}

/// Beside the hand on its +y side, resting on a surface at `top`.
Pose besideHand(const world::Scene& w, const std::string& agent, double radius, double height, double top) {
  const Pose X = handPose(w, agent);
  Vec3 side = X.linear().col(1);
  side.z() = 0;
  side.normalize();
  const Vec3 c = X.translation() + side * (0.016 + radius + 0.006);
  return makePose(Vec3(c.x(), c.y(), top + 0.5 * height));
}

const char* kHeader = "workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}\n";

}  // namespace

Scenario s14Scenario() {
  Scenario s;
  s.name = "s14-sit-box-tape";
  const std::string agents =
      "agents:\n  - {id: human1, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0], rpy: [0, 0, "
      "0]}}\n";
  std::string objects =
      "objects:\n" + boxLine("sofa", "furniture", Vec3(0.5, 0.36, 0.4), makePose(Vec3(-0.25, 0, 0.2)));
  world::Scene w = parse("name: " + s.name + "\n" + kHeader + objects + agents, s.name);
  const JointMap box_q = {{"r_shoulder_yaw", -40}, {"r_shoulder_pitch", 45}, {"r_elbow", 30}};
  const JointMap table_q = {{"r_shoulder_yaw", 20}, {"r_shoulder_pitch", 55}, {"r_elbow", 30}};
  const JointMap rest_q = {{"r_shoulder_yaw", 0}, {"r_shoulder_pitch", 0}, {"r_elbow", 0}};
  setJoints(w, "human1", box_q);
  const double box_top = handBottom(w, "human1") - 0.008;
  const Vec3 hb = handPose(w, "human1").translation();
  objects += boxLine("box", "object", Vec3(0.24, 0.24, box_top), makePose(Vec3(hb.x(), hb.y(), 0.5 * box_top)));
  setJoints(w, "human1", table_q);
  const double table_top = handBottom(w, "human1") - 0.008;
  const Vec3 ht = handPose(w, "human1").translation();
  objects += boxLine("table", "furniture", Vec3(0.5, 0.5, table_top),
                     makePose(Vec3(ht.x() + 0.2, ht.y() + 0.15, 0.5 * table_top)));
  const Pose tape0 = besideHand(w, "human1", 0.035, 0.03, table_top);
  objects += cylinderLine("grey_tape", 0.035, 0.03, tape0);
  s.scene_yaml =
      "# S14 (thesis Figs 5.12-5.15): a person sits down, stands up, rests a hand on a box and on the\n"
      "# table, then picks up the grey tape. Generated by situation::s14Scenario().\nname: " +
      s.name + "\n" + kHeader + objects + agents;

  world::Scene ref = parse(s.scene_yaml, s.name);
  const auto& sit = ref.agents()[0].model->semantics.postures.at("sitting");
  const auto& stand = ref.agents()[0].model->semantics.postures.at("standing");
  auto posture = [](const std::map<std::string, double>& p) {
    JointMap q;
    for (const auto& [j, v] : p) q[j] = j == "base_z" ? v : rad2deg(v);
    return q;
  };
  Script sc;
  // Phases 1 s long with at least 1.6 s between them, so each movement ends (t2 after the
  // smoothed value stops changing) before the next begins.
  s.marks = {{"sit_start", 1.0},   {"sit_end", 2.0},   {"stand_start", 4.0}, {"stand_end", 5.0},
             {"box_start", 6.6},   {"box_end", 7.6},   {"table_start", 9.6}, {"table_end", 10.6},
             {"lift_start", 12.6}, {"lift_end", 13.6}, {"end", 15.5}};
  const auto& m = s.marks;
  for (double t : {0.0, m.at("sit_start")}) sc.hold("human1", t, posture(stand));
  for (double t : {m.at("sit_end"), m.at("stand_start")}) sc.hold("human1", t, posture(sit));
  sc.hold("human1", m.at("stand_end"), posture(stand));
  for (double t : {0.0, m.at("box_start")}) sc.hold("human1", t, rest_q);
  for (double t : {m.at("box_end"), m.at("table_start")}) sc.hold("human1", t, box_q);
  for (double t : {m.at("table_end"), m.at("lift_start")}) sc.hold("human1", t, table_q);
  JointMap lifted = table_q;
  lifted["r_shoulder_pitch"] += 25;
  sc.hold("human1", m.at("lift_end"), lifted);
  sc.objects["grey_tape"] = carried("human1", tape0, m.at("lift_start"), m.at("end") + 1);
  s.stream_jsonl = render(s.scene_yaml, s.name, sc, m.at("end"), 10.0);
  return s;
}

Scenario sallyAnneScenario() {
  Scenario s;
  s.name = "sally-anne";
  const std::string agents =
      "agents:\n"
      "  - {id: human1, type: human, posture: standing, height: 1.75, pose: {xyz: [0, -0.75, 0], rpy: [0, 0, 90]}}\n"
      "  - {id: human2, type: human, posture: standing, height: 1.65, pose: {xyz: [0.95, 0.1, 0], rpy: [0, 0, 180]},"
      " joints: {neck_tilt: 35}}\n";
  world::Scene w = parse("name: " + s.name + "\n" + kHeader + "objects: []\n" + agents, s.name);
  const JointMap rest = {{"waist_pitch", 0}, {"r_shoulder_yaw", 0}, {"r_shoulder_pitch", 0}, {"r_elbow", 0}};
  const JointMap grab = {{"waist_pitch", 30}, {"r_shoulder_yaw", 0}, {"r_shoulder_pitch", 50}, {"r_elbow", 20}};
  setJoints(w, "human1", grab);
  const double top = handBottom(w, "human1") - 0.008;
  const Vec3 hg = handPose(w, "human1").translation();
  std::string objects =
      "objects:\n" + boxLine("table", "furniture", Vec3(1.2, 0.8, top), makePose(Vec3(0.0, hg.y() + 0.3, 0.5 * top)));
  const Pose tape0 = besideHand(w, "human1", 0.035, 0.03, top);
  // Where the tape ends: the hand turned 35° to the right and lowered until the carried tape's
  // bottom meets the box floor (bisection on the shoulder pitch).
  const Pose X_HT = handPose(w, "human1").inverse() * tape0;
  const double floor_top = top + 0.004 + 0.003;  // box floor (0.4 cm at this scale) + clearance
  JointMap put = grab;
  put["r_shoulder_yaw"] = -35;
  auto tapeBottom = [&](double pitch) {
    put["r_shoulder_pitch"] = pitch;
    setJoints(w, "human1", put);
    const Pose X = handPose(w, "human1") * X_HT;
    return (X * Vec3(0, 0, -0.015)).z() - 0.035 * std::abs(X.linear()(2, 0));
  };
  double lo = 30, hi = 110;  // the hand's lowest point is near 20°: above it the height only grows
  MANAVA_DEMAND(tapeBottom(lo) < floor_top && tapeBottom(hi) > floor_top, "sally-anne: no pitch puts the tape down");
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tapeBottom(mid) < floor_top ? lo : hi) = mid;
  }
  tapeBottom(hi);
  const Pose tape_end = handPose(w, "human1") * X_HT;
  objects += cylinderLine("grey_tape", 0.035, 0.03, tape0);
  objects +=
      "  - {id: box, type: object, container: true, shape: {mesh: {file: ../meshes/trashbin.obj, scale: [1.0, 1.0, "
      "0.4]}}, pose: " +
      poseYaml(makePose(Vec3(tape_end.translation().x(), tape_end.translation().y(), top))) + "}\n";
  s.scene_yaml =
      "# Sally-Anne: while human2 looks away, human1 moves the grey tape from the table into the box.\n"
      "# Generated by situation::sallyAnneScenario().\nname: " +
      s.name + "\n" + kHeader + objects + agents;
  s.marks = {{"turn_start", 0.5}, {"turn_end", 1.5}, {"grab_start", 1.5}, {"grab_end", 2.5},
             {"carry_end", 3.5},  {"let_go", 4.0},   {"back_end", 5.0},   {"end", 6.0}};
  const auto& m = s.marks;
  Script sc;
  sc.bases["human2"] = [m](double t) {
    const double a = std::clamp((t - m.at("turn_start")) / (m.at("turn_end") - m.at("turn_start")), 0.0, 1.0);
    return makePose(Vec3(0.95, 0.1, 0), Vec3(0, 0, deg2rad(180 - 180 * a)));
  };
  for (double t : {0.0, m.at("grab_start")}) sc.hold("human1", t, rest);
  for (double t : {m.at("grab_end"), m.at("grab_end") + 0.2}) sc.hold("human1", t, grab);
  JointMap over = put;
  over["r_shoulder_pitch"] = put["r_shoulder_pitch"] + 25;
  over["r_shoulder_yaw"] = -20;
  sc.hold("human1", 0.5 * (m.at("grab_end") + 0.2 + m.at("carry_end")), over);
  for (double t : {m.at("carry_end"), m.at("let_go")}) sc.hold("human1", t, put);
  sc.hold("human1", m.at("back_end"), rest);
  sc.objects["grey_tape"] = carried("human1", tape0, m.at("grab_end") + 0.2, m.at("let_go"));
  s.stream_jsonl = render(s.scene_yaml, s.name, sc, m.at("end"), 10.0);
  return s;
}

Scenario attentionScenario() {
  Scenario s;
  s.name = "attention-mug";
  const std::string objects = "objects:\n" +
                              boxLine("table", "furniture", Vec3(1.0, 2.0, 0.73), makePose(Vec3(0.9, 0.3, 0.365))) +
                              cylinderLine("mug", 0.04, 0.1, makePose(Vec3(0.7, 0.9, 0.78))) +
                              boxLine("book", "object", Vec3(0.2, 0.15, 0.04), makePose(Vec3(0.8, -0.1, 0.75)));
  const std::string agents =
      "agents:\n  - {id: human1, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0], rpy: [0, 0, "
      "0]}}\n";
  s.scene_yaml =
      "# A person looks at a book, then turns the head to a mug. Generated by situation::attentionScenario().\n"
      "name: " +
      s.name + "\n" + kHeader + objects + agents;
  world::Scene w = parse(s.scene_yaml, s.name);
  // Aim the head at a point by a few fixed-point steps on pan and tilt (the eye is off the neck axis).
  auto aim = [&](const Vec3& p) {
    JointMap q = {{"neck_pan", 0}, {"neck_tilt", 0}};
    for (int i = 0; i < 20; ++i) {
      setJoints(w, "human1", q);
      const world::Agent& a = w.agents()[0];
      const Pose X_WE = a.X_WL[a.model->semantics.eye_link] * a.model->semantics.X_LE;
      const Vec3 d = X_WE.inverse() * p;
      q["neck_pan"] += rad2deg(std::atan2(d.y(), d.x()));
      q["neck_tilt"] -= rad2deg(std::atan2(d.z(), d.head<2>().norm()));
    }
    return q;
  };
  const JointMap at_book = aim(Vec3(0.8, -0.1, 0.75)), at_mug = aim(Vec3(0.7, 0.9, 0.78));
  s.marks = {{"turn_start", 2.0}, {"turn_end", 2.5}, {"end", 5.0}};
  Script sc;
  for (double t : {0.0, s.marks["turn_start"]}) sc.hold("human1", t, at_book);
  sc.hold("human1", s.marks["turn_end"], at_mug);
  s.stream_jsonl = render(s.scene_yaml, s.name, sc, s.marks["end"], 10.0);
  return s;
}

Scenario jitterScenario(double seconds, double amplitude, unsigned seed) {
  Scenario base = s14Scenario();
  Scenario s;
  s.name = "jitter";
  s.scene_yaml = base.scene_yaml;
  world::Scene w = parse(s.scene_yaml, s.name);
  Rng rng(seed);
  std::string out;
  const int n = static_cast<int>(std::lround(seconds * 10.0));
  for (int i = 0; i <= n; ++i) {
    json line = {{"t", i / 10.0}};
    for (const world::Entity& e : w.entities()) {
      const Vec3 noise(rng.uniform(-amplitude, amplitude), rng.uniform(-amplitude, amplitude),
                       rng.uniform(-amplitude, amplitude));
      const Pose X0 = e.kind == world::EntityKind::Agent ? w.agent(e.agent).X_WB : e.X_WE;
      Pose X = X0;
      X.translation() += noise;
      line["poses"][e.name] = poseJson(X);
    }
    out += line.dump() + "\n";
  }
  s.stream_jsonl = out;
  return s;
}

Scenario benchScenario(double seconds, double hz, unsigned seed) {
  Scenario s;
  s.name = "bench-3-agents-20-objects";
  Rng rng(seed);
  std::string objects = "objects:\n" + boxLine("table", "furniture", Vec3(1.6, 1.0, 0.73), makePose(Vec3(0, 0, 0.365)));
  std::vector<Vec3> spots;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) spots.emplace_back(-0.64 + 0.32 * i, -0.36 + 0.24 * j, 0.73);
  for (int k = 0; k < 20; ++k) {
    const Vec3 p = spots[static_cast<std::size_t>(k)];
    const std::string id = "obj" + std::to_string(k);
    if (k % 2 == 0)
      objects += boxLine(id, "object", Vec3(0.08, 0.06, 0.1), makePose(p + Vec3(0, 0, 0.05)));
    else
      objects += cylinderLine(id, 0.035, 0.12, makePose(p + Vec3(0, 0, 0.06)));
  }
  const std::string agents =
      "agents:\n"
      "  - {id: walker, type: human, posture: standing, height: 1.75, pose: {xyz: [-1.0, -0.95, 0], rpy: [0, 0, 0]}}\n"
      "  - {id: watcher, type: human, posture: standing, height: 1.65, pose: {xyz: [1.15, 0.4, 0], rpy: [0, 0, 180]}}\n"
      "  - {id: worker, type: human, posture: sitting, height: 1.70, pose: {xyz: [-0.1, 0.85, 0], rpy: [0, 0, -90]}}\n";
  s.scene_yaml =
      "# Benchmark stream scene: 3 people, 20 objects. Generated by situation::benchScenario().\nname: " + s.name +
      "\n" + kHeader + objects + agents;
  Script sc;
  // The walker goes back and forth along the table at 0.5 m/s, pausing 2 s at each end.
  sc.bases["walker"] = [](double t) {
    const double period = 12.0, u = std::fmod(t, period);
    double x, yaw;
    if (u < 4)
      x = -1.0 + 0.5 * u, yaw = 0;
    else if (u < 6)
      x = 1.0, yaw = 0;
    else if (u < 10)
      x = 1.0 - 0.5 * (u - 6), yaw = 180;
    else
      x = -1.0, yaw = 180;
    return makePose(Vec3(x, -0.95, 0), Vec3(0, 0, deg2rad(yaw)));
  };
  // The watcher turns the head (period 6 s) and now and then the torso.
  Track pan, yaw;
  for (double t = 0; t <= seconds + 3; t += 3) pan.key(t, (static_cast<int>(t / 3) % 2 ? 40.0 : -40.0));
  for (double t = 0; t <= seconds + 5; t += 5) yaw.key(t, (static_cast<int>(t / 5) % 2 ? 15.0 : -15.0));
  sc.joints["watcher"]["neck_pan"] = pan;
  sc.joints["watcher"]["waist_yaw"] = yaw;
  // The worker reaches out and back every 3 s, and one object hops to a free spot each time.
  Track pitch;
  for (double t = 0; t <= seconds + 3; t += 3) pitch.key(t, 0).key(t + 1.0, 60).key(t + 1.5, 60).key(t + 2.5, 0);
  sc.joints["worker"]["r_shoulder_pitch"] = pitch;
  std::vector<Vec3> where = spots;
  for (int k = 0; k < 20; ++k) where[static_cast<std::size_t>(k)].z() += k % 2 == 0 ? 0.05 : 0.06;
  struct Hop {
    int obj;
    double t0;
    Vec3 from, to;
  };
  std::vector<Hop> hops;
  std::vector<Vec3> pos = where;
  for (double t = 1.0; t + 1.5 <= seconds; t += 3.0) {
    const int k = static_cast<int>(rng.uniform(0, 20)) % 20;
    Vec3 to = pos[static_cast<std::size_t>(k)];
    to.x() = std::clamp(to.x() + rng.uniform(-0.12, 0.12), -0.75, 0.75);
    to.y() = std::clamp(to.y() + rng.uniform(-0.08, 0.08), -0.45, 0.45);
    hops.push_back({k, t, pos[static_cast<std::size_t>(k)], to});
    pos[static_cast<std::size_t>(k)] = to;
  }
  for (int k = 0; k < 20; ++k) {
    std::vector<Hop> mine;
    for (const Hop& h : hops)
      if (h.obj == k) mine.push_back(h);
    if (mine.empty()) continue;
    const Vec3 start = where[static_cast<std::size_t>(k)];
    sc.objects["obj" + std::to_string(k)] = [mine, start](double t, const world::Scene&) {
      Vec3 p = start;
      for (const Hop& h : mine) {
        if (t < h.t0) break;
        const double a = std::min(1.0, (t - h.t0) / 1.5);
        p = h.from + a * (h.to - h.from);
        p.z() += 0.15 * std::sin(kPi * a);
      }
      return makePose(p);
    };
  }
  s.stream_jsonl = render(s.scene_yaml, s.name, sc, seconds, hz);
  return s;
}

}  // namespace manava::situation
