// Declared sizes of mesh files, checked before Assimp reads them (issue 10, a fuzz finding): PLY and
// OFF headers state how many vertices and faces follow, and Assimp trusts those counts: a
// 60-byte PLY declaring four billion vertices kept it reading and allocating for minutes. A
// declared body that cannot fit in the bytes that follow is refused here, in microseconds.
#include "mesh_header.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace manava::world::detail {
namespace {

/// Bytes one binary PLY scalar of `type` takes; 0 for an unknown type name.
std::uint64_t plyScalarBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool allDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

/// Parses a non-negative decimal count; nullopt when `text` is none (then Assimp gives its own
/// error) or has more digits than any file could hold instances.
std::optional<std::uint64_t> parseCount(const std::string& text) {
  if (!allDigits(text) || text.size() > 18) return std::nullopt;
  return std::stoull(text);
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;  ///< least bytes one instance takes in the body
  int properties = 0;
};

std::optional<std::string> checkPly(std::istream& in, std::uint64_t file_bytes) {
  std::string line;
  bool ascii = true;
  std::vector<PlyElement> elements;
  std::getline(in, line);  // "ply"
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string f;
      words >> f;
      ascii = f == "ascii";
    } else if (key == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      // Assimp reads the leading digits and ignores what follows ("400000000<garbage>", a fuzz
      // finding that allocated gigabytes), so the check reads them the same way.
      count =
          count.substr(0, static_cast<std::size_t>(std::find_if(count.begin(), count.end(),
                                                                [](unsigned char c) { return std::isdigit(c) == 0; }) -
                                                   count.begin()));
      const auto n = parseCount(count);
      if (!n) {
        if (allDigits(count)) return "element '" + e.name + "' declaring " + count + " instances";
        return std::nullopt;  // malformed: Assimp names it
      }
      e.count = *n;
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type, item_type;
      words >> type;
      if (type == "list") words >> type >> item_type;  // a list takes at least its count
      // A fuzz finding: an unknown type name (a mutated "int") kept Assimp's reader looping.
      if (plyScalarBytes(type) == 0) return "property type '" + type + "' (PLY knows char ... double)";
      if (!item_type.empty() && plyScalarBytes(item_type) == 0)
        return "property type '" + item_type + "' (PLY knows char ... double)";
      PlyElement& e = elements.back();
      ++e.properties;
      // ASCII: at least one character per value; binary: the scalar's (or list count's) size.
      e.min_bytes += ascii ? 1 : std::max<std::uint64_t>(1, plyScalarBytes(type));
    } else if (key == "end_header") {
      const auto at = in.tellg();
      if (at < 0) return std::nullopt;
      const std::uint64_t body = file_bytes - static_cast<std::uint64_t>(at);
      std::uint64_t needed = 0;
      for (const PlyElement& e : elements) {
        // Even an instance without properties costs the importer a step: one byte each bounds that.
        const std::uint64_t per = std::max<std::uint64_t>(1, e.min_bytes);
        if (e.count > body / per) {
          return "element '" + e.name + "' declaring " + std::to_string(e.count) + " instances of at least " +
                 std::to_string(per) + " bytes, in a body of " + std::to_string(body) + " bytes";
        }
        needed += e.count * per;
        if (needed > body) {
          return "elements needing at least " + std::to_string(needed) + " bytes, in a body of " +
                 std::to_string(body) + " bytes";
        }
      }
      return std::nullopt;
    }
  }
  // A fuzz finding: Assimp kept seeking through a PLY whose header never ends.
  return std::string("a PLY header without 'end_header'");
}

std::optional<std::string> checkOff(std::istream& in, std::uint64_t file_bytes) {
  std::string word;
  in >> word;  // "OFF", "COFF", "NOFF", ...
  std::string counts[2];
  // Comments may sit between the keyword and the counts.
  while (in >> counts[0] && counts[0][0] == '#') std::getline(in, word);
  in >> counts[1];
  const auto vertices = parseCount(counts[0]);
  const auto faces = parseCount(counts[1]);
  for (int k = 0; k < 2; ++k) {
    if (allDigits(counts[k]) && counts[k].size() > 18)
      return "a header declaring " + counts[k] + (k == 0 ? " vertices" : " faces");
  }
  if (!vertices || !faces) return std::nullopt;
  // A vertex is at least three one-character numbers and two separators; a face at least a
  // one-character count and a separator.
  const std::uint64_t needed = *vertices * 5 + *faces * 2;
  if (needed > file_bytes) {
    return "a header declaring " + std::to_string(*vertices) + " vertices and " + std::to_string(*faces) +
           " faces, in a file of " + std::to_string(file_bytes) + " bytes";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> meshHeaderMismatch(const std::filesystem::path& path, std::uint64_t file_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;  // the import names an unreadable file
  char head[4] = {};
  in.read(head, sizeof head);
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  if (start.rfind("ply", 0) == 0) return checkPly(in, file_bytes);
  std::string first;
  in >> first;
  if (first.size() >= 3 && first.size() <= 5 && first.compare(first.size() - 3, 3, "OFF") == 0) {
    in.seekg(0);
    return checkOff(in, file_bytes);
  }
  return std::nullopt;
}

}  // namespace manava::world::detail
