// Python view of the manipulation planner through its top-level entry point only (the layer is
// still changing): plan one task and get the `manava plan --json` document (docs/manipulation.md)
// as a dict, with its outcome status and failures.
#include "bindings.h"
#include "manava/manipulation/params.h"
#include "manava/manipulation/plan_json.h"
#include "manava/manipulation/planner.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::python {

void bindManipulation(py::module_& m) {
  m.def(
      "plan_task",
      [](const world::Scene& scene, const std::string& task, const std::string& object, const std::string& performer,
         const std::string& target, double deadline_ms, std::uint64_t seed) {
        using namespace manava::manipulation;
        const auto t = taskFromName(task);
        if (!t)
          throw py::value_error("task must be show, give, make-accessible, hide, put-away or hide-away, got '" + task +
                                "'");
        if (!(deadline_ms > 0)) throw py::value_error("deadline_ms must be > 0");
        PlanRequest req;
        req.task = *t;
        req.object = entityNamed(scene, object);
        if (scene.entity(req.object).kind != world::EntityKind::Object)
          throw py::value_error("'" + object + "' is not an object");
        req.performer = agentNamed(scene, performer);
        if (scene.agent(req.performer).isHuman() || scene.agent(req.performer).model->semantics.arms.empty())
          throw py::value_error("performer '" + performer + "' must be a robot with an arm");
        req.target = agentNamed(scene, target);
        if (!scene.agent(req.target).isHuman()) throw py::value_error("target '" + target + "' must be a human");
        req.deadline_ms = deadline_ms;
        req.seed = seed;
        std::string json;
        {
          py::gil_scoped_release nogil;
          perspective::PerspectiveEngine engine(scene);
          engine.computeAll();
          const Plan plan = planTask(engine, req);
          json = planJson(plan, req, scene, engine.hierarchy()).dump();
        }
        return py::module_::import("json").attr("loads")(json);
      },
      py::arg("scene"), py::arg("task"), py::arg("object"), py::arg("performer"), py::arg("target"),
      py::arg("deadline_ms") = 10000.0, py::arg("seed") = 1,
      "Plans a human-aware manipulation task (`manava plan --json` as a dict): status, failures, stages, "
      "grasp, place, trajectories.");
}

}  // namespace manava::python
