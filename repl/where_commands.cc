// train where, train size, train what, where
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "lang/base/file.h"
#include "lang/base/json_text.h"
#include "lang/lexicon.h"
#include "lang/base/suggest.h"
#include "repl/command.h"
#include "vision/dataset.h"
#include "vision/flat_space.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"
#include "world/random.h"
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
StatusOr<std::vector<WhereExample>> WhereExamples(const std::string& split_dir, Space space) {
  ELS_ASSIGN_OR_RETURN(scenes, LoadSplitScenes(split_dir));
  std::vector<WhereExample> examples;
  for (const Scene& scene : scenes) {
    const std::vector<WhereExample> pairs = space == Space::k2d ? FlatPairExamples(scene) : PairExamples(scene);
    examples.insert(examples.end(), pairs.begin(), pairs.end());
  }
  return examples;
}

StatusOr<std::vector<SizeExample>> SizeExamplesOf(const std::string& split_dir, Space space) {
  ELS_ASSIGN_OR_RETURN(scenes, LoadSplitScenes(split_dir));
  std::vector<SizeExample> examples;
  for (const Scene& scene : scenes) {
    const std::vector<SizeExample> some = SizeExamples(space == Space::k2d ? FlatScene(scene) : scene);
    examples.insert(examples.end(), some.begin(), some.end());
  }
  return examples;
}

}  // namespace

nlohmann::json Recipe(const Args& args, const std::string& data, std::chrono::steady_clock::time_point started) {
  nlohmann::json recipe = {{"command", args.Line()}};
  StatusOr<std::string> dataset = ReadFile(data + "/dataset.json");
  if (dataset.ok()) recipe["dataset"] = nlohmann::json::parse(*dataset, nullptr, false);
  if (const char* commit = std::getenv("ELS_SOURCE_COMMIT")) recipe["source_commit"] = commit;
  recipe["seconds"] = std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() * 10) / 10;
  return recipe;
}

