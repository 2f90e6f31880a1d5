#pragma once
// A lane centreline as a polyline, and the nearest point on it (math.md §3:
// d_l(p) is the distance to the nearest point on any segment).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

namespace vigil::planner {

template <typename Scalar, int MaxPoints = 8>
struct Polyline {
  using Point = Eigen::Matrix<Scalar, 2, 1>;
  static constexpr int kMaxPoints = MaxPoints;
  std::array<Point, MaxPoints> points{};
  int count = 0;
  Scalar half_width_m = Scalar(2.5);  // lane constraint bound d_lane

  // Rejects what would make the distance undefined: fewer than 2 points,
  // non-finite coordinates, a segment shorter than min_segment_m.
  bool valid(Scalar min_segment_m = Scalar(1e-6)) const {
    if (count < 2 || count > MaxPoints) return false;
    if (!(half_width_m > Scalar(0)) || !std::isfinite(half_width_m)) return false;
    for (int s = 0; s < count; ++s)
      if (!points[s].allFinite()) return false;
    for (int s = 0; s + 1 < count; ++s)
      if ((points[s + 1] - points[s]).norm() < min_segment_m) return false;
    return true;
  }
};

// The nearest point q on the polyline to p. `interior` is true when q lies
// strictly inside a segment; there the distance is |normal . (p - a)| and
// its Hessian vanishes, while at a vertex it is |p - q| (curved level sets).
template <typename Scalar>
struct NearestPoint {
  Eigen::Matrix<Scalar, 2, 1> q;
  Eigen::Matrix<Scalar, 2, 1> normal;  // unit normal of the nearest segment (left of travel)
  Scalar distance_m;
  bool interior;
};

template <typename Scalar, int MaxPoints>
NearestPoint<Scalar> nearest_point(const Polyline<Scalar, MaxPoints>& lane,
                                   const Eigen::Matrix<Scalar, 2, 1>& p) {
  NearestPoint<Scalar> best{};
  Scalar best_d2 = std::numeric_limits<Scalar>::infinity();
  for (int s = 0; s + 1 < lane.count; ++s) {
    const auto& a = lane.points[s];
    const Eigen::Matrix<Scalar, 2, 1> ab = lane.points[s + 1] - a;
    const Scalar len2 = ab.squaredNorm();
    const Scalar t_raw = (p - a).dot(ab) / len2;
    const Scalar t = t_raw < Scalar(0) ? Scalar(0) : (t_raw > Scalar(1) ? Scalar(1) : t_raw);
    const Eigen::Matrix<Scalar, 2, 1> q = a + t * ab;
    const Scalar d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best.q = q;
      const Scalar len = std::sqrt(len2);
      best.normal << -ab(1) / len, ab(0) / len;
      best.interior = t_raw > Scalar(0) && t_raw < Scalar(1);
    }
  }
  best.distance_m = std::sqrt(best_d2);
  return best;
}

}  // namespace vigil::planner
