// Input and output file checks: what a path is, inputs refused before reading, output targets
// checked before the work (docs/cli.md, "Inputs" and "Outputs").
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace manava {

/// Largest input file manava reads (scenes, URDFs, maps, tracks, meshes): larger ones are refused.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// What `path` is, in words for messages: "a regular file", "a directory", "a character device",
/// "a block device", "a pipe", "a socket", "no such file", ...
std::string describeFileKind(const std::filesystem::path& path);

/// Checks, before any work, that `path` can be written as an output file named by `option`
/// (e.g. "--svg"): its folder exists and is writable, and it is not a folder itself. Devices and
/// pipes are fine (they are written directly). @throws InputError(key = option) otherwise.
void checkOutputFile(const std::filesystem::path& path, const std::string& option);

/// Checks, before any work, that `dir` can hold output files: an existing writable folder, or an
/// absent one whose parent folder exists and is writable (it will be created).
/// @throws InputError(key = option) otherwise.
void checkOutputDir(const std::filesystem::path& dir, const std::string& option);

/// Flushes stdout. @returns false when anything written to it was lost (EPIPE, a full device).
bool flushStdout();

}  // namespace manava
