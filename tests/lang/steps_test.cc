#include "lang/steps.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(StepsTest, SplitsAtAVerbAfterASeparator) {
  const std::string blank(35, ' ');
  EXPECT_EQ(SplitSteps("put the red cube in the bowl, then put the blue cube left of it"),
            (std::vector<std::string>{"put the red cube in the bowl" + blank, blank + "put the blue cube left of it"}));
  EXPECT_EQ(SplitSteps("pick up the cylinder. put it behind the bowl."),
            (std::vector<std::string>{"pick up the cylinder" + std::string(25, ' '),
                                      std::string(22, ' ') + "put it behind the bowl."}));
  EXPECT_EQ(SplitSteps("Grab the ball and then Move it left of the cube; place the cube in the bowl").size(), 3u);
}

TEST(StepsTest, KeepsOneInstructionWhole) {
  // "and" joins relations; a period ends the instruction; no verb follows.
  for (const char* text : {"put the cube left of the ball and behind the bowl", "put the cube in the bowl.",
                           "the cube left of the ball, then the sphere", "there is a cube; put it in the bowl", ""})
    EXPECT_EQ(SplitSteps(text), std::vector<std::string>{text}) << text;
}

TEST(StepsTest, BlanksOneSpaceACharacter) {
  // Columns count characters: a two-byte character outside a step is one space.
  EXPECT_EQ(SplitSteps("put the cube in the bowl, then lift it \xc3\xa9")[0], "put the cube in the bowl                ");
}

}  // namespace
}  // namespace els
