#include "lang/parser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lang/conllu.h"
#include "lang/lexicon.h"
#include "lang/tree_text.h"

namespace els {
namespace {

struct Case {
  const char* utterance;
  const char* tree;  // canonical text, written by hand
};

class ParserTreeTest : public testing::TestWithParam<Case> {};

TEST_P(ParserTreeTest, GivesTheExactTree) {
  StatusOr<DependencyTree> tree = ParseUtterance(GetParam().utterance);
  ASSERT_TRUE(tree.ok()) << tree.status().message();
  EXPECT_EQ(TreeToText(*tree), GetParam().tree);
  // The canonical text reads back to itself.
  StatusOr<DependencyTree> back = TreeFromText(TreeToText(*tree));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(TreeToText(*back), GetParam().tree);
}

INSTANTIATE_TEST_SUITE_P(
    Utterances, ParserTreeTest,
    testing::Values(
        // Descriptions: clauses by comma, "and", full stop; several relations per subject.
        Case{"a red cube is in front of a blue cylinder and in front of a red sphere, the blue cylinder is in front "
             "of the red sphere.",
             "(description\n  (is (np 1 a red cube) (front (np 2 a blue cylinder)) (front (np 3 a red sphere)))\n"
             "  (is (np 2 the blue cylinder) (front (np 3 the red sphere))))"},
        Case{"a cube is left of a ball. the ball is behind a bowl", 
             "(description\n  (is (np 1 a cube) (left (np 2 a ball)))\n  (is (np 2 the ball) (behind (np 3 a bowl))))"},
        Case{"a cube is left of a ball and a bowl is right of the cube",
             "(description\n  (is (np 1 a cube) (left (np 2 a ball)))\n  (is (np 3 a bowl) (right (np 1 the cube))))"},
        Case{"a cube is left of a ball, and behind a bowl",
             "(description\n  (is (np 1 a cube) (left (np 2 a ball)) (behind (np 3 a bowl))))"},
        // Every relation form.
        Case{"a cube is to the left of a ball", "(description\n  (is (np 1 a cube) (left (np 2 a ball))))"},
        Case{"a cube is to the right of a ball", "(description\n  (is (np 1 a cube) (right (np 2 a ball))))"},
        Case{"a cube is right of a ball", "(description\n  (is (np 1 a cube) (right (np 2 a ball))))"},
        Case{"a cube is behind a ball", "(description\n  (is (np 1 a cube) (behind (np 2 a ball))))"},
        Case{"a cube is left behind a ball", "(description\n  (is (np 1 a cube) (left-behind (np 2 a ball))))"},
        Case{"a cube is left-behind a ball", "(description\n  (is (np 1 a cube) (left-behind (np 2 a ball))))"},
        Case{"a cube is right behind a ball", "(description\n  (is (np 1 a cube) (right-behind (np 2 a ball))))"},
        Case{"a cube is left in front of a ball", "(description\n  (is (np 1 a cube) (left-front (np 2 a ball))))"},
        Case{"a cube is left-front of a ball", "(description\n  (is (np 1 a cube) (left-front (np 2 a ball))))"},
        Case{"a cube is right in front of a ball", "(description\n  (is (np 1 a cube) (right-front (np 2 a ball))))"},
        Case{"a cube is right-front of a ball", "(description\n  (is (np 1 a cube) (right-front (np 2 a ball))))"},
        Case{"a cube is in a bowl", "(description\n  (is (np 1 a cube) (in (np 2 a bowl))))"},
        Case{"a cube is inside a bowl", "(description\n  (is (np 1 a cube) (in (np 2 a bowl))))"},
        Case{"a cube is inside of a bowl", "(description\n  (is (np 1 a cube) (in (np 2 a bowl))))"},
        Case{"a cube is on a ball", "(description\n  (is (np 1 a cube) (on (np 2 a ball))))"},
        Case{"a cube is on top of a ball", "(description\n  (is (np 1 a cube) (on (np 2 a ball))))"},
        // Paraphrases of adjectives and nouns; any adjective order; plurals; capitals.
        Case{"A big grey shiny block is left of a tiny matte ball",
             "(description\n  (is (np 1 a big grey shiny block) (left (np 2 a tiny matte ball))))"},
        Case{"a metallic large cyan thing is behind an object",
             "(description\n  (is (np 1 a metallic large cyan thing) (behind (np 2 an object))))"},
        // Without a copula: relations of the subject, joined by "and".
        Case{"a red cube left of a blue sphere and in front of a green cylinder",
             "(description\n  (np 1 a red cube (left (np 2 a blue sphere)) (front (np 3 a green cylinder))))"},
        Case{"a red cube", "(description\n  (np 1 a red cube))"},
        // Referring expressions: nested modifiers, nearest attachment.
        Case{"the blue cube to the right of the yellow sphere behind the green cylinder",
             "(refexp (np 1 the blue cube (right (np 2 the yellow sphere (behind (np 3 the green cylinder))))))"},
        Case{"the cube left of the ball and behind the bowl",
             "(refexp (np 1 the cube (left (np 2 the ball)) (behind (np 3 the bowl))))"},
        Case{"the cube", "(refexp (np 1 the cube))"},
        // Instructions.
        Case{"put the red cube to the left of the green bowl",
             "(instruction put (np 1 the red cube) (left (np 2 the green bowl)))"},
        Case{"place the cube in the bowl", "(instruction place (np 1 the cube) (in (np 2 the bowl)))"},
        Case{"move the small sphere behind the cylinder.",
             "(instruction move (np 1 the small sphere) (behind (np 2 the cylinder)))"},
        Case{"set the ball on top of the cube left of the bowl",
             "(instruction set (np 1 the ball) (on (np 2 the cube (left (np 3 the bowl)))))"},
        Case{"put the cube behind the ball into the bowl",
             "(instruction put (np 1 the cube) (behind (np 2 the ball (in (np 3 the bowl)))))"},
        // Relative clauses, chained to any depth, attach to the nearest phrase.
        Case{"the red cube that is left of the ball", "(refexp (np 1 the red cube (left (np 2 the ball))))"},
        Case{"the cube left of a ball which is left of a cylinder",
             "(refexp (np 1 the cube (left (np 2 a ball (left (np 3 a cylinder))))))"},
        Case{"The first one of the cylinder(s) from right that are in front of the thing that is behind the brown "
             "cylinder that is behind the second one of the tiny object(s) from front",
             "(refexp (np 1 the first one of the cylinder(s) from right (front (np 2 the thing (behind (np 3 the "
             "brown cylinder (behind (np 4 the second one of the tiny object(s) from front))))))))"},
        // Ordinals, numbers, "both", "other", pronouns.
        Case{"the second cube from the left", "(refexp (np 1 the second cube from the left))"},
        Case{"both cubes", "(refexp (np 1 both cubes))"},
        Case{"the leftmost cube that's behind the ball",
             "(refexp (np 1 the leftmost cube (behind (np 2 the ball))))"},
        Case{"the 2nd sphere on the left", "(refexp (np 1 the 2nd sphere on the left))"},
        Case{"the last cube from the right", "(refexp (np 1 the last cube from the right))"},
        Case{"two red cubes are left of a ball", "(description\n  (is (np 1 two red cubes) (left (np 2 a ball))))"},
        Case{"the other cube", "(refexp (np 1 the other cube))"},
        Case{"a cube is left of a ball and it is behind a cylinder",
             "(description\n  (is (np 1 a cube) (left (np 2 a ball)))\n  (is (np 1 it) (behind (np 3 a cylinder))))"},
        Case{"the cubes that are both left of the ball and behind it",
             "(refexp (np 1 the cubes (left (np 2 the ball)) (behind (np 2 it))))"},
        Case{"put it left of the bowl", "(instruction put (np 1 it) (left (np 2 the bowl)))"},
        // Verbs that only pick up: no goal; a relation is the phrase's own.
        Case{"pick up the blue cylinder", "(instruction pick (np 1 the blue cylinder))"},
        Case{"Pick the cube left of the bowl up.", "(instruction pick (np 1 the cube (left (np 2 the bowl))))"},
        Case{"grab it", "(instruction grab (np 1 it))"},
        Case{"set it down left of the ball", "(instruction set (np 1 it) (left (np 2 the ball)))"},
        Case{"put the second cube from the left in the bowl",
             "(instruction put (np 1 the second cube from the left) (in (np 2 the bowl)))"},
        // Topics, "there is", same-as, either/or, diagonals, above and under.
        Case{"Find the fifth one of the metal thing(s) from front; The second one of the ball(s) from right that are "
             "on the left side of it",
             "(refexp (find (np 1 the fifth one of the metal thing(s) from front)) (np 2 the second one of the ball(s) "
             "from right (left (np 1 it))))"},
        Case{"Look at small thing that is behind the ball; the cube(s) that are in front of it",
             "(refexp (look (np 1 small thing (behind (np 2 the ball)))) (np 3 the cube(s) (front (np 1 it))))"},
        Case{"there is a red cube left of a ball", "(description\n  (there (np 1 a red cube (left (np 2 a ball)))))"},
        Case{"Any other cyan cylinder(s) that have the same size as the second one of the rubber object(s) from left",
             "(refexp (np 1 any other cyan cylinder(s) (same-size (np 2 the second one of the rubber object(s) from "
             "left))))"},
        Case{"Any other things of the same color as the seventh one of the object(s) from left",
             "(refexp (np 1 any other things (same-color (np 2 the seventh one of the object(s) from left))))"},
        Case{"the cubes of the same colour as the ball",
             "(refexp (np 1 the cubes (same-color (np 2 the ball))))"},
        Case{"the spheres made of the same material as the big cylinder",
             "(refexp (np 1 the spheres (same-material (np 2 the big cylinder))))"},
        Case{"The green objects that are either the fourth one of the thing(s) from front or metal cylinder(s)",
             "(refexp (np 1 the green objects (is (np 2 the fourth one of the thing(s) from front)) (or is (np 3 metal "
             "cylinder(s)))))"},
        Case{"The things that are either the first one of the shiny thing(s) from left that are left of the cube or "
             "the ball",
             "(refexp (np 1 the things (is (np 2 the first one of the shiny thing(s) from left (left (np 3 the cube)))) "
             "(or is (np 4 the ball))))"},
        Case{"The sphere(s) that are both in front of the cube and right of the metal cylinder(s)",
             "(refexp (np 1 the sphere(s) (front (np 2 the cube)) (right (np 3 the metal cylinder(s)))))"},
        Case{"a cube is behind and to the left of a ball", "(description\n  (is (np 1 a cube) (left-behind (np 2 a ball))))"},
        Case{"a cube is on the left side of a ball", "(description\n  (is (np 1 a cube) (left (np 2 a ball))))"},
        Case{"a cube is above a ball", "(description\n  (is (np 1 a cube) (on (np 2 a ball))))"},
        Case{"the cube closest to the ball", "(refexp (np 1 the cube (closest (np 2 the ball))))"},
        Case{"the sphere that is farthest from the red cube",
             "(refexp (np 1 the sphere (farthest (np 2 the red cube))))"},
        Case{"a ball is beneath a cube", "(description\n  (is (np 1 a ball) (under (np 2 a cube))))"},
        // Eight objects in one description.
        Case{"a cube is left of a ball, a bowl is behind the ball, a cylinder is right of the bowl, a red cube is in "
             "front of the cylinder, a blue ball is left of the red cube, a green bowl is behind the blue ball, "
             "a small cylinder is right of the green bowl",
             "(description\n  (is (np 1 a cube) (left (np 2 a ball)))\n  (is (np 3 a bowl) (behind (np 2 the ball)))\n"
             "  (is (np 4 a cylinder) (right (np 3 the bowl)))\n  (is (np 5 a red cube) (front (np 4 the cylinder)))\n"
             "  (is (np 6 a blue ball) (left (np 5 the red cube)))\n  (is (np 7 a green bowl) (behind (np 6 the blue ball)))\n"
             "  (is (np 8 a small cylinder) (right (np 7 the green bowl))))"}));

TEST(ParserTest, CoReferenceJoinsMentionsOfOneObject) {
  StatusOr<DependencyTree> t = ParseUtterance("a red cube is left of a ball, the cube is behind a bowl");
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->objects.size(), 3u);
  EXPECT_EQ(t->objects[0].mentions, (std::vector<int>{0, 2}));
  EXPECT_EQ(t->objects[0].attributes.Describe(), "red cube");
  EXPECT_EQ(t->relations.size(), 2u);
  EXPECT_EQ(t->mentions[t->relations[1].subject].object, 0);
  // Refexps and instructions name scene objects: no phrase refers back.
  StatusOr<DependencyTree> r = ParseUtterance("the cube left of the cube");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->objects.size(), 2u);
}

