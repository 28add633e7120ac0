// Output of the perspective engine: the stable JSON of `manava perspective` (docs/perspective.md)
// and PLY point clouds of the Mightability Maps.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "manava/perspective/perspective_engine.h"

namespace manava::perspective {

struct ReportRequest {
  std::optional<AgentId> agent;  ///< only this agent; all when empty
  bool displacement = true;      ///< resolve No_Possible_Known by the on-demand displacement search
};

/// agents[].{id, states[], objects[].{id, see{effort, actions, state, score, occluders}, reach{effort,
/// hand, actions, state, obstructors}}, maps{}}, graph[], timing_ms{grid, states, maps, total}.
nlohmann::json perspectiveJson(const PerspectiveEngine& engine, const ReportRequest& req = {});

/// Writes one ASCII PLY per (agent, ability, effort level, hand) map, plus the support cells, into
/// `dir` (created), each atomically. @returns the files written.
std::vector<std::filesystem::path> exportPly(const PerspectiveEngine& engine, const std::filesystem::path& dir,
                                             std::optional<AgentId> agent = {});

}  // namespace manava::perspective
