#pragma once
// Small value types for points. Eigen stays inside the library's sources.
#include <cmath>

namespace fapkit {

struct Vec2 {
  double x = 0, y = 0;
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2, Vec2) = default;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr bool operator==(Vec3, Vec3) = default;
};

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec2 v) { return std::hypot(v.x, v.y); }
inline double norm(Vec3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
constexpr Vec2 frontal(Vec3 v) { return {v.x, v.y}; }

// (a - o) x (b - o): positive when o, a, b turn counter-clockwise (in a y-up frame).
constexpr double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
// The squared distance from p to the segment ab (to the point a when a == b).
constexpr double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double length2 = dot(ab, ab);
  double t = length2 > 0 ? dot(ap, ab) / length2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const Vec2 d = ap - t * ab;
  return dot(d, d);
}
inline double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) { return std::sqrt(squared_distance_to_segment(p, a, b)); }

}  // namespace fapkit
