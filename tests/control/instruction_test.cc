#include "control/instruction.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "control/table_world.h"
#include "lang/base/file.h"
#include "lang/parser.h"
#include "vision/renderer.h"
#include "vision/what_model.h"
#include "world/arm_world.h"
#include "world/where_model.h"

namespace els {
namespace {

template <typename Model>
Model Shipped(const std::string& name) {
  const std::string path = std::string(ELS_SOURCE_DIR) + "/models/" + name;
  return Model::FromJson(ReadFile(path).value(), path).value();
}

struct Fixture {
  Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  KinematicChain chain = ChainOf(robot);
  WhatModel what = Shipped<WhatModel>("what.json");
  WhereModel where = Shipped<WhereModel>("where.json");
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  InstructionModels Models() const { return {&what, &where, &where}; }
};

TEST(InstructionTest, PerceivesGroundsAndPlacesTheHeldCube) {
  Fixture f;
  auto world = MakeTableWorld(f.robot, f.chain, {2, 1}).value();
  world->Step(24);
  const DependencyTree tree = ParseUtterance("put the red cube left of the green bowl").value();
  std::vector<std::string> said;
  InstructionOptions options;
  options.say = [&](const std::string& line) { said.push_back(line); };
  int steps = 0;
  options.after_step = [&] {
    ++steps;
    return Status::Ok();
  };
  FeatureMap map(RobotMapGrid());
  InstructionReport report;
  const Status s = FollowInstruction(*world, f.chain, *f.renderer, tree, f.Models(), options, map, report);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(report.relation, "left");
  EXPECT_TRUE(report.perceived.starts_with("perceived: \"the red cube\" in the gripper")) << report.perceived;
  ASSERT_FALSE(said.empty());
  EXPECT_EQ(said[0], report.perceived);
  EXPECT_EQ(said.size(), report.steps.size() + 1);  // each step's line, indented
  EXPECT_GT(steps, 0);
  EXPECT_EQ(map.views(), 1);
  EXPECT_EQ(report.rgb.width, report.camera.width);
  // The anchor was grounded on the bowl (object 1 of the table).
  const Box bowl = world->CurrentScene().object(1).box;
  EXPECT_LT((report.anchor.center - bowl.center).head<2>().norm(), 0.5);
  EXPECT_TRUE(report.check.success) << report.check.verdict;
  EXPECT_TRUE(report.seen.success) << report.seen.verdict;
  EXPECT_TRUE(report.seen.verdict.starts_with("D_S ")) << report.seen.verdict;
  EXPECT_LT(report.final_position.x(), bowl.center.x());
}

TEST(InstructionTest, PicksUpThenPutsWhatItHoldsInTheBowl) {
  Fixture f;
  auto world = MakeTableWorld(f.robot, f.chain, {0, 2, true}).value();
  world->Step(24);
  FeatureMap map(RobotMapGrid());
  InstructionReport picked;
  Status s = FollowInstruction(*world, f.chain, *f.renderer, ParseUtterance("pick up the red cube").value(), f.Models(),
                               {}, map, picked);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(picked.relation, "");
  EXPECT_EQ(picked.grasps, 1);
  EXPECT_EQ(world->held(), 0);
  EXPECT_TRUE(picked.check.success) << picked.check.verdict;
  EXPECT_TRUE(picked.seen.success) << picked.seen.verdict;
  InstructionReport again;
  s = FollowInstruction(*world, f.chain, *f.renderer, ParseUtterance("grab the red cube").value(), f.Models(), {}, map,
                        again);
  EXPECT_EQ(s.message(), "\"the red cube\" is in the hand already");
  // "it" is what was picked; in the bowl, perception finds it where the hand let go.
  InstructionOptions options;
  options.discourse = {picked.placed};
  InstructionReport placed;
  s = FollowInstruction(*world, f.chain, *f.renderer, ParseUtterance("put it in the bowl").value(), f.Models(), options,
                        map, placed);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(placed.grasps, 0);
  EXPECT_TRUE(placed.check.success) << placed.check.verdict;
  EXPECT_TRUE(placed.seen.success) << placed.seen.verdict << placed.perceived;
  EXPECT_EQ(world->held(), -1);
}

// A grasp that slips (the fingers squeeze with 0.2 N while `weak` says so)
// is seen; the table is perceived again and the grasp tried once more.
TEST(InstructionTest, RetriesAGraspThatSlipped) {
  Fixture f;
  for (const int weak_grasps : {1, 2}) {
    auto world = MakeTableWorld(f.robot, f.chain, {0, 2, true}).value();
    world->Step(24);
    FeatureMap map(RobotMapGrid());
    InstructionReport report;
    InstructionOptions options;
    options.after_step = [&] {
      if (report.grasps <= weak_grasps && world->FingerGap() < 0.06) world->SetFingers(0, 0.2);
      return Status::Ok();
    };
    const Status s = FollowInstruction(*world, f.chain, *f.renderer,
                                       ParseUtterance("put the red cube left of the bowl").value(), f.Models(), options,
                                       map, report);
    EXPECT_EQ(report.grasps, 2);
    if (weak_grasps == 1) {
      ASSERT_TRUE(s.ok()) << s.message();
      EXPECT_TRUE(report.check.success) << report.check.verdict;
      ASSERT_GE(report.steps.size(), 2u);
      EXPECT_EQ(report.steps[0], "grasp 1: it slipped out of the fingers (41 N)");
    } else {
      EXPECT_EQ(s.message(), "the grasp failed twice: it slipped out of the fingers");
    }
  }
}

TEST(InstructionTest, SaysWhatItCannotDo) {
  Fixture f;
  auto world = MakeTableWorld(f.robot, f.chain, {0, 0}).value();
  world->Step(24);
  FeatureMap map(RobotMapGrid());
  InstructionReport report;
  const DependencyTree refexp = ParseUtterance("the red cube").value();
  Status s = FollowInstruction(*world, f.chain, *f.renderer, refexp, f.Models(), {}, map, report);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(report.perceived.empty());
  // The bowl is on the table and the hand holds the cube.
  const DependencyTree wrong = ParseUtterance("put the green bowl left of the red cube").value();
  s = FollowInstruction(*world, f.chain, *f.renderer, wrong, f.Models(), {}, map, report);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(s.message().find("the hand is full"), std::string::npos) << s.message();
  EXPECT_EQ(map.views(), 1);  // it did look
  EXPECT_EQ(world->held(), 0);
}

}  // namespace
}  // namespace els
