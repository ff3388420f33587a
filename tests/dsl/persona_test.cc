// Personas: table values per body and mobility, overrides, and the
// resolution of "persona:<id>.<param>" references in constraints.
#include <gtest/gtest.h>

#include "dsl/constraints_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

Json Personas() {
  return Json::array({{{"id", "owner"}, {"body", "adult"}, {"mobility", "none"}},
                      {{"id", "rider"}, {"mobility", "wheelchair"}},
                      {{"id", "kid"}, {"body", "child"}}});
}

// With the default personas, two activities: "solo" (owner) and "family" (owner, kid).
Json FileWith(const Json& constraints, const Json& personas = Personas()) {
  Json j = {{"format", "function2scene/constraints@1"}, {"personas", personas}, {"constraints", constraints}};
  if (personas == Personas())
    j["activities"] = Json::array({{{"id", "solo"}, {"personas", {"owner"}}},
                                   {{"id", "family"}, {"personas", {"owner", "kid"}}}});
  return j;
}

Json Path(const Json& width, const std::string& activity = "") {
  Json c = {{"id", "p"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
            {"to", "desk"}, {"min_width_m", width}};
  if (!activity.empty()) c["activity"] = activity;
  return c;
}

double ResolvedWidth(const Json& width, const std::string& activity = "", const Json& personas = Personas()) {
  ConstraintSet set = ParseConstraints(FileWith(Json::array({Path(width, activity)}), personas), "t.json");
  return set.constraints.at(0).Num("min_width_m");
}

std::string ErrorPointer(const Json& file, std::string* message) {
  try {
    ParseConstraints(file, "t.json");
  } catch (const InputError& e) {
    *message = e.what();
    return e.pointer();
  }
  *message = "";
  return "<no error>";
}

TEST(PersonaTable, AdultAgainstWheelchair) {
  auto adult = BaseParameters("adult", "none", 0);
  auto wheel = BaseParameters("adult", "wheelchair", 0);
  EXPECT_DOUBLE_EQ(adult.at("circulation_width_m").lo, 0.914);  // 36"
  EXPECT_DOUBLE_EQ(wheel.at("circulation_width_m").lo, 1.067);  // 42"
  EXPECT_DOUBLE_EQ(adult.at("turning_diameter_m").lo, 0.914);
  EXPECT_DOUBLE_EQ(wheel.at("turning_diameter_m").lo, 1.524);   // ADA 304.3.1, 60"
  EXPECT_DOUBLE_EQ(wheel.at("reach_high_m").lo, 1.219);         // ADA 308.2.1, 48"
  EXPECT_DOUBLE_EQ(wheel.at("reach_low_m").lo, 0.381);          // 15"
  EXPECT_DOUBLE_EQ(adult.at("bed_side_clearance_m").lo, 0.610); // 2'0"
  EXPECT_DOUBLE_EQ(adult.at("dining_service_clearance_m").lo, 1.016);  // 3'4"
  EXPECT_DOUBLE_EQ(adult.at("conversation_max_m").lo, 2.438);   // 8 ft
  EXPECT_TRUE(adult.at("seat_height_m").is_range);
  EXPECT_DOUBLE_EQ(adult.at("seat_height_m").lo, 0.406);
  EXPECT_DOUBLE_EQ(adult.at("seat_height_m").hi, 0.483);
  EXPECT_DOUBLE_EQ(wheel.at("work_surface_height_m").hi, 0.864);  // ADA 902.3, 34"
  EXPECT_FALSE(adult.at("circulation_width_m").is_range);
  // Every parameter of the table is present for every combination.
  for (const auto& body : kBodies)
    for (const auto& mob : kMobilities) {
      auto p = BaseParameters(body, mob, 0);
      for (const auto& info : PersonaParameters()) {
        ASSERT_TRUE(p.count(info.name)) << body << "/" << mob << " lacks " << info.name;
        EXPECT_EQ(p.at(info.name).is_range, info.range) << info.name;
        EXPECT_GE(p.at(info.name).hi, p.at(info.name).lo) << info.name;
      }
    }
  EXPECT_EQ(PersonaParameters().size(), 15u);
}

TEST(PersonaTable, HeightScalesStandingDimensions) {
  auto tall = BaseParameters("adult", "none", 1.925);  // 1.1 x the 1.75 m standard
  EXPECT_NEAR(tall.at("reach_high_m").lo, 1.829 * 1.1, 1e-12);
  EXPECT_NEAR(tall.at("eye_height_standing_m").lo, 1.575 * 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(tall.at("circulation_width_m").lo, 0.914);  // not a standing height
  // A wheelchair user's reach is the ADA figure whatever the height.
  EXPECT_DOUBLE_EQ(BaseParameters("adult", "wheelchair", 1.925).at("reach_high_m").lo, 1.219);
}

TEST(PersonaResolution, PersonaValuesInTheFile) {
  ConstraintSet set = ParseConstraints(FileWith(Json::array()), "t.json");
  ASSERT_EQ(set.personas.size(), 3u);
  EXPECT_EQ(set.FindPersona("rider")->body, "adult");  // default body
  EXPECT_EQ(set.FindPersona("kid")->mobility, "none");  // default mobility
  EXPECT_DOUBLE_EQ(set.FindPersona("owner")->params.at("circulation_width_m").lo, 0.914);
  EXPECT_DOUBLE_EQ(set.FindPersona("rider")->params.at("circulation_width_m").lo, 1.067);
  EXPECT_DOUBLE_EQ(set.FindPersona("kid")->params.at("circulation_width_m").lo, 0.762);
}

TEST(PersonaResolution, NamedPersona) {
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.circulation_width_m"), 0.914);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:rider.circulation_width_m"), 1.067);
  EXPECT_DOUBLE_EQ(ResolvedWidth(0.8), 0.8);  // a plain number stays
  ConstraintSet set = ParseConstraints(FileWith(Json::array({Path("persona:rider.passage_min_m")})), "t.json");
  EXPECT_DOUBLE_EQ(set.constraints[0].Num("min_width_m"), 0.813);
  EXPECT_EQ(set.constraints[0].sources.at("min_width_m"), "persona:rider.passage_min_m");
}

