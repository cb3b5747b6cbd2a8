#include "vision/learned_map.h"

#include <gtest/gtest.h>

#include "vision/proposals.h"

namespace els {
namespace {

// A GRNN grid whose voxels are occupied (1) inside `box` and free (0)
// elsewhere.
std::vector<float> Blocky(const GrnnOptions& o, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<float> occupancy;
  for (int z = 0; z < o.grid_z; ++z)
    for (int y = 0; y < o.grid_xy; ++y)
      for (int x = 0; x < o.grid_xy; ++x) {
        const Eigen::Vector3d c = GrnnVoxelCentre(o, x, y, z);
        occupancy.push_back((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all() ? 1.0f : 0.0f);
      }
  return occupancy;
}

TEST(LearnedMapTest, PaintsTheOccupancyAsOneObjectWhereItIsColouredByTheView) {
  const GrnnOptions o;
  const std::vector<float> occupancy = Blocky(o, {0.5, -0.5, 0}, {1.5, 0.5, 0.7});
  const Camera camera = CameraForView(View{0, 40}, Eigen::Vector3d::Zero(), 12, 64, 48);
  GrnnView view{ImageRgb8(64, 48, 3), ImageDepth(), camera};
  for (size_t i = 0; i < view.rgb.pixels.size(); i += 3) view.rgb.pixels[i] = 200;  // red everywhere
  FeatureMap map;
  PaintFromGrnn(map, o, occupancy, std::span(&view, 1));
  EXPECT_EQ(map.views(), 1);
  EXPECT_TRUE(map.lifted_only());
  EXPECT_TRUE(map.learned());  // so that grounding reads it with the D_A trained on learned maps
  const FeatureMap::Counts counts = map.Count();
  EXPECT_GT(counts.occupied, 1000u);
  EXPECT_GT(counts.free, counts.occupied);
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  ASSERT_EQ(proposals.size(), 1u);
  EXPECT_NEAR(proposals[0].box.center.x(), 1.0, 0.2);
  EXPECT_NEAR(proposals[0].box.center.y(), 0.0, 0.2);
  const size_t centre = map.Index(100, 80, 6);  // (1.025, 0.025, 0.325)
  ASSERT_TRUE(map.occupied(centre));
  EXPECT_NEAR(map.color(centre).x(), 200 / 255.0, 1e-5);
  EXPECT_EQ(map.color(centre).y(), 0);
  // Painting again replaces the map; nothing occupied is left of the first.
  PaintFromGrnn(map, o, Blocky(o, {9, 9, 9}, {9, 9, 9}), std::span(&view, 1));
  EXPECT_EQ(map.Count().occupied, 0u);
  map.Clear();
  EXPECT_FALSE(map.learned());
}

TEST(LearnedMapTest, LikelyButUnsureOccupancyIsPaintedInsideNotOccupied) {
  const GrnnOptions o;
  std::vector<float> occupancy = Blocky(o, {0.5, -0.5, 0}, {1.5, 0.5, 0.7});
  for (float& p : occupancy) p = p > 0 ? (kLearnedOccupied + 0.5f) / 2 : 0.1f;
  const Camera camera = CameraForView(View{0, 40}, Eigen::Vector3d::Zero(), 12, 64, 48);
  GrnnView view{ImageRgb8(64, 48, 3), ImageDepth(), camera};
  FeatureMap map;
  PaintFromGrnn(map, o, occupancy, std::span(&view, 1));
  EXPECT_EQ(map.Count().occupied, 0u);
  EXPECT_TRUE(ProposeBoxes(map).empty());
  const size_t centre = map.Index(100, 80, 6);
  EXPECT_GT(map.inside(centre), 0);
  EXPECT_EQ(map.free(centre), 0);
  EXPECT_GT(map.free(map.Index(20, 20, 6)), 0);  // (-2.975, -2.975, 0.325): unlikely, seen
}

TEST(LearnedMapTest, AViewFusedAfterThePaintMakesTheMapNoLongerLearned) {
  const GrnnOptions o;
  const Camera camera = CameraForView(View{0, 40}, Eigen::Vector3d::Zero(), 12, 64, 48);
  GrnnView view{ImageRgb8(64, 48, 3), ImageDepth(), camera};
  FeatureMap map;
  PaintFromGrnn(map, o, Blocky(o, {0.5, -0.5, 0}, {1.5, 0.5, 0.7}), std::span(&view, 1));
  ASSERT_TRUE(map.learned());
  const ImageDepth depth(64, 48, 1, 10.0f);
  ASSERT_TRUE(map.Fuse(view.rgb, depth, camera).ok());
  EXPECT_FALSE(map.learned());
  EXPECT_EQ(map.views(), 2);
}

}  // namespace
}  // namespace els
