#include "lang/tree_text.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(TreeTextTest, WrittenTreesReadBackExactly) {
  for (const char* text : {
           "(description\n  (is (np 1 a red cube) (front (np 2 a blue cylinder)))\n  (np 3 a small sphere (left (np 1 the red cube))))",
           "(refexp (np 1 the blue cube (right (np 2 the yellow sphere)) (behind (np 3 the bowl))))",
           "(instruction put (np 1 the red cube) (left-behind (np 2 the green bowl (on (np 3 a cube)))))"}) {
    StatusOr<DependencyTree> t = TreeFromText(text);
    ASSERT_TRUE(t.ok()) << t.status().message();
    EXPECT_EQ(TreeToText(*t), text);
  }
}

TEST(TreeTextTest, ObjectIdsCarryCoReference) {
  StatusOr<DependencyTree> t = TreeFromText("(description (is (np 1 a cube) (left (np 2 a ball))) (is (np 2 the ball) (behind (np 1 the cube))))");
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->objects.size(), 2u);
  EXPECT_EQ(t->objects[1].mentions, (std::vector<int>{1, 2}));
  EXPECT_EQ(t->words.size(), 13u);  // a cube is left of a ball, the ball is behind the cube
}

TEST(TreeTextTest, ErrorsPointIntoTheText) {
  auto message = [](const char* text) { return TreeFromText(text).status().message(); };
  auto first_line = [&](const char* text) {
    const std::string m = message(text);
    return m.substr(0, m.find('\n'));
  };
  EXPECT_EQ(message("(refexp (np 1 the cube (lft (np 2 the ball))))"),
            "column 25: unknown relation \"lft\" (did you mean \"left\"?)\n"
            "  (refexp (np 1 the cube (lft (np 2 the ball))))\n                          ^");
  EXPECT_EQ(first_line("(refexp (np 2 the cube))"),
            "column 13: objects are numbered in order of first mention: expected at most 1, got 2");
  EXPECT_EQ(TreeFromText("(refexp (np 1 the cube)").status().code(), StatusCode::kIncomplete);
  EXPECT_EQ(first_line("(description (is (np 1 a red cube) (left (np 1 the blue cube))))"),
            "column 48: object 1 is red in one mention and blue in another");
  EXPECT_EQ(first_line("(poem (np 1 a cube))"), "column 2: expected description, refexp or instruction, got \"poem\"");
  EXPECT_EQ(first_line("(refexp (np 1 cube the))"), "column 20: the noun ends the noun phrase, got \"the\" after it");
  EXPECT_EQ(first_line("(refexp (np 1 the red))"), "column 19: expected a noun (cube, sphere, cylinder, bowl, object or thing)");
}

TEST(TreeTextTest, HugeObjectNumbersAreAnErrorNotAnOverflow) {  // found by the fuzzer
  EXPECT_EQ(TreeFromText("(refexp (np 17777777777777777777 the cube))").status().code(), StatusCode::kInvalidArgument);
}

TEST(TreeTextTest, RecognisesWrittenTrees) {
  EXPECT_TRUE(LooksLikeTreeText("  (refexp"));
  EXPECT_FALSE(LooksLikeTreeText("the cube"));
}

}  // namespace
}  // namespace els
