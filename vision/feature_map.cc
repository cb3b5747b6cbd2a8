#include "vision/feature_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

namespace els {

FeatureMap::FeatureMap(const MapGrid& grid)
    : grid_(grid),
      surface_(static_cast<size_t>(grid.nx) * grid.ny * grid.nz, 0),
      free_(surface_.size(), 0),
      inside_(surface_.size(), 0),
      rgb_sum_(3 * surface_.size(), 0.0f) {}

void FeatureMap::Clear() {
  views_ = 0;
  measured_views_ = 0;
  shaped_views_ = 0;
  learned_ = false;
  solids_.clear();
  std::fill(surface_.begin(), surface_.end(), 0);
  std::fill(free_.begin(), free_.end(), 0);
  std::fill(inside_.begin(), inside_.end(), 0);
  std::fill(rgb_sum_.begin(), rgb_sum_.end(), 0.0f);
}

namespace {

// Whether `box` holds p, given p less the box's centre and the turn to its axes.
bool Holds(const Box& box, const Eigen::Rotation2Dd& to_box, const Eigen::Vector3d& p) {
  const Eigen::Vector2d q = to_box * p.head<2>();
  return std::abs(q.x()) <= box.half_extents.x() && std::abs(q.y()) <= box.half_extents.y() &&
         std::abs(p.z()) <= box.half_extents.z();
}

}  // namespace

void FeatureMap::ForEachVoxelIn(const Box& box, const std::function<void(size_t)>& f) const {
  const Eigen::Rotation2Dd to_box(-box.yaw_rad);
  const double reach = box.half_extents.head<2>().norm();
  auto cell = [&](double v, double lo, int n) { return std::clamp(static_cast<int>(std::floor((v - lo) / grid_.voxel_m)), 0, n - 1); };
  const Eigen::Vector3d& c = box.center;
  for (int z = cell(c.z() - box.half_extents.z(), grid_.min_corner.z(), grid_.nz);
       z <= cell(c.z() + box.half_extents.z(), grid_.min_corner.z(), grid_.nz); ++z)
    for (int y = cell(c.y() - reach, grid_.min_corner.y(), grid_.ny); y <= cell(c.y() + reach, grid_.min_corner.y(), grid_.ny); ++y)
      for (int x = cell(c.x() - reach, grid_.min_corner.x(), grid_.nx); x <= cell(c.x() + reach, grid_.min_corner.x(), grid_.nx);
           ++x) {
        if (Holds(box, to_box, Center(x, y, z) - c)) f(Index(x, y, z));
      }
}

void FeatureMap::Forget(const Box& box) {
  const Eigen::Rotation2Dd to_box(-box.yaw_rad);
  std::erase_if(solids_, [&](const Solid& s) { return Holds(box, to_box, s.box.center - box.center); });
  ForEachVoxelIn(box, [this](size_t i) {
    surface_[i] = free_[i] = inside_[i] = 0;
    for (int k = 0; k < 3; ++k) rgb_sum_[3 * i + k] = 0;
  });
}

void FeatureMap::Paint(size_t i, int surface, int free, const Eigen::Vector3f& colour, int inside) {
  surface_[i] = static_cast<uint16_t>(std::clamp(surface, 0, 65535));
  free_[i] = static_cast<uint16_t>(std::clamp(free, 0, 65535));
  inside_[i] = static_cast<uint16_t>(std::clamp(inside, 0, 65535));
  for (int k = 0; k < 3; ++k) rgb_sum_[3 * i + k] = surface_[i] * colour[k];
}

Eigen::Vector3d FeatureMap::Center(int x, int y, int z) const {
  return grid_.min_corner + grid_.voxel_m * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
}

Eigen::Vector3f FeatureMap::color(size_t i) const {
  if (surface_[i] == 0) return Eigen::Vector3f::Zero();
  return Eigen::Vector3f(rgb_sum_[3 * i], rgb_sum_[3 * i + 1], rgb_sum_[3 * i + 2]) / surface_[i];
}

bool Solid::Holds(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = p - box.center;
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Eigen::Vector3d l = Eigen::Vector3d(c * q.x() + s * q.y(), -s * q.x() + c * q.y(), q.z()).cwiseQuotient(box.half_extents);
  switch (shape) {
    case Shape::kCube: return l.cwiseAbs().maxCoeff() <= 1;
    case Shape::kSphere: return l.squaredNorm() <= 1;
    case Shape::kCylinder: return l.head<2>().squaredNorm() <= 1 && std::abs(l.z()) <= 1;
    case Shape::kBowl: {  // its wall: between the two hemispheres below the rim (l.z = 1)
      const double d = Eigen::Vector3d(l.x(), l.y(), (l.z() - 1) / 2).norm();
      return l.z() <= 1 && d <= 1 && d >= 1 - kBowlWall;
    }
  }
  return false;
}

Status FeatureMap::Fuse(const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, const ImageMask* guessed,
                        const std::vector<Solid>* solids) {
  if (rgb.channels != 3) return InvalidArgument("the colour image must have 3 channels");
  if (depth.channels != 1) return InvalidArgument("the depth image must have 1 channel");
  if (rgb.width != depth.width || rgb.height != depth.height)
    return InvalidArgument("the colour image is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                           " but the depth image is " + std::to_string(depth.width) + "x" +
                           std::to_string(depth.height));
  if (rgb.width != camera.width || rgb.height != camera.height)
    return InvalidArgument("the images are " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                           " but the camera is " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  for (float d : depth.pixels)
    if (!(d >= 0 && std::isfinite(d))) return InvalidArgument("the depth image has a negative or non-finite value");
  if (guessed != nullptr && (guessed->width != depth.width || guessed->height != depth.height))
    return InvalidArgument("the mask of guessed depths is not the depth image's size");
  if (views_ >= std::numeric_limits<uint16_t>::max() / kMeasured)  // each could count kMeasured in one voxel
    return FailedPrecondition("the map holds as many views as it can");
  // Camera coordinates of voxel (x, y, z): base + x*dx + y*dy + z*dz.
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  const Eigen::Matrix3d R = X_CW.linear();
  const Eigen::Vector3d base = X_CW * Center(0, 0, 0);
  const Eigen::Vector3d dx = R.col(0) * grid_.voxel_m, dy = R.col(1) * grid_.voxel_m, dz = R.col(2) * grid_.voxel_m;
  const double margin = grid_.margin_m;
  const int w = camera.width, h = camera.height;
  // How far behind a depth its surface reaches.
  auto band = [&](bool guess) { return guess ? grid_.guessed_reach_m : margin; };
  // The pixel of a point in camera coordinates, or -1 if it falls outside the image.
  auto pixel_of = [&](const Eigen::Vector3d& p) -> long {
    if (p.z() <= 0) return -1;
    const double inv = 1.0 / p.z();
    const int u = static_cast<int>(std::floor(camera.fx * p.x() * inv + camera.cx));
    const int v = static_cast<int>(std::floor(camera.fy * p.y() * inv + camera.cy));
    return u < 0 || v < 0 || u >= w || v >= h ? -1 : static_cast<long>(v) * w + u;
  };
  // Each solid's voxels, x0 y0 z0 x1 y1 z1 (inclusive), to cull by.
  std::vector<std::array<int, 6>> bounds;
  for (size_t k = 0; solids != nullptr && k < solids->size(); ++k) {
    const Solid& solid = (*solids)[k];
    Eigen::Vector3d lo = solid.box.center, hi = lo;
    for (const Eigen::Vector3d& c : solid.box.Corners()) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
    const Eigen::Array3i a = ((lo - grid_.min_corner) / grid_.voxel_m).array().floor().cast<int>().max(0);
    const Eigen::Array3i b = ((hi - grid_.min_corner) / grid_.voxel_m).array().floor().cast<int>().min(
        Eigen::Array3i(grid_.nx - 1, grid_.ny - 1, grid_.nz - 1));
    bounds.push_back({a.x(), a.y(), a.z(), b.x(), b.y(), b.z()});
  }
  // The first solid that holds voxel (x, y, z), or -1.
  auto holder = [&](int x, int y, int z) {
    for (size_t k = 0; k < bounds.size(); ++k) {
      const std::array<int, 6>& b = bounds[k];
      if (x >= b[0] && y >= b[1] && z >= b[2] && x <= b[3] && y <= b[4] && z <= b[5] &&
          (*solids)[k].Holds(Center(x, y, z)))
        return static_cast<int>(k);
    }
    return -1;
  };
  for (int z = 0; z < grid_.nz; ++z) {
    for (int y = 0; y < grid_.ny; ++y) {
      Eigen::Vector3d p = base + y * dy + z * dz;
      size_t i = Index(0, y, z);
      for (int x = 0; x < grid_.nx; ++x, p += dx, ++i) {
        const long at = pixel_of(p);
        if (at < 0) continue;
        const size_t pixel = static_cast<size_t>(at);
        const double measured = depth.pixels[pixel];
        if (measured <= 0) continue;
        const double sdf = measured - p.z();
        const bool guess = guessed != nullptr && guessed->pixels[pixel] != 0;
        const int weight = guess ? 1 : kMeasured;
        if (sdf > margin) {
          free_[i] = static_cast<uint16_t>(free_[i] + weight);
        } else if (sdf >= -band(guess)) {
          surface_[i] = static_cast<uint16_t>(surface_[i] + weight);
          for (int c = 0; c < 3; ++c) rgb_sum_[3 * i + c] += weight * (rgb.pixels[3 * pixel + c] / 255.0f);
        }
      }
    }
  }
  for (size_t k = 0; k < bounds.size(); ++k) {
    const std::array<int, 6>& b = bounds[k];
    for (int z = b[2]; z <= b[5]; ++z)
      for (int y = b[1]; y <= b[4]; ++y)
        for (int x = b[0]; x <= b[3]; ++x) {
          if (holder(x, y, z) != static_cast<int>(k)) continue;
          // What the view did not see of a solid (outside the image, where
          // it has no depth, behind its surface band) is the solid's inside.
          const Eigen::Vector3d p = base + x * dx + y * dy + z * dz;
          const long at = pixel_of(p);
          const size_t pixel = static_cast<size_t>(at);
          const bool seen = at >= 0 && depth.pixels[pixel] > 0 &&
                            depth.pixels[pixel] - p.z() >= -band(guessed != nullptr && guessed->pixels[pixel] != 0);
          if (!seen) inside_[Index(x, y, z)] = static_cast<uint16_t>(inside_[Index(x, y, z)] + 1);
        }
  }
  if (solids != nullptr) {
    const Eigen::Vector2d lo = grid_.min_corner.head<2>(), hi = lo + grid_.voxel_m * Eigen::Vector2d(grid_.nx, grid_.ny);
    std::copy_if(solids->begin(), solids->end(), std::back_inserter(solids_), [&](const Solid& s) {
      const Eigen::Vector2d c = s.box.center.head<2>();
      return (c.array() >= lo.array()).all() && (c.array() < hi.array()).all();
    });
    ++shaped_views_;
  }
  ++views_;
  learned_ = false;
  measured_views_ += guessed == nullptr;
  return Status::Ok();
}

FeatureMap::Counts FeatureMap::Count() const {
  Counts counts;
  for (size_t i = 0; i < size(); ++i) {
    if (occupied(i)) {
      ++counts.occupied;
    } else if (free_[i] > 0) {
      ++counts.free;
    } else {
      ++counts.unknown;
    }
  }
  return counts;
}

std::string FeatureMap::ToPly() const {
  std::string body;
  size_t n = 0;
  char line[96];
  for (int z = 0; z < grid_.nz; ++z)
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x) {
        const size_t i = Index(x, y, z);
        if (!occupied(i)) continue;
        const Eigen::Vector3d p = Center(x, y, z);
        const Eigen::Vector3f c = color(i) * 255.0f;
        std::snprintf(line, sizeof line, "%.4f %.4f %.4f %d %d %d\n", p.x(), p.y(), p.z(), static_cast<int>(c.x() + 0.5f),
                      static_cast<int>(c.y() + 0.5f), static_cast<int>(c.z() + 0.5f));
        body += line;
        ++n;
      }
  return "ply\nformat ascii 1.0\ncomment els feature map: occupied voxel centres, metres, world frame\nelement vertex " +
         std::to_string(n) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nend_header\n" + body;
}

ImageRgb8 RenderMap(const FeatureMap& map, const Camera& camera) {
  ImageRgb8 image(camera.width, camera.height, 3, 96);
  std::vector<float> zbuffer(static_cast<size_t>(camera.width) * camera.height, std::numeric_limits<float>::infinity());
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  const MapGrid& g = map.grid();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const size_t i = map.Index(x, y, z);
        if (!map.occupied(i)) continue;
        const Eigen::Vector3d p = X_CW * map.Center(x, y, z);
        if (p.z() <= 0.1) continue;
        const double u = camera.fx * p.x() / p.z() + camera.cx, v = camera.fy * p.y() / p.z() + camera.cy;
        const int half = std::max(1, static_cast<int>(std::ceil(0.5 * g.voxel_m * camera.fx / p.z())));
        // Lit from above: upper voxels a little brighter.
        const Eigen::Vector3f c = map.color(i) * (0.8f + 0.2f * static_cast<float>(z) / g.nz) * 255.0f;
        for (int b = static_cast<int>(v) - half; b <= static_cast<int>(v) + half; ++b)
          for (int a = static_cast<int>(u) - half; a <= static_cast<int>(u) + half; ++a) {
            if (a < 0 || b < 0 || a >= camera.width || b >= camera.height) continue;
            float& depth = zbuffer[static_cast<size_t>(b) * camera.width + a];
            if (p.z() >= depth) continue;
            depth = static_cast<float>(p.z());
            for (int k = 0; k < 3; ++k) image.at(a, b, k) = static_cast<uint8_t>(std::clamp(c[k], 0.0f, 255.0f));
          }
      }
  return image;
}

}  // namespace els
