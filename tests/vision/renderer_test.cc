#include "vision/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "world/generator.h"
#include "world/random.h"

namespace els {
namespace {

Renderer& TheRenderer() {
  static std::unique_ptr<Renderer> renderer = [] {
    StatusOr<std::unique_ptr<Renderer>> r = CreateRenderer();
    EXPECT_TRUE(r.ok()) << r.status().message();
    return r.ok() ? std::move(r).value() : nullptr;
  }();
  return *renderer;
}

// Distance along the ray o + t d to the box, or infinity (slab method).
double HitBox(const Box& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(box.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d ol = R.transpose() * (o - box.center), dl = R.transpose() * d;
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double a = (-box.half_extents[k] - ol[k]) / dl[k], b = (box.half_extents[k] - ol[k]) / dl[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

TEST(RendererTest, IsLlvmpipe) { EXPECT_NE(TheRenderer().name().find("llvmpipe"), std::string::npos); }

TEST(RendererTest, DepthAndMaskMatchRayCastingOfTheBoxes) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -1.2, 0.5, 0.4));
  scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kSmall, Material::kMetal, 1.0, -0.8, 1.1));
  scene.Add(MakeObject(Shape::kCube, Color::kGreen, SizeClass::kLarge, Material::kMetal, 0.6, 2.0, -0.3));
  for (const View view : {View{0, 30}, View{135, 12}, View{250, 60}}) {
    const Camera camera = CameraForView(view, Eigen::Vector3d(0, 0.5, 0), 9, 160, 120);
    Frame frame;
    ASSERT_TRUE(TheRenderer().Render(scene, camera, frame).ok());
    int agree = 0, checked = 0;
    double worst_depth_error = 0;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const Eigen::Vector3d d_C((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1);
        const Eigen::Vector3d o = camera.X_WC.translation(), d = camera.X_WC.linear() * d_C;
        double best = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();  // ground
        int id = 0;
        for (size_t i = 0; i < scene.size(); ++i) {
          const double t = HitBox(scene.object(i).box, o, d);
          if (t < best) {
            best = t;
            id = static_cast<int>(i) + 1;
          }
        }
        ++checked;
        if (frame.mask.at(u, v) == id) ++agree;
        if (frame.mask.at(u, v) == id && std::isfinite(best) && best < 60)
          worst_depth_error = std::max(worst_depth_error, std::abs(frame.depth.at(u, v) - best));
      }
    }
    // Only pixels on silhouette edges may disagree.
    EXPECT_GT(agree, checked * 0.99) << "view " << view.azimuth_deg;
    EXPECT_LT(worst_depth_error, 0.003) << "view " << view.azimuth_deg;
  }
}

TEST(RendererTest, EveryVisibleObjectIsInTheMask) {
  GeneratorOptions options;
  options.num_objects = 6;
  StatusOr<Scene> scene = GenerateScene(options, 11);
  ASSERT_TRUE(scene.ok());
  const Camera camera = CameraForView({0, 60}, Eigen::Vector3d::Zero(), 14, 256, 256);
  Frame frame;
  ASSERT_TRUE(TheRenderer().Render(*scene, camera, frame).ok());
  std::set<int> ids(frame.mask.pixels.begin(), frame.mask.pixels.end());
  EXPECT_EQ(ids, (std::set<int>{0, 1, 2, 3, 4, 5, 6}));
  // Each object's mask pixels carry its colour family: the object's hue.
  for (size_t i = 0; i < scene->size(); ++i) {
    const Eigen::Vector3i rgb = Rgb(scene->object(i).color);
    if (rgb.maxCoeff() - rgb.minCoeff() < 60) continue;  // gray has no hue
    int dominant_matches = 0, count = 0;
    int want_channel;
    rgb.maxCoeff(&want_channel);
    for (int y = 0; y < frame.mask.height; ++y) {
      for (int x = 0; x < frame.mask.width; ++x) {
        if (frame.mask.at(x, y) != static_cast<int>(i) + 1) continue;
        ++count;
        const Eigen::Vector3i p(frame.rgb.at(x, y, 0), frame.rgb.at(x, y, 1), frame.rgb.at(x, y, 2));
        int channel;
        p.maxCoeff(&channel);
        if (p[channel] == p[want_channel]) ++dominant_matches;
      }
    }
    EXPECT_GT(dominant_matches, count * 0.8) << scene->object(i).Description();
  }
}

