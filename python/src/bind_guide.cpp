// Python view of the guide layer: one guiding run on the bundled hall, returned as the run's JSON
// document (docs/guide.md lists its keys) decoded into Python values.
#include "bindings.h"
#include "manava/guide/guide_run.h"
#include "manava/guide/state_machine.h"

namespace manava::python {

void bindGuide(py::module_& m) {
  m.def(
      "guide_behaviours", [] { return guide::behaviourNames(); }, "Names of the simulated guided person's behaviours.");
  m.def(
      "run_guide",
      [](const std::string& person, const std::string& controller, std::uint64_t seed, bool stochastic,
         const std::string& params, const std::string& rules, std::optional<double> max_time_s) {
        const auto kind = guide::controllerKindFromString(controller);
        if (!kind)
          throw py::value_error("controller must be 'guide', 'wait_and_move' or 'follow_person', got '" + controller +
                                "'");
        guide::GuideScenario sc = guide::syntheticHallScenario(person);
        sc.stochastic = stochastic;
        if (max_time_s) sc.max_time_s = *max_time_s;
        const guide::GuideParams gp = params.empty() ? guide::defaultGuideParams() : guide::loadGuideParams(params);
        const navigation::RuleSet rs = rules.empty() ? navigation::defaultRuleSet() : navigation::loadRuleSet(rules);
        std::string json;
        {
          py::gil_scoped_release nogil;
          json = guide::guideRunJson(guide::runGuide(sc, *kind, seed, gp, rs), false);
        }
        return py::module_::import("json").attr("loads")(json);
      },
      py::arg("person") = "follow", py::arg("controller") = "guide", py::arg("seed") = 1, py::arg("stochastic") = false,
      py::arg("params") = "", py::arg("rules") = "", py::arg("max_time_s") = std::nullopt,
      "Guides a simulated person (a behaviour name or a tracks CSV) through the bundled hall; returns the "
      "run as a dict (metrics, states, trajectories; docs/guide.md).");
}

}  // namespace manava::python
