// Library version, echoed in every result JSON.
#pragma once

namespace manava {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace manava
