// Internal to world/: CLEVR objects as Bullet rigid bodies, shared by
// Settle() and ArmWorld.
//
// Cubes, spheres and cylinders are their primitives; a bowl is a base disc
// and a ring of thin walls (Bullet's primitives are convex). Rubber and metal
// have their densities and frictions. `scale` turns scene units into the
// simulation's metres; collision margins shrink with it.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "world/scene.h"

namespace els {

class BulletBodies {
 public:
  explicit BulletBodies(btDynamicsWorld* world) : world_(world) {}
  ~BulletBodies();
  BulletBodies(const BulletBodies&) = delete;
  BulletBodies& operator=(const BulletBodies&) = delete;

  /// Adds `o` (scene units) as a dynamic body, `scale` metres per unit.
  btRigidBody* AddObject(const Object& o, double scale = 1, int group = 1, int mask = -1);
  /// Adds a static body that takes ownership of `shape`.
  btRigidBody* AddStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, double friction,
                         int group = 1, int mask = -1);

 private:
  btCollisionShape* Keep(std::unique_ptr<btCollisionShape> shape);
  btCollisionShape* Bowl(const Eigen::Vector3d& h, double margin);
  btRigidBody* AddBody(btCollisionShape* shape, double mass, const btTransform& pose, double friction, int group,
                       int mask);

  btDynamicsWorld* world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btDefaultMotionState>> states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

}  // namespace els
