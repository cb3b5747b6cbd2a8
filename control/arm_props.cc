#include "control/arm_props.h"

#include <Eigen/Geometry>

#include "vision/render_style.h"

namespace els {
namespace {

constexpr double kTableThickness = 0.4;  // scene units
constexpr double kTableHeight = 10;      // scene units from the floor to the table top
const Eigen::Vector3f kLinkColor(0.9f, 0.18f, 0.01f);  // KUKA orange, linear
const Eigen::Vector3f kJointColor(0.05f, 0.05f, 0.05f);
const Eigen::Vector3f kFingerColor(0.35f, 0.35f, 0.37f);

Prop Solid(Shape shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& half, const Eigen::Vector3f& color,
           bool metal) {
  Prop p;
  p.shape = shape;
  p.model = Eigen::Affine3d(X_WS) * Eigen::Scaling(half);
  p.color = color;
  p.metal = metal;
  return p;
}

}  // namespace

std::vector<Prop> ArmProps(const ArmWorld& world) {
  const double s = world.setup().scale_m;
  std::vector<Prop> props;
  for (const ArmShape& placed : world.Shapes()) {
    const RobotShape& shape = placed.shape;
    Eigen::Isometry3d X_WS = shape.X_LS;
    X_WS.translation() /= s;
    const Eigen::Vector3f& color = placed.finger ? kFingerColor : kLinkColor;
    switch (shape.kind) {
      case RobotShape::kBox:
        props.push_back(Solid(Shape::kCube, X_WS, shape.size / s / 2, color, placed.finger));
        break;
      case RobotShape::kCylinder:
        props.push_back(Solid(Shape::kCylinder, X_WS,
                              Eigen::Vector3d(shape.size.x(), shape.size.x(), shape.size.y() / 2) / s, color, false));
        break;
      case RobotShape::kSphere:
        props.push_back(Solid(Shape::kSphere, X_WS, Eigen::Vector3d::Constant(shape.size.x() / s), color, false));
        break;
    }
  }
  // A dark ball at each joint but the wrist's last (it would hide the
  // hand), as wide as the links.
  double radius = 0;
  for (const ArmShape& placed : world.Shapes())
    if (placed.shape.kind == RobotShape::kCylinder) radius = std::max(radius, placed.shape.size.x());
  const std::vector<Eigen::Vector3d> joints = world.JointOrigins();  // then the tool point
  for (size_t i = 0; i + 2 < joints.size(); ++i)
    props.push_back(Solid(Shape::kSphere, Eigen::Isometry3d(Eigen::Translation3d(joints[i] / s)),
                          Eigen::Vector3d::Constant(radius * 1.02 / s), kJointColor, false));
  // The table top (its top face at z = 0), its legs and the floor.
  const ArmSetup& setup = world.setup();
  const Eigen::Vector2d lo = setup.table_lo, hi = setup.table_hi, mid = (lo + hi) / 2, half = (hi - lo) / 2;
  const Eigen::Vector3f gray = Eigen::Vector3f::Constant(RenderStyle{}.ground);
  auto at = [](double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); };
  props.push_back(Solid(Shape::kCube, at(mid.x(), mid.y(), -kTableThickness / 2),
                        Eigen::Vector3d(half.x(), half.y(), kTableThickness / 2), gray, false));
  const double leg = 0.4, leg_half = (kTableHeight - kTableThickness) / 2;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      props.push_back(Solid(Shape::kCube,
                            at(mid.x() + sx * (half.x() - leg), mid.y() + sy * (half.y() - leg), -kTableHeight + leg_half),
                            Eigen::Vector3d(leg / 2, leg / 2, leg_half), gray * 0.6f, false));
  props.push_back(Solid(Shape::kCube, at(mid.x(), mid.y(), -kTableHeight - 0.05), Eigen::Vector3d(60, 60, 0.05),
                        Eigen::Vector3f::Constant(0.12f), false));
  return props;
}

}  // namespace els
