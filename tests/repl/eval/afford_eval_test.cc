#include "repl/eval/afford_eval.h"

#include <gtest/gtest.h>

#include "lang/base/file.h"
#include "tests/repl/eval/eval_data.h"
#include "tests/temp_path.h"

namespace els {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name).string();
  EXPECT_TRUE(WriteFile(path, text).ok());
  return path;
}

TEST(AffordEvalTest, CountsRightAndNamesTheLinesJudgedAgainstTheirLabel) {
  const std::string path = Write("afford.tsv",
                                 "affordable\ta cube is left of a ball\n"
                                 "\n"
                                 "impossible\ta cube is left of a ball, the ball is left of the cube\n"
                                 "impossible\ta small cube is in a large bowl\n");  // labelled wrong on purpose
  StatusOr<std::vector<LabelledDescription>> items = ReadLabelledDescriptions(path);
  ASSERT_TRUE(items.ok()) << items.status().message();
  ASSERT_EQ(items->size(), 3u);
  EXPECT_EQ((*items)[2].line, 4);  // the empty line is counted, not kept
  const CanvasSpace space = Space3d(ShippedWhere(), ShippedSize(), 0.5);
  StatusOr<AffordEval> result = EvaluateAffordability(*items, space, AffordOptions{}, EvalHooks{});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result->total, 3);
  EXPECT_EQ(result->right, 2);
  EXPECT_EQ(result->wrong_lines, std::vector<int>{4});
}

TEST(AffordEvalTest, ABadLineNamesTheFileAndLine) {
  const std::string path = Write("bad.tsv", "affordable\ta cube is left of a ball\nmaybe\ta cube\n");
  StatusOr<std::vector<LabelledDescription>> items = ReadLabelledDescriptions(path);
  ASSERT_FALSE(items.ok());
  EXPECT_EQ(items.status().message(), path + ":2: expected affordable|impossible TAB description");
  const std::string typo = Write("typo.tsv", "affordable\ta cube is lft of a ball\n");
  items = ReadLabelledDescriptions(typo);
  ASSERT_FALSE(items.ok());
  EXPECT_TRUE(items.status().message().starts_with(typo + ":1: ")) << items.status().message();
}

TEST(AffordEvalTest, StopsWhenInterrupted) {
  const std::string path = Write("one.tsv", "affordable\ta cube is left of a ball\n");
  const std::vector<LabelledDescription> items = ReadLabelledDescriptions(path).value();
  EvalHooks hooks;
  hooks.interrupted = [] { return true; };
  StatusOr<AffordEval> result =
      EvaluateAffordability(items, Space3d(ShippedWhere(), ShippedSize(), 0.5), AffordOptions{}, hooks);
  EXPECT_EQ(result.status().code(), StatusCode::kInterrupted);
}

}  // namespace
}  // namespace els
