// The loader on large valid scenes: time grows no faster than it should.
// A stack of items each `on:` the one below used to take cubic time in the
// placement-cycle check (a lookup by name on every step of every walk):
// 2,000 items took 11 s, 5,000 would have taken minutes.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "tests/hardening/hardening_support.h"

namespace f2s_hardening {
namespace {

double SecondsToLoad(const Json& j) {
  auto t0 = std::chrono::steady_clock::now();
  (void)f2s::SceneFromJson(j, "stack.json");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// n boxes in a 10 x 10 m room, item k on item k + 1 (or k - 1), the bottom one on the floor.
Json Stack(int n, bool top_first) {
  Json scene = RectRoom(10, 10);
  for (int k = 0; k < n; ++k) {
    int level = top_first ? n - 1 - k : k;
    Json it = Box("item_" + std::to_string(k), 0, 0, 1, 0.1, 1);
    it["location"][1] = 0.05 + 0.1 * level;
    if (level > 0) it["placement"] = "on:item_" + std::to_string(top_first ? k + 1 : k - 1);
    scene["furniture"].push_back(it);
  }
  return scene;
}

TEST(LargeScene, FiveThousandItemStackLoadsQuickly) {
  // Both orders: walks from the top first, and from the bottom first.
  EXPECT_LT(SecondsToLoad(Stack(5000, true)), 10.0);
  EXPECT_LT(SecondsToLoad(Stack(5000, false)), 10.0);
}

TEST(LargeScene, LoopsAreStillFoundAndNamed) {
  Json scene = Stack(300, false);
  scene["furniture"][0]["placement"] = "on:item_299";  // the bottom on the top: one 300-item loop
  scene["furniture"][0]["location"][1] = 0.5;
  try {
    (void)f2s::SceneFromJson(scene, "loop.json");
    FAIL() << "a placement loop loaded";
  } catch (const f2s::InputError& e) {
    EXPECT_EQ(e.pointer(), "/furniture/0/placement");
    EXPECT_EQ(e.detail().rfind("placement cycle: item_0 on item_299 on item_298", 0), 0u) << e.detail().substr(0, 200);
    const std::string tail = " on item_1 on item_0";
    EXPECT_EQ(e.detail().substr(e.detail().size() - tail.size()), tail) << e.detail().substr(0, 200);
  }
  // Items leading into a loop (not on it) are not named: the first item of the loop is.
  scene = Stack(10, false);
  scene["furniture"][5]["placement"] = "on:item_7";  // item_6 on 5, 7 on 6, 5 on 7; 8, 9 above
  try {
    (void)f2s::SceneFromJson(scene, "loop.json");
    FAIL() << "a placement loop loaded";
  } catch (const f2s::InputError& e) {
    EXPECT_EQ(e.pointer(), "/furniture/5/placement");
    EXPECT_EQ(e.detail(), "placement cycle: item_5 on item_7 on item_6 on item_5");
  }
}

TEST(LargeScene, FiveThousandFreeItemsLoad) {
  Json scene = RectRoom(80, 80);
  for (int k = 0; k < 5000; ++k)
    scene["furniture"].push_back(Box("box_" + std::to_string(k), -39.5 + 1.0 * (k % 79), -39.5 + 1.0 * (k / 79), 0.5, 0.5, 0.5));
  EXPECT_LT(SecondsToLoad(scene), 10.0);
}

}  // namespace
}  // namespace f2s_hardening
