#include "manava/manipulation/pipeline.h"

#include <fmt/format.h>

#include <algorithm>

namespace manava::manipulation {

const char* stageKindName(StageKind k) {
  switch (k) {
    case StageKind::kGenerator: return "generator";
    case StageKind::kFilter: return "filter";
    case StageKind::kConnecting: return "connecting";
  }
  return "filter";
}

int emptyingStage(const std::vector<StageStats>& stages) {
  for (std::size_t i = 0; i < stages.size(); ++i)
    if (stages[i].in > 0 && stages[i].out == 0) return static_cast<int>(i);
  return -1;
}

FailureRecord describeEmptyStage(const StageStats& s) {
  FailureRecord f;
  f.stage = s.name;
  f.counts["in"] = s.in;
  f.counts["out"] = s.out;
  // Reasons by count, largest first, so the message leads with what pruned most.
  std::vector<std::pair<std::string, std::int64_t>> reasons(s.rejected.begin(), s.rejected.end());
  std::stable_sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::int64_t total = 0;
  std::string list;
  for (const auto& [why, n] : reasons) {
    total += n;
    f.counts[why] = n;
    list += fmt::format("{}{} {}", list.empty() ? "" : ", ", why, n);
  }
  if (!reasons.empty()) f.constraint = reasons.front().first;
  if (!s.emptied_by.empty()) f.constraint = s.emptied_by;
  f.message = fmt::format("0 of {} candidates passed", total > 0 ? total : s.in);
  if (!list.empty()) f.message += "; rejected: " + list;
  if (!s.last_detail.empty()) f.message += " (" + s.last_detail + ")";
  return f;
}

}  // namespace manava::manipulation
