// Plausibility of the sizes a mesh file declares in its header, checked before importing it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace manava::world::detail {

/// For PLY and OFF files (recognised by their first bytes, whatever the extension): a description
/// of the declared counts when they need more bytes than the file has, so that the importer never
/// loops or allocates for data that is not there; nullopt when they fit or the format declares no
/// sizes (OBJ; binary STL, which Assimp checks itself).
std::optional<std::string> meshHeaderMismatch(const std::filesystem::path& path, std::uint64_t file_bytes);

}  // namespace manava::world::detail
