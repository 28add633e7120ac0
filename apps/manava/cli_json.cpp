#include "cli_json.h"

#include <cmath>

#include "manava/core/version.h"

namespace manava::cli {

nlohmann::json jsonDocument(const std::string& schema_name) {
  return {{"manava_version", kVersion}, {"schema", "manava." + schema_name + "/1"}};
}

void tidyNumbers(nlohmann::json& j, int decimals) {
  if (j.is_object() || j.is_array()) {
    for (auto& child : j) tidyNumbers(child, decimals);
    return;
  }
  if (!j.is_number_float()) return;
  const double x = j.get<double>();
  if (!std::isfinite(x)) {
    j = nullptr;
    return;
  }
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(x * scale) / scale;
  // Beyond 2^53 / scale the product is no longer exact; such numbers are kept as they are.
  j = std::abs(x) * scale < 9e15 ? (r == 0.0 ? 0.0 : r) : x;
}

void stripTimings(nlohmann::json& j) {
  if (j.is_array()) {
    for (auto& child : j) stripTimings(child);
    return;
  }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end();) {
    const std::string& k = it.key();
    const bool timing = k == "timing" || k == "timing_ms" || k == "ms" ||
                        (k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0) || k.find("_ms_") != std::string::npos;
    if (timing) {
      it = j.erase(it);
    } else {
      stripTimings(it.value());
      ++it;
    }
  }
}

std::string finishJsonDocument(nlohmann::json body, const std::string& schema_name, bool no_timings) {
  nlohmann::json doc = jsonDocument(schema_name);
  // The header wins over a body key of the same name.
  for (auto it = body.begin(); it != body.end(); ++it)
    if (!doc.contains(it.key())) doc[it.key()] = std::move(it.value());
  tidyNumbers(doc);
  if (no_timings) stripTimings(doc);
  return doc.dump(2);
}

void addNoTimingsFlag(CLI::App& sub, bool& flag) {
  sub.add_flag("--no-timings", flag,
               "leave measured durations (ms, *_ms, timing) out of the JSON: runs compare byte for byte");
}

}  // namespace manava::cli
