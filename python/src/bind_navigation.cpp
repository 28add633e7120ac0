// Python view of the navigation layer: a socially-aware planner on a ROS map.
#include <pybind11/numpy.h>

#include <memory>

#include "bindings.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/social_planner.h"
#include "manava/navigation/structure.h"

namespace manava::python {
namespace {

using namespace manava::navigation;

// The map, its structure and the planner that borrows both (held together, never moved).
struct MapPlanner {
  OccupancyGrid grid;
  Structure structure;
  std::unique_ptr<SocialPlanner> planner;
  std::unique_ptr<ShortestPlanner> shortest;
  std::unique_ptr<VoronoiPlanner> voronoi;

  MapPlanner(const std::string& map_yaml, const std::string& rules_yaml)
      : grid(loadRosMap(map_yaml)), structure(buildStructure(grid)) {
    const RuleSet rules = rules_yaml.empty() ? defaultRuleSet() : loadRuleSet(rules_yaml);
    planner = std::make_unique<SocialPlanner>(grid, structure, rules);
    shortest = std::make_unique<ShortestPlanner>(grid, structure, rules.robot.radius_m);
    voronoi = std::make_unique<VoronoiPlanner>(grid, structure, rules.robot.radius_m);
  }
};

struct PyPlan {
  std::string status;
  py::array_t<double> path;
  py::array_t<double> milestones;
  double length_m = 0.0;
  double plan_ms = 0.0;
  int static_iterations = 0;
  int dynamic_iterations = 0;
  py::list events;
};

// A person as (x, y) or (x, y, vx, vy) or (x, y, vx, vy, facing_rad), frame of the map.
PersonState personFrom(const std::vector<double>& v, int id) {
  if (v.size() != 2 && v.size() != 4 && v.size() != 5) {
    throw py::value_error("a person is (x, y), (x, y, vx, vy) or (x, y, vx, vy, facing_rad)");
  }
  PersonState p;
  p.id = id;
  p.p_M = {v[0], v[1]};
  if (v.size() >= 4) p.v_M = {v[2], v[3]};
  if (v.size() == 5) p.facing_rad = v[4];
  return p;
}

PyPlan plan(MapPlanner& mp, const Vec2& start, const Vec2& goal, const std::vector<std::vector<double>>& people,
            const std::string& kind, std::optional<double> timeout_s) {
  PlanRequest req;
  req.start_M = start;
  req.goal_M = goal;
  for (std::size_t i = 0; i < people.size(); ++i) req.people.push_back(personFrom(people[i], static_cast<int>(i)));
  const Deadline deadline = timeout_s ? Deadline::in(*timeout_s) : Deadline::never();
  PlanResult r;
  {
    py::gil_scoped_release nogil;
    if (kind == "social") {
      r = mp.planner->plan(req, deadline);
    } else if (kind == "shortest") {
      r = mp.shortest->plan(req, deadline);
    } else if (kind == "voronoi") {
      r = mp.voronoi->plan(req, deadline);
    } else {
      py::gil_scoped_acquire gil;
      throw py::value_error("planner must be 'social', 'shortest' or 'voronoi', got '" + kind + "'");
    }
  }
  PyPlan p;
  p.status = toString(r.status);
  p.path = pointsArray(r.path_M);
  p.milestones = pointsArray(r.milestones_M);
  p.length_m = r.length_m;
  p.plan_ms = r.plan_ms;
  p.static_iterations = r.static_iterations;
  p.dynamic_iterations = r.dynamic_iterations;
  for (const PlanEvent& e : r.events) {
    py::dict d;
    d["type"] = e.type;
    d["reason"] = e.reason;
    d["person"] = e.person;
    d["side"] = e.side;
    d["distance_m"] = e.distance_m;
    p.events.append(d);
  }
  return p;
}

}  // namespace

void bindNavigation(py::module_& m) {
  py::class_<PyPlan>(m, "PathPlan", "A planned path (social_planner.h PlanResult), frame of the map.")
      .def_readonly("status", &PyPlan::status)
      .def_readonly("path", &PyPlan::path, "(N, 2) smooth path samples (m)")
      .def_readonly("milestones", &PyPlan::milestones, "(K, 2) ordered milestones, start .. goal")
      .def_readonly("length_m", &PyPlan::length_m)
      .def_readonly("plan_ms", &PyPlan::plan_ms)
      .def_readonly("static_iterations", &PyPlan::static_iterations)
      .def_readonly("dynamic_iterations", &PyPlan::dynamic_iterations)
      .def_readonly("events", &PyPlan::events, "decisions: dicts with type, reason, person, side, distance_m")
      .def("__repr__",
           [](const PyPlan& p) { return "<PathPlan " + p.status + ", " + std::to_string(p.length_m) + " m>"; });

  py::class_<MapPlanner>(m, "SocialPlanner",
                         "The socially-aware planner (thesis §6.2) on a ROS map_server map, with a rule set "
                         "(default data/navigation/rules.yaml).")
      .def(py::init<const std::string&, const std::string&>(), py::arg("map_yaml"), py::arg("rules") = "")
      .def("plan", &plan, py::arg("start"), py::arg("goal"), py::arg("people") = std::vector<std::vector<double>>{},
           py::arg("planner") = "social", py::arg("timeout_s") = std::nullopt,
           "Plans from start to goal (x, y in m) among people ((x, y[, vx, vy[, facing_rad]]) each).")
      .def_property_readonly("resolution", [](const MapPlanner& mp) { return mp.grid.resolution(); })
      .def(
          "is_free",
          [](const MapPlanner& mp, const Vec2& p) {
            const auto c = mp.grid.cellAt(p);
            return !mp.grid.blocked(c);
          },
          py::arg("point"), "Whether the map cell at the point is free.");
}

}  // namespace manava::python