TEST(ParserTest, MoreSpecificMentionPicksItsObject) {
  StatusOr<DependencyTree> t = ParseUtterance("a red cube is left of a cube, the red cube is behind a ball");
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->mentions[2].object, 0);
}

TEST(ParserTest, DependenciesFollowUniversalDependencies) {
  StatusOr<DependencyTree> t = ParseUtterance("put the red cube to the left of the green bowl");
  ASSERT_TRUE(t.ok());
  std::vector<std::string> got;
  for (const Word& w : t->words) got.push_back(w.form + "/" + std::to_string(w.head + 1) + "/" + w.deprel);
  EXPECT_EQ(got, (std::vector<std::string>{"put/0/root", "the/4/det", "red/4/amod", "cube/1/obj", "to/11/case",
                                           "the/5/fixed", "left/5/fixed", "of/5/fixed", "the/11/det", "green/11/amod",
                                           "bowl/1/obl"}));
}

TEST(ParserTest, NewFormsRoundTripThroughCanonicalTextAndConllu) {
  for (const char* text : {"The second one of the ball(s) from right that are on the left side of it",
                           "Find the cube; the balls that are either red things or the second one of the cube(s) from left",
                           "any other things that have the same shape as the cube",
                           "the cubes that are both left of the ball and behind it", "put that one left of the ball",
                           "pick up the cube behind the bowl", "lift the ball up", "put the cube down in the bowl",
                           "a cube is left of the ball that is behind a cylinder and it is in front of a bowl"}) {
    StatusOr<DependencyTree> tree = ParseUtterance(text);
    ASSERT_TRUE(tree.ok()) << text << ": " << tree.status().message();
    const std::string canonical = TreeToText(*tree);
    StatusOr<DependencyTree> conllu = TreeFromConllu(TreeToConllu(*tree, text));
    ASSERT_TRUE(conllu.ok()) << text << ": " << conllu.status().message();
    EXPECT_EQ(TreeToText(*conllu), canonical);
    StatusOr<DependencyTree> back = TreeFromText(canonical);
    ASSERT_TRUE(back.ok()) << back.status().message();
    StatusOr<DependencyTree> again = TreeFromConllu(TreeToConllu(*back, text));
    ASSERT_TRUE(again.ok()) << again.status().message();
    EXPECT_EQ(TreeToText(*again), canonical);
  }
}

