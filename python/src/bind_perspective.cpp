// Python view of the perspective layer: PerspectiveEngine over a Scene, least efforts, Mightability
// Maps as arrays of cell centres, what an agent sees of an object in a virtual state (occluders).
#include <pybind11/numpy.h>

#include "bindings.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::python {
namespace {

using namespace manava::perspective;

Ability abilityFrom(const std::string& s) {
  if (s == "see") return Ability::kSee;
  if (s == "reach") return Ability::kReach;
  throw py::value_error("ability must be 'see' or 'reach', got '" + s + "'");
}

// An effort level given as its name for that ability ("No_Effort", "Arm_Torso"…) or as 0..5.
Effort effortFrom(const PerspectiveEngine& e, Ability a, const py::object& v) {
  if (py::isinstance<py::int_>(v)) {
    const int level = v.cast<int>();
    if (level < 0 || level >= kEffortLevels) throw py::value_error("effort level must be 0..5");
    return static_cast<Effort>(level);
  }
  const std::string name = v.cast<std::string>();
  Effort out = Effort::kNone;
  if (!e.hierarchy().parse(a, name, out)) {
    std::string names;
    for (int l = 0; l < kEffortLevels; ++l) names += (l ? ", " : "") + e.hierarchy().name(a, static_cast<Effort>(l));
    throw py::value_error("unknown " + std::string(abilityName(a)) + " effort '" + name + "' (one of " + names + ")");
  }
  return out;
}

std::vector<std::string> names(const world::Scene& s, const std::vector<EntityId>& ids) {
  std::vector<std::string> out;
  for (EntityId id : ids) out.push_back(s.entity(id).name);
  return out;
}

// Least feasible effort as plain Python values.
struct PyLeastEffort {
  std::string effort;
  int level = 0;
  std::vector<std::string> actions;
  std::string state;
  int hand = -1;
  double score = 0.0;
  std::vector<std::string> blockers;
  std::optional<Eigen::Matrix4d> displaced_base;
};

PyLeastEffort toPy(const PerspectiveEngine& e, Ability a, const LeastEffort& le) {
  PyLeastEffort p;
  p.effort = e.hierarchy().name(a, le.effort);
  p.level = static_cast<int>(le.effort);
  p.actions = le.actions;
  p.state = le.state;
  p.hand = le.hand;
  p.score = le.score;
  p.blockers = names(e.scene(), le.blockers);
  if (le.displaced_base) p.displaced_base = poseMatrix(*le.displaced_base);
  return p;
}

py::array_t<double> cellCentres(const WorkspaceGrid& g, const Bitset& cells) {
  std::vector<Vec3> pts;
  pts.reserve(cells.count());
  cells.forEach([&](std::size_t c) { pts.push_back(g.center(c)); });
  return pointsArray(pts);
}

// What `agent` sees of `object` from the computed see-state `state` (a Fig. 4.7 code).
py::dict objectSee(const PerspectiveEngine& e, const std::string& agent, const std::string& object,
                   const std::string& state) {
  const world::Scene& s = e.scene();
  const AgentPerspective& ap = e.agent(agentNamed(s, agent));
  const EntityId obj = entityNamed(s, object);
  for (std::size_t k = 0; k < ap.see_states.size() && k < ap.see.size(); ++k) {
    const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.see_states[k])];
    if (vs.spec->code != state) continue;
    const ObjectSee& os = ap.see[k].objects.at(obj.value());
    py::dict d;
    d["status"] = seeStatusName(os.status);
    d["visible_cells"] = os.visible_cells;
    d["score"] = os.score;
    d["fov_fraction"] = os.fov_fraction;
    d["occluders"] = names(s, os.occluders);
    return d;
  }
  std::string codes;
  for (int i : ap.see_states) codes += (codes.empty() ? "" : ", ") + ap.states[static_cast<std::size_t>(i)].spec->code;
  throw py::key_error("agent '" + agent + "' has no computed see-state '" + state + "' (has: " + codes + ")");
}

}  // namespace

