// Python view of the affordance layer through its top-level entry points only (the layer is still
// changing): an agent's affordances and one task's least-effort candidates, each as the JSON
// document `manava affordances --json` prints (docs/affordance.md), decoded into Python values.
#include "bindings.h"
#include "manava/affordance/agent_affordances.h"
#include "manava/affordance/object_database.h"
#include "manava/affordance/report.h"
#include "manava/affordance/tasks.h"
#include "manava/core/file_io.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::python {
namespace {

py::object fromJson(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace

void bindAffordance(py::module_& m) {
  m.def(
      "agent_affordances",
      [](const world::Scene& scene, const std::string& agent) {
        const AgentId a = agentNamed(scene, agent);
        nlohmann::json j;
        {
          py::gil_scoped_release nogil;
          perspective::PerspectiveEngine engine(scene);
          engine.computeAll();
          affordance::ObjectDatabase db(affordance::defaultCacheDir(), dataDir(),
                                        affordance::loadGraspParams(dataDir() / "affordance" / "grasps.yaml"));
          const auto aff = affordance::agentAffordances(
              engine, db, a, affordance::loadAffordanceParams(dataDir() / "affordance" / "affordances.yaml"));
          j = affordance::agentAffordancesJson(aff, engine);
        }
        return fromJson(j);
      },
      py::arg("scene"), py::arg("agent"),
      "What one agent can do with each object (take, point, carry), which places it can put things on or "
      "into, and where it can move: `manava affordances SCENE --agent ID --json` as a dict.");
  m.def(
      "task_names", [] { return affordance::defaultTaskLibrary().names(); },
      "Agent-agent affordance tasks of data/affordance/tasks.yaml (give, show, make-accessible, ...).");
  m.def(
      "task_affordance",
      [](const world::Scene& scene, const std::string& task, const std::string& performer, const std::string& target,
         const std::string& object, const std::string& criterion) {
        const auto& lib = affordance::defaultTaskLibrary();
        if (!lib.find(task)) throw py::key_error("no task '" + task + "' in data/affordance/tasks.yaml");
        const auto crit = affordance::effortCriterionFrom(criterion);
        if (!crit)
          throw py::value_error("criterion must be balance, min-target or min-performer, got '" + criterion + "'");
        affordance::TaskQuery q{task, agentNamed(scene, performer), agentNamed(scene, target), std::nullopt};
        if (!object.empty()) q.object = entityNamed(scene, object);
        nlohmann::json j;
        {
          py::gil_scoped_release nogil;
          perspective::PerspectiveEngine engine(scene);
          engine.computeAll();
          affordance::TaskEvaluator ev(engine, lib,
                                       affordance::loadTaskParams(dataDir() / "affordance" / "tasks.yaml"));
          const auto r = ev.leastEffort(q, engine.agent(q.performer).caps, engine.agent(q.target).caps, *crit);
          j = affordance::taskJson(r, engine);
        }
        return fromJson(j);
      },
      py::arg("scene"), py::arg("task"), py::arg("performer"), py::arg("target"), py::arg("object") = "",
      py::arg("criterion") = "balance",
      "The least-effort candidate places of an agent-agent task (`manava affordances SCENE --task ... --json`): "
      "status, efforts, reduction, candidates.");
}

}  // namespace manava::python
