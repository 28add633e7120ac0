#include "manava/navigation/reactive_people.h"

#include <algorithm>
#include <cmath>

#include "manava/core/file_io.h"
#include "manava/core/random.h"
#include "manava/navigation/grid_search.h"

namespace manava::navigation {

YieldingReplayBehaviour::YieldingReplayBehaviour(Track track, YieldParams params)
    : track_(std::move(track)), params_(params), clock_s_(std::max(track_.start(), 0.0)) {}  // runs start at t = 0

void YieldingReplayBehaviour::step(const WorldView& view, PersonState& self, Rng& /*rng*/) {
  const YieldParams& P = params_;
  const double dt = view.dt_s;
  const double t_next = view.t_s + dt;
  const Vec2 d = self.p_M - view.robot.p_M;  // from the robot to the person
  const double dist = d.norm();
  const double gap = dist - self.radius_m - P.robot_radius_m;
  // Is the robot in the way (ahead, near the walking line)? Then the schedule slows and stops,
  // and the person steps aside: away from the robot, to their right when it is dead ahead.
  const Vec2 walk = track_.velocityAt(clock_s_);
  bool blocked = false;
  Vec2 aside = Vec2::Zero();
  if (walk.norm() > 0.1) {
    const Vec2 u = walk.normalized();
    const Vec2 right(u.y(), -u.x());
    const Vec2 rel = view.robot.p_M - self.p_M;
    const double along = rel.dot(u), across = rel.dot(right);
    blocked =
        along > 0.0 && along < P.block_range_m && std::abs(across) < self.radius_m + P.robot_radius_m + P.pass_margin_m;
    if (blocked) aside = (std::abs(across) < 1e-3 ? 1.0 : (across > 0 ? -1.0 : 1.0)) * right;
  }
  double rate = 1.0;
  if (blocked && gap < P.slow_gap_m) {
    rate = std::clamp((gap - P.stop_gap_m) / (P.slow_gap_m - P.stop_gap_m), 0.0, 1.0);
  } else if (!blocked && clock_s_ < view.t_s) {
    rate = std::min(P.max_catch_up, 1.0 + (view.t_s - clock_s_));
  }
  clock_s_ = std::min(clock_s_ + rate * dt, t_next);
  lag_s_ = std::max(0.0, t_next - clock_s_);
  // Sideways: the robot term of the social force and the side step against a spring back to the track.
  Vec2 f = -P.return_gain * offset_ - P.damping * offset_v_ + P.side_step_mps2 * aside;
  if (dist > 1e-9 && dist < 5.0)
    f += P.robot_strength * std::exp((self.radius_m + P.robot_radius_m - dist) / P.robot_range_m) * d / dist;
  offset_v_ += dt * f;
  Vec2 offset = offset_ + dt * offset_v_;
  if (offset.norm() > P.max_offset_m) offset *= P.max_offset_m / offset.norm();
  Vec2 next = track_.positionAt(clock_s_) + offset;
  if (view.true_map.blocked(view.true_map.cellAt(next))) {  // no stepping into walls: back on the track
    offset_v_ = Vec2::Zero();
    offset = offset_;
    next = track_.positionAt(clock_s_) + offset;
    if (view.true_map.blocked(view.true_map.cellAt(next))) {
      offset = Vec2::Zero();
      next = track_.positionAt(clock_s_);
    }
  }
  offset_ = offset;
  self.v_M = (next - self.p_M) / dt;
  self.p_M = next;
  if (self.v_M.norm() > 0.05) self.facing_rad = std::atan2(self.v_M.y(), self.v_M.x());
}

namespace {

/// True when the segment a–b touches a blocked cell (sampled at a third of a cell).
bool segmentBlocked(const OccupancyGrid& g, const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(3.0 * len / g.resolution())));
  for (int i = 0; i <= n; ++i) {
    if (g.blocked(g.cellAt(a + (b - a) * (static_cast<double>(i) / n)))) return true;
  }
  return false;
}

}  // namespace

std::vector<Track> clipTracksToFree(const std::vector<Track>& tracks, const OccupancyGrid& map, int min_samples,
                                    ClipStats* stats) {
  std::vector<Track> out;
  ClipStats st;
  for (const Track& t : tracks) {
    ++st.tracks_in;
    st.samples_in += static_cast<int>(t.p.size());
    int segment = 0;
    Track cur;
    const auto flush = [&] {
      if (static_cast<int>(cur.p.size()) >= std::max(2, min_samples)) {
        cur.id = t.id * 100 + segment++;
        st.samples_kept += static_cast<int>(cur.p.size());
        out.push_back(std::move(cur));
      }
      cur = Track{};
    };
    for (std::size_t i = 0; i < t.p.size(); ++i) {
      const bool free_here = !map.blocked(map.cellAt(t.p[i]));
      const bool joined = !cur.p.empty() && !segmentBlocked(map, cur.p.back(), t.p[i]);
      if (!free_here || (!cur.p.empty() && !joined)) flush();
      if (free_here) {
        cur.t_s.push_back(t.t_s[i]);
        cur.p.push_back(t.p[i]);
      }
    }
    flush();
    if (segment == 0) ++st.tracks_dropped;
  }
  st.segments_out = static_cast<int>(out.size());
  if (stats) *stats = st;
  return out;
}

