#include "vision/refexps.h"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "lang/parser.h"
#include "world/generator.h"
#include "world/relations.h"

namespace els {
namespace {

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

}  // namespace
}  // namespace els
