#include "world/arm_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "world/bullet_objects.h"

namespace els {
namespace {

// Collision groups: objects meet everything, the arm meets objects, the
// fingers meet objects and the table.
constexpr int kObjects = 1, kArm = 2, kTable = 4, kFingers = 8;
constexpr double kMotorGain = 0.2;      // Bullet's kp: the share of the error closed per step
constexpr double kFingerFriction = 2.5;  // Bullet multiplies it with the object's
constexpr double kTouching = 0.001;     // m: a contact this close touches
constexpr double kCouplingForce = 1000;  // N the fingers' coupling bears
constexpr double kSqueeze = 0.0003;     // m each finger starts inside what it holds

btVector3 Bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d Eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 Bt(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
Eigen::Matrix3d Eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
btTransform Bt(const Eigen::Isometry3d& X) { return btTransform(Bt(Eigen::Matrix3d(X.linear())), Bt(Eigen::Vector3d(X.translation()))); }
Eigen::Isometry3d Eig(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eig(t.getBasis());
  X.translation() = Eig(t.getOrigin());
  return X;
}

}  // namespace

struct ArmWorld::Impl {
  Impl() : dispatcher(&config), world(&dispatcher, &broadphase, &solver, &config), bodies(&world) {
    world.setGravity(btVector3(0, 0, -9.81));
    world.getSolverInfo().m_numIterations = 50;
  }
  ~Impl() {
    for (auto& m : motors) world.removeMultiBodyConstraint(m.get());
    if (coupling) world.removeMultiBodyConstraint(coupling.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (arm) world.removeMultiBody(arm.get());
  }

  // The frame of link i (-1: the base) in W: Bullet keeps each link at its
  // centre of mass.
  Eigen::Isometry3d LinkFrame(int i) const {
    const btTransform com = i < 0 ? arm->getBaseWorldTransform() : arm->getLink(i).m_cachedWorldTransform;
    return Eig(com) * links[i + 1]->X_LI.inverse();
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world;
  BulletBodies bodies;
  std::unique_ptr<btMultiBody> arm;
  std::vector<std::unique_ptr<btCompoundShape>> link_shapes;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
  std::unique_ptr<btMultiBodyGearConstraint> coupling;  // the fingers move as one, as a rack does
  std::vector<const RobotLink*> links;  // per multibody link, in `robot`: the base, the chain, the fingers
  std::vector<btMultiBodyLinkCollider*> finger_colliders;
  Robot robot;
  double finger_gap = 0, finger_force = 0;  // the fingers' command
  double finger_reach = 0, palm_gap = 0;
  std::vector<btRigidBody*> objects;
  Scene scene;  // the objects' attributes and half-extents
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
};

ArmWorld::ArmWorld(std::unique_ptr<Impl> impl, const ArmSetup& setup) : impl_(std::move(impl)), setup_(setup) {}
ArmWorld::~ArmWorld() = default;

StatusOr<std::unique_ptr<ArmWorld>> ArmWorld::Create(const Robot& robot, const Scene& scene, const ArmSetup& setup) {
  const int n = static_cast<int>(robot.joints.size()), f = static_cast<int>(robot.fingers.size());
  if (n == 0 || robot.links.size() != robot.joints.size() + 1)
    return InvalidArgument("robot \"" + robot.name + "\" has no chain of revolute joints to simulate");
  if (f != 2) return InvalidArgument("robot \"" + robot.name + "\" has " + std::to_string(f) + " fingers, not 2");
  if (setup.q.size() != n)
    return InvalidArgument("starting posture has " + std::to_string(setup.q.size()) + " joints, the robot " +
                           std::to_string(n));
  if (setup.fingers.size() != 0 && setup.fingers.size() != f)
    return InvalidArgument("starting posture has " + std::to_string(setup.fingers.size()) + " fingers, the robot " +
                           std::to_string(f));
  if (!(setup.scale_m > 0)) return InvalidArgument("the table's scale must be positive");
  if (setup.held >= static_cast<int>(scene.size()))
    return InvalidArgument("held object " + std::to_string(setup.held + 1) + " is not in the scene");
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.robot = robot;
  m.scene = scene;

  // The table: its top at z = 0, 5 cm thick; the floor under it.
  const double s = setup.scale_m;
  const Eigen::Vector2d half = (setup.table_hi - setup.table_lo) * s / 2, mid = (setup.table_hi + setup.table_lo) * s / 2;
  if (!(half.x() > 0 && half.y() > 0)) return InvalidArgument("the table's corners must span a rectangle");
  m.bodies.AddStatic(std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), 0.025)),
                     btTransform(btQuaternion::getIdentity(), btVector3(mid.x(), mid.y(), -0.025)), 0.8, kTable,
                     kObjects | kFingers);
  m.bodies.AddStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), -0.75), btTransform::getIdentity(), 0.8,
                     kTable, kObjects);
  for (const Object& o : scene.objects()) {
    m.objects.push_back(m.bodies.AddObject(o, s, kObjects, -1));
    m.objects.back()->setActivationState(DISABLE_DEACTIVATION);  // the fingers must wake what they touch
  }

  // The arm: the chain's links, then the fingers on the last one.
  for (const RobotLink& link : m.robot.links) m.links.push_back(&link);
  for (const RobotFinger& finger : m.robot.fingers) m.links.push_back(&finger.link);
  auto inertia = [](const RobotLink& link) {
    return btVector3(std::max(link.inertia(0, 0), 1e-6), std::max(link.inertia(1, 1), 1e-6),
                     std::max(link.inertia(2, 2), 1e-6));
  };
  m.arm = std::make_unique<btMultiBody>(n + f, robot.links[0].mass_kg, inertia(robot.links[0]), true, false);
  m.arm->setBaseWorldTransform(Bt(setup.X_WB * robot.links[0].X_LI));
  for (int i = 0; i < n + f; ++i) {
    const bool finger = i >= n;
    const Eigen::Isometry3d& X_PJ = finger ? robot.fingers[i - n].X_PJ : robot.joints[i].X_PJ;
    const Eigen::Vector3d& joint_axis = finger ? robot.fingers[i - n].axis : robot.joints[i].axis;
    const RobotLink& parent = *m.links[finger ? n : i];
    const RobotLink& child = *m.links[i + 1];
    // Bullet's frames are the links' centres of mass: the rotation from the
    // parent's to this one's at zero, the pivot from the parent's centre,
    // the centre from the pivot.
    const Eigen::Matrix3d R_PC = X_PJ.linear() * child.X_LI.linear();
    const Eigen::Matrix3d R_CPc = R_PC.transpose() * parent.X_LI.linear();
    btQuaternion rot;
    Bt(R_CPc).getRotation(rot);
    const Eigen::Vector3d parent_to_pivot =
        parent.X_LI.linear().transpose() * (X_PJ.translation() - parent.X_LI.translation());
    const Eigen::Vector3d pivot_to_com = child.X_LI.linear().transpose() * child.X_LI.translation();
    const Eigen::Vector3d axis = child.X_LI.linear().transpose() * joint_axis;
    if (finger) {
      m.arm->setupPrismatic(i, child.mass_kg, inertia(child), n - 1, rot, Bt(axis), Bt(parent_to_pivot),
                            Bt(pivot_to_com), true);
    } else {
      m.arm->setupRevolute(i, child.mass_kg, inertia(child), i - 1, rot, Bt(axis), Bt(parent_to_pivot),
                           Bt(pivot_to_com), true);
    }
  }
  m.arm->finalizeMultiDof();
  m.arm->setHasSelfCollision(false);
  m.arm->setLinearDamping(0.05);
  m.arm->setAngularDamping(0.05);
  for (int i = 0; i < n; ++i) m.arm->setJointPos(i, setup.q[i]);
  for (int k = 0; k < f; ++k)
    m.arm->setJointPos(n + k, setup.fingers.size() ? setup.fingers[k] : robot.fingers[k].upper_m);
  m.world.addMultiBody(m.arm.get());

  // Collision shapes, each in its link's centre-of-mass frame.
  for (int i = -1; i < n + f; ++i) {
    const RobotLink& link = *m.links[i + 1];
    if (link.shapes.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>();
    for (const RobotShape& shape : link.shapes) {
      std::unique_ptr<btCollisionShape> primitive;
      switch (shape.kind) {
        case RobotShape::kBox: primitive = std::make_unique<btBoxShape>(Bt(Eigen::Vector3d(shape.size / 2))); break;
        case RobotShape::kCylinder:
          primitive = std::make_unique<btCylinderShapeZ>(btVector3(shape.size[0], shape.size[0], shape.size[1] / 2));
          break;
        case RobotShape::kSphere: primitive = std::make_unique<btSphereShape>(shape.size[0]); break;
      }
      primitive->setMargin(i >= n ? 0.001 : 0.004);
      compound->addChildShape(Bt(link.X_LI.inverse() * shape.X_LS), primitive.get());
      m.shapes.push_back(std::move(primitive));
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m.arm.get(), i);
    collider->setCollisionShape(compound.get());
    m.link_shapes.push_back(std::move(compound));
    if (i >= n) {
      collider->setFriction(kFingerFriction);
      collider->setSpinningFriction(0.05);
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
      m.world.addCollisionObject(collider.get(), kFingers, kObjects | kTable);
      m.finger_colliders.push_back(collider.get());
    } else {
      collider->setFriction(0.8);
      m.world.addCollisionObject(collider.get(), kArm, kObjects);
    }
    if (i < 0) {
      m.arm->setBaseCollider(collider.get());
    } else {
      m.arm->getLink(i).m_collider = collider.get();
    }
    m.colliders.push_back(std::move(collider));
  }
  if (m.finger_colliders.size() != 2) return InvalidArgument("robot \"" + robot.name + "\" has fingers without shapes");
  // The fingertips are the finger shapes' farthest corners along the tool
  // axis; the palm is the last link's.
  auto deepest = [&](const RobotShape& shape, const Eigen::Isometry3d& X_LS) {
    double z = -1e9;
    for (int c = 0; c < 8; ++c) {
      Eigen::Vector3d corner = shape.kind == RobotShape::kBox ? Eigen::Vector3d(shape.size / 2)
                                                               : Eigen::Vector3d::Constant(shape.size[0]);
      for (int a = 0; a < 3; ++a)
        if (c >> a & 1) corner[a] = -corner[a];
      z = std::max(z, (robot.X_LT.inverse() * X_LS * corner).z());
    }
    return z;
  };
  for (const RobotFinger& finger : robot.fingers)
    for (const RobotShape& shape : finger.link.shapes)
      m.finger_reach = std::max(m.finger_reach, deepest(shape, finger.X_PJ * shape.X_LS));
  for (const RobotShape& shape : robot.links.back().shapes) m.palm_gap = std::max(m.palm_gap, -deepest(shape, shape.X_LS));
  m.arm->forwardKinematics(m.scratch_q, m.scratch_v);
  m.arm->updateCollisionObjectWorldTransforms(m.scratch_q, m.scratch_v);

  for (int i = 0; i < n + f; ++i) {
    const double effort = i < n ? robot.joints[i].effort_nm : robot.fingers[i - n].effort_n;
    auto motor = std::make_unique<btMultiBodyJointMotor>(m.arm.get(), i, 0, (effort > 0 ? effort : 100) * kArmStep);
    m.world.addMultiBodyConstraint(motor.get());
    m.motors.push_back(std::move(motor));
  }
  m.coupling = std::make_unique<btMultiBodyGearConstraint>(m.arm.get(), n, m.arm.get(), n + 1, btVector3(0, 0, 0),
                                                           btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                           btMatrix3x3::getIdentity());
  m.coupling->setGearRatio(-1);
  m.coupling->setErp(0.2);
  m.coupling->setMaxAppliedImpulse(kCouplingForce * kArmStep);
  m.world.addMultiBodyConstraint(m.coupling.get());
  std::unique_ptr<ArmWorld> world(new ArmWorld(std::move(impl), setup));
  world->SetJointTargets(setup.q);
  world->SetFingers(setup.finger_gap < 0 ? world->MaxFingerGap() : setup.finger_gap, setup.finger_force);
  if (setup.held >= 0) {
    // The held object starts between the fingers, its side across them, and
    // they close on it.
    const Eigen::Isometry3d X_WT = world->ToolPose();
    const Object& o = scene.object(setup.held);
    const double half = o.box.half_extents.x() * s;
    if (2 * half > world->MaxFingerGap())
      return InvalidArgument("the fingers cannot hold " + o.Description() + ": it is too wide");
    btTransform pose(btQuaternion(btVector3(0, 0, 1), std::atan2(X_WT.linear()(1, 0), X_WT.linear()(0, 0))), Bt(Eigen::Vector3d(X_WT.translation())));
    btRigidBody* body = world->impl_->objects[setup.held];
    body->setWorldTransform(pose);
    body->getMotionState()->setWorldTransform(pose);
    for (int k = 0; k < f; ++k) world->impl_->arm->setJointPos(n + k, half - kSqueeze);
    world->impl_->arm->forwardKinematics(world->impl_->scratch_q, world->impl_->scratch_v);
    world->impl_->arm->updateCollisionObjectWorldTransforms(world->impl_->scratch_q, world->impl_->scratch_v);
    world->SetFingers(0, setup.finger_force);
    world->Step(12);  // the contacts form
  }
  return world;
}

