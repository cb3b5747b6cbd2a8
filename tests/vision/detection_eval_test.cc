#include "vision/detection_eval.h"

#include <gtest/gtest.h>

#include "vision/camera.h"
#include "vision/flat_space.h"
#include "world/intersection.h"

namespace els {
namespace {

Box At(double x, double y) { return Box{Eigen::Vector3d(x, y, 0.35), Eigen::Vector3d::Constant(0.35), 0}; }

TEST(DetectionEvalTest, EachTruthBoxIsMatchedOnceByTheBestScoredBoxOnIt) {
  const std::vector<Box> truth{At(0, 0), At(2, 0)};
  // Scores best first: two boxes on the first truth box, one off everything, one on the second.
  const std::vector<Box> boxes{At(0.05, 0), At(0, 0.05), At(5, 5), At(2, 0.05)};
  const std::vector<double> scores{0.9, 0.8, 0.7, 0.6};
  const std::vector<Detection> d = MatchDetections(boxes, scores, truth, Iou3d, 0.5);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_TRUE(d[0].true_positive);
  EXPECT_FALSE(d[1].true_positive);  // its truth box is taken
  EXPECT_FALSE(d[2].true_positive);
  EXPECT_TRUE(d[3].true_positive);
  EXPECT_DOUBLE_EQ(d[1].score, 0.8);
}

TEST(DetectionEvalTest, AveragePrecisionIsTheAreaUnderTheMonotonePrecisionCurve) {
  // Perfect: every detection right, all found.
  EXPECT_DOUBLE_EQ(AveragePrecision({{0.9, true}, {0.8, true}}, 2), 1.0);
  // Half the truth never found: recall stops at 0.5.
  EXPECT_DOUBLE_EQ(AveragePrecision({{0.9, true}}, 2), 0.5);
  // Ranked right, wrong, right over 2 positives: precision 1 up to recall 0.5,
  // then 2/3 up to recall 1 (monotone envelope): 0.5 + 0.5 * 2/3.
  EXPECT_NEAR(AveragePrecision({{0.5, true}, {0.9, true}, {0.7, false}}, 2), 0.5 * 1 + 0.5 * 2.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(AveragePrecision({}, 3), 0.0);
}

TEST(DetectionEvalTest, AnImageRectBoundsTheProjectedBox) {
  const Camera camera = CameraForView({0, 30}, Eigen::Vector3d::Zero(), 10, 320, 240);
  const Box box = At(0, 0);
  const Box rect = ImageRect(box, camera);
  EXPECT_NEAR(rect.center.x(), camera.cx, 1.0);  // straight ahead, in the middle column
  EXPECT_GT(rect.half_extents.x(), 0);
  EXPECT_GT(rect.half_extents.y(), 0);
  EXPECT_DOUBLE_EQ(rect.half_extents.z(), 0);
  EXPECT_DOUBLE_EQ(Iou2d(rect, rect), 1.0);
}

}  // namespace
}  // namespace els
