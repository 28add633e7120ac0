// The `manava._manava` extension: core and world here, one bind_<layer>.cpp per later layer.
// Errors: bad input raises manava.InputError (a ValueError whose message has file, line, key,
// expected, got); unknown names raise KeyError.
#include <pybind11/numpy.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/version.h"
#include "manava/world/scene_loader.h"

namespace manava::python {

EntityId entityNamed(const world::Scene& scene, const std::string& name) {
  const auto id = scene.findEntity(name);
  if (!id) throw py::key_error("no entity named '" + name + "' in scene '" + scene.name + "'");
  return *id;
}

AgentId agentNamed(const world::Scene& scene, const std::string& name) {
  const auto id = scene.findAgent(name);
  if (!id) throw py::key_error("no agent named '" + name + "' in scene '" + scene.name + "'");
  return *id;
}

Eigen::Matrix4d poseMatrix(const Pose& X) { return X.matrix(); }

namespace {

using world::Scene;

Pose poseFrom(const Vec3& xyz, const Vec3& rpy) { return makePose(xyz, rpy); }

std::vector<std::string> entityNames(const Scene& s, const std::string& kind) {
  std::vector<std::string> out;
  for (const world::Entity& e : s.entities()) {
    if (kind.empty() || kind == world::entityKindName(e.kind)) out.push_back(e.name);
  }
  if (out.empty() && !kind.empty() && kind != "object" && kind != "furniture" && kind != "agent") {
    throw py::value_error("kind must be 'object', 'furniture' or 'agent', got '" + kind + "'");
  }
  return out;
}

std::vector<std::string> jointNames(const Scene& s, const std::string& agent) {
  const world::Agent& a = s.agent(agentNamed(s, agent));
  std::vector<std::string> out(static_cast<std::size_t>(a.model->kinematics.dof()));
  for (const world::Joint& j : a.model->kinematics.joints) {
    if (j.q_index >= 0) out[static_cast<std::size_t>(j.q_index)] = j.name;
  }
  return out;
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<Scene>(m, "Scene", "Entities, agents and their poses (world/scene.h). Copies are independent.")
      .def(py::init([](const std::string& path) { return world::loadScene(path); }), py::arg("path"),
           "Loads a scene file (docs/scene-format.md).")
      .def_readonly("name", &Scene::name)
      .def_property_readonly("source", [](const Scene& s) { return s.source.string(); })
      .def_property_readonly("workspace",
                             [](const Scene& s) {
                               py::dict d;
                               d["min"] = s.workspace.min;
                               d["max"] = s.workspace.max;
                               d["cell"] = s.workspace.cell;
                               return d;
                             })
      .def("entity_names", &entityNames, py::arg("kind") = "",
           "Names of the entities, optionally of one kind ('object', 'furniture', 'agent').")
      .def("agent_names",
           [](const Scene& s) {
             std::vector<std::string> out;
             for (const world::Agent& a : s.agents()) out.push_back(a.name);
             return out;
           })
      .def(
          "kind",
          [](const Scene& s, const std::string& n) { return world::entityKindName(s.entity(entityNamed(s, n)).kind); },
          py::arg("name"))
      .def(
          "pose", [](const Scene& s, const std::string& n) { return poseMatrix(s.entity(entityNamed(s, n)).X_WE); },
          py::arg("name"), "World pose of an entity (an agent's base) as a 4x4 matrix.")
      .def(
          "set_pose",
          [](Scene& s, const std::string& n, const Vec3& xyz, const Vec3& rpy) {
            s.setEntityPose(entityNamed(s, n), poseFrom(xyz, rpy));
          },
          py::arg("name"), py::arg("xyz"), py::arg("rpy") = Vec3::Zero(),
          "Moves an entity (an agent: its base). xyz in m, rpy in rad.")
      .def(
          "aabb",
          [](const Scene& s, const std::string& n) {
            const Aabb b = s.entityAabb(entityNamed(s, n));
            return std::make_pair(Vec3(b.min), Vec3(b.max));
          },
          py::arg("name"), "World bounds (min, max) of an entity's bodies.")
      .def(
          "revision", [](const Scene& s, const std::string& n) { return s.revision(entityNamed(s, n)); },
          py::arg("name"), "Bumped by every change of the entity.")
      .def("joint_names", &jointNames, py::arg("agent"), "Movable joints of an agent, in configuration order.")
      .def(
          "joints", [](const Scene& s, const std::string& a) { return Eigen::VectorXd(s.agent(agentNamed(s, a)).q); },
          py::arg("agent"))
      .def(
          "set_joints",
          [](Scene& s, const std::string& a, const Eigen::VectorXd& q) {
            const AgentId id = agentNamed(s, a);
            if (q.size() != s.agent(id).model->kinematics.dof()) {
              throw py::value_error("agent '" + a + "' has " + std::to_string(s.agent(id).model->kinematics.dof()) +
                                    " joints, got " + std::to_string(q.size()) + " values");
            }
            s.setAgentJoints(id, q);
          },
          py::arg("agent"), py::arg("q"))
      .def(
          "set_joint",
          [](Scene& s, const std::string& a, const std::string& joint, double value) {
            if (!s.setAgentJoint(agentNamed(s, a), joint, value)) {
              throw py::key_error("agent '" + a + "' has no movable joint '" + joint + "'");
            }
          },
          py::arg("agent"), py::arg("joint"), py::arg("value"), "Sets one joint (rad or m).")
      .def(
          "copy", [](const Scene& s) { return Scene(s); }, "An independent copy.")
      .def("__copy__", [](const Scene& s) { return Scene(s); })
      .def(
          "__deepcopy__", [](const Scene& s, py::dict) { return Scene(s); }, py::arg("memo"))
      .def("__repr__", [](const Scene& s) {
        return "<manava.Scene '" + s.name + "': " + std::to_string(s.entities().size()) + " entities, " +
               std::to_string(s.agents().size()) + " agents>";
      });
  m.def(
      "load_scene", [](const std::string& path) { return world::loadScene(path); }, py::arg("path"),
      "Loads a scene file.");
  m.def("default_scene_path", [] { return world::defaultScenePath().string(); });
}

}  // namespace manava::python

PYBIND11_MODULE(_manava, m) {
  namespace py = pybind11;
  m.doc() =
      "manava: socially intelligent robot reasoning (perspective, situation, affordance, manipulation, navigation, "
      "guide)";
  m.attr("__version__") = manava::kVersion;
  static py::exception<manava::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const manava::InputError& e) {
      input_error(e.formatAll().c_str());
    }
  });
  m.def(
      "data_dir", [] { return manava::dataDir().string(); },
      "The bundled data (scenes, robots, parameters): $MANAVA_DATA, else found beside the install.");
  m.def(
      "set_data_dir", [](const std::string& d) { manava::setDataDir(d); }, py::arg("path"),
      "Overrides data_dir() for this process; '' restores the default.");
  manava::python::bindWorld(m);
#ifdef MANAVA_HAS_PERSPECTIVE
  manava::python::bindPerspective(m);
#endif
#ifdef MANAVA_HAS_NAVIGATION
  manava::python::bindNavigation(m);
#endif
#ifdef MANAVA_HAS_GUIDE
  manava::python::bindGuide(m);
#endif
#ifdef MANAVA_HAS_SITUATION
  manava::python::bindSituation(m);
#endif
#ifdef MANAVA_HAS_AFFORDANCE
  manava::python::bindAffordance(m);
#endif
#ifdef MANAVA_HAS_MANIPULATION
  manava::python::bindManipulation(m);
#endif
}
