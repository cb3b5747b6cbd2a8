// ArmWorld: the KUKA arm at a table with CLEVR objects, simulated in Bullet.
//
// The arm is a btMultiBody built from its URDF (world/robot.h): a fixed
// base, one revolute joint per link with the URDF's masses, inertias and
// collision shapes, and a position motor on every joint (its torque limited
// by the URDF's effort). The table is a static box whose top is the scene's
// ground plane, over a floor 0.75 m below; the objects are the scene's, `scale` metres per scene unit,
// so "the world is an ordinary els scene" in scene units while the physics
// runs in metres (the table frame W: the scene's axes, metres).
//
// The hand's fingers (the URDF's prismatic joints) are links of the same
// multibody, each driven by a motor whose force is limited: SetFingers()
// closes them until they touch and then squeezes with that force, or opens
// them to a gap. What they hold, they hold by contact and friction; nothing
// welds an object to the hand. Deterministic: single-threaded, fixed 1/240 s
// steps. Not thread-safe.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "lang/base/status.h"
#include "world/robot.h"
#include "world/scene.h"

namespace els {

/// One of the arm's collision shapes in W (metres).
struct ArmShape {
  RobotShape shape;  // its X_LS is the pose in W
  bool finger = false;
};

struct ArmSetup {
  double scale_m = 0.1;                   // metres per scene unit
  Eigen::Vector2d table_lo = {-4, -3}, table_hi = {4, 7};  // the table top's corners, scene units
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the arm's base in W (metres)
  Eigen::VectorXd q;                      // starting joint angles
  Eigen::VectorXd fingers;                // starting finger positions (metres; empty: wide open)
  double finger_gap = -1;                 // the fingers' target gap (metres; < 0: wide open)
  double finger_force = 0;                // their force limit (newtons; 0: the URDF's effort)
  int held = -1;  // scene object moved between the fingers at the start, which close on it; or -1
};

inline constexpr double kArmStep = 1.0 / 240;  // seconds per physics step

class ArmWorld {
 public:
  /// Builds the world; fails when the setup does not fit the robot or a held
  /// object cannot be gripped in the starting pose.
  static StatusOr<std::unique_ptr<ArmWorld>> Create(const Robot& robot, const Scene& scene, const ArmSetup& setup);
  ~ArmWorld();

  /// A new world in this one's state (joints, object poses, grip), at rest.
  StatusOr<std::unique_ptr<ArmWorld>> Copy() const;

  const ArmSetup& setup() const { return setup_; }
  int dof() const;
  Eigen::VectorXd JointPositions() const;
  /// The tool frame in W, from the simulated joints.
  Eigen::Isometry3d ToolPose() const;
  /// Every joint's origin in W, base to tip, then the tool point: the arm's
  /// links as segments (for drawing).
  std::vector<Eigen::Vector3d> JointOrigins() const;
  /// The arm's collision shapes where they are, fingers included (for drawing).
  std::vector<ArmShape> Shapes() const;

  /// The motors' position targets (clamped to the joint limits).
  void SetJointTargets(const Eigen::VectorXd& q);
  /// Advances the simulation by `steps` steps of kArmStep.
  void Step(int steps);

  /// The objects where they are now, in scene units (boxes keep their
  /// half-extents and take the body's yaw).
  Scene CurrentScene() const;
  /// Object i's centre in W (metres).
  Eigen::Vector3d ObjectPosition(int i) const;
  double ObjectSpeed(int i) const;  // m/s
  double MaxObjectSpeed() const;

  /// The fingers' motors drive them to `gap_m` between the pads (clamped to
  /// their travel), each with at most `force_n` (0: the URDF's effort).
  void SetFingers(double gap_m, double force_n = 0);
  double FingerGap() const;      // metres between the pads now
  double MaxFingerGap() const;   // metres between the pads wide open
  double MaxFingerForce() const;  // newtons, each finger's motor at most
  /// How far the tool point is above the fingertips, and how far below the
  /// palm (metres).
  double FingerReach() const;
  double PalmGap() const;
  /// The object that both fingers touch, or -1.
  int held() const;

 private:
  struct Impl;
  explicit ArmWorld(std::unique_ptr<Impl> impl, const ArmSetup& setup);
  std::unique_ptr<Impl> impl_;
  ArmSetup setup_;
};

}  // namespace els
