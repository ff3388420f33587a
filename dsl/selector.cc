#include "dsl/selector.h"

#include <cmath>
#include <cstdlib>

namespace f2s {

std::string ParseSelector(const std::string& text, Selector* out) {
  Selector s;
  s.text = text;
  if (text.empty()) return "empty selector";
  auto prefixed = [&](const char* prefix, SelectorKind kind) {
    std::string p(prefix);
    if (text.rfind(p, 0) != 0) return false;
    s.kind = kind;
    s.name = text.substr(p.size());
    return true;
  };
  if (text == "all") s.kind = SelectorKind::kAll;
  else if (text == "floor") s.kind = SelectorKind::kFloor;
  else if (text == "wall") s.kind = SelectorKind::kWall;
  else if (prefixed("category:", SelectorKind::kCategory) || prefixed("cluster:", SelectorKind::kCluster) ||
           prefixed("zone:", SelectorKind::kZone) || prefixed("door:", SelectorKind::kDoor) ||
           prefixed("window:", SelectorKind::kWindow)) {
    if (s.name.empty()) return "selector \"" + text + "\" names nothing after the colon";
  } else if (text.rfind("point:", 0) == 0) {
    s.kind = SelectorKind::kPoint;
    std::string body = text.substr(6);
    // point:[x, z]
    auto l = body.find('['), r = body.find(']'), c = body.find(',');
    if (l == std::string::npos || r == std::string::npos || c == std::string::npos || !(l < c && c < r))
      return "selector \"" + text + "\" is not of the form point:[x, z]";
    char* end = nullptr;
    std::string xs = body.substr(l + 1, c - l - 1), zs = body.substr(c + 1, r - c - 1);
    double x = std::strtod(xs.c_str(), &end);
    if (end == xs.c_str()) return "selector \"" + text + "\": x is not a number";
    double z = std::strtod(zs.c_str(), &end);
    if (end == zs.c_str()) return "selector \"" + text + "\": z is not a number";
    if (!std::isfinite(x) || !std::isfinite(z) || std::fabs(x) > 1e6 || std::fabs(z) > 1e6)
      return "selector \"" + text + "\": coordinates must be finite";
    s.point = Vec2(x, z);
  } else if (text.find(':') != std::string::npos) {
    return "unknown selector \"" + text +
           "\"; accepted: an item name, \"all\", \"floor\", \"wall\", \"category:<c>\", \"cluster:<id>\", "
           "\"zone:<id>\", \"door:<name>\", \"window:<name>\", \"point:[x, z]\"";
  } else {
    s.kind = SelectorKind::kItem;
    s.name = text;
  }
  *out = s;
  return "";
}

}  // namespace f2s