void bindPerspective(py::module_& m) {
  py::class_<PyLeastEffort>(m, "LeastEffort", "Least feasible effort of an agent for an object (thesis §4.7).")
      .def_readonly("effort", &PyLeastEffort::effort, "level name, e.g. 'No_Effort', 'Arm_Torso'")
      .def_readonly("level", &PyLeastEffort::level, "0 (none) .. 5 (no possible known)")
      .def_readonly("actions", &PyLeastEffort::actions, "enabling actions in order")
      .def_readonly("state", &PyLeastEffort::state, "achieving virtual state code ('' when none)")
      .def_readonly("hand", &PyLeastEffort::hand, "reach: arm index in the agent's model")
      .def_readonly("score", &PyLeastEffort::score, "see: visible fraction in the achieving state")
      .def_readonly("blockers", &PyLeastEffort::blockers, "occluders / obstructors where it is blocked")
      .def_readonly("displaced_base", &PyLeastEffort::displaced_base, "Displacement: the chosen base pose (4x4)")
      .def("__repr__", [](const PyLeastEffort& p) { return "<LeastEffort " + p.effort + " state '" + p.state + "'>"; });

  py::class_<PerspectiveEngine>(m, "PerspectiveEngine",
                                "Mightability Analysis of a scene (perspective_engine.h). Keeps the scene alive; "
                                "call compute() after building and after moving things.")
      .def(py::init([](const world::Scene& scene) { return std::make_unique<PerspectiveEngine>(scene); }),
           py::arg("scene"), py::keep_alive<1, 2>())
      .def(
          "compute", [](PerspectiveEngine& e) { e.computeAll(); }, py::call_guard<py::gil_scoped_release>(),
          "Computes every agent's virtual states, maps and least efforts.")
      .def(
          "update",
          [](PerspectiveEngine& e, const std::vector<std::string>& moved) {
            SceneChange c;
            for (const std::string& n : moved) {
              const EntityId id = entityNamed(e.scene(), n);
              if (e.scene().entity(id).kind == world::EntityKind::Agent) {
                c.moved_agents.push_back(e.scene().entity(id).agent);
              } else {
                c.moved_entities.push_back(id);
              }
            }
            py::gil_scoped_release nogil;
            e.update(c);
          },
          py::arg("moved"), "Recomputes what the named entities' moves (already applied to the scene) change.")
      .def("objects", [](const PerspectiveEngine& e) { return names(e.scene(), e.objects()); })
      .def(
          "least_effort",
          [](const PerspectiveEngine& e, const std::string& agent, const std::string& object,
             const std::string& ability) {
            const Ability a = abilityFrom(ability);
            return toPy(e, a, e.leastEffort(agentNamed(e.scene(), agent), entityNamed(e.scene(), object), a));
          },
          py::arg("agent"), py::arg("object"), py::arg("ability") = "see")
      .def(
          "map",
          [](const PerspectiveEngine& e, const std::string& agent, const std::string& ability, const py::object& effort,
             int hand) {
            const Ability a = abilityFrom(ability);
            const Effort level = effortFrom(e, a, effort);
            if (static_cast<int>(level) >= kMapLevels) throw py::value_error("maps are kept for levels 0..3");
            return cellCentres(e.grid(), e.map(agentNamed(e.scene(), agent), a, level, hand));
          },
          py::arg("agent"), py::arg("ability"), py::arg("effort") = 0, py::arg("hand") = -1,
          "Mightability Map as an (N, 3) array of cell centres (m): places the agent might see / reach "
          "with at most that effort (hand -1: any).")
      .def("object_see", &objectSee, py::arg("agent"), py::arg("object"), py::arg("state") = "C",
           "What the agent sees of the object from a computed see-state: status, visible_cells, score, "
           "fov_fraction, occluders (nearest to the eye first).")
      .def(
          "effort_names",
          [](const PerspectiveEngine& e, const std::string& ability) {
            std::vector<std::string> out;
            for (int l = 0; l < kEffortLevels; ++l)
              out.push_back(e.hierarchy().name(abilityFrom(ability), static_cast<Effort>(l)));
            return out;
          },
          py::arg("ability"))
      .def_property_readonly("cell", [](const PerspectiveEngine& e) { return e.grid().cell(); })
      .def_property_readonly("scene", &PerspectiveEngine::scene, py::return_value_policy::reference_internal);
}

}  // namespace manava::python