TEST(PersonaResolution, StarTakesTheMostDemandingValue) {
  // Over every persona of the file: the wheelchair's 1.067 m.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.circulation_width_m"), 1.067);
  // Over the constraint's activity's personas only.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.circulation_width_m", "solo"), 0.914);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.circulation_width_m", "family"), 0.914);  // max(0.914, 0.762)
  // reach_high_m is demanding when low: the smallest over all (wheelchair 1.219, child 1.22).
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.reach_high_m"), 1.219);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.reach_high_m", "family"), 1.22);
  // reach_low_m is demanding when high.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.reach_low_m"), 0.381);
  // No personas at all: the default adult.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.circulation_width_m", "", Json::array()), 0.914);
}

// A size's sides may be references too: a free area the wheelchair turns in,
// in a constraint and in a zone; a range or an unknown persona fails at the side.
TEST(PersonaResolution, SizeSidesMayBeReferences) {
  Json zone_free = {{"id", "z"}, {"criterion", "A1"}, {"kind", "zone_free"}, {"targets", "zone:turn"},
                    {"size_m", {"persona:rider.turning_diameter_m", 1.0}}};
  Json file = FileWith(Json::array({zone_free}));
  file["clusters"] = Json::array({{{"id", "c"}, {"anchor", "desk"}}});
  file["zones"] = Json::array({{{"id", "turn"}, {"cluster", "c"}, {"size_m", {1.2, "persona:*.turning_diameter_m"}}}});
  ConstraintSet set = ParseConstraints(file, "t.json");
  const double turn = set.FindPersona("rider")->params.at("turning_diameter_m").lo;
  EXPECT_DOUBLE_EQ(set.constraints[0].sizes.at("size_m").first, turn);
  EXPECT_DOUBLE_EQ(set.constraints[0].sizes.at("size_m").second, 1.0);
  EXPECT_EQ(set.constraints[0].sources.at("size_m[0]"), "persona:rider.turning_diameter_m");
  EXPECT_DOUBLE_EQ(set.zones[0].depth, turn);
  EXPECT_DOUBLE_EQ(set.zones[0].width, 1.2);
  // The zone's max_distance_m too.
  file["zones"][0]["max_distance_m"] = "persona:rider.turning_diameter_m";
  EXPECT_DOUBLE_EQ(ParseConstraints(file, "t.json").zones[0].max_distance, turn);
  file["zones"][0]["max_distance_m"] = "persona:owner.seat_height_m";
  try {
    ParseConstraints(file, "t.json");
    ADD_FAILURE() << "a range as a zone's distance was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/zones/0/max_distance_m"), std::string::npos) << e.what();
  }
  file["zones"][0]["max_distance_m"] = 1.0;
  file["constraints"][0]["size_m"] = {"persona:owner.seat_height_m", 1.0};
  try {
    ParseConstraints(file, "t.json");
    ADD_FAILURE() << "a range as a side was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/constraints/0/size_m/0"), std::string::npos) << e.what();
  }
}

TEST(PersonaResolution, RangeMinAndMax) {
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.seat_height_m.min"), 0.406);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.seat_height_m.max"), 0.483);
  // "*" intersects ranges: owner [0.406, 0.483], rider [0.432, 0.483], kid [0.28, 0.36]
  // are disjoint, so the tightest common point: lo = max(lo) = 0.432, hi clamped up to lo.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.seat_height_m.min"), 0.432);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.seat_height_m.max"), 0.432);
  // Work surfaces over owner and rider: [0.711, 0.762] and [0.711, 0.864] -> [0.711, 0.762].
  Json two = Json::array({{{"id", "owner"}}, {{"id", "rider"}, {"mobility", "wheelchair"}}});
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.work_surface_height_m.min", "", two), 0.711);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:*.work_surface_height_m.max", "", two), 0.762);
  ConstraintSet set = ParseConstraints(FileWith(Json::array()), "t.json");
  ParamValue v;
  ASSERT_EQ(ResolvePersonaRef(set, "persona:rider.work_surface_height_m", "", &v), "");
  EXPECT_TRUE(v.is_range);
  EXPECT_DOUBLE_EQ(v.lo, 0.711);
  EXPECT_DOUBLE_EQ(v.hi, 0.864);
}

