#include "vision/assignment.h"

#include <algorithm>
#include <limits>

namespace els {

std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<int> column(rows, -1);
  if (rows == 0 || cols == 0) return column;
  if (rows > cols) {  // assign the columns to rows instead
    const std::vector<int> row = MinCostAssignment(cost.transpose());
    for (int j = 0; j < cols; ++j) column[row[j]] = j;
    return column;
  }
  // Potentials u (rows) and v (columns), 1-based with column 0 a sentinel;
  // owner[j] is the row holding column j. Each row is added by a shortest
  // augmenting path over the reduced costs.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0), v(cols + 1, 0), slack(cols + 1);
  std::vector<int> owner(cols + 1, 0), previous(cols + 1, 0);
  std::vector<bool> used(cols + 1);
  for (int i = 1; i <= rows; ++i) {
    owner[0] = i;
    int j0 = 0;
    std::fill(slack.begin(), slack.end(), kInf);
    std::fill(used.begin(), used.end(), false);
    do {
      used[j0] = true;
      const int i0 = owner[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const double reduced = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < slack[j]) slack[j] = reduced, previous[j] = j0;
        if (slack[j] < delta) delta = slack[j], j1 = j;
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[j]) {
          u[owner[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (owner[j0] != 0);
    do {
      const int j1 = previous[j0];
      owner[j0] = owner[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= cols; ++j)
    if (owner[j] != 0) column[owner[j] - 1] = j - 1;
  return column;
}

}  // namespace els
