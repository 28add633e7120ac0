// Python view of the situation layer: a SituationAssessor over a Scene, fed frames in the
// world-state stream format (docs/scene-format.md: degrees for revolute joints), with the facts,
// changes, events, divergences and params as the `manava facts --json` document (docs/facts.md).
#include <optional>

#include "bindings.h"
#include "manava/situation/assessor.h"
#include "manava/situation/report.h"
#include "manava/situation/situation_params.h"
#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"

namespace manava::python {
namespace {

using situation::SituationAssessor;

py::object fromJson(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

situation::SituationParams paramsFrom(const std::string& file) {
  return file.empty() ? situation::defaultSituationParams() : situation::loadSituationParams(file);
}

nlohmann::json report(const SituationAssessor& sa, const std::string& owner, std::optional<double> at) {
  if (!owner.empty() && owner != situation::kRobotOwner) {
    const auto b = sa.believers();
    if (std::find(b.begin(), b.end(), owner) == b.end())
      throw py::key_error("owner must be 'robot' or a human agent of the scene, got '" + owner + "'");
  }
  situation::ReportRequest req;
  req.owner = owner;
  req.at = at;
  return situation::factsReport(sa, req);
}

/// A frame given as a stream line: {"t": …, "poses": {...}, "joints": {...}}.
world::WorldFrame frameFrom(const SituationAssessor& sa, const py::dict& frame) {
  const std::string line = py::module_::import("json").attr("dumps")(frame).cast<std::string>();
  auto frames = world::parseWorldStream(line + "\n", "<python frame>");
  world::validateWorldStream(sa.scene(), frames, "<python frame>");
  return frames.front();
}

}  // namespace

void bindSituation(py::module_& m) {
  py::class_<SituationAssessor>(m, "SituationAssessor",
                                "Facts of a scene over time, and each person's beliefs (situation/assessor.h). It "
                                "moves the scene it was given as frames arrive.")
      .def(py::init([](world::Scene& scene, const std::string& params, bool perspective) {
             return std::make_unique<SituationAssessor>(scene, paramsFrom(params),
                                                        situation::AssessorOptions{perspective, false});
           }),
           py::arg("scene"), py::arg("params") = "", py::arg("perspective") = true, py::keep_alive<1, 2>(),
           "params: a situation params YAML ('' = data/situation/situation.yaml); perspective=False skips the "
           "perspective engine (no ability facts; every agent perceives everything).")
      .def(
          "start",
          [](SituationAssessor& sa, double t) {
            py::gil_scoped_release nogil;
            sa.start(t);
          },
          py::arg("t") = 0.0, "Facts of the scene as it is, at time t (once, before any frame).")
      .def(
          "step",
          [](SituationAssessor& sa, const py::dict& frame) {
            const world::WorldFrame f = frameFrom(sa, frame);
            py::gil_scoped_release nogil;
            const situation::FrameStats st = sa.step(f, "<python frame>");
            return std::make_pair(st.fact_changes, st.cpu_ms);
          },
          py::arg("frame"),
          "Applies one frame in the stream format ({'t', 'poses': {id: {'xyz', 'rpy' (deg)}}, 'joints': {agent: "
          "{joint: deg or m}}}); returns (fact changes, CPU ms).")
      .def_property_readonly("time", &SituationAssessor::time)
      .def("believers", &SituationAssessor::believers, "Agents that hold beliefs (every human).")
      .def(
          "report",
          [](const SituationAssessor& sa, const std::string& owner, std::optional<double> at) {
            return fromJson(report(sa, owner, at));
          },
          py::arg("owner") = "", py::arg("at") = std::nullopt,
          "The `manava facts --json` document: facts, changes, events, divergences, params.")
      .def(
          "facts",
          [](const SituationAssessor& sa, const std::string& owner, std::optional<double> at) {
            return fromJson(report(sa, owner, at)["facts"]);
          },
          py::arg("owner") = "", py::arg("at") = std::nullopt,
          "Facts held now (or at time `at`), of one owner ('robot' or a person) or of all.")
      .def(
          "divergences",
          [](const SituationAssessor& sa) { return fromJson(report(sa, "", std::nullopt)["divergences"]); },
          "False beliefs: agent, subject, fact, believed, actual, last_seen.");
  m.def(
      "assess",
      [](const std::string& scene_path, const std::string& stream, const std::string& params, const std::string& owner,
         std::optional<double> at) {
        world::Scene scene = world::loadScene(scene_path);
        std::vector<world::WorldFrame> frames;
        if (!stream.empty()) {
          frames = world::loadWorldStream(stream);
          world::validateWorldStream(scene, frames, stream);
        }
        SituationAssessor sa(scene, paramsFrom(params));
        {
          py::gil_scoped_release nogil;
          sa.start(frames.empty() ? 0.0 : frames.front().t);
          for (const auto& f : frames) sa.step(f, stream);
        }
        return fromJson(report(sa, owner, at));
      },
      py::arg("scene"), py::arg("stream") = "", py::arg("params") = "", py::arg("owner") = "",
      py::arg("at") = std::nullopt, "`manava facts SCENE [--stream] [--params] [--owner] [--at] --json` as a dict.");
  m.def(
      "situation_params",
      [](const std::string& file) { return fromJson(situation::situationParamsJson(paramsFrom(file))); },
      py::arg("file") = "", "The situation parameters (defaults, or a file over them) as a dict in file units.");
}

}  // namespace manava::python