TEST(ParserTest, NounPhrasesCarryTheirSetFeatures) {
  StatusOr<DependencyTree> t = ParseUtterance("Find the cube; the second one of any other red ball(s) from the back behind it");
  ASSERT_FALSE(t.ok());  // "any" comes first
  t = ParseUtterance("Find the cube; any other red ball(s) behind it");
  ASSERT_TRUE(t.ok()) << t.status().message();
  const Mention& balls = t->mentions[1];
  EXPECT_TRUE(balls.plural && balls.other && balls.definite);
  EXPECT_EQ(balls.attributes.Describe(), "red sphere");
  const Mention& it = t->mentions[2];
  EXPECT_TRUE(it.pronoun);
  EXPECT_FALSE(it.outside);
  EXPECT_EQ(it.object, t->mentions[0].object);
  t = ParseUtterance("the third cube from the back");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->mentions[0].ordinal, 3);
  EXPECT_EQ(t->mentions[0].from, "behind");
  t = ParseUtterance("the cube behind it");
  ASSERT_TRUE(t.ok());
  EXPECT_TRUE(t->mentions[1].outside);
  t = ParseUtterance("the last cube from the right");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->mentions[0].ordinal, 1);
  EXPECT_EQ(t->mentions[0].from, "left");
  EXPECT_FALSE(ParseUtterance("the leftmost cube from the right").ok());
  t = ParseUtterance("both red cubes");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->mentions[0].count, 2);
}