TEST(RendererTest, MetalShinesAndRubberDoesNot) {
  Scene scene;
  scene.Add(MakeObject(Shape::kSphere, Color::kRed, SizeClass::kLarge, Material::kMetal, -1, 0, 0));
  scene.Add(MakeObject(Shape::kSphere, Color::kRed, SizeClass::kLarge, Material::kRubber, 1, 0, 0));
  const Camera camera = CameraForView({0, 30}, Eigen::Vector3d(0, 0, 0.5), 7, 200, 150);
  Frame frame;
  ASSERT_TRUE(TheRenderer().Render(scene, camera, frame).ok());
  int highlights[3] = {0, 0, 0};
  for (int y = 0; y < frame.mask.height; ++y)
    for (int x = 0; x < frame.mask.width; ++x)
      if (std::min({frame.rgb.at(x, y, 0), frame.rgb.at(x, y, 1), frame.rgb.at(x, y, 2)}) > 220)
        ++highlights[frame.mask.at(x, y)];
  EXPECT_GT(highlights[1], 5) << "metal sphere shows a white highlight";
  EXPECT_EQ(highlights[2], 0) << "rubber sphere is matte";
}

TEST(RendererTest, SameInputSamePixels) {
  GeneratorOptions options;
  StatusOr<Scene> scene = GenerateScene(options, 5);
  ASSERT_TRUE(scene.ok());
  const Camera camera = CameraForView({40, 20}, Eigen::Vector3d::Zero(), 12, 128, 96);
  Frame a, b;
  ASSERT_TRUE(TheRenderer().Render(*scene, camera, a).ok());
  ASSERT_TRUE(TheRenderer().Render(Scene(), camera, b).ok());  // something else in between
  ASSERT_TRUE(TheRenderer().Render(*scene, camera, b).ok());
  EXPECT_EQ(a.rgb.pixels, b.rgb.pixels);
  EXPECT_EQ(a.depth.pixels, b.depth.pixels);
  EXPECT_EQ(a.mask.pixels, b.mask.pixels);
}

TEST(RendererTest, AStyleChangesColoursButNotWhereThingsAre) {
  Scene scene;
  scene.Add(MakeObject(Shape::kSphere, Color::kCyan, SizeClass::kLarge, Material::kRubber, -1.5, 0, 0));
  scene.Add(MakeObject(Shape::kCylinder, Color::kYellow, SizeClass::kSmall, Material::kMetal, 1, 1, 0.3));
  const Camera camera = CameraForView({120, 30}, Eigen::Vector3d::Zero(), 9, 128, 96);
  Frame plain, styled, again;
  ASSERT_TRUE(TheRenderer().Render(scene, camera, plain).ok());
  Rng rng(3);
  TheRenderer().SetStyle(RandomRenderStyle(rng));
  ASSERT_TRUE(TheRenderer().Render(scene, camera, styled).ok());
  TheRenderer().SetStyle(RenderStyle{});
  ASSERT_TRUE(TheRenderer().Render(scene, camera, again).ok());
  EXPECT_NE(plain.rgb.pixels, styled.rgb.pixels);
  EXPECT_EQ(plain.depth.pixels, styled.depth.pixels);
  EXPECT_EQ(plain.mask.pixels, styled.mask.pixels);
  EXPECT_EQ(plain.rgb.pixels, again.rgb.pixels);
}

