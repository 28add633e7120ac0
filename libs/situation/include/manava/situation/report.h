// JSON and text views of an assessment (keys in docs/facts.md): facts[], changes[], events[],
// divergences[].
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "manava/situation/assessor.h"

namespace manava::situation {

struct ReportRequest {
  std::string owner;         ///< only this owner's facts (and changes); empty = every owner
  std::optional<double> at;  ///< facts that held at this time instead of the current ones
};

nlohmann::json factJson(const Fact& f);
nlohmann::json factsReport(const SituationAssessor& sa, const ReportRequest& req = {});
/// One line per fact / change / event / divergence, for terminals.
std::string factsText(const nlohmann::json& report);

}  // namespace manava::situation