struct ErrorCase {
  const char* utterance;
  const char* message;
  StatusCode code;
};

class ParserErrorTest : public testing::TestWithParam<ErrorCase> {};

TEST_P(ParserErrorTest, SaysWhereAndWhat) {
  StatusOr<DependencyTree> tree = ParseUtterance(GetParam().utterance);
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.status().message(), GetParam().message);
  EXPECT_EQ(tree.status().code(), GetParam().code);
}

INSTANTIATE_TEST_SUITE_P(
    Errors, ParserErrorTest,
    testing::Values(
        ErrorCase{"a red cyliner", "column 7: unknown word \"cyliner\" (did you mean \"cylinder\" or \"cylinders\"?)\n"
                                   "  a red cyliner\n        ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"a red cube is left of a blue sphere and", 
                  "column 40: expected a noun phrase such as \"a red cube\" after \"and\"\n"
                  "  a red cube is left of a blue sphere and\n                                         ^",
                  StatusCode::kIncomplete},
        ErrorCase{"a red", "column 6: expected a noun (cube, sphere, cylinder, bowl, object or thing) after \"red\"\n  a red\n       ^",
                  StatusCode::kIncomplete},
        ErrorCase{"", "column 1: empty utterance: expected a noun phrase such as \"a red cube\"\n  \n  ^",
                  StatusCode::kIncomplete},
        ErrorCase{"a cube is a ball", "column 11: expected a relation such as \"left of\", \"behind\" or \"in\", got \"a\"\n"
                                      "  a cube is a ball\n            ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"a cube is left of a ball, the cube is behind the bowl",
                  "column 46: \"the bowl\" refers back to no earlier object; introduce it with \"a\" (\"a bowl\")\n"
                  "  a cube is left of a ball, the cube is behind the bowl\n                                               ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"a cube is left of a cube, the cube is behind a ball",
                  "column 27: \"the cube\" is ambiguous: it could be object 1 (cube) or object 2 (cube); say which\n"
                  "  a cube is left of a cube, the cube is behind a ball\n                            ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"the red blue cube", "column 9: a second colour \"blue\" in one noun phrase (already \"red\")\n"
                                       "  the red blue cube\n          ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"the cube! ", "column 9: unexpected character \"!\"\n  the cube! \n          ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"the cube, the ball", "column 11: a referring expression names one object; this starts another "
                                        "(a description introduces its objects with \"a\"; \"find X; the Y behind it\" names a topic first)\n"
                                        "  the cube, the ball\n            ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"put the cube", "column 13: expected where to put it: a relation such as \"left of\" after \"cube\"\n"
                                  "  put the cube\n              ^",
                  StatusCode::kIncomplete},
        ErrorCase{"a cube a ball", "column 8: expected \",\", \"and\" or \".\" between clauses, got \"a\"\n"
                                   "  a cube a ball\n         ^",
                  StatusCode::kInvalidArgument},
        ErrorCase{"a würfel", "column 3: unknown word \"würfel\"\n  a würfel\n    ^", StatusCode::kInvalidArgument},
        ErrorCase{"a cube\x01", "column 7: unexpected character \"\\x01\"\n  a cube \n        ^",
                  StatusCode::kInvalidArgument}));

