#include "manava/navigation/svg.h"

#include <cmath>
#include <sstream>

namespace manava::navigation {

std::string renderSvg(const OccupancyGrid& g, const Structure& s, const RuleSet& rules, const SimResult* run,
                      const std::vector<Vec2>& path, const SvgOptions& opt) {
  const int W = g.width(), H = g.height();
  const double res = g.resolution();
  auto X = [&](const Vec2& p) { return (p.x() - g.origin().x()) / res; };
  auto Y = [&](const Vec2& p) { return H - (p.y() - g.origin().y()) / res; };
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g fill=\"#222\">\n";
  // Blocked cells as horizontal runs keep the file small.
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W;) {
      const CellState c = g.at(Cell{x, y});
      if (c == CellState::kFree) {
        ++x;
        continue;
      }
      int e = x;
      while (e < W && g.at(Cell{e, y}) == c) ++e;
      o << "<rect x=\"" << x << "\" y=\"" << (H - 1 - y) << "\" width=\"" << (e - x) << "\" height=\"1\""
        << (c == CellState::kUnknown ? " fill=\"#bbb\"" : "") << "/>\n";
      x = e;
    }
  }
  o << "</g>\n";
  if (opt.voronoi) {
    o << "<g fill=\"#6c6\">\n";
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (!s.voronoi[i]) continue;
      const Cell c = g.cellOf(static_cast<int>(i));
      o << "<rect x=\"" << c.x << "\" y=\"" << (H - 1 - c.y) << "\" width=\"1\" height=\"1\"/>\n";
    }
    o << "</g>\n";
  }
  if (opt.ibls) {
    for (const Ibl& l : s.ibls) {
      const char* col = l.kind == IblKind::kWide       ? "#f99"
                        : l.kind == IblKind::kDoor     ? "#c0c"
                        : l.kind == IblKind::kCorridor ? "#06c"
                                                       : "#f60";
      o << "<line x1=\"" << X(l.p1_M) << "\" y1=\"" << Y(l.p1_M) << "\" x2=\"" << X(l.p2_M) << "\" y2=\"" << Y(l.p2_M)
        << "\" stroke=\"" << col << "\" stroke-width=\"0.6\"><title>IBL " << l.id << " " << toString(l.kind) << " "
        << l.length_m << " m</title></line>\n";
    }
  }
  auto polyline = [&](const std::vector<Vec2>& pts, const char* col, double w) {
    if (pts.size() < 2) return;
    o << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << w << "\" points=\"";
    for (const Vec2& p : pts) o << X(p) << "," << Y(p) << " ";
    o << "\"/>\n";
  };
  auto ellipse = [&](const Vec2& c, double heading, const RegionShape& r, const char* col) {
    // Front half-ellipse with the front/side semi-axes (the rear is drawn with the back axis).
    std::vector<Vec2> pts;
    for (int k = 0; k <= 48; ++k) {
      const double a = 2 * kPi * k / 48;
      const double ax = std::cos(a) >= 0 ? r.front_m : r.back_m;
      const double by = std::sin(a) >= 0 ? r.left_m : r.right_m;
      const Vec2 q(ax * std::cos(a), by * std::sin(a));
      pts.push_back(c + Vec2(std::cos(heading) * q.x() - std::sin(heading) * q.y(),
                             std::sin(heading) * q.x() + std::cos(heading) * q.y()));
    }
    polyline(pts, col, 0.8);
  };
  auto disc = [&](const Vec2& c, double r_m, const char* fill, const std::string& title) {
    o << "<circle cx=\"" << X(c) << "\" cy=\"" << Y(c) << "\" r=\"" << r_m / res << "\" fill=\"" << fill << "\"><title>"
      << title << "</title></circle>\n";
  };
  if (run) {
    for (std::size_t i = 0; i < run->people.size(); ++i) {
      std::vector<Vec2> tr;
      for (const auto& sm : run->people[i]) {
        if (sm.active) tr.push_back(sm.p_M);
      }
      polyline(tr, "#888", 1.0);
      const double radius = i < run->person_radii.size() ? run->person_radii[i] : 0.25;
      const int id = i < run->person_ids.size() ? run->person_ids[i] : static_cast<int>(i);
      if (opt.regions_at_closest_approach) {
        // The moment this person was closest to the robot: body, heading and regions there.
        std::size_t best = 0;
        double best_d = 1e18;
        for (std::size_t k = 0; k < run->people[i].size() && k < run->robot.size(); ++k) {
          if (!run->people[i][k].active) continue;
          const double d = (run->people[i][k].p_M - run->robot[k].p_M).norm();
          if (d < best_d) {
            best_d = d;
            best = k;
          }
        }
        if (best_d > opt.region_range_m) continue;
        const TrajectorySample& sm = run->people[i][best];
        ellipse(sm.p_M, sm.heading_rad, rules.proximity.social, "#fc8");
        ellipse(sm.p_M, sm.heading_rad, rules.proximity.personal, "#e80");
        std::ostringstream t;
        t.setf(std::ios::fixed);
        t.precision(1);
        t << "person " << id << " at t = " << sm.t_s << " s, " << best_d << " m from the robot";
        disc(sm.p_M, radius, "#e80", t.str());
        disc(run->robot[best].p_M, rules.robot.radius_m, "#66f",
             "robot at t = " + t.str().substr(t.str().find("t = ") + 4));
      } else {
        double next = 0.0;
        for (const auto& sm : run->people[i]) {
          if (!sm.active || sm.t_s < next) continue;
          next = sm.t_s + opt.region_every_s;
          ellipse(sm.p_M, sm.heading_rad, rules.proximity.personal, "#e80");
          ellipse(sm.p_M, sm.heading_rad, rules.proximity.social, "#fc8");
        }
      }
    }
    std::vector<Vec2> rp;
    for (const auto& sm : run->robot) rp.push_back(sm.p_M);
    polyline(rp, "#00f", 2.0);
  }
  polyline(path, "#0a0", 1.0);
  if (run && !run->robot.empty()) {
    disc(run->robot.front().p_M, rules.robot.radius_m, "#0a0", "start");
    if (!path.empty()) disc(path.back(), rules.robot.radius_m, "#d00", "goal");
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace manava::navigation
