#include "dsl/persona_table.h"

#include <stdexcept>

namespace f2s {

const std::vector<std::string> kBodies = {"adult", "child", "senior"};
const std::vector<std::string> kMobilities = {"none", "wheelchair", "walker", "cane"};

const std::vector<ParamInfo>& PersonaParameters() {
  static const std::vector<ParamInfo> k = {
      {"circulation_width_m", false, Demanding::kMax, "clear width of a primary circulation path"},
      {"passage_min_m", false, Demanding::kMax, "narrowest passable point (doorway, short pinch)"},
      {"turning_diameter_m", false, Demanding::kMax, "diameter of a full turn"},
      {"reach_low_m", false, Demanding::kMax, "lowest comfortable reach height"},
      {"reach_high_m", false, Demanding::kMin, "highest comfortable reach height"},
      {"eye_height_standing_m", false, Demanding::kMin, "eye height standing (seated in a wheelchair)"},
      {"eye_height_seated_m", false, Demanding::kMin, "eye height seated"},
      {"seat_height_m", true, Demanding::kIntersect, "comfortable seat height range"},
      {"work_surface_height_m", true, Demanding::kIntersect, "comfortable work surface height range"},
      {"chair_pullout_m", false, Demanding::kMax, "clear depth behind a chair to pull out and rise"},
      {"bed_side_clearance_m", false, Demanding::kMax, "clear width along a bed's access side"},
      {"seat_front_clearance_m", false, Demanding::kMax, "clear depth in front of a seat to sit and stand"},
      {"conversation_max_m", false, Demanding::kMin, "largest distance across a conversation group"},
      {"dining_service_clearance_m", false, Demanding::kMax, "clear depth behind seated diners"},
      {"door_approach_m", false, Demanding::kMax, "clear depth in front of a door to open it"},
  };
  return k;
}

const ParamInfo* FindPersonaParameter(const std::string& name) {
  for (const auto& p : PersonaParameters())
    if (p.name == name) return &p;
  return nullptr;
}

namespace {
ParamValue S(double v) { return {v, v, false}; }
ParamValue R(double lo, double hi) { return {lo, hi, true}; }
}  // namespace

std::map<std::string, ParamValue> BaseParameters(const std::string& body, const std::string& mobility,
                                                 double height_m) {
  std::map<std::string, ParamValue> p;
  // Standing adult (Panero & Zelnik, 50th percentile, rounded to inches).
  p["circulation_width_m"] = S(0.914);        // 36"
  p["passage_min_m"] = S(0.711);              // 28"
  p["turning_diameter_m"] = S(0.914);
  p["reach_low_m"] = S(0.305);                // 12", with a bend
  p["reach_high_m"] = S(1.829);               // 72" top shelf
  p["eye_height_standing_m"] = S(1.575);      // 62"
  p["eye_height_seated_m"] = S(1.168);        // 46"
  p["seat_height_m"] = R(0.406, 0.483);       // 16"-19"
  p["work_surface_height_m"] = R(0.711, 0.762);  // 28"-30"
  p["chair_pullout_m"] = S(0.762);            // 30"
  p["bed_side_clearance_m"] = S(0.610);       // 2'0"
  p["seat_front_clearance_m"] = S(0.457);     // 18"
  p["conversation_max_m"] = S(2.438);         // 8 ft
  p["dining_service_clearance_m"] = S(1.016); // 3'4"
  p["door_approach_m"] = S(0.610);
  double standard_height = 1.75;
  if (body == "child") {  // about 7 years
    standard_height = 1.22;
    p["circulation_width_m"] = S(0.762);
    p["passage_min_m"] = S(0.610);
    p["turning_diameter_m"] = S(0.762);
    p["reach_low_m"] = S(0.0);
    p["reach_high_m"] = S(1.22);
    p["eye_height_standing_m"] = S(1.12);
    p["eye_height_seated_m"] = S(0.86);
    p["seat_height_m"] = R(0.28, 0.36);
    p["work_surface_height_m"] = R(0.51, 0.61);
    p["chair_pullout_m"] = S(0.61);
    p["bed_side_clearance_m"] = S(0.51);
    p["seat_front_clearance_m"] = S(0.35);
    p["door_approach_m"] = S(0.5);
  } else if (body == "senior") {
    standard_height = 1.68;
    p["reach_low_m"] = S(0.457);                // 18": no deep bend
    p["reach_high_m"] = S(1.727);               // 68"
    p["eye_height_standing_m"] = S(1.524);
    p["eye_height_seated_m"] = S(1.12);
    p["seat_height_m"] = R(0.432, 0.508);       // 17"-20": easier to rise
    p["bed_side_clearance_m"] = S(0.762);       // 2'6"
    p["seat_front_clearance_m"] = S(0.508);
    p["door_approach_m"] = S(0.762);
  } else if (body != "adult") {
    throw std::invalid_argument("unknown body " + body);
  }
  if (height_m > 0 && mobility != "wheelchair") {
    double k = height_m / standard_height;
    for (const char* name : {"reach_high_m", "eye_height_standing_m", "eye_height_seated_m"})
      p[name] = S(p[name].lo * k);
  }
  if (mobility == "wheelchair") {  // ADA 2010
    p["circulation_width_m"] = S(1.067);        // 42" comfortable, 36" minimum
    p["passage_min_m"] = S(0.813);              // 32" (404.2.3)
    p["turning_diameter_m"] = S(1.524);         // 60" (304.3.1)
    p["reach_low_m"] = S(0.381);                // 15" (308.2.1)
    p["reach_high_m"] = S(1.219);               // 48" (308.2.1)
    p["eye_height_standing_m"] = S(1.194);      // seated in the chair, 47"
    p["eye_height_seated_m"] = S(1.194);
    p["seat_height_m"] = R(0.432, 0.483);       // transfer height 17"-19"
    p["work_surface_height_m"] = R(0.711, 0.864);  // 28"-34" (902.3)
    p["chair_pullout_m"] = S(1.219);            // 48" forward approach (305.3)
    p["bed_side_clearance_m"] = S(0.914);       // 36" along the bed
    p["seat_front_clearance_m"] = S(0.762);
    p["door_approach_m"] = S(1.524);            // 60" pull-side maneuvering (404.2.4)
  } else if (mobility == "walker") {
    p["circulation_width_m"] = S(0.965);        // 38"
    p["passage_min_m"] = S(0.813);
    p["turning_diameter_m"] = S(1.219);
    p["reach_low_m"] = S(0.457);
    p["bed_side_clearance_m"] = S(0.914);
    p["seat_front_clearance_m"] = S(0.610);
    p["door_approach_m"] = S(1.219);
  } else if (mobility == "cane") {
    p["passage_min_m"] = S(0.762);
    p["reach_low_m"] = S(0.457);
    p["bed_side_clearance_m"] = S(0.762);
    p["seat_front_clearance_m"] = S(0.508);
    p["door_approach_m"] = S(0.914);
  } else if (mobility != "none") {
    throw std::invalid_argument("unknown mobility " + mobility);
  }
  return p;
}

}  // namespace f2s