StatusOr<std::unique_ptr<ArmWorld>> ArmWorld::Copy() const {
  ArmSetup setup = setup_;
  setup.q = JointPositions();
  setup.fingers = Eigen::VectorXd(2);
  for (int k = 0; k < 2; ++k) setup.fingers[k] = impl_->arm->getJointPos(dof() + k);
  setup.finger_gap = impl_->finger_gap;
  setup.finger_force = impl_->finger_force;
  setup.held = -1;
  return Create(impl_->robot, CurrentScene(), setup);
}

int ArmWorld::dof() const { return static_cast<int>(impl_->robot.joints.size()); }

Eigen::VectorXd ArmWorld::JointPositions() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = impl_->arm->getJointPos(i);
  return q;
}

Eigen::Isometry3d ArmWorld::ToolPose() const { return impl_->LinkFrame(dof() - 1) * impl_->robot.X_LT; }

std::vector<Eigen::Vector3d> ArmWorld::JointOrigins() const {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < dof(); ++i) points.push_back(impl_->LinkFrame(i).translation());
  points.push_back(ToolPose().translation());
  return points;
}

std::vector<ArmShape> ArmWorld::Shapes() const {
  std::vector<ArmShape> shapes;
  for (int i = -1; i < static_cast<int>(impl_->links.size()) - 1; ++i) {
    const Eigen::Isometry3d X_WL = impl_->LinkFrame(i);
    for (const RobotShape& shape : impl_->links[i + 1]->shapes) {
      ArmShape placed{shape, i >= dof()};
      placed.shape.X_LS = X_WL * shape.X_LS;
      shapes.push_back(placed);
    }
  }
  return shapes;
}