TEST(PersonaResolution, Overrides) {
  Json personas = Json::array({{{"id", "owner"},
                                {"overrides", {{"circulation_width_m", 1.2}, {"seat_height_m", {0.45, 0.5}}}}}});
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.circulation_width_m", "", personas), 1.2);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.seat_height_m.min", "", personas), 0.45);
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.seat_height_m.max", "", personas), 0.5);
  // Parameters not overridden keep the table's value.
  EXPECT_DOUBLE_EQ(ResolvedWidth("persona:owner.passage_min_m", "", personas), 0.711);
}

TEST(PersonaErrors, UnknownPersona) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:guest.circulation_width_m")})), &msg),
            "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("unknown persona \"guest\"; declared: \"owner\", \"rider\", \"kid\""), std::string::npos) << msg;
}

TEST(PersonaErrors, UnknownParameter) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:owner.stride_m")})), &msg), "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("unknown persona parameter \"stride_m\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"circulation_width_m\""), std::string::npos) << msg;  // lists the accepted ones
}

TEST(PersonaErrors, RangeUsedAsANumber) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:owner.seat_height_m")})), &msg),
            "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("is a range; use \".min\" or \".max\""), std::string::npos) << msg;
}

TEST(PersonaErrors, MinMaxOnANumberParameter) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:owner.circulation_width_m.max")})), &msg),
            "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("applies only to range parameters"), std::string::npos) << msg;
}

TEST(PersonaErrors, OnlyOneRangeSuffix) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:owner.seat_height_m.max.min")})), &msg),
            "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("unknown persona parameter \"seat_height_m.max\""), std::string::npos) << msg;
}

TEST(PersonaErrors, MalformedReference) {
  std::string msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("persona:owner")})), &msg), "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("has no \".<param>\""), std::string::npos) << msg;
  EXPECT_EQ(ErrorPointer(FileWith(Json::array({Path("wide")})), &msg), "/constraints/0/min_width_m");
  EXPECT_NE(msg.find("expected a number or \"persona:<id>.<param>\", got \"wide\""), std::string::npos) << msg;
}

TEST(PersonaErrors, BadPersonaEntries) {
  std::string msg;
  Json p = Json::array({{{"id", "owner"}, {"mobility", "crutches"}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/mobility");
  EXPECT_NE(msg.find("unknown value \"crutches\"; accepted values: \"none\", \"wheelchair\", \"walker\", \"cane\""),
            std::string::npos)
      << msg;
  p = Json::array({{{"id", "owner"}, {"overrides", {{"stride_m", 0.7}}}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/overrides/stride_m");
  EXPECT_NE(msg.find("unknown key \"stride_m\""), std::string::npos) << msg;
  // A range override must be a range, a number override a number.
  p = Json::array({{{"id", "owner"}, {"overrides", {{"seat_height_m", 0.45}}}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/overrides/seat_height_m");
  EXPECT_NE(msg.find("expected an array of 2 numbers"), std::string::npos) << msg;
  p = Json::array({{{"id", "owner"}, {"overrides", {{"seat_height_m", {0.5, 0.45}}}}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/overrides/seat_height_m");
  EXPECT_NE(msg.find("min <= max"), std::string::npos) << msg;
  p = Json::array({{{"id", "owner"}, {"overrides", {{"circulation_width_m", {1.0, 1.2}}}}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/overrides/circulation_width_m");
  EXPECT_NE(msg.find("expected a number, got array"), std::string::npos) << msg;
  p = Json::array({{{"id", "owner"}}, {{"id", "owner"}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/1/id");
  EXPECT_NE(msg.find("duplicate id \"owner\""), std::string::npos) << msg;
  p = Json::array({{{"id", "owner"}, {"height_m", 3.1}}});
  EXPECT_EQ(ErrorPointer(FileWith(Json::array(), p), &msg), "/personas/0/height_m");
  EXPECT_NE(msg.find("between 0.5 and 2.5 m"), std::string::npos) << msg;
}

TEST(PersonaErrors, ActivityNamingAMissingPersona) {
  Json j = FileWith(Json::array());
  ASSERT_EQ(j["activities"].size(), 2u);
  j["activities"][1]["personas"] = {"owner", "grandma"};
  std::string msg;
  EXPECT_EQ(ErrorPointer(j, &msg), "/activities/1/personas/1");
  EXPECT_NE(msg.find("unknown persona \"grandma\""), std::string::npos) << msg;
}

}  // namespace
}  // namespace f2s
