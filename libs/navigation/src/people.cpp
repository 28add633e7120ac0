#include "manava/navigation/people.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"

namespace manava::navigation {

double PersonState::heading(double moving_mps) const {
  return moving(moving_mps) ? std::atan2(v_M.y(), v_M.x()) : facing_rad;
}

Vec2 PersonState::toLocal(const Vec2& q_M, double moving_mps) const {
  const double h = heading(moving_mps);
  const Vec2 d = q_M - p_M;
  return {std::cos(h) * d.x() + std::sin(h) * d.y(), -std::sin(h) * d.x() + std::cos(h) * d.y()};
}

Vec2 Track::positionAt(double t) const {
  if (t <= t_s.front()) return p.front();
  if (t >= t_s.back()) return p.back();
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const auto i = static_cast<std::size_t>(it - t_s.begin());
  const double a = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
  return (1.0 - a) * p[i - 1] + a * p[i];
}

Vec2 Track::velocityAt(double t) const {
  if (t_s.size() < 2) return Vec2::Zero();
  auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  std::size_t i = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(it - t_s.begin(), 1, static_cast<std::ptrdiff_t>(t_s.size()) - 1));
  return (p[i] - p[i - 1]) / (t_s[i] - t_s[i - 1]);
}

std::vector<Track> loadTracksCsv(const std::filesystem::path& path) {
  const std::string text = readTextFile(path);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& expected, const std::string& got) {
    throw InputError(InputIssue{{path.string(), line_no, 0}, "", expected, got});
  };
  if (!std::getline(in, line)) fail("a header 'frame,time_s,ped_id,x_m,y_m'", "an empty file");
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "frame,time_s,ped_id,x_m,y_m") fail("the header 'frame,time_s,ped_id,x_m,y_m'", "'" + line + "'");
  std::map<int, Track> by_id;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    double v[5];
    std::istringstream ls(line);
    std::string tok;
    int k = 0;
    while (std::getline(ls, tok, ',')) {
      if (k >= 5) fail("5 comma-separated columns", "more");
      char* end = nullptr;
      v[k] = std::strtod(tok.c_str(), &end);
      if (tok.empty() || *end != '\0' || !std::isfinite(v[k]))
        fail("a finite number in column " + std::to_string(k + 1), "'" + tok + "'");
      ++k;
    }
    if (k != 5) fail("5 comma-separated columns", std::to_string(k));
    // A fuzz finding: a ped_id such as 1e300 overflowed the int cast (undefined behaviour).
    if (!(v[2] >= 0.0 && v[2] <= 1e9 && v[2] == std::floor(v[2]))) {
      char got[32];
      std::snprintf(got, sizeof got, "%g", v[2]);
      fail("an integer ped_id in [0, 1000000000] in column 3", got);
    }
    Track& tr = by_id[static_cast<int>(v[2])];
    tr.id = static_cast<int>(v[2]);
    if (!tr.t_s.empty() && v[1] <= tr.t_s.back()) fail("time_s increasing per ped_id", std::to_string(v[1]));
    tr.t_s.push_back(v[1]);
    tr.p.emplace_back(v[3], v[4]);
  }
  if (by_id.empty()) fail("at least one row of tracks after the header", "only the header");
  std::vector<Track> out;
  for (auto& [id, tr] : by_id) out.push_back(std::move(tr));
  return out;
}

std::vector<Track> placeTracks(const std::vector<Track>& tracks, const TrackPlacement& pl) {
  const double c = std::cos(pl.rotation_rad), s = std::sin(pl.rotation_rad);
  std::vector<Track> out = tracks;
  for (Track& t : out) {
    for (auto& ts : t.t_s) ts -= pl.time_offset_s;
    for (auto& p : t.p) p = Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + pl.offset_M;
  }
  return out;
}

PersonState PersonGroup::asPerson() const {
  PersonState p;
  p.id = -1;
  p.p_M = centre_M;
  p.v_M = v_M;
  p.facing_rad = heading_rad;
  return p;
}

std::vector<PersonGroup> extractGroups(const std::vector<PersonState>& people, const GroupParams& gp,
                                       const ProximityParams& prox) {
  const std::size_t n = people.size();
  auto linked = [&](std::size_t i, std::size_t j) {
    const PersonState& a = people[i];
    const PersonState& b = people[j];
    if ((a.p_M - b.p_M).norm() > gp.link_distance_m) return false;
    const bool ma = a.moving(gp.moving_speed_mps), mb = b.moving(gp.moving_speed_mps);
    if (ma != mb) return false;
    if (!ma) return true;  // a standing group: proximity only
    if ((a.v_M - b.v_M).norm() > gp.max_speed_diff_mps) return false;
    return std::abs(wrapAngle(a.heading() - b.heading())) <= deg2rad(gp.max_heading_diff_deg);
  };
  std::vector<int> comp(n, -1);
  std::vector<PersonGroup> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (comp[i] >= 0) continue;
    std::vector<int> members{static_cast<int>(i)};
    comp[i] = static_cast<int>(i);
    for (std::size_t h = 0; h < members.size(); ++h) {
      for (std::size_t j = 0; j < n; ++j) {
        if (comp[j] < 0 && linked(static_cast<std::size_t>(members[h]), j)) {
          comp[j] = static_cast<int>(i);
          members.push_back(static_cast<int>(j));
        }
      }
    }
    if (members.size() < 2) continue;
    PersonGroup g;
    g.members = members;
    double sx = 0, sy = 0;
    for (int m : members) {
      g.centre_M += people[static_cast<std::size_t>(m)].p_M;
      g.v_M += people[static_cast<std::size_t>(m)].v_M;
      sx += std::cos(people[static_cast<std::size_t>(m)].heading(gp.moving_speed_mps));
      sy += std::sin(people[static_cast<std::size_t>(m)].heading(gp.moving_speed_mps));
    }
    g.centre_M /= static_cast<double>(members.size());
    g.v_M /= static_cast<double>(members.size());
    g.heading_rad = std::atan2(sy, sx);
    // Spread: farthest member for the front/back axis, farthest lateral offset per side.
    PersonState frame = g.asPerson();
    double far = 0, left = 0, right = 0;
    for (int m : members) {
      const Vec2 q = frame.toLocal(people[static_cast<std::size_t>(m)].p_M, 1e9);  // use facing = mean heading
      far = std::max(far, q.norm());
      if (q.y() >= 0)
        left = std::max(left, q.y());
      else
        right = std::max(right, -q.y());
    }
    g.personal = prox.personal.grown(far, far, left, right);
    g.social = prox.social.grown(far, far, left, right);
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<Track> placeTrackWindow(const std::vector<Track>& all, double t0, double window_s, const Vec2& centre_M,
                                    double rotation_rad) {
  std::vector<Track> in;
  Vec2 lo = Vec2::Constant(1e9), hi = Vec2::Constant(-1e9);
  for (const Track& t : all) {
    if (t.end() < t0 || t.start() > t0 + window_s || t.t_s.size() < 3) continue;
    in.push_back(t);
    for (const Vec2& p : t.p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Vec2 c = 0.5 * (lo + hi);
  const Vec2 rc(std::cos(rotation_rad) * c.x() - std::sin(rotation_rad) * c.y(),
                std::sin(rotation_rad) * c.x() + std::cos(rotation_rad) * c.y());
  TrackPlacement pl;
  pl.rotation_rad = rotation_rad;
  pl.time_offset_s = t0;
  pl.offset_M = centre_M - rc;
  return placeTracks(in, pl);
}

}  // namespace manava::navigation
