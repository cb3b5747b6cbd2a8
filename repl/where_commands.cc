// train where, where
#include <cmath>

#include "lang/base/file.h"
#include "lang/lexicon.h"
#include "lang/base/suggest.h"
#include "repl/command.h"
#include "vision/flat_space.h"
#include "world/relations.h"
#include "world/scene_json.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {
namespace {

// Per relation: how often the classifier agrees with the relation rule.
nlohmann::json Evaluate(const WhereModel& model, const std::vector<WhereExample>& examples, Reply& reply,
                        const char* split) {
  nlohmann::json result = nlohmann::json::object();
  const auto names = RelationNames();
  for (size_t r = 0; r < names.size(); ++r) {
    if (!model.Knows(names[r])) continue;
    int right = 0, positives = 0;
    for (const WhereExample& e : examples) {
      const bool truth = (e.holds >> r) & 1u;
      positives += truth;
      right += (model.Probability(names[r], e.subject, e.object).value() > 0.5) == truth;
    }
    const double accuracy = examples.empty() ? 0 : static_cast<double>(right) / examples.size();
    reply.Line(Format("  %-5s %-13s D_S accuracy %.3f over %zu pairs (%d hold)", split, names[r].c_str(), accuracy,
                      examples.size(), positives));
    result[names[r]] = accuracy;
  }
  return result;
}

// The where examples of a dataset split, with flat boxes for the 2D baseline.
StatusOr<std::vector<WhereExample>> WhereExamples(const std::string& split_dir, bool flat) {
  ELS_ASSIGN_OR_RETURN(scenes, LoadSplitScenes(split_dir));
  std::vector<WhereExample> examples;
  for (const Scene& scene : scenes) {
    const std::vector<WhereExample> pairs = flat ? FlatPairExamples(scene) : PairExamples(scene);
    examples.insert(examples.end(), pairs.begin(), pairs.end());
  }
  return examples;
}

StatusOr<std::vector<SizeExample>> SizeExamplesOf(const std::string& split_dir, bool flat) {
  ELS_ASSIGN_OR_RETURN(scenes, LoadSplitScenes(split_dir));
  std::vector<SizeExample> examples;
  for (const Scene& scene : scenes) {
    const std::vector<SizeExample> some = SizeExamples(flat ? FlatScene(scene) : scene);
    examples.insert(examples.end(), some.begin(), some.end());
  }
  return examples;
}

Status TrainWhere(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", flat ? "where2d.json" : "where.json"));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(train, WhereExamples(data + "/train", flat));
  WhereTrainingOptions options;
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(model, WhereModel::Train(train, options));
  std::string learned;
  for (const std::string& name : RelationNames())
    if (model.Knows(name)) learned += (learned.empty() ? "" : " ") + name;
  reply.Line(Format("trained %s on %zu pairs of %s/train; learned: %s", flat ? "2D" : "3D", train.size(), data.c_str(),
                    learned.empty() ? "nothing (too few examples)" : learned.c_str()));
  reply.data()["learned"] = learned;
  reply.data()["train"] = Evaluate(model, train, reply, "train");
  StatusOr<std::vector<WhereExample>> test = WhereExamples(data + "/test", flat);
  if (test.ok()) reply.data()["test"] = Evaluate(model, *test, reply, "test");
  ELS_RETURN_IF_ERROR(WriteFile(output, model.ToJson()));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  return Status::Ok();
}

Status TrainSize(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", flat ? "size2d.json" : "size.json"));
  ELS_ASSIGN_OR_RETURN(train, SizeExamplesOf(data + "/train", flat));
  ELS_ASSIGN_OR_RETURN(model, SizeModel::Train(train));
  reply.Line(Format("trained %s on %zu objects of %s/train", flat ? "2D" : "3D", train.size(), data.c_str()));
  StatusOr<std::vector<SizeExample>> test = SizeExamplesOf(data + "/test", flat);
  nlohmann::json kinds = nlohmann::json::array();
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder, Shape::kBowl}) {
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      if (model.Count(shape, size) == 0) continue;
      const Eigen::Vector3d mean = model.Mean(shape, size);
      // Held out: how far the test objects of this kind are from the mean.
      double error = 0;
      int n = 0;
      if (test.ok())
        for (const SizeExample& e : *test)
          if (e.shape == shape && e.size == size) error += (e.half_extents - mean).norm(), ++n;
      const std::string kind = std::string(Name(size)) + " " + std::string(Name(shape));
      reply.Line(Format("  %-15s %5d seen, mean half-extents %.3f %.3f %.3f; test error %.3f over %d", kind.c_str(),
                        model.Count(shape, size), mean.x(), mean.y(), mean.z(), n ? error / n : 0.0, n));
      kinds.push_back({{"kind", kind}, {"count", model.Count(shape, size)}, {"test_error", n ? error / n : 0.0}});
    }
  }
  reply.data()["kinds"] = std::move(kinds);
  ELS_RETURN_IF_ERROR(WriteFile(output, model.ToJson()));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  return Status::Ok();
}

