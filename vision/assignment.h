// The assignment problem: rows to distinct columns at the least total cost
// (the Hungarian method, O(rows^2 cols)). Deterministic.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace els {

/// For each row of `cost` its column, or -1 for the rows left over when
/// there are more rows than columns; the sum of the chosen costs is the
/// least of any such assignment.
std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost);

}  // namespace els
