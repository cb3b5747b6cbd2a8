#include "lang/conllu.h"

#include <gtest/gtest.h>

#include "lang/parser.h"
#include "lang/tree_text.h"

namespace els {
namespace {

TEST(ConlluTest, WritesOneLinePerWordWithHeadsAndObjects) {
  StatusOr<DependencyTree> t = ParseUtterance("the cube in the bowl");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(TreeToConllu(*t, "the cube in the bowl"),
            "# text = the cube in the bowl\n"
            "1\tthe\tthe\tDET\t_\t_\t2\tdet\t_\t_\n"
            "2\tcube\tcube\tNOUN\t_\t_\t0\troot\t_\tObject=1\n"
            "3\tin\tin\tADP\t_\t_\t5\tcase\t_\t_\n"
            "4\tthe\tthe\tDET\t_\t_\t5\tdet\t_\t_\n"
            "5\tbowl\tbowl\tNOUN\t_\t_\t2\tnmod\t_\tObject=2\n");
}

TEST(ConlluTest, RoundTripsEveryKind) {
  for (const char* text :
       {"a red cube is in front of a blue cylinder and in front of a red sphere, the blue cylinder is in front of "
        "the red sphere.",
        "the blue cube to the right of the yellow sphere behind the green cylinder",
        "put the red cube to the left of the green bowl", "a red cube left of a blue sphere and behind a bowl"}) {
    StatusOr<DependencyTree> t = ParseUtterance(text);
    ASSERT_TRUE(t.ok());
    StatusOr<DependencyTree> back = TreeFromConllu(TreeToConllu(*t, text));
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(TreeToText(*back), TreeToText(*t));
    for (size_t w = 0; w < t->words.size(); ++w) {
      EXPECT_EQ(back->words[w].head, t->words[w].head) << text << " word " << w;
      EXPECT_EQ(back->words[w].deprel, t->words[w].deprel);
    }
  }
}

TEST(ConlluTest, TakesTheAttachmentFromTheHeads) {
  // An external parser attached "behind the bowl" to the cube (word 2), not
  // to the nearest noun.
  const char* conllu =
      "1\tthe\t_\tDET\t_\t_\t2\tdet\t_\t_\n"
      "2\tcube\t_\tNOUN\t_\t_\t0\troot\t_\t_\n"
      "3\tleft\t_\tADP\t_\t_\t6\tcase\t_\t_\n"
      "4\tof\t_\tADP\t_\t_\t3\tfixed\t_\t_\n"
      "5\tthe\t_\tDET\t_\t_\t6\tdet\t_\t_\n"
      "6\tball\t_\tNOUN\t_\t_\t2\tnmod\t_\t_\n"
      "7\tbehind\t_\tADP\t_\t_\t9\tcase\t_\t_\n"
      "8\tthe\t_\tDET\t_\t_\t9\tdet\t_\t_\n"
      "9\tbowl\t_\tNOUN\t_\t_\t2\tnmod\t_\t_\n";
  StatusOr<DependencyTree> t = TreeFromConllu(conllu);
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(TreeToText(*t), "(refexp (np 1 the cube (left (np 2 the ball)) (behind (np 3 the bowl))))");
}

TEST(ConlluTest, BadInputNamesTheLine) {
  EXPECT_EQ(TreeFromConllu("1\tthe\t_\n").status().message(), "CoNLL-U line 1: expected 10 tab-separated fields, got 3");
  EXPECT_EQ(TreeFromConllu("2\tthe\t_\tDET\t_\t_\t0\troot\t_\t_\n").status().message(),
            "CoNLL-U line 1: expected word ID 1, got \"2\"");
  EXPECT_EQ(TreeFromConllu("1\tthe\t_\tDET\t_\t_\t2\tdet\t_\t_\n2\tcube\t_\tNOUN\t_\t_\t7\troot\t_\t_\n")
                .status()
                .message(),
            "CoNLL-U line 2: HEAD 7 is past the last word");
  // A cycle: the ball modifies the cube and the cube the ball.
  const char* cycle =
      "1\tthe\t_\tDET\t_\t_\t2\tdet\t_\t_\n"
      "2\tcube\t_\tNOUN\t_\t_\t5\tnmod\t_\t_\n"
      "3\tleft\t_\tADP\t_\t_\t5\tcase\t_\t_\n"
      "4\tthe\t_\tDET\t_\t_\t5\tdet\t_\t_\n"
      "5\tball\t_\tNOUN\t_\t_\t2\tnmod\t_\t_\n";
  EXPECT_FALSE(TreeFromConllu(cycle).ok());
  EXPECT_TRUE(LooksLikeConllu("# text = x\n1\ta\ta\tDET\t_\t_\t2\tdet\t_\t_\n"));
  EXPECT_FALSE(LooksLikeConllu("the cube"));
}

}  // namespace
}  // namespace els