void ArmWorld::SetJointTargets(const Eigen::VectorXd& q) {
  for (int i = 0; i < dof(); ++i) {
    const RobotJoint& j = impl_->robot.joints[i];
    impl_->motors[i]->setPositionTarget(std::clamp(q[i], j.lower_rad, j.upper_rad), kMotorGain);
    impl_->motors[i]->setVelocityTarget(0, 1.0);
    if (j.velocity_rad_s > 0) impl_->motors[i]->setRhsClamp(j.velocity_rad_s);
  }
}

void ArmWorld::SetFingers(double gap_m, double force_n) {
  Impl& m = *impl_;
  m.finger_gap = std::clamp(gap_m, 0.0, MaxFingerGap());
  m.finger_force = force_n;
  for (int k = 0; k < 2; ++k) {
    const RobotFinger& finger = m.robot.fingers[k];
    btMultiBodyJointMotor& motor = *m.motors[dof() + k];
    motor.setPositionTarget(std::clamp(m.finger_gap / 2, finger.lower_m, finger.upper_m), kMotorGain);
    motor.setVelocityTarget(0, 1.0);
    if (finger.velocity_m_s > 0) motor.setRhsClamp(finger.velocity_m_s);
    motor.setMaxAppliedImpulse((force_n > 0 ? std::min(force_n, finger.effort_n) : finger.effort_n) * kArmStep);
  }
}

