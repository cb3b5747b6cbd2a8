// train what, ground
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "lang/base/file.h"
#include "lang/parser.h"
#include "repl/command.h"
#include "vision/assignment.h"
#include "vision/dataset.h"
#include "vision/detection_eval.h"
#include "vision/flat_space.h"
#include "vision/feature_map.h"
#include "vision/ground_lifting.h"
#include "vision/grounding.h"
#include "vision/image_io.h"
#include "vision/proposals.h"
#include "vision/refexps.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"
#include "world/intersection.h"
#include "world/random.h"
#include "world/where_model.h"

namespace els {
namespace {

StatusOr<std::vector<WhatExample>> SplitExamples(Session& session, const std::string& split,
                                                 const std::vector<std::string>& stems, int scenes, uint64_t seed,
                                                 bool flat, bool lifted) {
  ELS_ASSIGN_OR_RETURN(views, ListViews(split, stems, scenes));
  Rng rng(seed);
  std::vector<WhatExample> examples;
  ELS_RETURN_IF_ERROR(FuseEachView(session, views, "crops of " + split, lifted, [&](const LoadedView& view, const FeatureMap& map) {
    if (flat) {
      AddImageExamples(view.scene, view.Visible(), map, view.rgb, view.camera.camera, rng, examples);
    } else {
      AddViewExamples(view.scene, view.Visible(), map, rng, examples);
    }
    return Status::Ok();
  }));
  return examples;
}

Status TrainWhat(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
  const bool lifted = args.Has("--rgb");
  if (flat && lifted) return args.Error("--rgb trains the 3D D_A (the 2D one reads the image, not the map)");
  if (lifted && args.Has("--generator")) return args.Error("--generator: G_A is fitted to RGB-D crops; train it without --rgb");
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", "data"));
  ELS_ASSIGN_OR_RETURN(output, args.Text("--output", flat ? "what2d.json" : lifted ? "what_rgb.json" : "what.json"));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
  const std::vector<std::string> stems = args.Values("--views");
  ELS_ASSIGN_OR_RETURN(train, SplitExamples(session, data + "/train", stems, static_cast<int>(scenes), seed, flat, lifted));
  ELS_ASSIGN_OR_RETURN(model, WhatModel::Train(train, WhatTrainingOptions{}));
  reply.Line(Format("trained %s D_A on %zu crops of %s/train%s", flat ? "2D" : "3D", train.size(), data.c_str(),
                    lifted ? ", each view lifted from its colour image" : ""));
  StatusOr<std::vector<WhatExample>> test =
      SplitExamples(session, data + "/test", stems, static_cast<int>(scenes), seed + 1, flat, lifted);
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
  ELS_RETURN_IF_ERROR(WriteFile(output, model.ToJson()));
  reply.Line("wrote " + output);
  reply.data()["output"] = output;
  if (!flat && !lifted) {  // G_A, from the same crops
    ELS_ASSIGN_OR_RETURN(generator_path, args.Text("--generator", "what_generator.json"));
    ELS_ASSIGN_OR_RETURN(generator, WhatGenerator::Train(train));
    ELS_RETURN_IF_ERROR(WriteFile(generator_path, generator.ToJson()));
    reply.Line("wrote " + generator_path + " (G_A)");
    reply.data()["generator"] = generator_path;
  }
  return Status::Ok();
}

// The imagined scene's canvas against the map: each imagined object's crop
// of the canvas (G_A's appearance, painted) against the proposals' crops of
// the map, every object a different proposal, at the least total distance.
Status Compare(Session& session, const Args&, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(canvas, ImaginedMap(session));
  const Session::Imagined& imagined = session.imagined();
  ELS_ASSIGN_OR_RETURN(map, LoadedMap(session));
  ELS_ASSIGN_OR_RETURN(generator, session.what_generator());
  const std::vector<Proposal> proposals = ProposeBoxes(*map);
  if (proposals.empty()) return FailedPrecondition("the map has no proposals to compare with");
  std::vector<Eigen::VectorXf> drawn;
  for (const Box& box : imagined.boxes) drawn.push_back(CropFeatures(*canvas, box));
  Eigen::MatrixXd distance(drawn.size(), proposals.size());
  for (size_t j = 0; j < proposals.size(); ++j) {
    const Eigen::VectorXf seen = CropFeatures(*map, proposals[j].box);
    for (size_t k = 0; k < drawn.size(); ++k) distance(k, j) = generator->Distance(imagined.phrases[k], drawn[k], seen);
  }
  const std::vector<int> match = MinCostAssignment(distance);
  nlohmann::json matches = nlohmann::json::array();
  double total = 0;
  int matched = 0;
  for (size_t k = 0; k < match.size(); ++k) {
    const std::string phrase = imagined.phrases[k].Describe();
    if (match[k] < 0) {
      reply.Line(Format("imagined %zu (\"%s\"): no proposal left (the map has %zu)", k + 1, phrase.c_str(),
                        proposals.size()));
      continue;
    }
    const double d = distance(k, match[k]);
    reply.Line(Format("imagined %zu (\"%s\") is proposal %d: distance %.2f", k + 1, phrase.c_str(), match[k] + 1, d));
    matches.push_back({{"imagined", k + 1}, {"proposal", match[k] + 1}, {"distance", d}});
    total += d;
    ++matched;
  }
  reply.Line(Format("the imagined scene against the map: mean distance %.2f over %s, each a different proposal",
                    total / matched, Count(matched, "object").c_str()));
  reply.data()["matches"] = std::move(matches);
  reply.data()["mean_distance"] = total / matched;
  return Status::Ok();
}

std::string Phrase(const DependencyTree& tree, int object) { return tree.objects[object].attributes.Describe(); }

Status GroundTree(Session& session, const DependencyTree& tree, bool gt_boxes, bool flat, Reply& reply) {
  if (tree.kind != UtteranceKind::kReferringExpression)
    return InvalidArgument("only a referring expression (\"the ... \") can be grounded");
  ELS_ASSIGN_OR_RETURN(loaded, LoadedMap(session));
  const FeatureMap& map = *loaded;
  ELS_ASSIGN_OR_RETURN(what, session.what_model_for(map, flat));
  ELS_ASSIGN_OR_RETURN(where, session.where_model(flat));
  std::vector<Box> candidates;
  if (gt_boxes) {
    for (const Object& o : session.scene().objects()) candidates.push_back(o.box);
    if (candidates.empty()) return FailedPrecondition("--boxes gt needs a scene (\"scene load\", \"scene generate\")");
  } else {
    for (const Proposal& p : ProposeBoxes(map)) candidates.push_back(p.box);
  }
  GroundingOptions options;
  if (session.camera_frame()) {
    options.view = session.last_view()->camera;  // a non-empty map has one
  }
  std::vector<Box> rects;
  StatusOr<Grounding> found =
      flat ? GroundInImage(tree, candidates, session.last_view()->camera, session.last_view()->rgb, *what, *where,
                           rects)
           : Ground(tree, candidates, map, *what, *where, options);
  ELS_RETURN_IF_ERROR(found.status());
  const Grounding& grounding = *found;
  const char* kind = gt_boxes ? "scene object" : "proposal";
  const int referent = grounding.referent;
  if (grounding.ranked.empty()) {
    reply.Line(Format("nothing in the map fits: no %s is \"%s\" by D_A (0.4 or more) with every stated relation "
                      "holding by D_S (0.5 or more)", kind, Phrase(tree, referent).c_str()));
    reply.data()["found"] = false;
    return Status::Ok();
  }
  const Assignment& best = grounding.ranked[0];
  auto describe = [&](const Assignment& a) {
    for (size_t o = 0; o < tree.objects.size(); ++o)
      reply.Line(Format("  \"%s\" -> %s %d: D_A %.3f", Phrase(tree, static_cast<int>(o)).c_str(), kind, a.boxes[o] + 1,
                        a.unary[o]));
    for (size_t r = 0; r < tree.relations.size(); ++r) {
      const Relation& rel = tree.relations[r];
      reply.Line(Format("  %s %s %s: D_S %.3f", Phrase(tree, tree.mentions[rel.subject].object).c_str(), rel.name.c_str(),
                        Phrase(tree, tree.mentions[rel.object].object).c_str(), a.pairwise[r]));
    }
  };
  if (grounding.ambiguous) {
    const Assignment& second = grounding.ranked[1];
    reply.Line(Format("\"%s\" is ambiguous: %s %d (score %.3f) or %s %d (score %.3f); which one is meant?",
                      Phrase(tree, referent).c_str(), kind, best.boxes[referent] + 1, best.score, kind,
                      second.boxes[referent] + 1, second.score));
    reply.data()["ambiguous"] = true;
    reply.data()["candidates"] = {best.boxes[referent] + 1, second.boxes[referent] + 1};
    return Status::Ok();
  }
  const Box& box = candidates[best.boxes[referent]];
  reply.Line(Format("\"%s\" is %s %d, score %.3f%s", Phrase(tree, referent).c_str(), kind, best.boxes[referent] + 1,
                    best.score, flat ? " (2D baseline)" : ""));
  if (flat) {
    const Box& rect = rects[best.boxes[referent]];
    reply.Line(Format("  rectangle: centre %.1f %.1f, size %.1f %.1f (pixels of the last loaded view)", rect.center.x(),
                      rect.center.y(), 2 * rect.half_extents.x(), 2 * rect.half_extents.y()));
    reply.data()["rect"] = {{"center", {rect.center.x(), rect.center.y()}},
                            {"size", {2 * rect.half_extents.x(), 2 * rect.half_extents.y()}}};
  } else {
    reply.Line(Format("  box: centre %.3f %.3f %.3f, size %.3f %.3f %.3f, yaw %.1f (world frame)", box.center.x(),
                      box.center.y(), box.center.z(), 2 * box.half_extents.x(), 2 * box.half_extents.y(),
                      2 * box.half_extents.z(), box.yaw_rad * 180 / M_PI));
  }
  describe(best);
  if (grounding.ranked.size() > 1)
    reply.Line(Format("  next best: %s %d, score %.3f", kind, grounding.ranked[1].boxes[referent] + 1,
                      grounding.ranked[1].score));
  if (!flat) {
    session.set_referent(box);
    reply.data()["box"] = BoxJson(box);
  }
  reply.data()["found"] = true;
  reply.data()["score"] = best.score;
  reply.data()["index"] = best.boxes[referent] + 1;
  return Status::Ok();
}

// The public CLEVR scenes (../shared/eval/clevr_public): each line of
// refexps.tsv grounded in its image, from proposals, words read as seen from
// the camera. Right when the box centre is nearest (on the ground) to the
// target's 3d_coords, within 0.5.
Status EvaluateClevr(Session& session, const std::string& dir, bool from_rgb, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(what, session.what_model(false, from_rgb));
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  ELS_ASSIGN_OR_RETURN(scenes_text, ReadFile(dir + "/scenes.json"));
  const nlohmann::json scenes = nlohmann::json::parse(scenes_text, nullptr, false);
  if (scenes.is_discarded() || !scenes.contains("scenes")) return Corrupt(InFile(dir + "/scenes.json", "not a CLEVR scenes file"));
  ELS_ASSIGN_OR_RETURN(lines, ReadFile(dir + "/refexps.tsv"));
  int right = 0, total = 0, line_number = 0;
  size_t start = 0;
  FeatureMap map;
  int loaded = -1;
  Camera camera;
  while (start < lines.size()) {
    size_t end = lines.find('\n', start);
    if (end == std::string::npos) end = lines.size();
    const std::string line = lines.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (line.empty()) continue;
    std::vector<std::string> fields;
    size_t from = 0;
    for (size_t tab; (tab = line.find('\t', from)) != std::string::npos; from = tab + 1)
      fields.push_back(line.substr(from, tab - from));
    fields.push_back(line.substr(from));
    const std::string where_text = dir + "/refexps.tsv:" + std::to_string(line_number);
    if (fields.size() != 4) return Corrupt(where_text + ": expected image TAB target TAB kind TAB expression");
    const std::optional<long long> image = ParseInt(fields[0]), target = ParseInt(fields[1]);
    if (!image || !target || *image < 0 || *image >= static_cast<long long>(scenes["scenes"].size()))
      return Corrupt(where_text + ": bad image or target index");
    const nlohmann::json& objects = scenes["scenes"][*image]["objects"];
    if (*target < 0 || *target >= static_cast<long long>(objects.size())) return Corrupt(where_text + ": bad target");
    if (loaded != *image) {
      char stem[32];
      std::snprintf(stem, sizeof stem, "/%06lld", *image);
      const std::string base = dir + stem;
      ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(base + "_camera.json"));
      ELS_ASSIGN_OR_RETURN(file, CameraFromJson(camera_text, base + "_camera.json"));
      file.camera = FromBlenderPixels(file.camera);
      ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(base + "_rgb.png"));
      map.Clear();
      if (from_rgb) {
        ELS_RETURN_IF_ERROR(FuseFromGround(map, rgb, file.camera).status());
      } else {
        ELS_ASSIGN_OR_RETURN(depth, ReadDepth(base + "_depth.png", file.depth_scale));
        ELS_RETURN_IF_ERROR(map.Fuse(rgb, depth, file.camera));
      }
      camera = file.camera;
      loaded = static_cast<int>(*image);
    }
    StatusOr<DependencyTree> tree = ParseUtterance(fields[3]);
    if (!tree.ok()) return Status(tree.status().code(), where_text + ": " + tree.status().message());
    std::vector<Box> candidates;
    for (const Proposal& p : ProposeBoxes(map)) candidates.push_back(p.box);
    GroundingOptions options;
    options.view = camera;
    ELS_ASSIGN_OR_RETURN(grounding, Ground(*tree, candidates, map, *what, *where, options));
    bool ok = false;
    if (!grounding.ranked.empty() && !grounding.ambiguous) {
      const Box& box = candidates[grounding.ranked[0].boxes[grounding.referent]];
      double nearest = 1e9;
      int index = -1;
      for (size_t i = 0; i < objects.size(); ++i) {
        const auto& c = objects[i]["3d_coords"];
        const double d = std::hypot(c[0].get<double>() - box.center.x(), c[1].get<double>() - box.center.y());
        if (d < nearest) nearest = d, index = static_cast<int>(i);
      }
      ok = index == *target && nearest <= 0.5;
    }
    ++total;
    right += ok;
    if (!ok) reply.Line(Format("%s: wrong: %s", where_text.c_str(), fields[3].c_str()));
  }
  reply.Line(Format("grounding on %s: %d of %d right (%.1f%%), from proposals%s, words as seen from each camera",
                    dir.c_str(), right, total, total ? 100.0 * right / total : 0.0,
                    from_rgb ? " of the colour images lifted by the ground plane" : ""));
  reply.data()["right"] = right;
  reply.data()["total"] = total;
  return Status::Ok();
}

