#include "control/placement.h"

#include <gtest/gtest.h>

#include <string>

#include "control/table_world.h"
#include "lang/base/file.h"

namespace els {
namespace {

struct Fixture {
  Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  KinematicChain chain = ChainOf(robot);
  WhereModel where =
      WhereModel::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/where.json").value(), "where.json").value();
  WhereModel where2d =
      WhereModel::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/where2d.json").value(), "where2d.json")
          .value();
};

// The true boxes, as perfect perception would see them.
TableView TrueView(const ArmWorld& world) {
  const Scene scene = world.CurrentScene();
  TableView view;
  view.object = scene.object(0).box;
  view.anchor = scene.object(1).box;
  view.anchor_is_bowl = true;
  for (size_t i = 2; i < scene.size(); ++i) view.others.push_back(scene.object(i).box);
  return view;
}

// From true boxes (perfect perception), the 3D planner puts the cube by
// each of the evaluation's seven relations on a seeded table with two
// distractors, and the rule confirms it. iLQR's cost never rises, and the
// closed loop brings the cube within 1 cm of its carrying goal.
TEST(PlacementTest, PlacesTheHeldCubeByEachRelationFromTrueBoxes) {
  Fixture f;
  for (const char* relation : {"left", "left-behind", "left-front", "right", "right-behind", "right-front", "in"}) {
    auto world = MakeTableWorld(f.robot, f.chain, TableWorldOptions{3, 2}).value();
    ToolController tool(*world, f.chain, 0);
    PlacementOptions options;
    options.seed = 7;
    StatusOr<PlacementReport> report = PlaceHeldObject(tool, relation, TrueView(*world), f.where, options);
    ASSERT_TRUE(report.ok()) << relation << ": " << report.status().message();
    for (size_t i = 1; i < report->costs.size(); ++i) EXPECT_LE(report->costs[i], report->costs[i - 1]) << relation;
    EXPECT_LT(report->reached_error_m, 0.01) << relation;
    EXPECT_LT(report->dynamics_residual, 0.005) << relation;
    const PlacementCheck check = CheckPlacement(*world, 0, 1, relation);
    EXPECT_TRUE(check.success) << relation << ": " << check.verdict;
    EXPECT_EQ(world->held(), -1);
  }
}

TEST(PlacementTest, WhatCannotBeDoneIsSaidAndTheCubeStaysHeld) {
  Fixture f;
  auto world = MakeTableWorld(f.robot, f.chain, TableWorldOptions{0, 0}).value();
  ToolController tool(*world, f.chain, 0);
  TableView seen = TrueView(*world);
  StatusOr<PlacementReport> on = PlaceHeldObject(tool, "on", seen, f.where, PlacementOptions{});
  EXPECT_EQ(on.status().message(), "a bowl takes things in it, not on it");
  StatusOr<PlacementReport> near = PlaceHeldObject(tool, "near", seen, f.where, PlacementOptions{});
  EXPECT_EQ(near.status().code(), StatusCode::kFailedPrecondition);
  seen.anchor_is_bowl = false;
  StatusOr<PlacementReport> in = PlaceHeldObject(tool, "in", seen, f.where, PlacementOptions{});
  EXPECT_EQ(in.status().message(), "only a bowl can have something put in it");
  PlacementOptions cramped;
  cramped.workspace_lo = cramped.workspace_hi = Eigen::Vector2d(0.5, 0.5);  // no room anywhere
  StatusOr<PlacementReport> left = PlaceHeldObject(tool, "left", TrueView(*world), f.where, cramped);
  EXPECT_EQ(left.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(left.status().message().find("within the arm's reach"), std::string::npos) << left.status().message();
  EXPECT_EQ(world->held(), 0);
}

}  // namespace
}  // namespace els
