#include "world/robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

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
  for (urdf::LinkConstSharedPtr link = root; !link->child_joints.empty();) {
    if (link->child_joints.size() > 1)
      return Corrupt(InFile(path, "link \"" + link->name + "\" branches; only serial arms are supported"));
    const urdf::Joint& j = *link->child_joints[0];
    const urdf::LinkConstSharedPtr child = model->getLink(j.child_link_name);
    if (!child) return Corrupt(InFile(path, "joint \"" + j.name + "\" has no child link"));
    pending = pending * Pose(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::REVOLUTE) {
      if (!j.limits) return Corrupt(InFile(path, "revolute joint \"" + j.name + "\" has no limits"));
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
    } else if (j.type != urdf::Joint::FIXED) {
      return Corrupt(InFile(path, "joint \"" + j.name + "\" is neither revolute nor fixed"));
    }
    link = child;
  }
  if (robot.joints.empty()) return Corrupt(InFile(path, "the robot has no revolute joints"));
  robot.X_LT = pending;
  return robot;
}

}  // namespace els