// D_A's word probabilities for one proposal of the map.
Status What(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(loaded, LoadedMap(session));
  const FeatureMap& map = *loaded;
  ELS_ASSIGN_OR_RETURN(what, session.what_model_for(map));
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  const std::optional<long long> n = ParseInt(args.positional()[0]);
  if (!n || *n < 1 || *n > static_cast<long long>(proposals.size()))
    return args.Error("expected a proposal number from 1 to " + std::to_string(proposals.size()) + " (see \"propose\")");
  const Eigen::VectorXf features = CropFeatures(map, proposals[*n - 1].box);
  std::string line;
  for (const std::string& word : what->Words()) {
    ELS_ASSIGN_OR_RETURN(p, what->WordProbability(word, features));
    line += Format("%s%s %.2f", line.empty() ? "" : ", ", word.c_str(), p);
    reply.data()["words"][word] = p;
  }
  reply.Line("D_A for proposal " + args.positional()[0] + ": " + line);
  return Status::Ok();
}

// View invariance: the same object's crop from two views 180 degrees
// apart (same elevation, each view fused alone, or lifted from its colour
// image alone when `lifted`, as D_A's maps are), compared by cosine
// similarity -- of the raw crop features and of D_A's word probabilities --
// against the same for two different objects.
Status MeasureInvariance(const WhatModel& what, const std::vector<ViewFiles>& views, bool lifted, Reply& reply) {
  double same[2] = {0, 0}, other[2] = {0, 0};
  int n_same = 0, n_other = 0;
  auto cosine = [](const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
    return static_cast<double>(a.dot(b) / std::max(1e-9f, a.norm() * b.norm()));
  };
  const std::vector<std::string> all_words = what.Words();
  // Each visible object's crop features and D_A word probabilities in a view.
  auto crops = [&](const LoadedView& view, const FeatureMap& map, const std::vector<int>& objects) {
    std::vector<std::pair<Eigen::VectorXf, Eigen::VectorXf>> out;
    for (int i : objects) {
      Eigen::VectorXf f = CropFeatures(map, view.scene.object(i).box), p(static_cast<int>(all_words.size()));
      for (size_t w = 0; w < all_words.size(); ++w)
        p[static_cast<int>(w)] = static_cast<float>(what.WordProbability(all_words[w], f).value());
      out.emplace_back(std::move(f), std::move(p));
    }
    return out;
  };
  FeatureMap a_map, b_map;
  for (const ViewFiles& a : views) {
    // The partner: azimuth + 180 at the same elevation, in the same scene.
    const int azimuth = std::atoi(a.stem.c_str() + 2);
    if (azimuth >= 180) continue;
    char partner[32];
    std::snprintf(partner, sizeof partner, "az%03d%s", azimuth + 180, a.stem.c_str() + 5);
    const ViewFiles b{a.scene_dir, partner};
    if (!std::filesystem::exists(b.scene_dir + "/" + b.stem + "_camera.json")) continue;
    ELS_ASSIGN_OR_RETURN(va, LoadView(a));
    ELS_ASSIGN_OR_RETURN(vb, LoadView(b));
    a_map.Clear();
    b_map.Clear();
    for (auto [view, map] : {std::pair{&va, &a_map}, std::pair{&vb, &b_map}}) {
      if (lifted) {
        ELS_RETURN_IF_ERROR(FuseFromGround(*map, view->rgb, view->camera.camera).status());
      } else {
        ELS_RETURN_IF_ERROR(map->Fuse(view->rgb, view->depth, view->camera.camera));
      }
    }
    const std::vector<int> in_a = va.Visible(), in_b = vb.Visible();
    std::vector<int> both;
    for (int i : in_a)
      if (std::find(in_b.begin(), in_b.end(), i) != in_b.end()) both.push_back(i);
    const auto from_a = crops(va, a_map, both), from_b = crops(vb, b_map, both);
    for (size_t i = 0; i < both.size(); ++i)
      for (size_t j = 0; j < both.size(); ++j) {
        double* into = i == j ? same : other;
        into[0] += cosine(from_a[i].first, from_b[j].first);
        into[1] += cosine(from_a[i].second, from_b[j].second);
        (i == j ? n_same : n_other) += 1;
      }
  }
  if (n_same == 0) return Status::Ok();
  reply.Line(Format("  view invariance, views 180 degrees apart: cosine of crop features %.3f for the same object, "
                    "%.3f for different ones; of D_A's word probabilities %.3f and %.3f (%d objects)",
                    same[0] / n_same, n_other ? other[0] / n_other : 0.0, same[1] / n_same,
                    n_other ? other[1] / n_other : 0.0, n_same));
  reply.data()["invariance"] = {{"features_same", same[0] / n_same}, {"features_other", n_other ? other[0] / n_other : 0.0},
                                {"words_same", same[1] / n_same}, {"words_other", n_other ? other[1] / n_other : 0.0}};
  return Status::Ok();
}

