#include "world/arm_world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "world/bullet_objects.h"

namespace els {
namespace {

// Collision groups: objects meet everything, the arm meets objects only.
constexpr int kObjects = 1, kArm = 2, kTable = 4;
constexpr double kMotorGain = 0.2;      // Bullet's kp: the share of the error closed per step
constexpr double kGripReach = 0.01;     // m between the tool point and the object's top
constexpr double kGripAxis = 0.015;     // m off the tool axis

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
    if (grip) world.removeMultiBodyConstraint(grip.get());
    for (auto& m : motors) world.removeMultiBodyConstraint(m.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (arm) world.removeMultiBody(arm.get());
  }

  // The frame of link i (-1: the base) in W: Bullet keeps each link at its
  // centre of mass.
  Eigen::Isometry3d LinkFrame(int i) const {
    const btTransform com = i < 0 ? arm->getBaseWorldTransform() : arm->getLink(i).m_cachedWorldTransform;
    return Eig(com) * X_LI[i + 1].inverse();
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
  std::unique_ptr<btMultiBodyFixedConstraint> grip;
  std::vector<Eigen::Isometry3d> X_LI;  // per link (base first), its inertial frame
  Robot robot;
  std::vector<RobotJoint> joints;
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  std::vector<btRigidBody*> objects;
  Scene scene;  // the objects' attributes and half-extents
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
};

ArmWorld::ArmWorld(std::unique_ptr<Impl> impl, const ArmSetup& setup) : impl_(std::move(impl)), setup_(setup) {}
ArmWorld::~ArmWorld() = default;

StatusOr<std::unique_ptr<ArmWorld>> ArmWorld::Create(const Robot& robot, const Scene& scene, const ArmSetup& setup) {
  const int n = static_cast<int>(robot.joints.size());
  if (n == 0 || robot.links.size() != robot.joints.size() + 1)
    return InvalidArgument("robot \"" + robot.name + "\" has no chain of revolute joints to simulate");
  if (setup.q.size() != n)
    return InvalidArgument("starting posture has " + std::to_string(setup.q.size()) + " joints, the robot " +
                           std::to_string(n));
  if (!(setup.scale_m > 0)) return InvalidArgument("the table's scale must be positive");
  if (setup.held >= static_cast<int>(scene.size()))
    return InvalidArgument("held object " + std::to_string(setup.held + 1) + " is not in the scene");
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.robot = robot;
  m.joints = robot.joints;
  m.X_LT = robot.X_LT;
  m.scene = scene;

  // The table: its top at z = 0, 5 cm thick; the floor under it.
  const double s = setup.scale_m;
  const Eigen::Vector2d half = (setup.table_hi - setup.table_lo) * s / 2, mid = (setup.table_hi + setup.table_lo) * s / 2;
  if (!(half.x() > 0 && half.y() > 0)) return InvalidArgument("the table's corners must span a rectangle");
  m.bodies.AddStatic(std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), 0.025)),
                     btTransform(btQuaternion::getIdentity(), btVector3(mid.x(), mid.y(), -0.025)), 0.8, kTable, kObjects);
  m.bodies.AddStatic(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), -0.75), btTransform::getIdentity(), 0.8,
                     kTable, kObjects);
  for (const Object& o : scene.objects()) m.objects.push_back(m.bodies.AddObject(o, s, kObjects, -1));

  // The arm.
  for (const RobotLink& link : robot.links) m.X_LI.push_back(link.X_LI);
  auto inertia = [](const RobotLink& link) {
    return btVector3(std::max(link.inertia(0, 0), 1e-6), std::max(link.inertia(1, 1), 1e-6),
                     std::max(link.inertia(2, 2), 1e-6));
  };
  m.arm = std::make_unique<btMultiBody>(n, robot.links[0].mass_kg, inertia(robot.links[0]), true, false);
  m.arm->setBaseWorldTransform(Bt(setup.X_WB * robot.links[0].X_LI));
  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[i];
    const RobotLink& parent = robot.links[i];
    const RobotLink& child = robot.links[i + 1];
    // Bullet's frames are the links' centres of mass: the rotation from the
    // parent's to this one's at zero angle, the pivot from the parent's
    // centre, the centre from the pivot.
    const Eigen::Matrix3d R_PC = j.X_PJ.linear() * child.X_LI.linear();
    const Eigen::Matrix3d R_CPc = R_PC.transpose() * parent.X_LI.linear();
    btQuaternion rot;
    Bt(R_CPc).getRotation(rot);
    const Eigen::Vector3d parent_to_pivot =
        parent.X_LI.linear().transpose() * (j.X_PJ.translation() - parent.X_LI.translation());
    const Eigen::Vector3d pivot_to_com = child.X_LI.linear().transpose() * child.X_LI.translation();
    const Eigen::Vector3d axis = child.X_LI.linear().transpose() * j.axis;
    m.arm->setupRevolute(i, child.mass_kg, inertia(child), i - 1, rot, Bt(axis), Bt(parent_to_pivot),
                         Bt(pivot_to_com), true);
  }
  m.arm->finalizeMultiDof();
  m.arm->setHasSelfCollision(false);
  m.arm->setLinearDamping(0.05);
  m.arm->setAngularDamping(0.05);
  for (int i = 0; i < n; ++i) m.arm->setJointPos(i, setup.q[i]);
  m.world.addMultiBody(m.arm.get());

  // Collision shapes, each in its link's centre-of-mass frame.
  for (int i = -1; i < n; ++i) {
    const RobotLink& link = robot.links[i + 1];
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
      primitive->setMargin(0.004);
      compound->addChildShape(Bt(link.X_LI.inverse() * shape.X_LS), primitive.get());
      m.shapes.push_back(std::move(primitive));
    }
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m.arm.get(), i);
    collider->setCollisionShape(compound.get());
    collider->setFriction(0.8);
    m.link_shapes.push_back(std::move(compound));
    m.world.addCollisionObject(collider.get(), kArm, kObjects);
    if (i < 0) {
      m.arm->setBaseCollider(collider.get());
    } else {
      m.arm->getLink(i).m_collider = collider.get();
    }
    m.colliders.push_back(std::move(collider));
  }
  m.arm->forwardKinematics(m.scratch_q, m.scratch_v);
  m.arm->updateCollisionObjectWorldTransforms(m.scratch_q, m.scratch_v);

  for (int i = 0; i < n; ++i) {
    const RobotJoint& j = robot.joints[i];
    const double effort = j.effort_nm > 0 ? j.effort_nm : 100;
    auto motor = std::make_unique<btMultiBodyJointMotor>(m.arm.get(), i, 0, effort * kArmStep);
    m.world.addMultiBodyConstraint(motor.get());
    m.motors.push_back(std::move(motor));
  }
  std::unique_ptr<ArmWorld> world(new ArmWorld(std::move(impl), setup));
  world->SetJointTargets(setup.q);
  if (setup.held >= 0) {
    // The held object starts in the closed fingers.
    const Eigen::Isometry3d X_WT = world->ToolPose();
    const Object& o = scene.object(setup.held);
    const Eigen::Vector3d centre = X_WT.translation() - Eigen::Vector3d(0, 0, o.box.half_extents.z() * s + 0.005);
    btTransform pose = world->impl_->objects[setup.held]->getWorldTransform();
    pose.setOrigin(Bt(centre));
    world->impl_->objects[setup.held]->setWorldTransform(pose);
    world->impl_->objects[setup.held]->getMotionState()->setWorldTransform(pose);
    ELS_RETURN_IF_ERROR(world->Grip(setup.held));
  }
  return world;
}

