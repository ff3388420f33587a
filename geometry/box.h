#pragma once
// Oriented rectangles on the floor plane (an item's footprint, a clearance
// box), templated on the scalar type.
#include <array>
#include <string>

#include "geometry/pose.h"

namespace f2s {

template <typename T>
struct Box2 {
  Pose2<T> pose;
  T half_w, half_d;  // along local +X and local +Z

  // Corners counter-clockwise in the (x, z) plane as a mathematical plane
  // (x right, z up): local (+,-), (+,+), (-,+), (-,-) mapped through the pose
  // may come out either way round, so callers needing a winding use
  // ConvexPolygon, which normalizes.
  std::array<Vec2T<T>, 4> Corners() const {
    // Pose2::ToWorld's formula with one sine and cosine for all four.
    T c, s;
    CosSin(pose.phi, &c, &s);
    auto at = [&](const T& u, const T& v) { return Vec2T<T>(pose.x + u * c + v * s, pose.z - u * s + v * c); };
    return {at(half_w, -half_d), at(half_w, half_d), at(-half_w, half_d), at(-half_w, -half_d)};
  }
  T Area() const { return T(4) * half_w * half_d; }
};

using Box = Box2<double>;

// The box of `depth` x `width` outside one side of `b`, touching it:
// side 0 front (+v), 1 back (-v), 2 right (+u), 3 left (-u). Width defaults
// to that side's length when width <= 0. `gap` moves it off the face.
enum class Side { kFront = 0, kBack = 1, kRight = 2, kLeft = 3 };

// A side by its name in the constraint format ("front", "back", "right",
// "left"; the kinds' enums admit no other).
inline Side SideNamed(const std::string& name) {
  return name == "back" ? Side::kBack : name == "right" ? Side::kRight : name == "left" ? Side::kLeft : Side::kFront;
}

template <typename T>
Box2<T> SideBox(const Box2<T>& b, Side side, const T& depth, const T& width, const T& gap = T(0)) {
  Box2<T> out;
  out.pose = b.pose;
  T half_depth = depth * T(0.5);
  switch (side) {
    case Side::kFront:
    case Side::kBack: {
      T sign = side == Side::kFront ? T(1) : T(-1);
      Vec2T<T> c = b.pose.ToWorld(T(0), sign * (b.half_d + gap + half_depth));
      out.pose.x = c.x(); out.pose.z = c.y();
      out.half_w = width > T(0) ? width * T(0.5) : b.half_w;
      out.half_d = half_depth;
      break;
    }
    case Side::kRight:
    case Side::kLeft: {
      T sign = side == Side::kRight ? T(1) : T(-1);
      Vec2T<T> c = b.pose.ToWorld(sign * (b.half_w + gap + half_depth), T(0));
      out.pose.x = c.x(); out.pose.z = c.y();
      out.half_w = half_depth;
      out.half_d = width > T(0) ? width * T(0.5) : b.half_d;
      break;
    }
  }
  return out;
}

}  // namespace f2s
