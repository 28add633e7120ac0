// File helpers: whole-file reads with clear errors (regular files and pipes only, bounded size;
// see file_checks.h), and writes that never half-write a file nor replace a device: temp file +
// rename for regular files, direct writes for devices and pipes.
#pragma once

#include <filesystem>
#include <string>

namespace manava {

/// Reads a whole file. Directories, devices and files over kMaxInputFileBytes are refused.
/// @throws InputError naming the file and what it is when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

/// Writes `content` to `path`. A regular (or absent) file is replaced atomically: a temporary file
/// beside it, then rename. Anything else (a device such as /dev/null, a pipe) is written directly
/// and never replaced. Creates parent directories (apps refuse a missing folder earlier, with
/// checkOutputFile). @throws std::runtime_error when the write fails (a full disk, /dev/full).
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
