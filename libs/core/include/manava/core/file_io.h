// File helpers: whole-file reads with clear errors, and atomic writes (temp file + rename) so a
// failing run never leaves a half-written output.
#pragma once

#include <filesystem>
#include <string>

namespace manava {

/// Reads a whole file. @throws InputError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

/// Writes `content` to `path` atomically: a temporary file beside it, then rename.
/// Creates parent directories. @throws std::runtime_error when the file cannot be written.
void writeFileAtomic(const std::filesystem::path& path, const std::string& content);

/// The bundled data directory (scenes, robots, parameters), first of: setDataDir(), $MANAVA_DATA,
/// <prefix>/share/manava/data when the binary holding manava is installed under <prefix>, the
/// data of the install manavaConfig.cmake came from (static libraries), the source tree's data/
/// (build trees). docs/embedding.md.
std::filesystem::path dataDir();

/// Overrides dataDir() for this process (an embedding program's own data); empty restores it.
void setDataDir(const std::filesystem::path& dir);

/// The optional ../shared directory of real public data; empty path when absent.
std::filesystem::path sharedDataDir();

}  // namespace manava
