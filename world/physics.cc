#include "world/physics.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace els {
namespace {

constexpr double kDensityRubber = 1100;  // kg/m^3
constexpr double kDensityMetal = 7800;
constexpr int kBowlWalls = 16;

double ShapeVolume(const Object& o) {
  const Eigen::Vector3d& h = o.box.half_extents;
  switch (o.shape) {
    case Shape::kCube: return 8 * h.prod();
    case Shape::kSphere: return 4.0 / 3.0 * std::numbers::pi * h.prod();
    case Shape::kCylinder: return 2 * std::numbers::pi * h.prod();
    case Shape::kBowl: return 0.3 * 2 * std::numbers::pi * h.prod();  // a thin shell
  }
  return 8 * h.prod();
}

// Owns every Bullet object of one simulation.
class World {
 public:
  World()
      : dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, -9.81));
    ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    AddBody(ground_shape_.get(), 0, btTransform::getIdentity(), 0.8);
  }

  ~World() {
    for (int i = world_.getNumCollisionObjects() - 1; i >= 0; --i) {
      btCollisionObject* obj = world_.getCollisionObjectArray()[i];
      world_.removeCollisionObject(obj);
    }
  }

  btRigidBody* AddObject(const Object& o) {
    const Eigen::Vector3d& h = o.box.half_extents;
    btCollisionShape* shape = nullptr;
    switch (o.shape) {
      case Shape::kCube:
        shape = Keep(std::make_unique<btBoxShape>(btVector3(h.x(), h.y(), h.z())));
        break;
      case Shape::kSphere:
        shape = Keep(std::make_unique<btSphereShape>(h.x()));
        break;
      case Shape::kCylinder:
        shape = Keep(std::make_unique<btCylinderShapeZ>(btVector3(h.x(), h.y(), h.z())));
        break;
      case Shape::kBowl:
        shape = Bowl(h);
        break;
    }
    const double density = o.material == Material::kMetal ? kDensityMetal : kDensityRubber;
    const double mass = density * ShapeVolume(o);
    btTransform pose(btQuaternion(btVector3(0, 0, 1), o.box.yaw_rad),
                     btVector3(o.box.center.x(), o.box.center.y(), o.box.center.z()));
    return AddBody(shape, mass, pose, o.material == Material::kMetal ? 0.4 : 0.9);
  }

  btDiscreteDynamicsWorld& world() { return world_; }

 private:
  btCollisionShape* Keep(std::unique_ptr<btCollisionShape> shape) {
    shapes_.push_back(std::move(shape));
    return shapes_.back().get();
  }

  // A base disc and a ring of thin walls: Bullet's primitives are convex.
  btCollisionShape* Bowl(const Eigen::Vector3d& h) {
    auto compound = std::make_unique<btCompoundShape>();
    const double wall = kBowlWall * h.x();
    btCollisionShape* base = Keep(std::make_unique<btCylinderShapeZ>(btVector3(h.x() * 0.6, h.y() * 0.6, wall / 2)));
    compound->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -h.z() + wall / 2)), base);
    const double chord = 2 * h.x() * std::sin(std::numbers::pi / kBowlWalls);
    btCollisionShape* panel = Keep(std::make_unique<btBoxShape>(btVector3(wall / 2, chord / 2, h.z())));
    for (int k = 0; k < kBowlWalls; ++k) {
      const double a = 2 * std::numbers::pi * k / kBowlWalls;
      const double r = h.x() - wall / 2;
      compound->addChildShape(btTransform(btQuaternion(btVector3(0, 0, 1), a),
                                          btVector3(r * std::cos(a), r * std::sin(a), 0)),
                              panel);
    }
    return Keep(std::move(compound));
  }

  btRigidBody* AddBody(btCollisionShape* shape, double mass, const btTransform& pose,
                       double friction) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    states_.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, states_.back().get(), shape, inertia);
    info.m_friction = friction;
    info.m_rollingFriction = 0.01;
    info.m_restitution = 0.1;
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    world_.addRigidBody(bodies_.back().get());
    return bodies_.back().get();
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btDefaultMotionState>> states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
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
