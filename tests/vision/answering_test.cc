#include "vision/answering.h"

#include <gtest/gtest.h>

#include "tests/vision/what_helpers.h"
#include "tests/world/test_models.h"
#include "vision/refexps.h"
#include "world/generator.h"

namespace els {
namespace {

class AnsweringTest : public ::testing::Test {
 protected:
  AnsweringTest() {
    scene_.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -1.5, 0, 0.3));
    scene_.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kLarge, Material::kRubber, 1.5, 0, 0.2));
    scene_.Add(MakeObject(Shape::kSphere, Color::kYellow, SizeClass::kSmall, Material::kMetal, 0, 2, 0));
    FuseRendered(scene_, {0, 40}, map_);
    for (const Object& o : scene_.objects()) boxes_.push_back(o.box);
    read_ = ReadInMap(boxes_, map_);
  }

  Answer Ask(const char* text) {
    question_ = ParseQuestion(text).value();
    return AnswerQuestion(question_, boxes_, read_.features, TestWhatModel(), TestWhereModel(), {}).value();
  }
  // The answer, and that the scene's truth agrees with it.
  std::string Checked(const char* text) {
    const Answer a = Ask(text);
    EXPECT_EQ(a.text, TrueAnswer(question_, scene_, {0, 1, 2})) << text;
    EXPECT_GE(a.confidence, 0.0);
    EXPECT_LE(a.confidence, 1.0);
    return a.text;
  }

  Scene scene_;
  FeatureMap map_;
  std::vector<Box> boxes_;
  CandidateReadings read_;
  Question question_;
};

TEST_F(AnsweringTest, EachKindOfQuestion) {
  EXPECT_EQ(Checked("How many cubes are there?"), "2");
  EXPECT_EQ(Checked("How many cubes are left of the sphere?"), "1");
  EXPECT_EQ(Checked("Is there a red cube?"), "yes");
  EXPECT_EQ(Checked("Are there any cylinders?"), "no");
  EXPECT_EQ(Checked("What color is the cube left of the sphere?"), "red");
  EXPECT_EQ(Checked("What is the yellow thing made of?"), "metal");
  EXPECT_EQ(Checked("There is a yellow thing; what shape is it?"), "sphere");
  EXPECT_EQ(Checked("Is the red cube the same size as the blue cube?"), "yes");
  EXPECT_EQ(Checked("Do the red cube and the sphere have the same color?"), "no");
  EXPECT_EQ(Checked("Are there more cubes than spheres?"), "yes");
  EXPECT_EQ(Checked("Is the number of spheres the same as the number of red things?"), "yes");
  EXPECT_EQ(Checked("How many other things are the same size as the red cube?"), "1");
}

TEST_F(AnsweringTest, EvidenceNamesTheCandidates) {
  const Answer a = Ask("How many cubes are left of the sphere?");
  ASSERT_EQ(a.evidence.size(), 2u);
  EXPECT_EQ(a.evidence[0].role, "\"the sphere\"");
  EXPECT_EQ(a.evidence[0].candidate, 2);
  EXPECT_EQ(a.evidence[0].reading, "small yellow metal sphere");
  EXPECT_EQ(a.evidence[1].role, "counted");
  EXPECT_EQ(a.evidence[1].candidate, 0);
  EXPECT_EQ(a.referents, std::vector<int>{0});
}

TEST_F(AnsweringTest, FalsePremiseAndAmbiguityGiveNoAnswer) {
  const Answer premise = Ask("What color is the cube left of the cylinder?");
  EXPECT_EQ(premise.text, "");
  EXPECT_EQ(premise.problem, "nothing is \"the cylinder\"");
  const Answer empty = Ask("What color is the cube behind the sphere?");
  EXPECT_EQ(empty.text, "");
  EXPECT_EQ(empty.problem, "nothing is \"the cube behind the sphere\"");
  const Answer tie = Ask("What color is the cube?");
  EXPECT_TRUE(tie.cannot_tell);
  EXPECT_EQ(tie.text, "");
  EXPECT_NE(tie.doubt.find("could be candidate"), std::string::npos) << tie.doubt;
  // Both cubes are large: the tie does not matter.
  const Answer same = Ask("What size is the cube?");
  EXPECT_FALSE(same.cannot_tell);
  EXPECT_EQ(same.text, "large");
}

TEST_F(AnsweringTest, ItNamesTheDiscourse) {
  question_ = ParseQuestion("What color is it?").value();
  GroundingOptions options;
  options.discourse = {1};
  const Answer a = AnswerQuestion(question_, boxes_, read_.features, TestWhatModel(), TestWhereModel(), options).value();
  EXPECT_EQ(a.text, "blue");
  EXPECT_FALSE(AnswerQuestion(question_, boxes_, read_.features, TestWhatModel(), TestWhereModel(), {}).ok());
}

}  // namespace
}  // namespace els
