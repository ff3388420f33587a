#pragma once
// How an item's footprint hangs off a pose parameter block [x, z, yaw]:
// half sizes, a local offset (a deployed state, or an `on:` item riding on
// its parent's block) and a yaw offset.
#include "geometry/box.h"

namespace f2s {

struct BoxShape {
  double hw = 0.5, hd = 0.5;    // half width (local X), half depth (local Z)
  double ox = 0, oz = 0;        // centre offset in the block's local frame
  double dyaw = 0;              // yaw relative to the block
};

template <typename T>
Box2<T> MakeBox(const T* pose, const BoxShape& s) {
  Box2<T> b;
  if (s.ox == 0 && s.oz == 0) {
    // No offset: no rotation of it either (a sine and cosine per residual
    // otherwise, the largest single cost of the overlap terms).
    b.pose = Pose2<T>{pose[0], pose[1], pose[2] + T(s.dyaw)};
  } else {
    Vec2T<T> c = Pose2<T>{pose[0], pose[1], pose[2]}.ToWorld(T(s.ox), T(s.oz));
    b.pose = Pose2<T>{c.x(), c.y(), pose[2] + T(s.dyaw)};
  }
  b.half_w = T(s.hw);
  b.half_d = T(s.hd);
  return b;
}

}  // namespace f2s
