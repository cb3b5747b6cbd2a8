#include "world/robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <tuple>

#include "lang/base/file.h"

namespace els {
namespace {

Eigen::Isometry3d Pose(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

RobotLink Link(const urdf::Link& l) {
  RobotLink link;
  link.name = l.name;
  if (l.inertial) {
    link.mass_kg = l.inertial->mass;
    link.X_LI = Pose(l.inertial->origin);
    const urdf::Inertial& i = *l.inertial;
    link.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  }
  for (const urdf::CollisionSharedPtr& c : l.collision_array) {
    if (!c || !c->geometry) continue;
    RobotShape shape;
    shape.X_LS = Pose(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        shape.kind = RobotShape::kBox;
        shape.size = {b.dim.x, b.dim.y, b.dim.z};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& y = static_cast<const urdf::Cylinder&>(*c->geometry);
        shape.kind = RobotShape::kCylinder;
        shape.size = {y.radius, y.length, 0};
        break;
      }
      case urdf::Geometry::SPHERE: {
        shape.kind = RobotShape::kSphere;
        shape.size = {static_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0};
        break;
      }
      default:
        continue;  // meshes are not used
    }
    link.shapes.push_back(shape);
  }
  return link;
}

// Adds `part`, fixed at X_LP in `link`'s frame, to `link`: its shapes, and
// its mass and inertia about the two's common centre of mass.
void FoldInto(RobotLink& link, const RobotLink& part, const Eigen::Isometry3d& X_LP) {
  for (RobotShape shape : part.shapes) {
    shape.X_LS = X_LP * shape.X_LS;
    link.shapes.push_back(shape);
  }
  const double m = link.mass_kg + part.mass_kg;
  if (part.mass_kg <= 0 || m <= 0) return;
  const Eigen::Isometry3d X_LI2 = X_LP * part.X_LI;
  const Eigen::Vector3d c = (link.mass_kg * link.X_LI.translation() + part.mass_kg * X_LI2.translation()) / m;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& [mass, X, I] : {std::tuple(link.mass_kg, link.X_LI, link.inertia), std::tuple(part.mass_kg, X_LI2, part.inertia)}) {
    const Eigen::Vector3d d = X.translation() - c;
    inertia += X.linear() * I * X.linear().transpose() + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  link.mass_kg = m;
  link.X_LI = Eigen::Isometry3d::Identity();
  link.X_LI.translation() = c;
  link.inertia = inertia;
}

}  // namespace

StatusOr<Robot> LoadUrdf(const std::string& path) {
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // our message says what failed
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) return Corrupt(InFile(path, "not a valid URDF robot (urdfdom could not parse it)"));
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) return Corrupt(InFile(path, "the robot has no root link"));
  Robot robot;
  robot.name = model->getName();
  robot.links.push_back(Link(*root));
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints since the last revolute one
  for (urdf::LinkConstSharedPtr link = root;;) {
    const urdf::Joint* next = nullptr;  // the chain's continuation
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      const urdf::Joint& j = *joint;
      const urdf::LinkConstSharedPtr child = model->getLink(j.child_link_name);
      if (!child) return Corrupt(InFile(path, "joint \"" + j.name + "\" has no child link"));
      if (j.type != urdf::Joint::PRISMATIC) {
        if (next) return Corrupt(InFile(path, "link \"" + link->name + "\" branches; only serial arms are supported"));
        next = &j;
        continue;
      }
      if (!j.limits) return Corrupt(InFile(path, "prismatic joint \"" + j.name + "\" has no limits"));
      if (!child->child_joints.empty())
        return Corrupt(InFile(path, "finger \"" + j.name + "\" carries more links; a finger ends its branch"));
      RobotFinger finger;
      finger.name = j.name;
      finger.X_PJ = pending * Pose(j.parent_to_joint_origin_transform);
      finger.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
      finger.lower_m = j.limits->lower;
      finger.upper_m = j.limits->upper;
      finger.velocity_m_s = j.limits->velocity;
      finger.effort_n = j.limits->effort;
      finger.link = Link(*child);
      robot.fingers.push_back(finger);
    }
    if (!next) break;
    const urdf::Joint& j = *next;
    const urdf::LinkConstSharedPtr child = model->getLink(j.child_link_name);
    pending = pending * Pose(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::REVOLUTE) {
      if (!j.limits) return Corrupt(InFile(path, "revolute joint \"" + j.name + "\" has no limits"));
      if (!robot.fingers.empty())
        return Corrupt(InFile(path, "revolute joint \"" + j.name + "\" comes after a finger; fingers end the arm"));
      RobotJoint joint;
      joint.name = j.name;
      joint.X_PJ = pending;
      joint.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
      joint.lower_rad = j.limits->lower;
      joint.upper_rad = j.limits->upper;
      joint.velocity_rad_s = j.limits->velocity;
      joint.effort_nm = j.limits->effort;
      robot.joints.push_back(joint);
      robot.links.push_back(Link(*child));
      pending = Eigen::Isometry3d::Identity();
    } else if (j.type == urdf::Joint::FIXED) {
      FoldInto(robot.links.back(), Link(*child), pending);
    } else {
      return Corrupt(InFile(path, "joint \"" + j.name + "\" is neither revolute, prismatic nor fixed"));
    }
    link = child;
  }
  if (robot.joints.empty()) return Corrupt(InFile(path, "the robot has no revolute joints"));
  robot.X_LT = pending;
  return robot;
}

}  // namespace els
