#include "lang/question.h"

#include <gtest/gtest.h>

#include "lang/tree_text.h"

namespace els {
namespace {

// The kind, attribute or comparison, and each part's tree, on one line.
std::string Read(const char* text) {
  StatusOr<Question> q = ParseQuestion(text);
  if (!q.ok()) return "error: " + q.status().message().substr(0, q.status().message().find('\n'));
  std::string out(Name(q->kind));
  if (!q->attribute.empty()) out += " " + q->attribute;
  if (!q->value.empty()) out += " " + q->value;
  if (!q->comparison.empty()) out += " " + q->comparison;
  for (const DependencyTree& part : q->parts) {
    std::string tree = TreeToText(part);
    std::erase(tree, '\n');
    out += " | " + tree;
  }
  return out;
}

TEST(QuestionTest, ClevrFramesAroundReferringExpressions) {
  EXPECT_EQ(Read("How many red cubes are there?"), "count | (refexp (np 1 red cubes))");
  EXPECT_EQ(Read("What number of things are left of the ball?"),
            "count | (refexp (np 1 things (left (np 2 the ball))))");
  EXPECT_EQ(Read("Are there any cylinders behind the cube?"),
            "exist | (refexp (np 1 any cylinders (behind (np 2 the cube))))");
  EXPECT_EQ(Read("Is there a metal cube?"), "exist | (refexp (np 1 a metal cube))");
  EXPECT_EQ(Read("Are any gray spheres visible?"), "exist | (refexp (np 1 any gray spheres))");
  EXPECT_EQ(Read("What color is the cube left of the ball?"),
            "query color | (refexp (np 1 the cube (left (np 2 the ball))))");
  EXPECT_EQ(Read("What is the size of the cube?"), "query size | (refexp (np 1 the cube))");
  EXPECT_EQ(Read("The tiny thing is what shape?"), "query shape | (refexp (np 1 the tiny thing))");
  EXPECT_EQ(Read("The cube has what color?"), "query color | (refexp (np 1 the cube))");
  EXPECT_EQ(Read("What is the ball made of?"), "query material | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("What material is the ball made of?"), "query material | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("The ball is made of what material?"), "query material | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("How big is the ball?"), "query size | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("what is the large metal thing"), "query shape | (refexp (np 1 the large metal thing))");
  EXPECT_EQ(Read("What colour does the cube have?"), "query color | (refexp (np 1 the cube))");
}

TEST(QuestionTest, TopicsAndComparisons) {
  EXPECT_EQ(Read("There is a red ball; what is its size?"), "query size | (refexp (np 1 a red ball))");
  EXPECT_EQ(Read("There is a ball; how many cubes are left of it?"),
            "count | (refexp (there (np 1 a ball)) (np 2 cubes (left (np 1 it))))");
  EXPECT_EQ(Read("Is the cube the same size as the ball?"),
            "compare size | (refexp (np 1 the cube)) | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("Do the cube left of the ball and the cylinder have the same color?"),
            "compare color | (refexp (np 1 the cube (left (np 2 the ball)))) | (refexp (np 1 the cylinder))");
  EXPECT_EQ(Read("Is the material of the cube the same as the ball?"),
            "compare material | (refexp (np 1 the cube)) | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("Are the cube and the ball made of the same material?"),
            "compare material | (refexp (np 1 the cube)) | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("There is a cube; does it have the same shape as the ball?"),
            "compare shape | (refexp (np 1 a cube)) | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("Are there more cubes than balls?"),
            "compare-count more | (refexp (np 1 cubes)) | (refexp (np 1 balls))");
  EXPECT_EQ(Read("Is the number of cubes less than the number of balls?"),
            "compare-count fewer | (refexp (np 1 cubes)) | (refexp (np 1 balls))");
  // "and" inside the first set: the split is where both parts parse.
  EXPECT_EQ(Read("Are there the same number of cubes that are both left of the ball and behind the cylinder and "
                 "spheres?"),
            "compare-count same | (refexp (np 1 cubes (left (np 2 the ball)) (behind (np 3 the cylinder)))) | "
            "(refexp (np 1 spheres))");
  EXPECT_EQ(Read("Is there anything else of the same color as the cube?"),
            "exist | (refexp (np 1 any other thing (same-color (np 2 the cube))))");
  EXPECT_EQ(Read("Is there another cube that has the same size as the ball?"),
            "exist | (refexp (np 1 an other cube (same-size (np 2 the ball))))");
  EXPECT_EQ(Read("How many other things are there of the same size as the ball?"),
            "count | (refexp (np 1 other things (same-size (np 2 the ball))))");
}

TEST(QuestionTest, WhatPeopleType) {
  EXPECT_EQ(Read("how many balls do you see?"), "count | (refexp (np 1 balls))");
  EXPECT_EQ(Read("how many objects in total?"), "count | (refexp (np 1 objects))");
  EXPECT_EQ(Read("How many cubes are there left of the ball?"),
            "count | (refexp (np 1 cubes (left (np 2 the ball))))");
  EXPECT_EQ(Read("How many things are blue?"), "count | (refexp (np 1 blue things))");
  EXPECT_EQ(Read("How many things are the same colour as the sphere?"),
            "count | (refexp (np 1 things (same-color (np 2 the sphere))))");
  EXPECT_EQ(Read("what's the color of the sphere?"), "query color | (refexp (np 1 the sphere))");
  EXPECT_EQ(Read("is the small cube blue?"), "verify color blue | (refexp (np 1 the small cube))");
  EXPECT_EQ(Read("Is the ball made of metal?"), "verify material metal | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("Is the red thing a cylinder?"), "verify shape cylinder | (refexp (np 1 the red thing))");
  EXPECT_EQ(Read("which object is left of the ball?"),
            "query shape | (refexp (np 1 the object (left (np 2 the ball))))");
  EXPECT_EQ(Read("what is behind the cube?"), "query shape | (refexp (np 1 the thing (behind (np 2 the cube))))");
  EXPECT_EQ(Read("Is anything behind the yellow sphere?"),
            "exist | (refexp (np 1 any thing (behind (np 2 the yellow sphere))))");
  EXPECT_EQ(Read("Is the large cube bigger than the ball?"),
            "compare size larger | (refexp (np 1 the large cube)) | (refexp (np 1 the ball))");
  EXPECT_EQ(Read("Are all the cylinders rubber?"),
            "compare-count same | (refexp (np 1 the cylinders)) | (refexp (np 1 the rubber cylinders))");
}

TEST(QuestionTest, AnswersFromCountsAndValues) {
  auto answer = [](const char* text, std::vector<int> counts, std::vector<std::string> values) {
    return AnswerFrom(ParseQuestion(text).value(), counts, values);
  };
  EXPECT_EQ(answer("How many cubes are there?", {3}, {}), "3");
  EXPECT_EQ(answer("Is there a cube?", {0}, {}), "no");
  EXPECT_EQ(answer("What color is the cube?", {1}, {"red"}), "red");
  EXPECT_EQ(answer("Is the cube red?", {1}, {"red"}), "yes");
  EXPECT_EQ(answer("Is the cube the same size as the ball?", {1, 1}, {"large", "small"}), "no");
  EXPECT_EQ(answer("Is the cube bigger than the ball?", {1, 1}, {"large", "small"}), "yes");
  EXPECT_EQ(answer("Is the cube smaller than the ball?", {1, 1}, {"large", "small"}), "no");
  EXPECT_EQ(answer("Are there fewer cubes than balls?", {1, 2}, {}), "yes");
  EXPECT_EQ(answer("Are there as many cubes as balls?", {2, 2}, {}), "yes");
}

TEST(QuestionTest, ErrorsPointAtTheirColumn) {
  EXPECT_EQ(Read("What color are the cubes?"),
            "error: column 16: \"the cubes\" are several; ask about one (\"the red cube\"), or count them (\"how many ...\")");
  EXPECT_EQ(Read("How many?"), "error: column 9: expected a noun phrase such as \"the red cube\"");
  EXPECT_EQ(ParseQuestion("how many").status().code(), StatusCode::kIncomplete);
  EXPECT_EQ(Read("What is the weather?"), "error: column 13: unknown word \"weather\" (did you mean \"either\"?)");
  EXPECT_EQ(Read("How many cubes? How many balls?"), "error: column 15: one question at a time: \"?\" ends it");
  EXPECT_TRUE(Read("The cube is left of the ball?").starts_with("error: column 1: not a question"));
}

TEST(QuestionTest, LooksLikeQuestion) {
  EXPECT_TRUE(LooksLikeQuestion("the red cube?"));
  EXPECT_TRUE(LooksLikeQuestion("How many cubes"));
  EXPECT_TRUE(LooksLikeQuestion("is there a cube"));
  EXPECT_TRUE(LooksLikeQuestion("there is a ball; what color is it"));
  EXPECT_FALSE(LooksLikeQuestion("the red cube"));
  EXPECT_FALSE(LooksLikeQuestion("Find the cube; the balls behind it"));
  EXPECT_FALSE(LooksLikeQuestion("put the cube left of the ball"));
}

TEST(QuestionTest, ProgramsReadEarlierSteps) {
  const Question q = ParseQuestion("Are there more cubes left of the red ball than cylinders?").value();
  EXPECT_EQ(ProgramText(QuestionProgram(q)),
            "0 scene; 1 filter_shape[cube](0); 2 scene; 3 filter_color[red](2); 4 filter_shape[sphere](3); "
            "5 unique(4); 6 relate[left](5); 7 intersect(1,6); 8 count(7); 9 scene; 10 filter_shape[cylinder](9); "
            "11 count(10); 12 greater_than(8,11)");
  const Question topic = ParseQuestion("There is a ball; what color is the cube behind it?").value();
  EXPECT_EQ(ProgramText(QuestionProgram(topic)),
            "0 scene; 1 filter_shape[cube](0); 2 scene; 3 filter_shape[sphere](2); 4 unique(3); 5 relate[behind](4); "
            "6 intersect(1,5); 7 unique(6); 8 query_color(7)");
}

}  // namespace
}  // namespace els