std::vector<CrowdWalker> roomToRoomCrowd(const OccupancyGrid& map, const Structure& structure, const CrowdSpec& spec,
                                         std::uint64_t seed) {
  // Rooms: local maxima of the clearance above the threshold, the widest first, thinned.
  std::vector<std::pair<float, int>> peaks;
  const int w = map.width(), h = map.height();
  const auto& dist = structure.field.dist_m;
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const int i = map.index({x, y});
      const float c = dist[static_cast<std::size_t>(i)];
      if (c < spec.room_clearance_m || map.at(i) != CellState::kFree) continue;
      bool peak = true;
      for (int dy = -1; dy <= 1 && peak; ++dy) {
        for (int dx = -1; dx <= 1 && peak; ++dx)
          peak = dist[static_cast<std::size_t>(map.index({x + dx, y + dy}))] <= c;
      }
      if (peak) peaks.emplace_back(-c, i);
    }
  }
  std::sort(peaks.begin(), peaks.end());
  std::vector<Vec2> rooms;
  for (const auto& [negc, i] : peaks) {
    const Vec2 p = map.centre(map.cellOf(i));
    bool far = true;
    for (const Vec2& r : rooms) far = far && (r - p).norm() >= spec.min_room_gap_m;
    if (far) rooms.push_back(p);
  }
  std::vector<CrowdWalker> out;
  if (rooms.size() < 2) return out;
  Rng rng(seed);
  GridSearch search(map, structure);
  constexpr double kWalkerInflation = 0.3;
  int tries = 0;
  while (static_cast<int>(out.size()) < spec.count && tries++ < 20 * spec.count) {
    const auto pick = [&] {
      return static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(rooms.size()) - 1e-9));
    };
    const std::size_t a = pick();
    std::size_t b = pick(), c = pick();
    if (b == a || c == b) continue;
    // Start somewhere inside room a (within half its clearance), free and clear of the walls.
    const double ca = structure.clearance(map, rooms[a]);
    const double ang = rng.uniform(-kPi, kPi), rad = rng.uniform(0.0, 0.5 * ca);
    const Vec2 start = rooms[a] + rad * Vec2(std::cos(ang), std::sin(ang));
    if (structure.clearance(map, start) < kWalkerInflation) continue;
    std::vector<Vec2> way{start};
    bool ok = true;
    for (const Vec2& to : {rooms[b], rooms[c]}) {
      const SearchResult sr = search.search({.start_M = way.back(), .goal_M = to, .inflation_m = kWalkerInflation});
      if (sr.status != SearchStatus::kFound) {
        ok = false;
        break;
      }
      const std::vector<Vec2> corners = search.shortcut(sr.path_M, kWalkerInflation + 0.1);
      way.insert(way.end(), corners.begin() + 1, corners.end());
    }
    if (!ok || way.size() < 2) continue;
    CrowdWalker wk;
    wk.initial.id = 1000 + static_cast<int>(out.size());
    wk.initial.p_M = start;
    wk.initial.facing_rad = std::atan2(way[1].y() - start.y(), way[1].x() - start.x());
    wk.waypoints_M = std::move(way);
    wk.speed_mps = spec.speed_mps * rng.uniform(0.8, 1.2);
    out.push_back(std::move(wk));
  }
  return out;
}

std::vector<std::string> PeopleParams::validate() const {
  std::vector<std::string> bad = params::validate(*this);
  if (yield.stop_gap_m > yield.slow_gap_m)
    bad.push_back("yield.stop_gap_m: expected a gap <= slow_gap_m (" + params::detail::formatNumber(yield.slow_gap_m) +
                  "), got " + params::detail::formatNumber(yield.stop_gap_m));
  return bad;
}

PeopleParams loadPeopleParams(const std::filesystem::path& path) {
  const YamlValue doc = loadYamlFile(path);
  PeopleParams p;
  if (doc.isNull()) return p;
  params::readYaml(doc, p);
  if (p.yield.stop_gap_m > p.yield.slow_gap_m) {
    const YamlValue y = doc.at("yield");
    const YamlValue at = y.find("stop_gap_m") ? y.at("stop_gap_m") : y;
    at.fail("a gap <= slow_gap_m", at.describe());
  }
  return p;
}

const PeopleParams& defaultPeopleParams() {
  static const PeopleParams p = [] {
    const auto file = dataDir() / "navigation" / "people.yaml";
    std::error_code ec;
    return std::filesystem::exists(file, ec) ? loadPeopleParams(file) : PeopleParams{};
  }();
  return p;
}

}  // namespace manava::navigation
