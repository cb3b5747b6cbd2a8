#include "world/where_model.h"

#include <gtest/gtest.h>

#include "lang/lexicon.h"
#include "world/generator.h"
#include "world/relations.h"

namespace els {
namespace {

std::vector<WhereExample> Examples(uint64_t first_seed, int scenes) {
  std::vector<WhereExample> examples;
  for (int s = 0; s < scenes; ++s) {
    GeneratorOptions options;
    options.num_objects = 3 + s % 8;
    const StatusOr<Scene> generated = GenerateScene(options, first_seed + s);
    if (!generated.ok()) continue;  // too many objects for this seed
    const std::vector<WhereExample> pairs = PairExamples(*generated);
    examples.insert(examples.end(), pairs.begin(), pairs.end());
  }
  return examples;
}

class WhereModelTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    WhereTrainingOptions options;
    options.max_examples = 3000;
    model_ = new WhereModel(WhereModel::Train(Examples(0, 80), options).value());
  }
  static void TearDownTestSuite() { delete model_; }
  static WhereModel* model_;
};
WhereModel* WhereModelTest::model_ = nullptr;

TEST_F(WhereModelTest, ClassifierIsAccurateOnHeldOutScenes) {
  const std::vector<WhereExample> test = Examples(100000, 40);  // scenes never seen in training
  const auto names = RelationNames();
  for (size_t r = 0; r < 8; ++r) {  // the directions; no bowls or stacks in these scenes
    ASSERT_TRUE(model_->Knows(names[r])) << names[r];
    int right = 0;
    for (const WhereExample& e : test) {
      const bool predicted = model_->Probability(names[r], e.subject, e.object).value() > 0.5;
      right += predicted == static_cast<bool>((e.holds >> r) & 1u);
    }
    const double accuracy = static_cast<double>(right) / test.size();
    EXPECT_GT(accuracy, 0.95) << names[r];
  }
  EXPECT_FALSE(model_->Knows("in"));
  EXPECT_EQ(model_->Probability("in", Box{}, Box{}).status().message(), "the where model has not learned \"in\"");
}

TEST_F(WhereModelTest, GeneratorSamplesOffsetsWhereTheRelationHolds) {
  const auto names = RelationNames();
  Rng rng(5);
  const Object anchor = MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, 0, 0, 0);
  for (size_t r = 0; r < 8; ++r) {
    int holds = 0;
    const int n = 400;
    for (int k = 0; k < n; ++k) {
      Object subject = anchor;
      subject.box.center += model_->SampleOffset(names[r], rng).value();
      holds += Holds(names[r], subject, anchor);
    }
    EXPECT_GT(holds, n * 0.9) << names[r];
  }
}

// Within the offsets of CLEVR's table D_S answers; beyond them the rule.
TEST_F(WhereModelTest, TrustedProbabilityIsTheRuleWhereDsNeverLearned) {
  const Box a{{0, 0, 0.35}, {0.35, 0.35, 0.35}, 0};
  Box near = a, far = a, far_front_right = a;
  near.center.x() = 2;
  far.center.x() = 9;
  far_front_right.center = {2, -11, 0.35};
  EXPECT_EQ(model_->TrustedProbability("left", a, near).value(), model_->Probability("left", a, near).value());
  EXPECT_EQ(model_->TrustedProbability("left", a, far).value(), 1.0);
  EXPECT_EQ(model_->TrustedProbability("right", a, far).value(), 0.0);
  EXPECT_EQ(model_->TrustedProbability("left-front", far_front_right, a).value(), 0.0) << "right, not left";
  EXPECT_EQ(model_->TrustedProbability("right-front", far_front_right, a).value(), 1.0);
}

TEST_F(WhereModelTest, JsonRoundTripKeepsEveryProbability) {
  StatusOr<WhereModel> back = WhereModel::FromJson(model_->ToJson(), "where.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->ToJson(), model_->ToJson());
  const Box a{{0.5, 1, 0.35}, {0.35, 0.35, 0.35}, 0}, b{{-1, 0.2, 0.7}, {0.7, 0.7, 0.7}, 0};
  EXPECT_EQ(back->Probability("right", a, b).value(), model_->Probability("right", a, b).value());
  EXPECT_EQ(WhereModel::FromJson("{\"format\":\"els-where\",\"relations\":{\"sideways\":{}}}", "w.json").status().message(),
            "w.json: relations.sideways: not a relation");
}

TEST(WhereModelTrainingTest, SameSeedSameModel) {
  WhereTrainingOptions options;
  options.max_examples = 1000;
  options.epochs = 50;
  const std::vector<WhereExample> examples = Examples(7, 30);
  EXPECT_EQ(WhereModel::Train(examples, options)->ToJson(), WhereModel::Train(examples, options)->ToJson());
}

}  // namespace
}  // namespace els
