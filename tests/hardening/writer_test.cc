// The solved-scene writer never writes NaN: SceneToJson and WriteScene
// refuse a non-finite number anywhere in a scene, naming the item (or
// structure element) and the JSON pointer; WriteScene names the file and
// leaves nothing behind (no output, no temporary).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "tests/hardening/hardening_support.h"

namespace f2s_hardening {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

f2s::Scene SpareRoom() { return f2s::LoadScene(SourceDir() + "/examples/spare_room/scene.json"); }

// The InputError SceneToJson throws for `scene`; fails when it does not throw.
f2s::InputError WriterError(const f2s::Scene& scene) {
  try {
    (void)f2s::SceneToJson(scene);
  } catch (const f2s::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "SceneToJson wrote a non-finite number";
  return f2s::InputError("", "", "");
}

TEST(SceneWriter, FiniteSceneWrites) {
  f2s::Scene s = SpareRoom();
  Json j = f2s::SceneToJson(s);
  EXPECT_EQ(FirstBadNumber(j), "");
}

TEST(SceneWriter, NaNLocationNamesTheItem) {
  f2s::Scene s = SpareRoom();
  int i = s.ItemIndex("armchair");
  ASSERT_GE(i, 0);
  s.furniture[i].location.x() = kNaN;
  f2s::InputError e = WriterError(s);
  EXPECT_EQ(e.pointer(), "/furniture/" + std::to_string(i) + "/location/0");
  EXPECT_NE(e.detail().find("item \"armchair\""), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("nan"), std::string::npos) << e.what();
}

TEST(SceneWriter, EveryNumberOfAnItemIsChecked) {
  auto expect_refused = [](const std::function<void(f2s::Item*)>& spoil, const std::string& pointer_tail) {
    f2s::Scene s = SpareRoom();
    int i = s.ItemIndex("sofa_bed");
    spoil(&s.furniture[i]);
    f2s::InputError e = WriterError(s);
    EXPECT_EQ(e.pointer(), "/furniture/" + std::to_string(i) + pointer_tail) << e.what();
    EXPECT_NE(e.detail().find("item \"sofa_bed\""), std::string::npos) << e.what();
  };
  expect_refused([](f2s::Item* it) { it->facing = kNaN; }, "/facing");
  expect_refused([](f2s::Item* it) { it->facing = kInf; }, "/facing");
  expect_refused([](f2s::Item* it) { it->dimensions.z() = kInf; }, "/dimensions/2");
  expect_refused([](f2s::Item* it) { it->location.y() = -kInf; }, "/location/1");
  expect_refused([](f2s::Item* it) { it->states["deployed"].offset.z() = kNaN; }, "/states/deployed/offset/2");
  expect_refused([](f2s::Item* it) { it->poses["sleep"] = {Eigen::Vector3d(0, 0, kNaN), 0}; }, "/poses/sleep/location/2");
  expect_refused([](f2s::Item* it) { it->extra["_score"] = kNaN; }, "/_score");
}

TEST(SceneWriter, StructureAndZonesAreChecked) {
  f2s::Scene s = SpareRoom();
  s.structure[2].location.z() = kNaN;
  f2s::InputError e = WriterError(s);
  EXPECT_EQ(e.pointer(), "/room_structure/2/location/2");
  EXPECT_NE(e.detail().find("structure element \"" + s.structure[2].name + "\""), std::string::npos) << e.what();

  s = SpareRoom();
  s.zones = Json::array({Json{{"id", "desk_work"}, {"center", {0.5, kNaN}}}});
  e = WriterError(s);
  EXPECT_EQ(e.pointer(), "/zones/0/center/1");
  EXPECT_NE(e.detail().find("\"zones\""), std::string::npos) << e.what();
}

TEST(SceneWriter, WriteSceneNamesTheFileAndWritesNothing) {
  TempDir dir;
  f2s::Scene s = SpareRoom();
  s.furniture[0].location.x() = kNaN;
  std::string out = dir / "solved.json";
  try {
    f2s::WriteScene(s, out);
    FAIL() << "WriteScene wrote a NaN";
  } catch (const f2s::InputError& e) {
    EXPECT_EQ(e.file(), out);
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("item \"" + s.furniture[0].name + "\""), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.Entries().empty());
  // An existing file is left as it was.
  WriteText(out, "previous\n");
  EXPECT_THROW(f2s::WriteScene(s, out), f2s::InputError);
  EXPECT_EQ(ReadText(out), "previous\n");
  EXPECT_EQ(dir.Entries().size(), 1u);
}

}  // namespace
}  // namespace f2s_hardening
