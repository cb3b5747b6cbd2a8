#include "world/bullet_objects.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace els {
namespace {

constexpr double kDensityRubber = 1100;  // kg/m^3
constexpr double kDensityMetal = 7800;
constexpr int kBowlWalls = 16;
constexpr double kMargin = 0.04;  // Bullet's default, at scale 1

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

}  // namespace

BulletBodies::~BulletBodies() {
  for (auto& body : bodies_) world_->removeRigidBody(body.get());
}

btCollisionShape* BulletBodies::Keep(std::unique_ptr<btCollisionShape> shape) {
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

btCollisionShape* BulletBodies::Bowl(const Eigen::Vector3d& h, double margin) {
  auto compound = std::make_unique<btCompoundShape>();
  const double wall = kBowlWall * h.x();
  btCollisionShape* base = Keep(std::make_unique<btCylinderShapeZ>(btVector3(h.x() * 0.6, h.y() * 0.6, wall / 2)));
  base->setMargin(std::min(margin, wall / 4));
  compound->addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -h.z() + wall / 2)), base);
  const double chord = 2 * h.x() * std::sin(std::numbers::pi / kBowlWalls);
  btCollisionShape* panel = Keep(std::make_unique<btBoxShape>(btVector3(wall / 2, chord / 2, h.z())));
  panel->setMargin(std::min(margin, wall / 4));
  for (int k = 0; k < kBowlWalls; ++k) {
    const double a = 2 * std::numbers::pi * k / kBowlWalls;
    const double r = h.x() - wall / 2;
    compound->addChildShape(btTransform(btQuaternion(btVector3(0, 0, 1), a),
                                        btVector3(r * std::cos(a), r * std::sin(a), 0)),
                            panel);
  }
  return Keep(std::move(compound));
}

btRigidBody* BulletBodies::AddObject(const Object& o, double scale, int group, int mask) {
  const Eigen::Vector3d h = o.box.half_extents * scale;
  const double margin = kMargin * scale;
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
      shape = Bowl(h, margin);
      break;
  }
  if (o.shape != Shape::kBowl && o.shape != Shape::kSphere) shape->setMargin(margin);
  const double density = o.material == Material::kMetal ? kDensityMetal : kDensityRubber;
  const double mass = density * ShapeVolume(o) * scale * scale * scale;
  const Eigen::Vector3d c = o.box.center * scale;
  btTransform pose(btQuaternion(btVector3(0, 0, 1), o.box.yaw_rad), btVector3(c.x(), c.y(), c.z()));
  return AddBody(shape, mass, pose, o.material == Material::kMetal ? 0.4 : 0.9, group, mask);
}

btRigidBody* BulletBodies::AddStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                                     double friction, int group, int mask) {
  return AddBody(Keep(std::move(shape)), 0, pose, friction, group, mask);
}

btRigidBody* BulletBodies::AddBody(btCollisionShape* shape, double mass, const btTransform& pose, double friction,
                                   int group, int mask) {
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(mass, inertia);
  states_.push_back(std::make_unique<btDefaultMotionState>(pose));
  btRigidBody::btRigidBodyConstructionInfo info(mass, states_.back().get(), shape, inertia);
  info.m_friction = friction;
  info.m_rollingFriction = 0.01;
  info.m_restitution = 0.1;
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  world_->addRigidBody(bodies_.back().get(), group, mask);
  return bodies_.back().get();
}

}  // namespace els
