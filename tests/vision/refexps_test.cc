#include "vision/refexps.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <numbers>
#include <set>

#include "lang/lexicon.h"
#include "lang/parser.h"
#include "world/generator.h"
#include "world/relations.h"

namespace els {
namespace {

GeneratorOptions EightObjects() {
  GeneratorOptions options;
  options.num_objects = 8;
  return options;
}

TEST(RefexpsTest, EachNamesExactlyItsTarget) {
  int relational = 0, total = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Scene scene = GenerateScene(GeneratorOptions{}, 300 + seed).value();
    std::vector<int> all;
    for (size_t i = 0; i < scene.size(); ++i) all.push_back(static_cast<int>(i));
    for (const Refexp& r : MakeRefexps(scene, all)) {
      const DependencyTree tree = ParseUtterance(r.text).value();
      ASSERT_EQ(tree.kind, UtteranceKind::kReferringExpression) << r.text;
      auto fits = [&](int object, const Object& o) {
        const Attributes& a = tree.objects[object].attributes;
        return (a.shape.empty() || a.shape == Name(o.shape)) && (a.color.empty() || a.color == Name(o.color)) &&
               (a.size.empty() || a.size == Name(o.size)) && (a.material.empty() || a.material == Name(o.material));
      };
      int matching = 0, found = -1;
      for (size_t i = 0; i < scene.size(); ++i) {
        bool ok = fits(0, scene.object(i));
        for (const Relation& rel : tree.relations) {
          bool some = false;
          for (size_t j = 0; j < scene.size(); ++j)
            some |= j != i && fits(1, scene.object(j)) && Holds(rel.name, scene.object(i), scene.object(j));
          ok &= some;
        }
        if (ok) ++matching, found = static_cast<int>(i);
      }
      EXPECT_EQ(matching, 1) << r.text;
      EXPECT_EQ(found, r.target) << r.text;
      // A relational one names its anchor: the one object its second phrase fits.
      EXPECT_EQ(r.anchor >= 0, r.relational) << r.text;
      if (r.relational) {
        int anchors = 0;
        for (size_t j = 0; j < scene.size(); ++j) anchors += fits(1, scene.object(j));
        EXPECT_EQ(anchors, 1) << r.text;
        EXPECT_TRUE(fits(1, scene.object(r.anchor))) << r.text;
        EXPECT_TRUE(Holds(tree.relations[0].name, scene.object(r.target), scene.object(r.anchor))) << r.text;
      }
      relational += r.relational;
      ++total;
    }
  }
  EXPECT_GT(relational, total / 4);
}

TEST(RefexpsTest, TrueReferentsFollowTheRuleAndTheAttributes) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -2.5, 0, 0));
  scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kLarge, Material::kMetal, 0, 0, 0));
  scene.Add(MakeObject(Shape::kSphere, Color::kRed, SizeClass::kSmall, Material::kMetal, 2.5, 0, 0));
  scene.Add(MakeObject(Shape::kCylinder, Color::kYellow, SizeClass::kLarge, Material::kRubber, -1.25, 2.5, 0));
  const std::vector<int> all = {0, 1, 2, 3};
  auto referents = [&](const char* text) { return TrueReferents(ParseUtterance(text).value(), scene, all); };
  EXPECT_EQ(referents("the cubes"), (std::vector<int>{0, 1}));
  EXPECT_EQ(referents("the second cube from the left"), (std::vector<int>{1}));
  EXPECT_EQ(referents("the first one of the thing(s) from behind"), (std::vector<int>{3}));
  EXPECT_EQ(referents("the fifth thing from the left"), (std::vector<int>{}));
  EXPECT_EQ(referents("any other things of the same color as the red cube"), (std::vector<int>{2}));
  EXPECT_EQ(referents("the things that are either the sphere or yellow things"), (std::vector<int>{2, 3}));
  EXPECT_EQ(referents("the things that are both right of the red cube and left of the sphere"), (std::vector<int>{1, 3}));
  EXPECT_EQ(referents("Find the yellow cylinder; the things that are in front of it"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(referents("the cube behind it"), (std::vector<int>{}));
  EXPECT_EQ(referents("the thing closest to the sphere"), (std::vector<int>{1}));
  EXPECT_EQ(referents("the things farthest from the sphere"), (std::vector<int>{0}));
  EXPECT_EQ(referents("the thing closest to the cubes"), (std::vector<int>{}));  // which cube?
  EXPECT_EQ(TrueReferents(ParseUtterance("the cubes").value(), scene, {1, 2}), (std::vector<int>{1}));
}

TEST(RefexpsTest, EveryFamilyIsMadeInItsOwnShape) {
  std::map<std::string, int> made;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Scene scene = GenerateScene(EightObjects(), 500 + seed).value();
    std::vector<int> all;
    for (size_t i = 0; i < scene.size(); ++i) all.push_back(static_cast<int>(i));
    const std::vector<Refexp> refexps = MakeFamilyRefexps(scene, all, seed, 2);
    EXPECT_EQ(refexps, MakeFamilyRefexps(scene, all, seed, 2));  // deterministic
    for (const Refexp& r : refexps) {
      const DependencyTree tree = ParseUtterance(r.text).value();
      ASSERT_EQ(tree.kind, UtteranceKind::kReferringExpression) << r.text;
      ++made[r.family];
      int ordinals = 0, same = 0, alternatives = 0;
      for (const Mention& m : tree.mentions) ordinals += m.ordinal > 0;
      for (const Relation& rel : tree.relations) same += !SameAttribute(rel.name).empty(), alternatives += rel.alternative;
      const size_t spatial = tree.relations.size() - static_cast<size_t>(same);
      if (r.family == "zero_hop") {
        EXPECT_TRUE(ordinals == 1 && tree.relations.empty()) << r.text;
      }
      if (r.family == "one_hop") {
        EXPECT_GE(spatial, 1u) << r.text;
      }
      if (r.family == "two_hop") {
        EXPECT_GE(spatial, 2u) << r.text;
      }
      if (r.family == "three_hop") {
        EXPECT_GE(spatial, 3u) << r.text;
      }
      if (r.family == "same_relate") {
        EXPECT_TRUE(same == 1 && tree.mentions[tree.target].other) << r.text;
      }
      if (r.family == "single_and") {
        EXPECT_GE(tree.mentions[tree.target].modifiers.size(), 2u) << r.text;
      }
      if (r.family == "single_or") {
        EXPECT_EQ(alternatives, 1) << r.text;
      }
    }
  }
  for (const std::string& family : RefexpFamilies()) EXPECT_GE(made[family], 10) << family;
}

