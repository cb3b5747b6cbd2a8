#include "repl/eval/proposal_eval.h"

#include <gtest/gtest.h>

#include <numeric>

#include "tests/repl/eval/eval_data.h"

namespace els {
namespace {

TEST(ProposalEvalTest, FindsTheObjectsOfRgbdViews) {
  const std::vector<ViewFiles> views = EvalTestViews();
  ASSERT_EQ(views.size(), 8u);  // two test scenes, four views each
  int objects = 0;
  for (const ViewFiles& v : views) objects += static_cast<int>(LoadView(v).value().Visible().size());
  ProposalEvalOptions options;
  options.list_misses = true;
  int progress_calls = 0;
  EvalHooks hooks;
  hooks.progress = [&](std::string_view, int done, int total) {
    EXPECT_EQ(done, progress_calls++);
    EXPECT_EQ(total, 8);
  };
  StatusOr<ProposalEval> result = EvaluateProposals(views, options, hooks);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(progress_calls, 8);
  EXPECT_EQ(result->views, 8);
  EXPECT_EQ(result->objects, objects);
  EXPECT_GE(result->ap_3d, 0.9);
  EXPECT_GE(result->ap_2d, 0.9);
  EXPECT_GE(result->proposals, static_cast<size_t>(result->recall_3d * objects));
  // Every miss is counted by its view's elevation, and no miss is a hit.
  int by_elevation = 0;
  for (const auto& [elevation, n] : result->misses_by_elevation) by_elevation += n;
  EXPECT_EQ(by_elevation, static_cast<int>(result->misses.size()));
  for (const ProposalMiss& m : result->misses) {
    EXPECT_LT(m.best_iou, 0.5);
    EXPECT_GT(m.object, 0);
  }
  // Recall is the share of objects a proposal covers at IoU 0.5; a miss has none.
  EXPECT_LE(static_cast<double>(result->misses.size()), (1 - result->recall_3d) * objects + 1e-9);
}

TEST(ProposalEvalTest, ColourAloneIsEvaluatedToo) {
  ProposalEvalOptions options;
  options.sensing = Sensing::kRgb;
  StatusOr<ProposalEval> result = EvaluateProposals(EvalTestViews(), options, EvalHooks{});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_GT(result->ap_3d, 0.5);
  EXPECT_TRUE(result->misses.empty());  // not asked for
}

// A lifting hook replaces the fusion: one that fuses the depth it is given
// scores colour-alone views as RGB-D fusion does, and one that paints
// nothing finds nothing; with colour alone it is given no depth.
TEST(ProposalEvalTest, ALiftingHookLiftsEachViewInsteadOfTheRules) {
  const StatusOr<ProposalEval> rgbd = EvaluateProposals(EvalTestViews(), {}, EvalHooks{});
  ASSERT_TRUE(rgbd.ok());
  ProposalEvalOptions rgb;
  rgb.sensing = Sensing::kRgb;
  EvalHooks hooks;
  int lifted = 0;
  hooks.lift = [&](const ImageRgb8& image, const ImageDepth& depth, const Camera& camera, FeatureMap& map) {
    ++lifted;
    EXPECT_TRUE(depth.pixels.empty());
    EXPECT_EQ(map.views(), 0);
    return map.Fuse(image, LoadView(EvalTestViews()[static_cast<size_t>(lifted - 1)]).value().depth, camera);
  };
  const StatusOr<ProposalEval> hooked = EvaluateProposals(EvalTestViews(), rgb, hooks);
  ASSERT_TRUE(hooked.ok()) << hooked.status().message();
  EXPECT_EQ(lifted, 8);
  EXPECT_EQ(hooked->ap_3d, rgbd->ap_3d);
  EXPECT_EQ(hooked->proposals, rgbd->proposals);
  hooks.lift = [](const ImageRgb8&, const ImageDepth&, const Camera&, FeatureMap&) { return Status::Ok(); };
  EXPECT_EQ(EvaluateProposals(EvalTestViews(), rgb, hooks)->proposals, 0u);
}

TEST(ProposalEvalTest, StopsWhenInterruptedAndReportsAMissingView) {
  EvalHooks hooks;
  hooks.interrupted = [] { return true; };
  EXPECT_EQ(EvaluateProposals(EvalTestViews(), {}, hooks).status().code(), StatusCode::kInterrupted);
  const std::vector<ViewFiles> missing{{EvalTestSplit() + "/000004", "az999_el99"}};
  EXPECT_FALSE(EvaluateProposals(missing, {}, EvalHooks{}).ok());
}

}  // namespace
}  // namespace els
