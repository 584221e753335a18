// A point or displacement in the plane and its arithmetic. SI metres in the project's APIs,
// but nothing here depends on the unit. Plain value, header-only.
#pragma once

#include <cmath>

namespace swima::geom {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator-(Vec2 a) {
  return {-a.x, -a.y};
}
inline Vec2 operator*(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {a.x * s, a.y * s};
}
inline Vec2 operator/(Vec2 a, double s) {
  return {a.x / s, a.y / s};
}
inline Vec2& operator+=(Vec2& a, Vec2 b) {
  return a = a + b;
}
inline Vec2& operator-=(Vec2& a, Vec2 b) {
  return a = a - b;
}
inline bool operator==(Vec2 a, Vec2 b) {
  return a.x == b.x && a.y == b.y;
}
inline double Dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
// z component of the 3-D cross product: > 0 when b is counter-clockwise from a.
inline double Cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double SquaredLength(Vec2 a) {
  return Dot(a, a);
}
// hypot: no overflow or underflow for large or tiny components.
inline double Length(Vec2 a) {
  return std::hypot(a.x, a.y);
}
inline double Distance(Vec2 a, Vec2 b) {
  return Length(a - b);
}
// Unit vector at `angle_rad` counter-clockwise from +x.
inline Vec2 UnitFromAngle(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}
// `v` turned counter-clockwise by `angle_rad`.
inline Vec2 Rotate(Vec2 v, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace swima::geom
