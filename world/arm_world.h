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
// The gripper is a documented grasp constraint, not fingers with friction:
// Grip() engages a fixed constraint between the last link and an object only
// when the open fingers can close on it (its top within 1 cm of the tool
// point, its centre within 1.5 cm of the tool axis, its width within the
// 12 cm opening); Release() drops it and physics takes over. While held, the
// object does not collide with the arm. Deterministic: single-threaded,
// fixed 1/240 s steps. Not thread-safe.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "lang/base/status.h"
#include "world/robot.h"
#include "world/scene.h"

namespace els {

struct ArmSetup {
  double scale_m = 0.1;                   // metres per scene unit
  Eigen::Vector2d table_lo = {-4, -3}, table_hi = {4, 7};  // the table top's corners, scene units
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // the arm's base in W (metres)
  Eigen::VectorXd q;                      // starting joint angles
  int held = -1;                          // scene object held at the start, or -1
};

inline constexpr double kArmStep = 1.0 / 240;  // seconds per physics step
inline constexpr double kGripOpening = 0.12;    // metres between the open fingers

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

  Status Grip(int object);
  void Release();
  int held() const { return held_; }

 private:
  struct Impl;
  explicit ArmWorld(std::unique_ptr<Impl> impl, const ArmSetup& setup);
  std::unique_ptr<Impl> impl_;
  ArmSetup setup_;
  int held_ = -1;
};

}  // namespace els
