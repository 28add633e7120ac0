// Mesh file headers, checked before Assimp reads them (issue 10, fuzz findings): PLY and OFF
// headers state how many vertices and faces follow, and Assimp trusts those counts: a 60-byte PLY
// declaring four billion vertices kept it reading and allocating for minutes. A declared body that
// cannot fit in the bytes that follow is refused here, in microseconds. PLY files are checked in
// full (header grammar, then the body walked against it): Assimp's PLY reader loops on malformed
// headers, reads past short binary bodies and leaks on values it cannot parse.
#include "mesh_header.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

namespace manava::world::detail {
namespace {

const char* const kSizesFit = "a mesh whose declared sizes fit the file";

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

struct PlyProperty {
  std::string name;
  std::string type;        ///< the value's type (a list's item type)
  std::string count_type;  ///< a list's count type; empty for a scalar
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;  ///< least bytes one instance takes in the body
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, LittleEndian, BigEndian };

/// Splits a line at spaces and tabs (the only separators Assimp's PLY reader knows).
std::vector<std::string> plyWords(std::string_view line) {
  std::vector<std::string> words;
  std::string word;
  for (char c : line) {
    if (c == ' ' || c == '\t') {
      if (!word.empty()) words.push_back(std::move(word));
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

/// The first byte of `line` that no PLY header line holds (a control byte or one above ASCII), as
/// text for the message; empty when there is none.
std::string strayByte(const std::string& line) {
  for (unsigned char c : line) {
    if ((c < 0x20 && c != '\t') || c >= 0x7f) return fmt::format("0x{:02x}", c);
  }
  return {};
}

std::string shown(std::string_view text) {
  std::string out;
  for (unsigned char c : text.substr(0, 60)) out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  return out + (text.size() > 60 ? "..." : "");
}

bool isIntegerType(const std::string& type) {
  return plyScalarBytes(type) != 0 && type != "float" && type != "float32" && type != "double" && type != "float64";
}

/// A decimal number as PLY's ASCII body writes one: [sign] digits [. digits] [e [sign] digits],
/// without the fraction and exponent for an integer type.
bool isPlyNumber(std::string_view t, bool integer) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    return i - from;
  };
  if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
  std::size_t n = digits();
  if (!integer && i < t.size() && t[i] == '.') {
    ++i;
    n += digits();
  }
  if (n == 0) return false;
  if (!integer && i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

/// A face list of fewer than three corners: Assimp's triangulation asserts on those (a
/// mixed mesh of faces and empty faces aborted the process).
bool tooFewCorners(const PlyElement& e, const PlyProperty& p, std::uint64_t values) {
  return e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index") && values < 3;
}

std::string instanceName(const PlyElement& e, std::uint64_t i) {
  return fmt::format("element '{}' instance {} of {}", e.name, i + 1, e.count);
}

/// Walks an ASCII body as Assimp reads it, one instance a line, every value a number, so that
/// Assimp never meets a value it cannot parse (it throws mid-mesh and leaks what it built) or a
/// body that ends early.
std::optional<std::string> walkAsciiBody(const std::vector<PlyElement>& elements, std::string_view body,
                                         int first_line) {
  std::size_t at = 0;
  int number = first_line - 1;
  for (const PlyElement& e : elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      if (at >= body.size()) return "the body ends before " + instanceName(e, i);
      std::size_t end = body.find('\n', at);
      if (end == std::string_view::npos) end = body.size();
      std::string_view line = body.substr(at, end - at);
      at = end + 1;
      ++number;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const std::vector<std::string> w = plyWords(line);
      std::size_t k = 0;
      for (const PlyProperty& p : e.properties) {
        std::uint64_t values = 1;
        if (!p.count_type.empty()) {
          if (k >= w.size() || !isPlyNumber(w[k], true) || w[k][0] == '-')
            return fmt::format("line {}: {} where the count of list '{}' should be", number,
                               k < w.size() ? "'" + shown(w[k]) + "'" : std::string("nothing"), p.name);
          values = w[k].size() > 9 ? std::numeric_limits<std::uint64_t>::max() : std::stoull(w[k]);
          if (tooFewCorners(e, p, values))
            return fmt::format("line {}: {} with {} corners (a face has at least 3)", number, instanceName(e, i),
                               values);
          ++k;
        }
        if (values > w.size() - k)
          return fmt::format("line {}: {} has {} values left where property '{}' needs {}", number, instanceName(e, i),
                             w.size() - k, p.name, values > 999999999 ? std::string("more") : std::to_string(values));
        for (std::uint64_t v = 0; v < values; ++v, ++k) {
          if (!isPlyNumber(w[k], isIntegerType(p.type)))
            return fmt::format("line {}: '{}' where a {} value of property '{}' should be", number, shown(w[k]), p.type,
                               p.name);
        }
      }
    }
  }
  return std::nullopt;
}

/// Walks a binary body: every scalar's bytes and every list's count and items must lie inside it
/// (Assimp reads past the end of a short body).
std::optional<std::string> walkBinaryBody(const std::vector<PlyElement>& elements, std::string_view body,
                                          bool big_endian) {
  std::uint64_t at = 0;
  const std::uint64_t size = body.size();
  for (const PlyElement& e : elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        std::uint64_t values = 1;
        if (!p.count_type.empty()) {
          const std::uint64_t bytes = plyScalarBytes(p.count_type);
          if (bytes > size - at) return "the body ends inside " + instanceName(e, i);
          std::uint64_t raw = 0;
          for (std::uint64_t b = 0; b < bytes; ++b) {
            const auto byte = static_cast<unsigned char>(body[at + (big_endian ? b : bytes - 1 - b)]);
            raw = (raw << 8) | byte;
          }
          const bool is_signed = p.count_type[0] != 'u';
          if (is_signed && (raw >> (8 * bytes - 1)) != 0)
            return fmt::format("{}: a negative count of list '{}'", instanceName(e, i), p.name);
          values = raw;
          if (tooFewCorners(e, p, values))
            return fmt::format("{} with {} corners (a face has at least 3)", instanceName(e, i), values);
          at += bytes;
        }
        const std::uint64_t bytes = plyScalarBytes(p.type);
        if (values > (size - at) / bytes)
          return fmt::format("the body ends inside {} (list '{}' of {} values)", instanceName(e, i), p.name, values);
        at += values * bytes;
      }
    }
  }
  return std::nullopt;
}

/// The header is read in full and refused at its first line that is not PLY: Assimp's reader
/// skips lines it does not know and, at the end of the file, seeks for more forever (fuzz
/// findings: a header without 'end_header', an 'element' line without a name or count, an
/// unknown property type). Then the body is walked against the header. What reaches Assimp is a
/// well-formed header with a body that holds exactly what it declares.
std::optional<MeshHeaderProblem> checkPly(std::istream& in, std::uint64_t file_bytes) {
  const std::string kGrammar =
      "a PLY header of 'format', 'element NAME COUNT', 'property TYPE NAME', 'property list TYPE TYPE NAME', "
      "'comment' and 'obj_info' lines ending at 'end_header'";
  auto bad = [&](int number, const std::string& what) {
    return MeshHeaderProblem{kGrammar, fmt::format("header line {}: {}", number, what)};
  };
  std::string line;
  std::optional<PlyFormat> format;
  std::vector<PlyElement> elements;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const std::string stray = strayByte(line); !stray.empty())
      return bad(number, "'" + shown(line) + "' holding the byte " + stray);
    const std::vector<std::string> w = plyWords(line);
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") return bad(number, "'" + shown(line) + "' where 'ply' starts the file");
      continue;
    }
    const std::string key = w.empty() ? std::string() : w[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (format || !elements.empty()) return bad(number, "a second or late 'format' line");
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return bad(number, "'" + shown(line) + "' (formats: ascii, binary_little_endian, binary_big_endian)");
      format = w[1] == "ascii" ? PlyFormat::Ascii
                               : (w[1] == "binary_little_endian" ? PlyFormat::LittleEndian : PlyFormat::BigEndian);
    } else if (key == "element") {
      if (!format) return bad(number, "an 'element' line before the 'format' line");
      if (w.size() != 3) return bad(number, "'" + shown(line) + "' (an element takes a name and a count)");
      if (!allDigits(w[2])) return bad(number, "element '" + shown(w[1]) + "' counting '" + shown(w[2]) + "'");
      const auto n = parseCount(w[2]);
      if (!n) return MeshHeaderProblem{kSizesFit, "element '" + shown(w[1]) + "' declaring " + w[2] + " instances"};
      elements.push_back(PlyElement{w[1], *n, 0, {}});
    } else if (key == "property") {
      if (elements.empty()) return bad(number, "a 'property' line before any 'element' line");
      const bool list = w.size() == 5 && w[1] == "list";
      if (w.size() != 3 && !list) return bad(number, "'" + shown(line) + "' (a property takes a type and a name)");
      // A fuzz finding: an unknown type name (a mutated "int") kept Assimp's reader looping.
      const std::string& type = w[list ? 3 : 1];
      if (plyScalarBytes(type) == 0)
        return bad(number, "property type '" + shown(type) + "' (PLY knows char ... double)");
      if (list && !isIntegerType(w[2]))
        return bad(number, "list count type '" + shown(w[2]) + "' (a list is counted by an integer type)");
      PlyElement& e = elements.back();
      e.properties.push_back(PlyProperty{w.back(), type, list ? w[2] : std::string()});
      // ASCII: at least one character per value; binary: the scalar's (or list count's) size.
      e.min_bytes += *format == PlyFormat::Ascii ? 1 : plyScalarBytes(list ? w[2] : type);
    } else if (key == "end_header") {
      if (w.size() != 1) return bad(number, "'" + shown(line) + "' (expected 'end_header' alone)");
      const auto at = in.tellg();
      if (at < 0) return std::nullopt;
      const std::uint64_t body = file_bytes - static_cast<std::uint64_t>(at);
      // The cheap bound first: absurd counts are refused before any walk.
      std::uint64_t needed = 0;
      for (const PlyElement& e : elements) {
        // Even an instance without properties costs the importer a step: one byte each bounds that.
        const std::uint64_t per = std::max<std::uint64_t>(1, e.min_bytes);
        if (e.count > body / per) {
          return MeshHeaderProblem{kSizesFit, "element '" + e.name + "' declaring " + std::to_string(e.count) +
                                                  " instances of at least " + std::to_string(per) +
                                                  " bytes, in a body of " + std::to_string(body) + " bytes"};
        }
        needed += e.count * per;
        if (needed > body) {
          return MeshHeaderProblem{kSizesFit, "elements needing at least " + std::to_string(needed) +
                                                  " bytes, in a body of " + std::to_string(body) + " bytes"};
        }
      }
      const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      const auto walked = *format == PlyFormat::Ascii
                              ? walkAsciiBody(elements, bytes, number + 1)
                              : walkBinaryBody(elements, bytes, *format == PlyFormat::BigEndian);
      if (walked) return MeshHeaderProblem{"a PLY body holding what its header declares", *walked};
      return std::nullopt;
    } else {
      return bad(number, "'" + shown(line) + "'");
    }
  }
  // A fuzz finding: Assimp kept seeking through a PLY whose header never ends.
  return MeshHeaderProblem{kGrammar, "a PLY header without 'end_header'"};
}

std::optional<MeshHeaderProblem> checkOff(std::istream& in, std::uint64_t file_bytes) {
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
      return MeshHeaderProblem{kSizesFit, "a header declaring " + counts[k] + (k == 0 ? " vertices" : " faces")};
  }
  if (!vertices || !faces) return std::nullopt;
  // A vertex is at least three one-character numbers and two separators; a face at least a
  // one-character count and a separator.
  const std::uint64_t needed = *vertices * 5 + *faces * 2;
  if (needed > file_bytes) {
    return MeshHeaderProblem{kSizesFit, "a header declaring " + std::to_string(*vertices) + " vertices and " +
                                            std::to_string(*faces) + " faces, in a file of " +
                                            std::to_string(file_bytes) + " bytes"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<MeshHeaderProblem> meshHeaderMismatch(const std::filesystem::path& path, std::uint64_t file_bytes) {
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
