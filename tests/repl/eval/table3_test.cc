#include "repl/eval/table3.h"

#include <gtest/gtest.h>

#include "control/table_world.h"
#include "tests/repl/eval/eval_data.h"
#include "vision/renderer.h"
#include "world/arm_world.h"

namespace els {
namespace {

TEST(Table3Test, RunsEachRelationSpaceAndTrialOnce) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const WhereModel where2d = ReadShippedModel<WhereModel>("where2d.json");
  const InstructionModels models3d{&ShippedWhat(), &ShippedWhere(), &ShippedWhere()};
  const InstructionModels models2d{&ShippedWhat(), &ShippedWhere(), &where2d};
  Table3Options options;
  options.trials = 1;
  options.distractors = 1;
  options.relations = {"left", "in"};
  std::vector<Table3Trial> heard;
  StatusOr<Table3> table = RunTable3(robot, chain, *renderer, models3d, models2d, options, EvalHooks{},
                                     [&](const Table3Trial& t) { heard.push_back(t); });
  ASSERT_TRUE(table.ok()) << table.status().message();
  ASSERT_EQ(table->trials.size(), 4u);  // 2 relations x 2 spaces x 1 trial
  ASSERT_EQ(heard.size(), 4u);
  EXPECT_EQ(table->trials[0].relation, "left");
  EXPECT_EQ(table->trials[0].space, Space::k3d);
  EXPECT_EQ(table->trials[1].space, Space::k2d);
  EXPECT_EQ(table->trials[3].relation, "in");
  int successes = 0;
  for (const Table3Trial& t : table->trials) {
    EXPECT_FALSE(t.outcome.empty());
    successes += t.success;
  }
  EXPECT_EQ(table->Successes(Space::k3d) + table->Successes(Space::k2d), successes);
  EXPECT_EQ(table->Successes("left", Space::k3d), table->trials[0].success ? 1 : 0);
  EXPECT_TRUE(table->trials[0].success) << table->trials[0].outcome;  // the 3D planner, as Table 3 shows
  EXPECT_GT(table->slowest_seconds, 0);
  ASSERT_NE(table->last_world, nullptr);
  EXPECT_EQ(Table3Relations().size(), 7u);
}

// Pick and place: each shape to the bowl, to another object and on a cube;
// "in" only for the bowl.
TEST(Table3Test, PickAndPlaceRunsEachGroup) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const InstructionModels models{&ShippedWhat(), &ShippedWhere(), &ShippedWhere()};
  Table3Options options;
  options.trials = 1;
  options.pick_and_place = true;
  options.spaces = {Space::k3d};
  options.shapes = {Shape::kCylinder};
  options.relations = {"left", "in"};
  StatusOr<Table3> table = RunTable3(robot, chain, *renderer, models, models, options, EvalHooks{}, {});
  ASSERT_TRUE(table.ok()) << table.status().message();
  ASSERT_EQ(table->trials.size(), 4u);  // left and in of the bowl, left of the object, on the cube
  EXPECT_EQ(table->GroupTrials("cylinder / bowl", Space::k3d), 2);
  EXPECT_EQ(table->GroupTrials("cylinder / object", Space::k3d), 1);
  EXPECT_EQ(table->GroupTrials("cylinder / on a cube", Space::k3d), 1);
  EXPECT_EQ(table->trials[3].relation, "on");
  for (const Table3Trial& t : table->trials) {
    EXPECT_TRUE(t.success) << t.group << " " << t.relation << ": " << t.outcome;
    EXPECT_TRUE(t.judged);
  }
  EXPECT_GE(table->Agreements(Space::k3d), 2);
  EXPECT_EQ(table->Judged(Space::k3d), 4);
  EXPECT_EQ(table->GraspFailures(Space::k3d), 0);
  options.distractors = 0;  // nothing else to put things by
  EXPECT_EQ(RunTable3(robot, chain, *renderer, models, models, options, EvalHooks{}, {}).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(Table3Test, StopsWhenInterrupted) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const InstructionModels models{&ShippedWhat(), &ShippedWhere(), &ShippedWhere()};
  EvalHooks hooks;
  hooks.interrupted = [] { return true; };
  EXPECT_EQ(RunTable3(robot, chain, *renderer, models, models, {}, hooks, {}).status().code(), StatusCode::kInterrupted);
}

}  // namespace
}  // namespace els