StatusOr<std::unique_ptr<ArmWorld>> ArmWorld::Copy() const {
  ArmSetup setup = setup_;
  setup.q = JointPositions();
  setup.held = held_;
  return Create(impl_->robot, CurrentScene(), setup);
}

int ArmWorld::dof() const { return static_cast<int>(impl_->joints.size()); }

Eigen::VectorXd ArmWorld::JointPositions() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = impl_->arm->getJointPos(i);
  return q;
}

Eigen::Isometry3d ArmWorld::ToolPose() const { return impl_->LinkFrame(dof() - 1) * impl_->X_LT; }

std::vector<Eigen::Vector3d> ArmWorld::JointOrigins() const {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < dof(); ++i) points.push_back(impl_->LinkFrame(i).translation());
  points.push_back(ToolPose().translation());
  return points;
}

void ArmWorld::SetJointTargets(const Eigen::VectorXd& q) {
  for (int i = 0; i < dof(); ++i) {
    const RobotJoint& j = impl_->joints[i];
    impl_->motors[i]->setPositionTarget(std::clamp(q[i], j.lower_rad, j.upper_rad), kMotorGain);
    impl_->motors[i]->setVelocityTarget(0, 1.0);
    if (j.velocity_rad_s > 0) impl_->motors[i]->setRhsClamp(j.velocity_rad_s);
  }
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

Status ArmWorld::Grip(int object) {
  if (held_ >= 0) return FailedPrecondition("the gripper already holds object " + std::to_string(held_ + 1));
  if (object < 0 || object >= static_cast<int>(impl_->objects.size()))
    return InvalidArgument("there is no object " + std::to_string(object + 1) + " to grip");
  const Eigen::Isometry3d X_WT = ToolPose();
  const Object& o = impl_->scene.object(object);
  const Eigen::Vector3d h = o.box.half_extents * setup_.scale_m;
  const Eigen::Vector3d c = ObjectPosition(object);
  const double top_gap = X_WT.translation().z() - (c.z() + h.z());
  const double off_axis = (c - X_WT.translation()).head<2>().norm();
  const double width = 2 * std::min(h.x(), h.y());
  char why[160];
  if (width > kGripOpening) {
    std::snprintf(why, sizeof why, "is %.0f mm wide; the fingers open to %.0f mm", width * 1000, kGripOpening * 1000);
  } else if (std::abs(top_gap) > kGripReach || off_axis > kGripAxis) {
    std::snprintf(why, sizeof why, "is not between the fingers (its top %.0f mm below the tool point, %.0f mm off its axis)",
                  top_gap * 1000, off_axis * 1000);
  } else {
    why[0] = 0;
  }
  if (why[0]) return FailedPrecondition("cannot grip " + o.Description() + ": it " + why);
  Impl& m = *impl_;
  btRigidBody* body = m.objects[object];
  const btTransform com = m.arm->getLink(dof() - 1).m_cachedWorldTransform;
  const btTransform X_CO = com.inverse() * body->getCenterOfMassTransform();
  m.grip = std::make_unique<btMultiBodyFixedConstraint>(m.arm.get(), dof() - 1, body, X_CO.getOrigin(),
                                                        btVector3(0, 0, 0), X_CO.getBasis(),
                                                        btMatrix3x3::getIdentity());
  m.grip->setMaxAppliedImpulse(50);
  m.world.addMultiBodyConstraint(m.grip.get());
  m.world.removeRigidBody(body);
  m.world.addRigidBody(body, kObjects, kObjects | kTable);
  body->setActivationState(DISABLE_DEACTIVATION);
  held_ = object;
  return Status::Ok();
}

void ArmWorld::Release() {
  if (held_ < 0) return;
  Impl& m = *impl_;
  m.world.removeMultiBodyConstraint(m.grip.get());
  m.grip.reset();
  btRigidBody* body = m.objects[held_];
  m.world.removeRigidBody(body);
  m.world.addRigidBody(body, kObjects, -1);
  body->setActivationState(ACTIVE_TAG);
  held_ = -1;
}

}  // namespace els
