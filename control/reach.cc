#include "control/reach.h"

#include <cmath>

#include "control/ik.h"
#include "control/tool_control.h"

namespace els {

double ReachMap::AreaM2() const {
  int n = 0;
  for (char r : reached) n += r != 0;
  return n * step * step * scale_m * scale_m;
}

double ReachMap::Covered(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  int in = 0, hit = 0;
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const Eigen::Vector2d p = lo + step * Eigen::Vector2d(ix, iy);
      if ((p.array() < a.array() - 1e-9).any() || (p.array() > b.array() + 1e-9).any()) continue;
      ++in;
      hit += At(ix, iy);
    }
  return in ? static_cast<double>(hit) / in : 0;
}

StatusOr<ReachMap> MeasureReach(const KinematicChain& chain, const ArmSetup& setup, double z, double step,
                                const Eigen::VectorXd& q_seed, const std::function<bool()>& interrupted) {
  if (!(step > 0)) return InvalidArgument("the grid step must be positive");
  ReachMap map;
  map.lo = setup.table_lo;
  map.hi = setup.table_hi;
  map.step = step;
  map.scale_m = setup.scale_m;
  map.nx = static_cast<int>(std::floor((map.hi.x() - map.lo.x()) / step + 1e-9)) + 1;
  map.ny = static_cast<int>(std::floor((map.hi.y() - map.lo.y()) / step + 1e-9)) + 1;
  if (static_cast<long>(map.nx) * map.ny > 20000) return InvalidArgument("the grid step is too fine: over 20000 points");
  map.reached.assign(static_cast<size_t>(map.nx) * map.ny, 0);
  const IkOptions options = ToolIkOptions();
  const Eigen::Isometry3d X_BW = setup.X_WB.inverse();
  for (int iy = 0; iy < map.ny; ++iy) {
    if (interrupted && interrupted()) return Interrupted();
    for (int ix = 0; ix < map.nx; ++ix) {
      const Eigen::Vector2d p = (map.lo + step * Eigen::Vector2d(ix, iy)) * setup.scale_m;
      for (double yaw : {0.0, M_PI / 2}) {
        const Eigen::Vector4d pose(p.x(), p.y(), z * setup.scale_m, yaw);
        if (SolvePoseIk(chain, X_BW * ToolDown(pose), q_seed, options).ok()) {
          map.reached[static_cast<size_t>(iy * map.nx + ix)] = 1;
          break;
        }
      }
    }
  }
  return map;
}

}  // namespace els
