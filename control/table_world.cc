#include "control/table_world.h"

#include <cmath>
#include <functional>

#include "control/grasp.h"
#include "control/ik.h"
#include "vision/flat_space.h"
#include "world/intersection.h"
#include "world/random.h"

namespace els {
namespace {

constexpr double kHoldGap = 1.3;  // scene units (9 cm) between the bowl's rim and the held cube

}  // namespace

ArmSetup TableArmSetup() {
  ArmSetup setup;
  setup.scale_m = kTableScale;
  setup.table_lo = {-4, -3};
  setup.table_hi = {4, 9.5};
  setup.X_WB.translation() = Eigen::Vector3d(0, 8.5 * kTableScale, 0);
  setup.X_WB.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return setup;
}

MapGrid RobotMapGrid() {
  MapGrid grid;
  grid.nz = 64;
  return grid;
}

Camera RobotCamera() { return ReferenceCamera(); }

StatusOr<std::unique_ptr<ArmWorld>> MakeTableWorld(const Robot& robot, const KinematicChain& chain,
                                                   const TableWorldOptions& options) {
  if (options.distractors < 0 || options.distractors > 4)
    return InvalidArgument("a table holds 0 to 4 distractors, not " + std::to_string(options.distractors));
  if (options.shape == Shape::kBowl || (options.shape != Shape::kCube && !options.hand_empty))
    return InvalidArgument("the hand starts holding the red cube; other red objects start on the table");
  Rng rng(options.seed);
  Scene scene;
  const Object bowl = MakeObject(Shape::kBowl, Color::kGreen, SizeClass::kLarge, Material::kRubber,
                                 rng.Uniform(-1.5, 1.5), rng.Uniform(-0.7, 0.7), 0);
  Object cube = MakeObject(options.shape, Color::kRed, SizeClass::kSmall, Material::kRubber, bowl.box.center.x(),
                           bowl.box.center.y(), 0);
  cube.box.center.z() = 2 * bowl.box.half_extents.z() + kHoldGap + cube.box.half_extents.z();
  scene.Add(cube);
  scene.Add(bowl);
  static constexpr Shape kShapes[] = {Shape::kCube, Shape::kSphere, Shape::kCylinder};
  static constexpr Color kColors[] = {Color::kGray, Color::kBlue, Color::kBrown, Color::kPurple, Color::kCyan,
                                      Color::kYellow};
  // Distractors (and an unheld cube) where objects are set out, clear of
  // what stands on the table (not of the cube while it is in the air).
  auto place = [&](const std::function<Object()>& draw, bool is_cube) -> Status {
    for (int tries = 0; tries < 500; ++tries) {
      Object o = draw();
      Box padded = o.box;
      padded.half_extents += Eigen::Vector3d::Constant(0.3);
      bool clear = true;
      for (size_t j = 1; j < scene.size(); ++j) clear = clear && !Interpenetrate(padded, scene.object(j).box);
      if (!clear) continue;
      if (is_cube) {
        scene.SetBox(0, o.box);
      } else {
        scene.Add(o);
      }
      return Status::Ok();
    }
    return FailedPrecondition("no room on the table for another object");
  };
  auto anywhere = [&](double r) {
    return Eigen::Vector2d(rng.Uniform(kSetOutLo.x() + r, kSetOutHi.x() - r),
                           rng.Uniform(kSetOutLo.y() + r, kSetOutHi.y() - r));
  };
  for (int k = 0; k < options.distractors; ++k)
    ELS_RETURN_IF_ERROR(place(
        [&] {
          const SizeClass size = rng.Uniform() < 0.5 ? SizeClass::kSmall : SizeClass::kLarge;
          const Shape drawn = kShapes[rng.Index(3)];
          const Shape shape = k == 0 && options.cube_first ? Shape::kCube : drawn;
          const Color color = kColors[rng.Index(6)];
          const Material material = rng.Uniform() < 0.5 ? Material::kRubber : Material::kMetal;
          const Eigen::Vector2d at = anywhere(size == SizeClass::kLarge ? 0.7 : 0.35);
          return MakeObject(shape, color, size, material, at.x(), at.y(), rng.Uniform(0, M_PI / 2));
        },
        false));
  if (options.hand_empty)
    ELS_RETURN_IF_ERROR(place(
        [&] {
          const Eigen::Vector2d at = anywhere(0.35);
          return MakeObject(options.shape, Color::kRed, SizeClass::kSmall, Material::kRubber, at.x(), at.y(),
                            rng.Uniform(0, M_PI / 2));
        },
        true));
  // The start: the tool pointing down where it holds the cube over the bowl
  // (`cube` is still there, whatever the scene says).
  ArmSetup setup = TableArmSetup();
  setup.q = Eigen::VectorXd(chain.dof());
  setup.q << 0, 0.8, 0, -1.6, 0, 0.7, 0;
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_WT.translation() = cube.box.center * setup.scale_m;
  IkOptions ik;
  ik.tolerance_m = 1e-3;
  ik.tolerance_rad = 0.01;
  ELS_ASSIGN_OR_RETURN(start, SolvePoseIk(chain, setup.X_WB.inverse() * X_WT, setup.q, ik));
  setup.q = start.q;
  setup.held = options.hand_empty ? -1 : 0;
  setup.finger_force = GraspForce(cube.box, setup.scale_m);
  return ArmWorld::Create(robot, scene, setup);
}

}  // namespace els