// Referential detection on a dataset split: referring expressions made from
// each view's true scene, grounded in that view alone; right when the box
// has a 3D IoU of 0.5 or more with the target's. Ambiguous or empty answers
// count as none given.
Status EvaluateGrounding(Session& session, const Args& args, const std::string& split, bool gt_boxes, bool flat,
                         Reply& reply) {
  ELS_ASSIGN_OR_RETURN(what, session.what_model(flat, args.Has("--rgb")));
  ELS_ASSIGN_OR_RETURN(where, session.where_model(flat));
  ELS_ASSIGN_OR_RETURN(limit, args.Int("--scenes", 1000000, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(views, ListViews(split, args.Values("--views"), static_cast<int>(limit)));
  struct Tally {
    int total = 0, answered = 0, right = 0;
  };
  Tally kinds[2];
  int ambiguous = 0, unfitted = 0;  // answers withheld
  // Why nothing fitted, the first of these that holds: no candidate on the
  // target (IoU 0.5 in the space's own terms), D_A under the threshold
  // there, the same two for the anchor, else D_S.
  std::array<int, 5> why{};
  const GroundingOptions thresholds;
  ELS_RETURN_IF_ERROR(FuseEachView(session, views, "ground --eval", args.Has("--rgb"), [&](const LoadedView& view, const FeatureMap& map) {
    std::vector<Box> candidates;
    if (gt_boxes) {
      for (const Object& o : view.scene.objects()) candidates.push_back(o.box);
    } else {
      for (const Proposal& p : ProposeBoxes(map)) candidates.push_back(p.box);
    }
    for (const Refexp& refexp : MakeRefexps(view.scene, view.Visible())) {
      ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(refexp.text));
      std::vector<Box> rects;
      StatusOr<Grounding> found =
          flat ? GroundInImage(tree, candidates, view.camera.camera, view.rgb, *what, *where, rects)
               : Ground(tree, candidates, map, *what, *where, thresholds);
      ELS_RETURN_IF_ERROR(found.status());
      const Grounding& grounding = *found;
      Tally& t = kinds[refexp.relational];
      ++t.total;
      if (grounding.ambiguous) {
        ++ambiguous;
        continue;
      }
      // A candidate's overlap with a scene object, in the space's own terms.
      auto overlap = [&](size_t j, int object) {
        const Box& truth = view.scene.object(object).box;
        return flat ? Iou2d(rects[j], ImageRect(truth, view.camera.camera)) : Iou3d(candidates[j], truth);
      };
      if (grounding.ranked.empty()) {
        ++unfitted;
        auto covering = [&](int object) {  // the candidate that overlaps a scene object most, at 0.5 or more, or -1
          int best = -1;
          double most = 0.5;
          for (size_t j = 0; j < candidates.size(); ++j)
            if (const double iou = overlap(j, object); iou >= most) best = static_cast<int>(j), most = iou;
          return best;
        };
        auto phrase_score = [&](int tree_object, int j) {
          const Eigen::VectorXf f = flat ? ImageCropFeatures(view.rgb, rects[j]) : CropFeatures(map, candidates[j]);
          return what->Score(tree.objects[tree_object].attributes, f);
        };
        auto cause = [&]() -> StatusOr<int> {  // an index into `why`
          const int target = covering(refexp.target);
          if (target < 0) return 0;
          ELS_ASSIGN_OR_RETURN(target_score, phrase_score(grounding.referent, target));
          if (target_score < thresholds.min_unary) return 1;
          const int anchor = refexp.anchor >= 0 ? covering(refexp.anchor) : -1;
          if (anchor < 0) return 2;
          ELS_ASSIGN_OR_RETURN(anchor_score, phrase_score(grounding.referent == 0 ? 1 : 0, anchor));
          return anchor_score < thresholds.min_unary ? 3 : 4;
        };
        ELS_ASSIGN_OR_RETURN(c, cause());
        ++why[static_cast<size_t>(c)];
        continue;
      }
      ++t.answered;
      t.right += overlap(static_cast<size_t>(grounding.ranked[0].boxes[grounding.referent]), refexp.target) >= 0.5;
    }
    return Status::Ok();
  }));
  auto f1 = [](const Tally& t) {
    const double p = t.answered ? static_cast<double>(t.right) / t.answered : 0, r = t.total ? static_cast<double>(t.right) / t.total : 0;
    return std::array<double, 3>{p, r, p + r > 0 ? 2 * p * r / (p + r) : 0};
  };
  const Tally all{kinds[0].total + kinds[1].total, kinds[0].answered + kinds[1].answered, kinds[0].right + kinds[1].right};
  const char* from = gt_boxes ? "true boxes" : "proposals";
  const char* space = flat ? "2D (the baseline; right: 2D IoU of 0.5)" : "3D";
  for (int k = 0; k < 3; ++k) {
    const Tally& t = k < 2 ? kinds[k] : all;
    const auto [p, r, f] = f1(t);
    const char* name = k == 0 ? "attributes" : k == 1 ? "relations" : "all";
    reply.Line(Format("  %-10s F1 %.3f (precision %.3f, recall %.3f) over %d expressions", name, f, p, r, t.total));
    reply.data()[name] = {{"f1", f}, {"precision", p}, {"recall", r}, {"expressions", t.total}};
  }
  reply.Line(Format("  withheld   %d ambiguous, %d with nothing that fits", ambiguous, unfitted));
  reply.data()["withheld"] = {{"ambiguous", ambiguous}, {"nothing_fits", unfitted}};
  reply.Line(Format("  why nothing fits (first that holds): no box on the target %d, its D_A < %.1f %d, no box on the anchor %d, "
                    "its D_A < %.1f %d, D_S < %.1f %d",
                    why[0], thresholds.min_unary, why[1], why[2], thresholds.min_unary, why[3], thresholds.min_pairwise, why[4]));
  reply.data()["withheld"]["why"] = {{"target_unboxed", why[0]}, {"target_phrase", why[1]}, {"anchor_unboxed", why[2]},
                                     {"anchor_phrase", why[3]}, {"relation", why[4]}};
  reply.Line(Format("referential detection in %s from %s, one %s each: %zu views of %s", space, from,
                    args.Has("--rgb") ? "RGB view lifted by the ground plane" : "RGB-D view", views.size(),
                    split.c_str()));
  return flat ? Status::Ok() : MeasureInvariance(*what, views, args.Has("--rgb"), reply);
}

Status GroundCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(clevr, args.Text("--eval-clevr", ""));
  ELS_ASSIGN_OR_RETURN(split, args.Text("--eval", ""));
  const std::string text = JoinedPositional(args);
  if (!clevr.empty() || !split.empty()) {
    if (!text.empty()) return args.Error("takes either a referring expression or --eval/--eval-clevr DIR, not both");
    if (!clevr.empty()) {
      if (args.Has("--space")) return args.Error("--eval-clevr grounds in 3D only");
      return EvaluateClevr(session, clevr, args.Has("--rgb"), reply);
    }
  }
  ELS_ASSIGN_OR_RETURN(boxes, args.Text("--boxes", "proposals"));
  if (boxes != "proposals" && boxes != "gt") return args.Error("--boxes is \"proposals\" or \"gt\", got \"" + boxes + "\"");
  ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
  if (!split.empty()) return EvaluateGrounding(session, args, split, boxes == "gt", flat, reply);
  if (text.empty()) return args.Error("needs a referring expression, or --eval-clevr DIR");
  StatusOr<DependencyTree> tree = ParseUtterance(text);
  if (!tree.ok()) return Status(tree.status().code(), "ground: " + tree.status().message());
  return GroundTree(session, *tree, boxes == "gt", flat, reply);
}

}  // namespace

