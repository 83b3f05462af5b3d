// A three-vector over any scalar type (double, long double, float128 or the
// Taylor recording scalar), so that model code is written once.
#pragma once

#include <cmath>

namespace marsim {

template <class S>
struct Vec3 {
  S x, y, z;

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
  Vec3 operator*(const S& s) const { return {x * s, y * s, z * s}; }
  Vec3 operator/(const S& s) const { return {x / s, y / s, z / s}; }
  friend Vec3 operator*(const S& s, const Vec3& v) { return v * s; }
};

template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S>
S norm(const Vec3<S>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}

}  // namespace marsim
