// Shared helpers of the libFuzzer targets: a private scratch folder for loaders that take files,
// and the one rule every target checks: bad input is an InputError, nothing else escapes.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "manava/core/error.h"

namespace manava::fuzz {

/// A folder of this process, created once, for inputs that loaders read from files.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("manava-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeScratch(const std::string& name, const std::string& bytes) {
  const auto p = scratchDir() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  return p;
}

/// Splits a fuzz input at the first occurrence of `sep` (a two-part input: e.g. URDF + YAML).
inline std::pair<std::string, std::string> splitInput(const std::string& in, const std::string& sep) {
  const auto at = in.find(sep);
  if (at == std::string::npos) return {in, std::string()};
  return {in.substr(0, at), in.substr(at + sep.size())};
}

/// Runs `f`; an InputError is the expected outcome of bad input, anything else aborts the run
/// (libFuzzer records it as a crash with the input).
template <class F>
void expectOnlyInputErrors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace manava::fuzz