Status GroundUtterance(Session& session, const DependencyTree& tree, Reply& reply) {
  return GroundTree(session, tree, false, false, reply);
}

void AddGroundCommands(std::vector<Command>& t) {
  t.push_back({"ground", "[TEXT]", 0, 1000,
               {{"--boxes", "", "proposals|gt", "candidates: proposals from the map (default) or the scene's true boxes"},
                {"--eval", "", "DIR", "instead: F1 on referring expressions made from each view of a dataset split"},
                {"--views", "", "STEM ...", "with --eval: only these views (e.g. az030_el40)"},
                {"--scenes", "", "N", "with --eval: only the first N scenes"},
                {"--eval-clevr", "", "DIR", "instead: accuracy on public CLEVR scenes (refexps.tsv, scenes.json, images)"},
                {"--rgb", "", "", "with --eval or --eval-clevr: lift each view from its colour image alone (as load rgb)"},
                kSpaceFlag},
               "find the box a referring expression means in the loaded map (D_A, D_S)", GroundCommand});
  t.push_back({"what", "N", 1, 1, {}, "the what detector's probability of each word for proposal N of the map", What});
  t.push_back({"compare", "", 0, 0, {},
               "match the imagined scene's objects (G_A's appearance painted in its canvas) to distinct proposals of the map, nearest in features",
               Compare});
  t.push_back({"train what", "", 0, 0,
               {{"--data", "", "DIR", "a dataset with rendered views: trains on DIR/train, tests on DIR/test"},
                {"--output", "-o", "FILE", "where to write the model (default what.json)"},
                {"--generator", "", "FILE", "3D: where to write G_A, fitted to the same crops (default what_generator.json)"},
                {"--rgb", "", "", "train on maps lifted from each view's colour image alone (as load rgb; default output what_rgb.json)"},
                {"--views", "", "STEM ...", "only these views (e.g. az030_el40)"},
                {"--scenes", "", "N", "only the first N scenes of each split"},
                {"--seed", "", "S", "random seed of the empty boxes (default: the session's)"},
                kSpaceFlag},
               "train the what detector D_A on crops of the map (true boxes, proposals); print its test accuracy per word",
               TrainWhat});
}

}  // namespace els
