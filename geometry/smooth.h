#pragma once
// Smoothed primitives that keep Ceres Jacobians finite and non-stalling.
#include <cmath>

namespace f2s {

// |x| smoothed as sqrt(x^2 + eps^2): never below |x| (conservative for
// separating-axis radii), and differentiable at 0, where the exact kink
// stalls Levenberg-Marquardt at right angles.
template <typename T>
T SmoothAbs(const T& x, double eps = 1e-3) {
  using std::sqrt;
  return sqrt(x * x + T(eps * eps));
}

// max(0, x) keeps its derivative at contact (x = 0 from above).
template <typename T>
T Hinge(const T& x) {
  using std::fmax;
  return x > T(0) ? x : T(0);
}

// sqrt(a^2 + b^2) without a NaN Jacobian at the origin.
template <typename T>
T SafeNorm(const T& a, const T& b) {
  using std::sqrt;
  return sqrt(a * a + b * b + T(1e-18));
}

}  // namespace f2s
