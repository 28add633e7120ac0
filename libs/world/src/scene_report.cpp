// Scene -> JSON / text.
#include "manava/world/scene_report.h"

#include <fmt/format.h>

namespace manava::world {

namespace {
using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json poseJson(const Pose& p) {
  return {{"xyz", vec(p.translation())}, {"rpy", vec(rpyFromRotation(p.linear()) * (180.0 / kPi))}};
}

json shapeJson(const Shape& s) {
  json j{{"kind", shapeKind(s)}};
  if (const auto* b = std::get_if<Box>(&s)) j["size"] = vec(b->size);
  if (const auto* c = std::get_if<Cylinder>(&s)) {
    j["radius"] = c->radius;
    j["height"] = c->height;
  }
  if (const auto* sp = std::get_if<Sphere>(&s)) j["radius"] = sp->radius;
  if (const auto* m = std::get_if<MeshShape>(&s)) {
    j["file"] = m->source;
    j["triangles"] = m->mesh ? m->mesh->triangles.size() : 0;
  }
  return j;
}

json agentFrames(const Agent& a) {
  const auto& sem = a.model->semantics;
  json f;
  f["base"] = poseJson(a.X_WB);
  if (sem.eye_link >= 0) f["eye"] = poseJson(a.X_WL[sem.eye_link] * sem.X_LE);
  for (const auto& arm : sem.arms) {
    f[arm.side + "_shoulder"] = poseJson(a.X_WL[arm.shoulder_link]);
    f[arm.side + "_hand"] = poseJson(a.X_WL[arm.hand_link]);
  }
  return f;
}
}  // namespace

json sceneToJson(const Scene& scene) {
  json j;
  j["name"] = scene.name;
  const auto d = scene.workspace.dims();
  j["workspace"] = {{"min", vec(scene.workspace.min)},
                    {"max", vec(scene.workspace.max)},
                    {"cell", scene.workspace.cell},
                    {"dims", {d[0], d[1], d[2]}},
                    {"cells", scene.workspace.cellCount()}};
  j["entities"] = json::array();
  for (std::size_t i = 0; i < scene.entities().size(); ++i) {
    const Entity& e = scene.entities()[i];
    const Aabb box = scene.entityAabb(EntityId(static_cast<EntityId::value_type>(i)));
    json ej{{"id", e.name},
            {"kind", entityKindName(e.kind)},
            {"pose", poseJson(e.X_WE)},
            {"aabb", {{"min", vec(box.min)}, {"max", vec(box.max)}}}};
    if (e.kind != EntityKind::Agent) {
      ej["shape"] = shapeJson(e.shape);
      ej["weight"] = e.props.weight_kg;
      ej["graspable"] = e.props.graspable;
      if (e.props.is_support) ej["support"] = *e.props.is_support;
      if (e.props.is_container) ej["container"] = *e.props.is_container;
    }
    j["entities"].push_back(std::move(ej));
  }
  j["agents"] = json::array();
  for (const Agent& a : scene.agents()) {
    json aj{{"id", a.name},
            {"kind", a.isHuman() ? "human" : "robot"},
            {"model", a.model->name},
            {"dof", a.model->kinematics.dof()},
            {"links", a.model->kinematics.links.size()},
            {"posture", a.posture},
            {"frames", agentFrames(a)}};
    if (a.isHuman()) aj["height"] = a.height;
    json joints = json::object();
    for (const auto& jt : a.model->kinematics.joints) {
      if (jt.q_index < 0) continue;
      const double v = a.q[jt.q_index];
      joints[jt.name] = jt.type == JointType::Prismatic ? v : rad2deg(v);
    }
    aj["joints"] = std::move(joints);
    j["agents"].push_back(std::move(aj));
  }
  return j;
}

std::string sceneSummary(const Scene& scene) {
  std::size_t objects = 0, furniture = 0;
  for (const auto& e : scene.entities()) {
    objects += e.kind == EntityKind::Object;
    furniture += e.kind == EntityKind::Furniture;
  }
  const auto d = scene.workspace.dims();
  std::string out = fmt::format("scene '{}': {} entities ({} objects, {} furniture, {} agents)\n", scene.name,
                                scene.entities().size(), objects, furniture, scene.agents().size());
  out += fmt::format("workspace: {} x {} x {} cells of {:.3f} m = {} cells\n", d[0], d[1], d[2], scene.workspace.cell,
                     scene.workspace.cellCount());
  out += fmt::format("{:<14} {:<6} {:<18} {:>4} {:>6}  {}\n", "agent", "kind", "model", "dof", "links", "posture");
  for (const Agent& a : scene.agents())
    out +=
        fmt::format("{:<14} {:<6} {:<18} {:>4} {:>6}  {}\n", a.name, a.isHuman() ? "human" : "robot", a.model->name,
                    a.model->kinematics.dof(), a.model->kinematics.links.size(), a.posture.empty() ? "-" : a.posture);
  return out;
}

}  // namespace manava::world
