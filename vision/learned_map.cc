#include "vision/learned_map.h"

#include <algorithm>
#include <cmath>

namespace els {
namespace {

// Trilinear interpolation of the GRNN's occupancy at world point p (clamped
// to the outermost voxel centres).
float Occupancy(const GrnnOptions& o, std::span<const float> occupancy, const Eigen::Vector3d& p) {
  const Eigen::Vector3d step = (o.hi - o.lo).cwiseQuotient(Eigen::Vector3d(o.grid_xy, o.grid_xy, o.grid_z));
  const Eigen::Vector3d q = (p - o.lo).cwiseQuotient(step) - Eigen::Vector3d::Constant(0.5);
  const int n[3] = {o.grid_xy, o.grid_xy, o.grid_z};
  int lo[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(q[a], 0.0, n[a] - 1.0);
    lo[a] = std::min(static_cast<int>(c), n[a] - 2);
    t[a] = c - lo[a];
  }
  double sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const int x = lo[0] + (corner & 1), y = lo[1] + (corner >> 1 & 1), z = lo[2] + (corner >> 2 & 1);
    const double w = (corner & 1 ? t[0] : 1 - t[0]) * (corner & 2 ? t[1] : 1 - t[1]) * (corner & 4 ? t[2] : 1 - t[2]);
    sum += w * occupancy[(static_cast<size_t>(z) * o.grid_xy + y) * o.grid_xy + x];
  }
  return static_cast<float>(sum);
}

}  // namespace

void PaintFromGrnn(FeatureMap& map, const GrnnOptions& o, std::span<const float> occupancy,
                   std::span<const GrnnView> views) {
  map.Clear();
  const MapGrid& g = map.grid();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const Eigen::Vector3d p = map.Center(x, y, z);
        const Eigen::Vector3d in = (p - o.lo).cwiseQuotient(o.hi - o.lo);
        if ((in.array() < 0).any() || (in.array() > 1).any()) continue;
        const GrnnView* seen_by = nullptr;
        Eigen::Vector3d pixel;
        for (const GrnnView& v : views) {
          pixel = v.camera.Project(p);
          if (pixel.z() > 0 && pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < v.rgb.width && pixel.y() < v.rgb.height) {
            seen_by = &v;
            break;
          }
        }
        if (!seen_by) continue;
        const size_t i = map.Index(x, y, z);
        const float occupied = Occupancy(o, occupancy, p);
        if (occupied <= 0.5f) {
          map.Paint(i, 0, FeatureMap::kMeasured, Eigen::Vector3f::Zero());
          continue;
        }
        if (occupied <= kLearnedOccupied) {
          map.Paint(i, 0, 0, Eigen::Vector3f::Zero(), FeatureMap::kMeasured);
          continue;
        }
        const size_t at = (static_cast<size_t>(pixel.y()) * seen_by->rgb.width + static_cast<size_t>(pixel.x())) * 3;
        const Eigen::Vector3f colour(seen_by->rgb.pixels[at] / 255.0f, seen_by->rgb.pixels[at + 1] / 255.0f,
                                     seen_by->rgb.pixels[at + 2] / 255.0f);
        map.Paint(i, FeatureMap::kMeasured, 0, colour);
      }
  const int n = static_cast<int>(views.size());
  map.PaintedFrom(n, o.depth_input ? n : 0);
}

std::vector<bool> SolidVoxels(const GrnnOptions& o, std::span<const Solid> solids) {
  std::vector<bool> in;
  in.reserve(static_cast<size_t>(o.grid_xy) * o.grid_xy * o.grid_z);
  for (int z = 0; z < o.grid_z; ++z)
    for (int y = 0; y < o.grid_xy; ++y)
      for (int x = 0; x < o.grid_xy; ++x) {
        const Eigen::Vector3d p = GrnnVoxelCentre(o, x, y, z);
        in.push_back(std::any_of(solids.begin(), solids.end(), [&](const Solid& s) { return s.Holds(p); }));
      }
  return in;
}

}  // namespace els
