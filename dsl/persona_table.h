#pragma once
// The anthropometric parameter table personas are resolved against.
//
// Sources: J. Panero & M. Zelnik, "Human Dimension & Interior Space" (1979),
// sections on circulation (36" primary paths), bedrooms (2'0"-3'0" bed side
// clearance), dining (3'4" behind seated diners), living rooms (conversation
// within 8 ft), seating and work-surface heights; and the 2010 ADA Standards
// for Accessible Design: 403.5.1 (36" clear width), 404.2.3 (32" door
// clearance), 304.3.1 (60" turning circle), 308.2 (15"-48" forward reach),
// 902.3 (28"-34" work surfaces), 305.3 (30" x 48" clear floor space).
// Every value is in metres; docs/format.md lists the table.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace f2s {

struct ParamValue {
  double lo = 0, hi = 0;
  bool is_range = false;
  double value() const { return lo; }
};

enum class Demanding { kMax, kMin, kIntersect };

struct ParamInfo {
  std::string name;
  bool range = false;
  Demanding demanding = Demanding::kMax;  // how `persona:*` combines personas
  std::string doc;
};

// Every parameter a persona has, in table order.
const std::vector<ParamInfo>& PersonaParameters();
const ParamInfo* FindPersonaParameter(const std::string& name);

extern const std::vector<std::string> kBodies;      // adult, child, senior
extern const std::vector<std::string> kMobilities;  // none, wheelchair, walker, cane

// The table's values for one body and mobility (height_m scales standing
// dimensions when given; <= 0 means not given).
std::map<std::string, ParamValue> BaseParameters(const std::string& body, const std::string& mobility,
                                                 double height_m);

}  // namespace f2s
