#pragma once
// Poses on the floor plane, following the scene spec exactly:
// world (x, z) with +X east and +Z south; `facing` is a compass bearing
// (0 north = -Z, 90 east = +X); the yaw about +Y is phi = 180deg - facing and
// a local footprint point (u, v) maps to
//   x = cx + u cos(phi) + v sin(phi),   z = cz - u sin(phi) + v cos(phi).
// Local +Z (v) is the front, local +X (u) is the item's right side as seen by
// a person standing in front of it. Written on the scalar type so that
// ceres::Jet can flow through.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace f2s {

template <typename T>
using Vec2T = Eigen::Matrix<T, 2, 1>;
using Vec2 = Vec2T<double>;

constexpr double kPi = 3.14159265358979323846;
inline double DegToRad(double d) { return d * kPi / 180.0; }
inline double RadToDeg(double r) { return r * 180.0 / kPi; }

// Normalizes any bearing to [0, 360).
inline double NormalizeBearing(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r >= 360.0) r -= 360.0;
  return r;
}
inline double FacingToYaw(double facing_deg) { return DegToRad(180.0 - facing_deg); }
inline double YawToFacing(double yaw) { return NormalizeBearing(180.0 - RadToDeg(yaw)); }

// Smallest absolute difference of two angles in degrees, in [0, 180].
inline double AngleDiffDeg(double a, double b) {
  double d = std::fabs(NormalizeBearing(a - b));
  return d > 180.0 ? 360.0 - d : d;
}

// Unit vector of a compass bearing in world (x, z).
inline Vec2 BearingDir(double facing_deg) {
  double f = DegToRad(facing_deg);
  return {std::sin(f), -std::cos(f)};
}
// Compass bearing of a world direction.
inline double DirToBearing(const Vec2& d) { return NormalizeBearing(RadToDeg(std::atan2(d.x(), -d.y()))); }

// cos and sin of a yaw through a four-entry memo per thread: a solve asks
// for the same few yaws (items held square to the walls) millions of times
// and the two libm calls were a tenth of it. Exactly the values std::cos and
// std::sin give, so results do not change.
struct CosSinValue { double c, s; };
inline CosSinValue CachedCosSin(double a) {
  // Keyed on the bits: -0.0 == 0.0, but sin(-0.0) is -0.0.
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  thread_local std::uint64_t key[4] = {~0ull, ~0ull, ~0ull, ~0ull};  // a NaN nobody asks for
  thread_local CosSinValue value[4] = {{NAN, NAN}, {NAN, NAN}, {NAN, NAN}, {NAN, NAN}};
  thread_local unsigned next = 0;
  for (int i = 0; i < 4; ++i)
    if (key[i] == bits) return value[i];
  unsigned k = next++ & 3u;
  key[k] = bits;
  value[k] = {std::cos(a), std::sin(a)};
  return value[k];
}

// *c = cos(phi), *s = sin(phi) for double or a ceres::Jet (its value part
// through the memo, its derivative part as Ceres's own cos and sin form it).
template <typename T>
void CosSin(const T& phi, T* c, T* s) {
  if constexpr (std::is_same_v<T, double>) {
    CosSinValue v = CachedCosSin(phi);
    *c = v.c;
    *s = v.s;
  } else {
    CosSinValue v = CachedCosSin(phi.a);
    *c = T(v.c, -v.s * phi.v);
    *s = T(v.s, v.c * phi.v);
  }
}

template <typename T>
struct Pose2 {
  T x, z, phi;  // centre and yaw (radians)

  Vec2T<T> center() const { return Vec2T<T>(x, z); }
  // Local +Z (front) and local +X (right) as world unit vectors.
  Vec2T<T> front() const {
    T c, s;
    CosSin(phi, &c, &s);
    return Vec2T<T>(s, c);
  }
  Vec2T<T> right() const {
    T c, s;
    CosSin(phi, &c, &s);
    return Vec2T<T>(c, -s);
  }
  Vec2T<T> ToWorld(const T& u, const T& v) const {
    T c, s;
    CosSin(phi, &c, &s);
    return Vec2T<T>(x + u * c + v * s, z - u * s + v * c);
  }
  // Inverse of ToWorld: world point to local (u, v).
  Vec2T<T> ToLocal(const Vec2T<T>& p) const {
    T c, s;
    CosSin(phi, &c, &s);
    T dx = p.x() - x, dz = p.y() - z;
    return Vec2T<T>(dx * c - dz * s, dx * s + dz * c);
  }
};

inline Pose2<double> PoseFromFacing(double x, double z, double facing_deg) {
  return {x, z, FacingToYaw(facing_deg)};
}

}  // namespace f2s