double ArmWorld::FingerGap() const { return impl_->arm->getJointPos(dof()) + impl_->arm->getJointPos(dof() + 1); }

double ArmWorld::MaxFingerGap() const { return impl_->robot.fingers[0].upper_m + impl_->robot.fingers[1].upper_m; }

double ArmWorld::MaxFingerForce() const { return impl_->robot.fingers[0].effort_n; }

double ArmWorld::FingerReach() const { return impl_->finger_reach; }

double ArmWorld::PalmGap() const { return impl_->palm_gap; }

int ArmWorld::held() const {
  const Impl& m = *impl_;
  const btCollisionDispatcher& dispatcher = m.dispatcher;
  std::vector<int> touched[2];
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(i);
    for (int k = 0; k < 2; ++k) {
      const btCollisionObject* finger = m.finger_colliders[k];
      const btCollisionObject* other = manifold.getBody0() == finger   ? manifold.getBody1()
                                       : manifold.getBody1() == finger ? manifold.getBody0()
                                                                       : nullptr;
      if (other == nullptr) continue;
      bool touching = false;
      for (int c = 0; c < manifold.getNumContacts(); ++c)
        touching = touching || manifold.getContactPoint(c).getDistance() < kTouching;
      if (!touching) continue;
      for (size_t o = 0; o < m.objects.size(); ++o)
        if (m.objects[o] == other) touched[k].push_back(static_cast<int>(o));
    }
  }
  for (int o : touched[0])
    if (std::find(touched[1].begin(), touched[1].end(), o) != touched[1].end()) return o;
  return -1;
}

