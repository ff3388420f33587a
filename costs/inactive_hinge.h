#pragma once
// Most hinge terms are inactive at any moment (two boxes 30 cm apart, a
// waypoint well clear of an item): r = max(0, d) is 0 with a zero
// gradient. Autodiff would still push every operation through Jets (one
// value and 3-6 derivatives each); these helpers let a functor evaluate d
// in plain doubles first and return 0 when it is clearly inactive. The
// scalar part of a Jet computation is the same double computation, so the
// result only differs where d is within kInactiveBelow of 0, where the Jet
// path is taken anyway.
#include <ceres/jet.h>

#include <type_traits>

namespace f2s {

constexpr double kInactiveBelow = -1e-12;

inline double ScalarPart(double x) { return x; }
template <typename T, int N>
double ScalarPart(const ceres::Jet<T, N>& x) {
  return x.a;
}

// The value part of a [x, z, yaw] pose block.
template <typename T>
void ScalarPose(const T* p, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = ScalarPart(p[i]);
}

template <typename T>
constexpr bool kIsJet = !std::is_same_v<T, double>;

}  // namespace f2s
