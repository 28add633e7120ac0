#include "manava/navigation/spline.h"

#include <algorithm>
#include <stdexcept>

namespace manava::navigation {

CubicSpline2::CubicSpline2(const std::vector<Vec2>& pts, const Vec2* start_tangent) : p_(pts) {
  if (pts.size() < 2) throw std::invalid_argument("CubicSpline2: needs at least 2 points");
  const std::size_t n = pts.size();
  knots_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double h = (pts[i] - pts[i - 1]).norm();
    if (h < 1e-9) throw std::invalid_argument("CubicSpline2: repeated consecutive points");
    knots_[i] = knots_[i - 1] + h;
  }
  // Tridiagonal system for the knot derivatives m_i of a C² cubic spline (Thomas algorithm):
  // h_i m_{i-1} + 2(h_{i-1}+h_i) m_i + h_{i-1} m_{i+1} = 3 (h_i d_{i-1} + h_{i-1} d_i), d = slopes.
  std::vector<double> a(n, 0.0), b(n, 0.0), c(n, 0.0);
  std::vector<Vec2> r(n, Vec2::Zero());
  auto h = [&](std::size_t i) { return knots_[i + 1] - knots_[i]; };
  auto d = [&](std::size_t i) -> Vec2 { return (p_[i + 1] - p_[i]) / h(i); };
  if (start_tangent && start_tangent->norm() > 1e-9) {
    b[0] = 1.0;
    r[0] = start_tangent->normalized();
  } else {
    b[0] = 2.0;
    c[0] = 1.0;
    r[0] = 3.0 * d(0);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    a[i] = h(i);
    b[i] = 2.0 * (h(i - 1) + h(i));
    c[i] = h(i - 1);
    r[i] = 3.0 * (h(i) * d(i - 1) + h(i - 1) * d(i));
  }
  a[n - 1] = 1.0;
  b[n - 1] = 2.0;
  r[n - 1] = 3.0 * d(n - 2);
  for (std::size_t i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  m_.assign(n, Vec2::Zero());
  m_[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m_[i] = (r[i] - c[i] * m_[i + 1]) / b[i];
}

std::size_t CubicSpline2::piece(double s) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - knots_.begin() - 1));
  return std::min(i, knots_.size() - 2);
}

Vec2 CubicSpline2::position(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = piece(s);
  const double h = knots_[i + 1] - knots_[i];
  const double t = (s - knots_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p_[i] + (t3 - 2 * t2 + t) * h * m_[i] + (-2 * t3 + 3 * t2) * p_[i + 1] +
         (t3 - t2) * h * m_[i + 1];
}

Vec2 CubicSpline2::derivative(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = piece(s);
  const double h = knots_[i + 1] - knots_[i];
  const double t = (s - knots_[i]) / h;
  const double t2 = t * t;
  return ((6 * t2 - 6 * t) * p_[i] + (-6 * t2 + 6 * t) * p_[i + 1]) / h + (3 * t2 - 4 * t + 1) * m_[i] +
         (3 * t2 - 2 * t) * m_[i + 1];
}

Vec2 CubicSpline2::secondDerivative(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = piece(s);
  const double h = knots_[i + 1] - knots_[i];
  const double t = (s - knots_[i]) / h;
  return ((12 * t - 6) * p_[i] + (-12 * t + 6) * p_[i + 1]) / (h * h) +
         ((6 * t - 4) * m_[i] + (6 * t - 2) * m_[i + 1]) / h;
}

std::vector<Vec2> CubicSpline2::sample(double step) const {
  std::vector<Vec2> out;
  const int n = std::max(1, static_cast<int>(std::ceil(length() / step)));
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) out.push_back(position(length() * i / n));
  return out;
}

}  // namespace manava::navigation