void ArmWorld::Step(int steps) {
  for (int k = 0; k < steps; ++k) impl_->world.stepSimulation(kArmStep, 0, kArmStep);
  impl_->arm->forwardKinematics(impl_->scratch_q, impl_->scratch_v);
}

Scene ArmWorld::CurrentScene() const {
  Scene scene = impl_->scene;
  for (size_t i = 0; i < scene.size(); ++i) {
    const btTransform& pose = impl_->objects[i]->getCenterOfMassTransform();
    Box box = scene.object(i).box;
    box.center = Eig(pose.getOrigin()) / setup_.scale_m;
    const btVector3 x_axis = pose.getBasis().getColumn(0);
    if (scene.object(i).shape != Shape::kSphere) box.yaw_rad = std::atan2(x_axis.y(), x_axis.x());
    scene.SetBox(i, box);
  }
  return scene;
}

Eigen::Vector3d ArmWorld::ObjectPosition(int i) const {
  return Eig(impl_->objects[i]->getCenterOfMassTransform().getOrigin());
}

double ArmWorld::ObjectSpeed(int i) const { return impl_->objects[i]->getLinearVelocity().length(); }

double ArmWorld::MaxObjectSpeed() const {
  double v = 0;
  for (size_t i = 0; i < impl_->objects.size(); ++i) v = std::max(v, ObjectSpeed(static_cast<int>(i)));
  return v;
}

}  // namespace els
