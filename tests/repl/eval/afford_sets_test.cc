#include "repl/eval/afford_sets.h"

#include <gtest/gtest.h>

#include "lang/parser.h"

namespace els {
namespace {

TEST(AffordSetsTest, AlternatesLabelsAndEveryLineParsesAsADescriptionOfItsObjects) {
  AffordSetOptions options;
  options.count = 10;
  options.min_objects = 5;
  options.max_objects = 7;
  options.seed = 4;
  StatusOr<std::vector<std::string>> lines = MakeAffordSet(options);
  ASSERT_TRUE(lines.ok()) << lines.status().message();
  ASSERT_EQ(lines->size(), 10u);
  for (size_t i = 0; i < lines->size(); ++i) {
    const std::string& line = (*lines)[i];
    const size_t tab = line.find('\t');
    EXPECT_EQ(line.substr(0, tab), i % 2 == 0 ? "affordable" : "impossible");
    StatusOr<DependencyTree> tree = ParseUtterance(line.substr(tab + 1));
    ASSERT_TRUE(tree.ok()) << line << ": " << tree.status().message();
    EXPECT_EQ(tree->kind, UtteranceKind::kDescription);
    EXPECT_GE(tree->objects.size(), 5u) << line;
    EXPECT_LE(tree->objects.size(), 7u) << line;
    EXPECT_GE(tree->relations.size(), tree->objects.size()) << "each object related, and the chain closed";
  }
  EXPECT_EQ(*MakeAffordSet(options), *lines) << "seeded";
  options.seed = 5;
  EXPECT_NE(*MakeAffordSet(options), *lines);
}

TEST(AffordSetsTest, RefusesObjectCountsTheGeneratorCannotMake) {
  AffordSetOptions options;
  options.min_objects = 2;
  EXPECT_EQ(MakeAffordSet(options).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace els
