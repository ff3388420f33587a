#include "dsl/implicit_constraints.h"

#include "dsl/constraint_kinds.h"

namespace f2s {

int AddImplicitConstraints(ConstraintSet* set) {
  struct Need {
    const char* kind;
    const char* criterion;
    const char* rule;
  };
  const Need needs[] = {
      {"inside_room", "S1", "every footprint lies inside the floor (implicit: the file states no inside_room)"},
      {"no_overlap", "S1", "no two footprints overlap (implicit: the file states no no_overlap)"},
      {"door_swing_clear", "S2", "every hinged door's swing is clear (implicit: the file states no door_swing_clear)"},
      {"supported", "S2",
       "every item rests on its support: floor items on the floor, wall items flush to a wall, on: items on their "
       "parent (implicit: the file states no supported)"},
  };
  int added = 0;
  for (const auto& n : needs) {
    bool present = false;
    for (const auto& c : set->constraints) present = present || c.kind == n.kind;
    if (present) continue;
    Constraint c;
    c.id = std::string("implicit-") + n.kind;
    c.criterion = n.criterion;
    c.tier = DefaultTier(n.criterion);
    c.kind = n.kind;
    c.rule = n.rule;
    c.if_fail = "move the offending item until the check passes";
    c.pointer = "/constraints";
    for (const auto& p : FindKind(n.kind)->params)
      if (p.has_default) c.numbers[p.name] = p.default_number;
    c.raw = {{"id", c.id}, {"criterion", c.criterion}, {"kind", c.kind}, {"rule", c.rule}, {"implicit", true}};
    set->constraints.push_back(c);
    ++added;
  }
  return added;
}

}  // namespace f2s
