#include "repl/eval/grounding_eval.h"

#include <gtest/gtest.h>

#include <numeric>

#include "tests/repl/eval/eval_data.h"
#include "vision/refexps.h"

namespace els {
namespace {

// The expressions the harness makes, by kind, counted independently.
std::pair<int, int> ExpressionCounts(const std::vector<ViewFiles>& views) {
  int attributes = 0, relations = 0;
  for (const ViewFiles& v : views) {
    const LoadedView view = LoadView(v).value();
    for (const Refexp& r : MakeRefexps(view.scene, view.Visible())) (r.relational ? relations : attributes) += 1;
  }
  return {attributes, relations};
}

TEST(GroundingEvalTest, CountsEveryExpressionAndGroundsMostFromTrueBoxes) {
  const std::vector<ViewFiles> views = EvalTestViews();
  const auto [attributes, relations] = ExpressionCounts(views);
  ASSERT_GT(attributes, 0);
  ASSERT_GT(relations, 0);
  GroundingEvalOptions options;
  options.candidates = Candidates::kTrueBoxes;
  StatusOr<GroundingEval> result = EvaluateGrounding(views, options, ShippedWhat(), ShippedWhere(), EvalHooks{});
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_EQ(result->views, 8);
  EXPECT_EQ(result->attributes.total, attributes);
  EXPECT_EQ(result->relations.total, relations);
  const GroundingTally all = result->All();
  EXPECT_EQ(all.total, attributes + relations);
  // Every expression is answered or withheld, and a withheld one has a cause.
  EXPECT_EQ(all.answered + result->ambiguous + result->nothing_fits, all.total);
  EXPECT_EQ(std::accumulate(result->why.begin(), result->why.end(), 0), result->nothing_fits);
  EXPECT_GE(all.F1(), 0.9);
  EXPECT_LE(all.right, all.answered);
}

TEST(GroundingEvalTest, TheBaselineIsWorseOnRelations) {
  GroundingEvalOptions options;
  options.space = Space::k2d;
  options.candidates = Candidates::kTrueBoxes;
  const WhatModel what2d = ReadShippedModel<WhatModel>("what2d.json");
  const WhereModel where2d = ReadShippedModel<WhereModel>("where2d.json");
  StatusOr<GroundingEval> flat = EvaluateGrounding(EvalTestViews(), options, what2d, where2d, EvalHooks{});
  ASSERT_TRUE(flat.ok()) << flat.status().message();
  options.space = Space::k3d;
  StatusOr<GroundingEval> deep = EvaluateGrounding(EvalTestViews(), options, ShippedWhat(), ShippedWhere(), EvalHooks{});
  ASSERT_TRUE(deep.ok());
  EXPECT_EQ(flat->relations.total, deep->relations.total);
  EXPECT_LT(flat->relations.F1(), deep->relations.F1());
}

TEST(GroundingEvalTest, TalliesFollowTheirDefinitions) {
  const GroundingTally t{10, 8, 6};
  EXPECT_DOUBLE_EQ(t.Precision(), 0.75);
  EXPECT_DOUBLE_EQ(t.Recall(), 0.6);
  EXPECT_DOUBLE_EQ(t.F1(), 2 * 0.75 * 0.6 / 1.35);
  EXPECT_DOUBLE_EQ(GroundingTally{}.F1(), 0);
}

TEST(GroundingEvalTest, OneObjectSeenFromOppositeSidesIsMoreAlikeThanTwo) {
  StatusOr<std::optional<ViewInvariance>> v = MeasureViewInvariance(EvalTestViews(), Sensing::kRgbd, ShippedWhat());
  ASSERT_TRUE(v.ok()) << v.status().message();
  ASSERT_TRUE(v->has_value());  // azimuths 0 and 180 at each elevation
  EXPECT_GT((*v)->objects, 0);
  EXPECT_GT((*v)->words_same, (*v)->words_other);
  // A view from azimuth 180 or more is the partner, never the first of a pair.
  const ViewFiles back = EvalTestViews()[2];
  ASSERT_EQ(back.stem, "az180_el30");
  EXPECT_FALSE(MeasureViewInvariance({back}, Sensing::kRgbd, ShippedWhat()).value().has_value());
}

}  // namespace
}  // namespace els