TEST(RefexpsTest, QuestionsOfEveryFamilyWithTheirTrueAnswers) {
  std::map<std::string, int> made;
  std::map<std::string, std::set<std::string>> answers;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Scene scene = GenerateScene(EightObjects(), 700 + seed).value();
    std::vector<int> all;
    for (size_t i = 0; i < scene.size(); ++i) all.push_back(static_cast<int>(i));
    const std::vector<MadeQuestion> questions = MakeQuestions(scene, all, seed, 3);
    EXPECT_EQ(questions, MakeQuestions(scene, all, seed, 3));  // deterministic
    for (const MadeQuestion& q : questions) {
      const Question parsed = ParseQuestion(q.text).value();
      EXPECT_EQ(TrueAnswer(parsed, scene, all), q.answer) << q.text;
      const bool compares = q.family == "comparison" || q.family == "compare_integer";
      EXPECT_EQ(parsed.parts.size(), compares ? 2u : 1u) << q.text;
      ++made[q.family];
      answers[q.family].insert(q.answer);
    }
  }
  for (const std::string& family : QuestionFamilies()) {
    EXPECT_GE(made[family], 20) << family;
    EXPECT_GE(answers[family].size(), 2u) << family;  // not one answer for all
  }
}

TEST(RefexpsTest, TrueAnswersCountAndPresuppose) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -1.5, 0, 0));
  scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kSmall, Material::kMetal, 1.5, 0, 0));
  scene.Add(MakeObject(Shape::kSphere, Color::kRed, SizeClass::kSmall, Material::kRubber, 0, 2, 0));
  const std::vector<int> all = {0, 1, 2};
  auto answer = [&](const char* text) { return TrueAnswer(ParseQuestion(text).value(), scene, all); };
  EXPECT_EQ(answer("How many red things are there?"), "2");
  EXPECT_EQ(answer("How many cubes are left of the sphere?"), "1");
  EXPECT_EQ(answer("Is the red cube the same color as the sphere?"), "yes");
  EXPECT_EQ(answer("What is the small cube made of?"), "metal");
  EXPECT_EQ(answer("Are there fewer spheres than cubes?"), "yes");
  EXPECT_EQ(answer("What color is the cube?"), "");                  // two cubes
  EXPECT_EQ(answer("How many things are left of the cylinder?"), "");  // no cylinder
  EXPECT_EQ(TrueAnswer(ParseQuestion("How many red things are there?").value(), scene, {0, 1}), "1");
}

}  // namespace
}  // namespace els