TEST(RendererTest, AnObjectCastsASoftShadowAwayFromTheKeyLight) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 0, 0));
  const double side = 2 * scene.object(0).box.half_extents.x();
  const Camera camera = CameraForView({0, 60}, Eigen::Vector3d::Zero(), 9, 160, 120);
  RenderStyle style;
  style.key = Eigen::Vector3f(1, 0, 1);  // 45 degrees above +x: the shadow falls towards -x, as long as the cube is tall
  style.shadow = 0.8f;
  style.shadow_blur = 0.1f;
  Frame lit, shadowed;
  TheRenderer().SetStyle(RenderStyle{.key = style.key});
  ASSERT_TRUE(TheRenderer().Render(scene, camera, lit).ok());
  TheRenderer().SetStyle(style);
  ASSERT_TRUE(TheRenderer().Render(scene, camera, shadowed).ok());
  TheRenderer().SetStyle(RenderStyle{});
  EXPECT_EQ(lit.depth.pixels, shadowed.depth.pixels);
  EXPECT_EQ(lit.mask.pixels, shadowed.mask.pixels);
  auto level = [&camera](const Frame& frame, double x) {
    const Eigen::Vector3d p = camera.Project(Eigen::Vector3d(x, 0, 0));
    const int u = static_cast<int>(p.x()), v = static_cast<int>(p.y());
    return frame.rgb.at(u, v, 0) + frame.rgb.at(u, v, 1) + frame.rgb.at(u, v, 2);
  };
  const double behind = -side / 2 - side / 2, beside = side / 2 + 0.3;  // half way along the shadow; the lit side
  EXPECT_LT(level(shadowed, behind), 0.8 * level(lit, behind));
  EXPECT_NEAR(level(shadowed, beside), level(lit, beside), 3);
  // Soft: between the full shadow and full light at its far end.
  const double edge = -side / 2 - side;
  EXPECT_GT(level(shadowed, edge), level(shadowed, behind) + 3);
  EXPECT_LT(level(shadowed, edge), level(lit, edge) - 3);
}

TEST(RendererTest, ABevelRoundsACubesCornersAndKeepsItsFaces) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 0, 0));
  const Camera camera = CameraForView({30, 35}, Eigen::Vector3d(0, 0, 0.7), 6, 160, 120);
  Frame sharp, round;
  ASSERT_TRUE(TheRenderer().Render(scene, camera, sharp).ok());
  RenderStyle style;
  style.cube_bevel = kMaxCubeBevel;
  TheRenderer().SetStyle(style);
  ASSERT_TRUE(TheRenderer().Render(scene, camera, round).ok());
  TheRenderer().SetStyle(RenderStyle{});
  int sharp_pixels = 0, round_pixels = 0, same_depth = 0, both = 0;
  for (size_t i = 0; i < sharp.mask.pixels.size(); ++i) {
    sharp_pixels += sharp.mask.pixels[i] == 1;
    round_pixels += round.mask.pixels[i] == 1;
    if (sharp.mask.pixels[i] == 1 && round.mask.pixels[i] == 1) {
      ++both;
      same_depth += std::abs(sharp.depth.pixels[i] - round.depth.pixels[i]) < 1e-3;
    }
  }
  EXPECT_LT(round_pixels, sharp_pixels * 0.98) << "the corners are cut";
  EXPECT_GT(round_pixels, sharp_pixels * 0.85);
  EXPECT_GT(same_depth, both / 3) << "the flat middle of each face stays where it was";
}

