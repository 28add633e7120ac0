#include "manava/navigation/grid_map.h"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"

namespace manava::navigation {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, Vec2 origin_M)
    : width_(width), height_(height), resolution_(resolution_m), origin_(std::move(origin_M)) {
  if (width <= 0 || height <= 0 || !(resolution_m > 0.0)) {
    throw std::invalid_argument("OccupancyGrid: width, height and resolution must be positive");
  }
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), CellState::kFree);
}

Cell OccupancyGrid::cellAt(const Vec2& p_M) const {
  const Vec2 q = (p_M - origin_) / resolution_;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
}

Vec2 OccupancyGrid::centre(Cell c) const { return origin_ + resolution_ * Vec2(c.x + 0.5, c.y + 0.5); }

void OccupancyGrid::fillDisc(const Vec2& centre_M, double radius_m, CellState state) {
  const Cell lo = cellAt(centre_M - Vec2::Constant(radius_m));
  const Cell hi = cellAt(centre_M + Vec2::Constant(radius_m));
  for (int y = std::max(0, lo.y); y <= std::min(height_ - 1, hi.y); ++y) {
    for (int x = std::max(0, lo.x); x <= std::min(width_ - 1, hi.x); ++x) {
      if ((centre({x, y}) - centre_M).norm() <= radius_m) set({x, y}, state);
    }
  }
}

void OccupancyGrid::fillRect(const Vec2& lo_M, const Vec2& hi_M, CellState state) {
  const Cell lo = cellAt(lo_M);
  const Cell hi = cellAt(hi_M);
  for (int y = std::max(0, lo.y); y <= std::min(height_ - 1, hi.y); ++y) {
    for (int x = std::max(0, lo.x); x <= std::min(width_ - 1, hi.x); ++x) set({x, y}, state);
  }
}

namespace {

/// Tokenizer over a PGM header: skips whitespace and '#' comments, tracks the line for messages.
struct PgmReader {
  const std::string& s;
  const std::string& name;
  std::size_t pos = 0;
  int line = 1;

  [[noreturn]] void fail(const std::string& expected, const std::string& got) const {
    throw InputError(InputIssue{{name, line, 0}, "pgm", expected, got});
  }
  void skipSpace() {
    while (pos < s.size()) {
      const char c = s[pos];
      if (c == '#') {
        while (pos < s.size() && s[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line;
        ++pos;
      } else {
        break;
      }
    }
  }
  int number(const char* what) {
    skipSpace();
    const std::size_t start = pos;
    while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
    if (start == pos)
      fail(std::string("a decimal integer (") + what + ")",
           pos < s.size() ? "'" + s.substr(pos, 1) + "'" : "end of file");
    if (pos - start > 9) fail(std::string("a ") + what + " below 10^9", "'" + s.substr(start, pos - start) + "'");
    return std::stoi(s.substr(start, pos - start));
  }
};

}  // namespace

PgmImage parsePgm(const std::string& bytes, const std::string& name) {
  PgmReader r{bytes, name};
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5')) {
    r.fail("a PGM image starting with P2 or P5", bytes.empty() ? "an empty file" : "'" + bytes.substr(0, 2) + "'");
  }
  const bool binary = bytes[1] == '5';
  r.pos = 2;
  PgmImage img;
  img.width = r.number("width");
  img.height = r.number("height");
  img.maxval = r.number("maxval");
  if (img.width <= 0 || img.height <= 0)
    r.fail("a positive width and height", std::to_string(img.width) + "x" + std::to_string(img.height));
  if (img.maxval <= 0 || img.maxval > 255) r.fail("maxval in 1..255 (8-bit grey)", std::to_string(img.maxval));
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  // The header is checked against what the file holds before anything is allocated: a binary
  // raster needs n bytes after the one separating whitespace byte, an ASCII one at least a digit
  // and a separator per pixel (so a 50000 x 50000 header on a 1 KB file fails at once).
  const std::size_t body = bytes.size() - std::min(bytes.size(), r.pos + (binary ? 1 : 0));
  const std::size_t need = binary ? n : 2 * n - 1;
  if (body < need) {
    r.fail(std::to_string(img.width) + "x" + std::to_string(img.height) + " pixels (" + std::to_string(need) +
               (binary ? " bytes" : " bytes at least") + " of pixel data)",
           std::to_string(body) + " bytes");
  }
  img.pixels.resize(n);
  if (binary) {
    ++r.pos;  // exactly one whitespace byte separates the header from the raster
    for (std::size_t i = 0; i < n; ++i) img.pixels[i] = static_cast<std::uint8_t>(bytes[r.pos + i]);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const int v = r.number("pixel value");
      if (v > img.maxval) r.fail("a pixel value <= maxval " + std::to_string(img.maxval), std::to_string(v));
      img.pixels[i] = static_cast<std::uint8_t>(v);
    }
  }
  return img;
}

