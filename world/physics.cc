#include "world/physics.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "world/bullet_objects.h"

namespace els {
namespace {

// Owns every Bullet object of one simulation.
class World {
 public:
  World() : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_), bodies_(&world_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    bodies_.AddStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity(), 0.8);
  }

  btRigidBody* AddObject(const Object& o) { return bodies_.AddObject(o); }
  btDiscreteDynamicsWorld& world() { return world_; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  BulletBodies bodies_;
};

}  // namespace

StatusOr<SettleResult> Settle(const Scene& scene, const SettleOptions& options) {
  if (!(options.seconds > 0 && options.seconds <= 60))
    return InvalidArgument("simulated time must be in (0, 60] s, got " + std::to_string(options.seconds));
  World world;
  std::vector<btRigidBody*> bodies;
  for (const Object& o : scene.objects()) bodies.push_back(world.AddObject(o));
  const int steps = static_cast<int>(std::lround(options.seconds / options.step_s));
  for (int i = 0; i < steps; ++i) {
    if (options.interrupted && options.interrupted()) return Interrupted();
    world.world().stepSimulation(options.step_s, 0, options.step_s);
  }
  SettleResult result;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Object& o = scene.object(i);
    const btTransform& pose = bodies[i]->getCenterOfMassTransform();
    const btVector3 p = pose.getOrigin();
    const btVector3 up = pose.getBasis().getColumn(2);
    const btVector3 x_axis = pose.getBasis().getColumn(0);
    SettledObject s;
    s.box = o.box;
    s.box.center = {p.x(), p.y(), p.z()};
    s.box.yaw_rad = std::atan2(x_axis.y(), x_axis.x());
    s.displacement_m = (s.box.center - o.box.center).norm();
    s.tilt_rad = std::acos(std::clamp<double>(up.z(), -1.0, 1.0));
    s.tipped = o.shape != Shape::kSphere && s.tilt_rad > 10 * std::numbers::pi / 180;
    if (o.shape == Shape::kSphere) s.box.yaw_rad = o.box.yaw_rad;  // a sphere's spin is invisible
    result.max_speed_m_s = std::max<double>(result.max_speed_m_s, bodies[i]->getLinearVelocity().length());
    result.objects.push_back(s);
  }
  return result;
}

}  // namespace els
