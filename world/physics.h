// Physics of a scene on the ground plane, simulated with Bullet.
//
// Settle() drops the scene's objects into a rigid-body world (a static
// ground at z = 0; cubes, spheres and cylinders as their primitives, a bowl
// as a base and a ring of walls; rubber and metal with their densities) and
// steps it, then reports where each object came to rest. It is how els tells
// a stable arrangement from one that falls. Deterministic: Bullet is run
// single-threaded with a fixed step. Thread-safe (no shared state).
#pragma once

#include <functional>
#include <vector>

#include "lang/base/status.h"
#include "world/scene.h"

namespace els {

struct SettleOptions {
  double seconds = 2.0;        // simulated time, (0, 60]
  double step_s = 1.0 / 240;   // fixed physics step
  std::function<bool()> interrupted;  // polled every step; may be empty
};

struct SettledObject {
  Box box;                     // the resting box; yaw only (see `tipped`)
  double displacement_m = 0;   // distance the centre moved
  double tilt_rad = 0;         // angle between the object's up axis and +z
  bool tipped = false;         // tilt over 10 degrees (never for spheres)
};

struct SettleResult {
  std::vector<SettledObject> objects;  // in scene order
  double max_speed_m_s = 0;            // fastest object at the end
  bool at_rest() const { return max_speed_m_s < 1e-2; }
};

StatusOr<SettleResult> Settle(const Scene& scene, const SettleOptions& options);

}  // namespace els
