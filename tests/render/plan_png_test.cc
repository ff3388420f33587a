// The PNG plan: right size, not blank, the walls and items actually drawn.
#include <gtest/gtest.h>

#include "render/cairo_canvas.h"
#include "render/plan.h"
#include "tests/render/render_test_support.h"

namespace {

using namespace f2s_render_test;

TEST(PlanPng, SizeAndPixels) {
  Case c = MakeCase();
  std::string png = f2s::render::RenderPlanPng(c.scene, c.room, &c.set, "day", 768);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  Image im;
  ASSERT_TRUE(DecodePng(png, &im));
  EXPECT_EQ(im.width, 768);
  f2s::render::PlanOptions options;
  options.width_px = 768;
  f2s::render::PlanView view(f2s::render::PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day", options);
  EXPECT_EQ(im.height, view.height());
  // Ink covers a real share of the image, and the walls are there: dark
  // pixels (#3b3b3b) along the image's middle row.
  size_t ink = InkPixels(im, 0, 0, im.width, im.height);
  EXPECT_GT(ink, size_t(im.width) * im.height / 10);
  int dark = 0;
  for (int x = 0; x < im.width; ++x) {
    uint32_t p = im.At(x, im.height / 3);
    if (R(p) < 80 && G(p) < 80 && B(p) < 80) ++dark;
  }
  EXPECT_GE(dark, 4);  // both side walls cross that row
  // The sofa's colour (#5B7DB1) appears (mixed lighter by the fill).
  size_t blue = 0;
  for (uint32_t p : im.pixels)
    if (B(p) > R(p) + 40 && B(p) > G(p) + 15) ++blue;
  EXPECT_GT(blue, 1000u);
}

TEST(PlanPng, EveryModeStacked) {
  Case c = MakeCase();
  Image one, all;
  ASSERT_TRUE(DecodePng(f2s::render::RenderPlanPng(c.scene, c.room, &c.set, "day", 500), &one));
  ASSERT_TRUE(DecodePng(f2s::render::RenderPlanPng(c.scene, c.room, &c.set, "", 500), &all));
  EXPECT_EQ(all.width, 500);
  EXPECT_GT(all.height, one.height + one.height / 2);
}

TEST(PlanPng, WithoutConstraints) {
  Case c = MakeCase();
  Image im;
  ASSERT_TRUE(DecodePng(f2s::render::RenderPlanPng(c.scene, c.room, nullptr, "", 400), &im));
  EXPECT_EQ(im.width, 400);
  EXPECT_GT(InkPixels(im, 0, 0, im.width, im.height), size_t(im.width) * im.height / 20);
}

TEST(CairoCanvas, StartsWhiteAndDraws) {
  f2s::render::CairoCanvas canvas(50, 40);
  Image blank;
  ASSERT_TRUE(DecodePng(canvas.EncodePng(), &blank));
  EXPECT_EQ(InkPixels(blank, 0, 0, 50, 40), 0u);
  canvas.Rect(10, 10, 20, 10, f2s::render::Paint::Fill(f2s::render::Rgba{1, 0, 0, 1}));
  Image im;
  ASSERT_TRUE(DecodePng(canvas.EncodePng(), &im));
  EXPECT_EQ(im.width, 50);
  EXPECT_EQ(im.height, 40);
  EXPECT_EQ(InkPixels(im, 0, 0, 50, 40), 200u);
  uint32_t p = im.At(15, 15);
  EXPECT_EQ(R(p), 255);
  EXPECT_EQ(G(p), 0);
}

TEST(PlanFile, WrittenByExtension) {
  Case c = MakeCase();
  std::string dir = ::testing::TempDir();
  f2s::render::PlanInput in{&c.scene, &c.room, &c.set, nullptr};
  f2s::render::WritePlanFile(dir + "/plan_test.PNG", in, "day");
  f2s::render::WritePlanFile(dir + "/plan_test.svg", in, "day");
  EXPECT_THROW(f2s::render::WritePlanFile(dir + "/plan_test.pdf", in, "day"), std::invalid_argument);
  // A missing directory: an error, and nothing left behind.
  EXPECT_ANY_THROW(f2s::render::WritePlanFile(dir + "/no/such/dir/plan.svg", in, "day"));
  std::FILE* f = std::fopen((dir + "/plan_test.PNG").c_str(), "rb");
  ASSERT_TRUE(f);
  std::fclose(f);
}

}  // namespace
