#pragma once
// Selectors name what a constraint applies to: an item, `all`, `floor`,
// `wall`, `category:<c>`, `cluster:<id>`, `zone:<id>`, `door:<name>`,
// `window:<name>`, `point:[x, z]`.
#include <string>
#include <vector>

#include "geometry/pose.h"

namespace f2s {

enum class SelectorKind { kItem, kAll, kFloor, kWall, kCategory, kCluster, kZone, kDoor, kWindow, kPoint };

struct Selector {
  SelectorKind kind = SelectorKind::kItem;
  std::string name;  // item, category, cluster, zone, door or window name
  Vec2 point = Vec2::Zero();
  std::string text;  // as written

  bool IsItemSet() const {
    return kind == SelectorKind::kItem || kind == SelectorKind::kAll || kind == SelectorKind::kFloor ||
           kind == SelectorKind::kWall || kind == SelectorKind::kCategory || kind == SelectorKind::kCluster;
  }
};

// Parses one selector; returns an empty string on success, else the reason.
std::string ParseSelector(const std::string& text, Selector* out);

}  // namespace f2s