// CLEVR's colours are linear reflectances in its Blender scenes, and its
// images sRGB: brown (129, 74, 25) comes out with the hue of its encoding,
// about 34 degrees, not the 28 degrees of the raw triple.
TEST(RendererTest, ShadesClevrColoursLinearlyAndWritesSrgb) {
  Scene scene;
  scene.Add(MakeObject(Shape::kSphere, Color::kBrown, SizeClass::kLarge, Material::kRubber, 0, 0, 0));
  const Camera camera = CameraForView({0, 30}, Eigen::Vector3d(0, 0, 0.7), 6, 160, 120);
  Frame frame;
  ASSERT_TRUE(TheRenderer().Render(scene, camera, frame).ok());
  double r = 0, g = 0, b = 0;
  int n = 0;
  for (int y = 0; y < frame.mask.height; ++y)
    for (int x = 0; x < frame.mask.width; ++x)
      if (frame.mask.at(x, y) == 1) r += frame.rgb.at(x, y, 0), g += frame.rgb.at(x, y, 1), b += frame.rgb.at(x, y, 2), ++n;
  ASSERT_GT(n, 1000);
  const double hue = 60 * (g - b) / (r - b);  // red is the largest, blue the smallest
  EXPECT_NEAR(hue, 34.4, 3.0);
  EXPECT_LT((r - b) / r, 0.65) << "the encoding lowers saturation from the raw 0.81";
}

TEST(RendererTest, RejectsBadSizes) {
  Camera camera = CameraForView({0, 30}, Eigen::Vector3d::Zero(), 10, 0, 0);
  Frame frame;
  const Status s = TheRenderer().Render(Scene(), camera, frame);
  EXPECT_EQ(s.message(), "image size must be from 1x1 to 4096x4096, got 0x0");
}

TEST(RendererTest, PropsAreDrawnWithDepthAndLeftOutOfTheMask) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 2, 0, 0));
  const Camera camera = CameraForView(View{0, 30}, Eigen::Vector3d::Zero(), 9, 160, 120);
  // A tall orange cylinder at the origin, 0.5 wide, 2 high.
  Prop pillar;
  pillar.shape = Shape::kCylinder;
  pillar.model = Eigen::Translation3d(0, 0, 1) * Eigen::Scaling(Eigen::Vector3d(0.25, 0.25, 1));
  pillar.color = Eigen::Vector3f(1, 0.3f, 0);
  const std::vector<Prop> props = {pillar};
  Frame plain, staged, bare;
  ASSERT_TRUE(TheRenderer().Render(scene, camera, plain).ok());
  ASSERT_TRUE(TheRenderer().Render(scene, Stage{props, true}, camera, staged).ok());
  ASSERT_TRUE(TheRenderer().Render(scene, Stage{{}, false}, camera, bare).ok());
  // The pillar's middle: nearer than the ground behind it, orange, mask 0.
  const Eigen::Vector3d mid_C = camera.X_WC.inverse() * Eigen::Vector3d(0, 0, 1);
  const int u = static_cast<int>(camera.fx * mid_C.x() / mid_C.z() + camera.cx);
  const int v = static_cast<int>(camera.fy * mid_C.y() / mid_C.z() + camera.cy);
  EXPECT_NEAR(staged.depth.at(u, v), mid_C.z() - 0.25, 0.05);
  EXPECT_GT(plain.depth.at(u, v), staged.depth.at(u, v) + 1);
  EXPECT_GT(staged.rgb.at(u, v, 0), 2 * staged.rgb.at(u, v, 2));
  EXPECT_EQ(staged.mask.at(u, v), 0);
  // The cube is in all three; without the ground the sky is behind it.
  const Eigen::Vector3d cube_C = camera.X_WC.inverse() * scene.object(0).box.center;
  const int cu = static_cast<int>(camera.fx * cube_C.x() / cube_C.z() + camera.cx);
  const int cv = static_cast<int>(camera.fy * cube_C.y() / cube_C.z() + camera.cy);
  for (const Frame* f : {&plain, &staged, &bare}) EXPECT_EQ(f->mask.at(cu, cv), 1);
  EXPECT_EQ(bare.depth.at(u, v), 0);
  EXPECT_GT(plain.depth.at(u, v), 0);
}

}  // namespace
}  // namespace els