StatusOr<size_t> ObjectNumber(const Session& session, const Args& args, const std::string& text) {
  std::optional<long long> n = ParseInt(text);
  if (!n || *n < 1 || *n > static_cast<long long>(session.scene().size()))
    return args.Error("expected an object number from 1 to " + std::to_string(session.scene().size()) + ", got \"" +
                      text + "\"");
  return static_cast<size_t>(*n - 1);
}

Status Where(Session& session, const Args& args, Reply& reply) {
  const std::vector<std::string>& p = args.positional();
  ELS_ASSIGN_OR_RETURN(model, session.where_model());
  const std::vector<std::string> names(RelationNames().begin(), RelationNames().end());
  const std::string& relation = p[1];
  if (std::find(names.begin(), names.end(), relation) == names.end())
    return args.Error("unknown relation \"" + relation + "\"" + DidYouMean(relation, names));
  ELS_ASSIGN_OR_RETURN(a, ObjectNumber(session, args, p[0]));
  ELS_ASSIGN_OR_RETURN(b, ObjectNumber(session, args, p[2]));
  const Object& subject = session.scene().object(a);
  const Object& object = session.scene().object(b);
  ELS_ASSIGN_OR_RETURN(probability, model->Probability(relation, subject.box, object.box));
  const bool rule = Holds(relation, subject, object);
  reply.Line(Format("D_S: %s %s %s with probability %.3f; the rule says %s", p[0].c_str(), relation.c_str(),
                    p[2].c_str(), probability, rule ? "it holds" : "it does not"));
  reply.data()["probability"] = probability;
  reply.data()["rule"] = rule;
  return Status::Ok();
}

}  // namespace

void AddWhereCommands(std::vector<Command>& t) {
  t.push_back({"train size", "", 0, 0,
               {{"--data", "", "DIR", "a dataset (see \"dataset generate\"): trains on DIR/train, tests on DIR/test"},
                {"--output", "-o", "FILE", "where to write the model (default size.json, size2d.json)"},
                kSpaceFlag},
               "train the size model (noun phrase -> box sizes); print each kind's size and test error", TrainSize});
  t.push_back({"train where", "", 0, 0,
               {{"--data", "", "DIR", "a dataset (see \"dataset generate\"): trains on DIR/train, tests on DIR/test"},
                {"--output", "-o", "FILE", "where to write the model (default where.json, where2d.json)"},
                {"--seed", "", "S", "random seed (default: the session's)"},
                kSpaceFlag},
               "train the where classifier D_S and generator G_S; print their accuracy per relation", TrainWhere});
  t.push_back({"where", "A RELATION B", 3, 3, {},
               "the learned classifier's probability that scene object A is RELATION of object B", Where});
}

}  // namespace els