OccupancyGrid loadRosMap(const std::filesystem::path& yaml_path) {
  const YamlValue doc = loadYamlFile(yaml_path);
  doc.allowOnly({"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  IssueCollector issues;
  const YamlValue image = doc.at("image");
  const double res = doc.at("resolution").asPositive();
  const std::vector<double> origin = doc.at("origin").asNumbers(3);
  const int negate = doc.has("negate") ? doc.at("negate").asInt() : 0;
  const double occ = doc.at("occupied_thresh").asDouble();
  const double fre = doc.at("free_thresh").asDouble();
  if (doc.has("mode")) doc.at("mode").asEnum({"trinary", "scale", "raw"});
  if (negate != 0 && negate != 1) issues.add(doc.at("negate").issue("0 or 1", doc.at("negate").describe()));
  if (occ <= 0.0 || occ > 1.0)
    issues.add(doc.at("occupied_thresh").issue("a number in (0, 1]", doc.at("occupied_thresh").describe()));
  if (fre < 0.0 || fre >= occ)
    issues.add(doc.at("free_thresh").issue("a number in [0, occupied_thresh)", doc.at("free_thresh").describe()));
  // A millimetre to ten metres per cell: beyond that the number is a unit or typing error (and a
  // tiny resolution makes every metric radius millions of cells).
  if (res < 1e-3 || res > 10.0)
    issues.add(doc.at("resolution").issue("a cell size in [0.001, 10] m", doc.at("resolution").describe()));
  if (!std::isfinite(origin[0]) || !std::isfinite(origin[1]) || std::abs(origin[0]) > 1e6 || std::abs(origin[1]) > 1e6)
    issues.add(doc.at("origin").issue("an origin within 1000 km of the map frame", doc.at("origin").describe()));
  if (std::abs(origin[2]) > 1e-9)
    issues.add(
        doc.at("origin").issue("an origin yaw of 0 (rotated maps are not supported)", std::to_string(origin[2])));
  issues.throwIfAny();

  std::filesystem::path img_path = image.asString();
  if (img_path.is_relative()) img_path = yaml_path.parent_path() / img_path;
  std::string bytes;
  try {
    bytes = readTextFile(img_path);
  } catch (const InputError& e) {
    image.fail("a readable PGM file", "'" + img_path.string() + "' (" + e.issues().front().got + ")");
  }
  const PgmImage img = parsePgm(bytes, img_path.string());
  OccupancyGrid grid(img.width, img.height, res, Vec2(origin[0], origin[1]));
  grid.name = yaml_path.string();
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      const double v = img.pixels[static_cast<std::size_t>(row) * img.width + col] / static_cast<double>(img.maxval);
      const double p = negate ? v : 1.0 - v;
      const CellState s = p > occ ? CellState::kOccupied : (p < fre ? CellState::kFree : CellState::kUnknown);
      grid.set({col, img.height - 1 - row}, s);  // image row 0 is the top of the map
    }
  }
  return grid;
}

void writeRosMap(const OccupancyGrid& grid, const std::filesystem::path& yaml_path) {
  std::string pgm = "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  for (int row = 0; row < grid.height(); ++row) {
    for (int x = 0; x < grid.width(); ++x) {
      const CellState s = grid.at(Cell{x, grid.height() - 1 - row});
      pgm.push_back(static_cast<char>(s == CellState::kFree ? 254 : s == CellState::kOccupied ? 0 : 205));
    }
  }
  const std::filesystem::path img = yaml_path.parent_path() / (yaml_path.stem().string() + ".pgm");
  writeFileAtomic(img, pgm);
  std::ostringstream y;
  y << "image: " << img.filename().string() << "\nresolution: " << grid.resolution() << "\norigin: ["
    << grid.origin().x() << ", " << grid.origin().y()
    << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  writeFileAtomic(yaml_path, y.str());
}

OccupancyGrid walledArea(double width_m, double height_m, double resolution_m) {
  OccupancyGrid g(static_cast<int>(std::lround(width_m / resolution_m)),
                  static_cast<int>(std::lround(height_m / resolution_m)), resolution_m);
  const double r = resolution_m;
  g.fillRect({0, 0}, {width_m, r}, CellState::kOccupied);
  g.fillRect({0, height_m - r}, {width_m, height_m}, CellState::kOccupied);
  g.fillRect({0, 0}, {r, height_m}, CellState::kOccupied);
  g.fillRect({width_m - r, 0}, {width_m, height_m}, CellState::kOccupied);
  return g;
}

}  // namespace manava::navigation
