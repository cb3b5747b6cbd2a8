#include "repl/eval/clevr_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "lang/base/file.h"
#include "tests/repl/eval/eval_data.h"
#include "tests/temp_path.h"

namespace els {
namespace {

namespace fs = std::filesystem;

const std::string kPublic = [] {
  const char* env = std::getenv("ELS_EVAL_DIR");
  return (env ? env : std::string(ELS_SOURCE_DIR) + "/../shared/eval") + "/clevr_public";
}();

TEST(ClevrEvalTest, GroundsEveryLineOfThePublicRenders) {
  if (!fs::exists(kPublic)) GTEST_SKIP() << kPublic << " is not here";
  const std::string lines = ReadFile(kPublic + "/refexps.tsv").value();
  const int expected = static_cast<int>(std::count(lines.begin(), lines.end(), '\n'));
  StatusOr<ClevrEval> result = EvaluateClevr(kPublic, "refexps.tsv", Sensing::kRgbd, ShippedWhat(), ShippedWhere(), EvalHooks{});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result->total, expected);
  EXPECT_EQ(result->right + static_cast<int>(result->wrong.size()), result->total);
  for (const std::string& w : result->wrong) EXPECT_TRUE(w.starts_with(kPublic + "/refexps.tsv:")) << w;
}

TEST(ClevrEvalTest, AMalformedLineNamesItsLine) {
  if (!fs::exists(kPublic)) GTEST_SKIP() << kPublic << " is not here";
  const fs::path dir = TempPath("clevr_bad");
  fs::create_directories(dir);
  fs::copy_file(kPublic + "/scenes.json", dir / "scenes.json", fs::copy_options::overwrite_existing);
  ASSERT_TRUE(WriteFile((dir / "refexps.tsv").string(), "0\t3\trelation\n").ok());
  StatusOr<ClevrEval> result = EvaluateClevr(dir.string(), "refexps.tsv", Sensing::kRgbd, ShippedWhat(), ShippedWhere(), EvalHooks{});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().message(),
            (dir / "refexps.tsv").string() + ":1: expected image TAB target TAB family TAB expression");
  ASSERT_TRUE(WriteFile((dir / "refexps.tsv").string(), "\n99\t0\tattributes\tthe cube\n").ok());
  result = EvaluateClevr(dir.string(), "refexps.tsv", Sensing::kRgbd, ShippedWhat(), ShippedWhere(), EvalHooks{});
  EXPECT_EQ(result.status().message(), (dir / "refexps.tsv").string() + ":2: bad image or target index");
}

TEST(ClevrEvalTest, AFolderWithoutScenesIsAnError) {
  StatusOr<ClevrEval> result =
      EvaluateClevr(TempPath("no_such_clevr").string(), "refexps.tsv", Sensing::kRgbd, ShippedWhat(), ShippedWhere(), EvalHooks{});
  EXPECT_EQ(result.status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace els
