// JSON spelling of navigation metrics, shared by `navigate` and `bench navigation`.
#pragma once

#include <nlohmann/json.hpp>

#include "manava/navigation/metrics.h"

namespace manava::cli {

/// A metric as JSON: integer counts, booleans, numbers, null for nothing-happened.
inline nlohmann::json metricJson(const navigation::MetricValue& v) {
  using K = navigation::MetricValue::Kind;
  switch (v.kind) {
    case K::kCount: return static_cast<long long>(v.value);
    case K::kBool: return v.value != 0.0;
    case K::kNumber: return v.value;
    case K::kNull: return nullptr;
  }
  return nullptr;
}

}  // namespace manava::cli
