// Plausibility of the sizes a mesh file declares in its header, checked before importing it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace manava::world::detail {

/// Why a mesh file's header is refused, in the words of an InputIssue.
struct MeshHeaderProblem {
  std::string expected;
  std::string got;
};

/// For PLY and OFF files (recognised by their first bytes, whatever the extension): a description
/// of the header when it is malformed (PLY: any line outside the PLY grammar) or its declared
/// counts need more bytes than the file has, so that the importer never loops or allocates for
/// data that is not there; nullopt when it is sound or the format declares no sizes (OBJ; binary
/// STL, which Assimp checks itself).
std::optional<MeshHeaderProblem> meshHeaderMismatch(const std::filesystem::path& path, std::uint64_t file_bytes);

}  // namespace manava::world::detail
