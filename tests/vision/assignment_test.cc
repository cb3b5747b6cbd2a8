#include "vision/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "world/random.h"

namespace els {
namespace {

double Total(const Eigen::MatrixXd& cost, const std::vector<int>& column) {
  double sum = 0;
  for (int i = 0; i < static_cast<int>(column.size()); ++i)
    if (column[i] >= 0) sum += cost(i, column[i]);
  return sum;
}

// The least total over every way to give min(rows, cols) rows distinct columns.
double BruteForce(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<int> slot(std::max(rows, cols));
  std::iota(slot.begin(), slot.end(), 0);
  double best = 1e300;
  do {  // row i takes column slot[i] when both exist
    double sum = 0;
    for (int i = 0; i < rows; ++i)
      if (slot[i] < cols) sum += cost(i, slot[i]);
    best = std::min(best, sum);
  } while (std::next_permutation(slot.begin(), slot.end()));
  return best;
}

TEST(AssignmentTest, BeatsTakingTheCheapestFirst) {
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2, 2, 100;  // greedy: 1 + 100
  EXPECT_EQ(MinCostAssignment(cost), (std::vector<int>{1, 0}));
}

TEST(AssignmentTest, MatchesBruteForceOnRandomRectangles) {
  Rng rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 6;
    Eigen::MatrixXd cost(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) cost(i, j) = rng.Uniform(0, 10);
    const std::vector<int> column = MinCostAssignment(cost);
    ASSERT_EQ(static_cast<int>(column.size()), rows);
    std::vector<int> taken;
    for (int c : column)
      if (c >= 0) taken.push_back(c);
    EXPECT_EQ(static_cast<int>(taken.size()), std::min(rows, cols));
    std::sort(taken.begin(), taken.end());
    EXPECT_EQ(std::adjacent_find(taken.begin(), taken.end()), taken.end()) << "a column taken twice";
    EXPECT_NEAR(Total(cost, column), BruteForce(cost), 1e-9) << rows << "x" << cols;
  }
}

TEST(AssignmentTest, EmptyCostsAssignNothing) {
  EXPECT_TRUE(MinCostAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(MinCostAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace els