TEST(ParserTest, LongInputIsCutInTheMessage) {
  std::string text;
  for (int i = 0; i < 10; ++i) text += "the cube left of ";
  text += "the cyl";
  StatusOr<DependencyTree> t = ParseUtterance(text);
  ASSERT_FALSE(t.ok());
  const std::string& m = t.status().message();
  EXPECT_EQ(m.substr(0, 28), "column 175: unknown word \"cy");
  EXPECT_NE(m.find("\n  ..."), std::string::npos);
  EXPECT_LT(m.size(), 250u);
}

TEST(ParserTest, HugeInputFailsCleanly) {
  std::string text;
  while (text.size() < 100000) text += "the cube left of ";
  StatusOr<DependencyTree> t = ParseUtterance(text);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message().substr(0, t.status().message().find('\n')),
            "column 4353: utterance too long: at most 1024 words");
  EXPECT_FALSE(ParseUtterance(std::string(2 << 20, 'a')).ok());
}

TEST(ParserTest, ReadingsListEveryProjectiveAttachment) {
  StatusOr<DependencyTree> t = ParseUtterance("the cube left of the ball behind the bowl");
  ASSERT_TRUE(t.ok());
  const std::vector<DependencyTree> readings = AlternativeReadings(*t);
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(TreeToText(readings[0]), TreeToText(*t));
  EXPECT_EQ(TreeToText(readings[1]), "(refexp (np 1 the cube (left (np 2 the ball)) (behind (np 3 the bowl))))");
  StatusOr<DependencyTree> four = ParseUtterance("the cube left of the ball behind the bowl in front of the sphere");
  EXPECT_EQ(AlternativeReadings(*four).size(), 5u);  // Catalan(3)
}

// The public affordability set: every description parses into its 3 objects,
// 3 relations, and one mention per determiner.
TEST(ParserTest, AffordDevDescriptionsAllParse) {
  const char* env = std::getenv("ELS_EVAL_DIR");
  const std::string path = (env ? std::string(env) : std::string(ELS_SOURCE_DIR) + "/../shared/eval") + "/afford_dev.tsv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  std::ifstream in(path);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const std::string text = line.substr(line.find('\t') + 1);
    StatusOr<DependencyTree> t = ParseUtterance(text);
    ASSERT_TRUE(t.ok()) << text << "\n" << t.status().message();
    EXPECT_EQ(t->kind, UtteranceKind::kDescription);
    EXPECT_EQ(t->objects.size(), 3u) << text;
    EXPECT_EQ(t->relations.size(), 3u) << text;
    size_t determiners = 0;
    for (size_t at = 0; (at = text.find(' ', at)) != std::string::npos; ++at) {
      determiners += text.compare(at, 3, " a ") == 0 || text.compare(at, 5, " the ") == 0;
      determiners -= text.compare(at, 8, " to the ") == 0;  // "to the left of" has no determiner
    }
    determiners += text.starts_with("a ") || text.starts_with("the ");
    EXPECT_EQ(t->mentions.size(), determiners) << text;
    ++n;
  }
  EXPECT_EQ(n, 40);
}

}  // namespace
}  // namespace els