namespace {

// Writes a model's JSON to `path` with its Recipe inside.
Status WriteModel(const Args& args, const std::string& data, const std::string& path, const std::string& model,
                  std::chrono::steady_clock::time_point started) {
  nlohmann::json doc = nlohmann::json::parse(model);
  doc["recipe"] = Recipe(args, data, started);
  if (const std::string bad = NonFinitePath(doc); !bad.empty())  // dump() would write null
    return Internal(InFile(path, "not written: the trained model's " + bad + " is not finite"));
  return WriteFile(path, JsonText(doc));
}

Status TrainWhere(Session& session, const Args& args, Reply& reply) {
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", space == Space::k2d ? "where2d.json" : "where.json"));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(train, WhereExamples(data + "/train", space));
  WhereTrainingOptions options;
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(model, WhereModel::Train(train, options));
  std::string learned;
  for (const std::string& name : RelationNames())
    if (model.Knows(name)) learned += (learned.empty() ? "" : " ") + name;
  reply.Line(Format("trained %s on %zu pairs of %s/train; learned: %s", Name(space), train.size(), data.c_str(),
                    learned.empty() ? "nothing (too few examples)" : learned.c_str()));
  reply.data()["learned"] = learned;
  reply.data()["train"] = Evaluate(model, train, reply, "train");
  StatusOr<std::vector<WhereExample>> test = WhereExamples(data + "/test", space);
  if (test.ok()) reply.data()["test"] = Evaluate(model, *test, reply, "test");
  ELS_RETURN_IF_ERROR(WriteModel(args, data, output, model.ToJson(), started));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  return Status::Ok();
}

Status TrainSize(Session& session, const Args& args, Reply& reply) {
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", space == Space::k2d ? "size2d.json" : "size.json"));
  ELS_ASSIGN_OR_RETURN(train, SizeExamplesOf(data + "/train", space));
  ELS_ASSIGN_OR_RETURN(model, SizeModel::Train(train));
  reply.Line(Format("trained %s on %zu objects of %s/train", Name(space), train.size(), data.c_str()));
  StatusOr<std::vector<SizeExample>> test = SizeExamplesOf(data + "/test", space);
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
  ELS_RETURN_IF_ERROR(WriteModel(args, data, output, model.ToJson(), started));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  return Status::Ok();
}

StatusOr<std::vector<WhatExample>> SplitExamples(const EvalHooks& hooks, const std::string& split,
                                                 const std::vector<std::string>& stems, int scenes, uint64_t seed,
                                                 Space space, Sensing sensing) {
  ELS_ASSIGN_OR_RETURN(views, ListViews(split, stems, scenes));
  Rng rng(seed);
  std::vector<WhatExample> examples;
  ELS_RETURN_IF_ERROR(FuseEachView(views, sensing, "crops of " + split, hooks, [&](const LoadedView& view, const FeatureMap& map) {
    if (space == Space::k2d) {
      AddImageExamples(view.scene, view.Visible(), map, view.rgb, view.camera.camera, rng, examples);
    } else {
      AddViewExamples(view.scene, view.Visible(), map, rng, examples);
    }
    return Status::Ok();
  }));
  return examples;
}

Status TrainWhat(Session& session, const Args& args, Reply& reply) {
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  const bool flat = space == Space::k2d, lifted = args.Has("--rgb");
  const Sensing sensing = lifted ? Sensing::kRgb : Sensing::kRgbd;
  if (flat && lifted) return args.Error("--rgb trains the 3D D_A (the 2D one reads the image, not the map)");
  if (flat && args.Has("--lifting")) return args.Error("--lifting: the 2D D_A reads the image, not the map");
  ELS_ASSIGN_OR_RETURN(hooks, LiftingHooks(session, args, sensing));
  const bool learned = static_cast<bool>(hooks.lift);
  if ((lifted || learned) && args.Has("--generator"))
    return args.Error("--generator: G_A is fitted to RGB-D crops fused by their depth; train it without --rgb or --lifting");
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  const char* fallback = flat      ? "what2d.json"
                         : learned ? (lifted ? "what_grnn_rgb.json" : "what_grnn.json")
                         : lifted  ? "what_rgb.json"
                                   : "what.json";
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", fallback));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
  const std::vector<std::string> stems = args.Values("--views");
  ELS_ASSIGN_OR_RETURN(train, SplitExamples(hooks, data + "/train", stems, static_cast<int>(scenes), seed, space, sensing));
  ELS_ASSIGN_OR_RETURN(model, WhatModel::Train(train, WhatTrainingOptions{}));
  const char* how = learned ? (lifted ? ", each view lifted from its colour image by the GRNN" : ", each view lifted by the GRNN")
                    : lifted ? ", each view lifted from its colour image"
                             : "";
  reply.Line(Format("trained %s D_A on %zu crops of %s/train%s", Name(space), train.size(), data.c_str(), how));
  StatusOr<std::vector<WhatExample>> test =
      SplitExamples(hooks, data + "/test", stems, static_cast<int>(scenes), seed + 1, space, sensing);
  nlohmann::json accuracy = nlohmann::json::object();
  if (test.ok()) {
    for (const std::string& word : model.Words()) {
      // "object" over every crop; an attribute word over the crops of objects.
      int right = 0, holds = 0, crops = 0;
      for (const WhatExample& e : *test) {
        if (word != "object" && e.words.empty()) continue;
        const bool truth = word == "object" ? !e.words.empty()
                                            : std::find(e.words.begin(), e.words.end(), word) != e.words.end();
        ++crops;
        holds += truth;
        right += (model.WordProbability(word, e.features).value() > 0.5) == truth;
      }
      const double a = crops ? static_cast<double>(right) / crops : 0;
      reply.Line(Format("  test  %-9s accuracy %.3f over %d crops (%d hold)", word.c_str(), a, crops, holds));
      accuracy[word] = a;
    }
  }
  reply.data()["test"] = std::move(accuracy);
  ELS_RETURN_IF_ERROR(WriteModel(args, data, output, model.ToJson(), started));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  if (!flat && !lifted && !learned) {  // G_A, from the same crops
    ELS_ASSIGN_OR_RETURN(generator_path, args.Text("--generator", "what_generator.json"));
    ELS_ASSIGN_OR_RETURN(generator, WhatGenerator::Train(train));
    ELS_RETURN_IF_ERROR(WriteModel(args, data, generator_path, generator.ToJson(), started));
    reply.Line("wrote " + generator_path + " (G_A)");
    reply.data()["generator"] = generator_path;
  }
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
               "train the where classifier and generator; print their accuracy per relation", TrainWhere});
  t.push_back({"train what", "", 0, 0,
               {{"--data", "", "DIR", "a dataset with rendered views: trains on DIR/train, tests on DIR/test"},
                {"--output", "-o", "FILE", "where to write the model (default what.json; what_grnn.json, what_grnn_rgb.json learned)"},
                {"--generator", "", "FILE", "3D: where to write G_A, fitted to the same crops (default what_generator.json)"},
                {"--rgb", "", "", "train on maps lifted from each view's colour image alone (as load rgb; default output what_rgb.json)"},
                kLiftingFlag, kWeightsFlag,
                {"--views", "", "STEM ...", "only these views (e.g. az030_el40)"},
                {"--scenes", "", "N", "only the first N scenes of each split"},
                {"--seed", "", "S", "random seed of the empty boxes (default: the session's)"},
                kSpaceFlag},
               "train the what detector on crops of the map (true boxes, proposals); print its test accuracy per word",
               TrainWhat});
  t.push_back({"where", "A RELATION B", 3, 3, {},
               "the learned classifier's probability that scene object A is RELATION of object B", Where, "language"});
}

}  // namespace els
