// ground, what, compare
#include <algorithm>
#include <cmath>

#include "lang/lexicon.h"
#include "lang/parser.h"
#include "repl/command.h"
#include "vision/compare.h"
#include "vision/feature_map.h"
#include "vision/grounding.h"
#include "vision/proposals.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"
#include "world/where_model.h"

namespace els {
namespace {

// The imagined scene's canvas against the map: each imagined object's crop
// of the canvas (G_A's appearance, painted) against the proposals' crops of
// the map, every object a different proposal, at the least total distance.
Status Compare(Session& session, const Args&, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(canvas, ImaginedMap(session));
  const Session::Imagined& imagined = session.imagined();
  ELS_ASSIGN_OR_RETURN(map, LoadedMap(session));
  ELS_ASSIGN_OR_RETURN(generator, session.what_generator());
  std::vector<ImaginedObject> objects;
  for (size_t k = 0; k < imagined.boxes.size(); ++k) objects.push_back({imagined.phrases[k], imagined.boxes[k]});
  ELS_ASSIGN_OR_RETURN(comparison, CompareImagined(*canvas, objects, *map, *generator));
  nlohmann::json matches = nlohmann::json::array();
  for (size_t k = 0; k < comparison.objects.size(); ++k) {
    const std::string phrase = imagined.phrases[k].Describe();
    const ComparedObject& c = comparison.objects[k];
    if (c.proposal < 0) {
      reply.Line(Format("imagined %zu (\"%s\"): no proposal left (the map has %zu)", k + 1, phrase.c_str(),
                        comparison.proposals));
      continue;
    }
    reply.Line(Format("imagined %zu (\"%s\") is proposal %d: distance %.2f", k + 1, phrase.c_str(), c.proposal + 1,
                      c.distance));
    matches.push_back({{"imagined", k + 1}, {"proposal", c.proposal + 1}, {"distance", c.distance}});
  }
  reply.Line(Format("the imagined scene against the map: mean distance %.2f over %s, each a different proposal",
                    comparison.mean_distance, Count(comparison.matched, "object").c_str()));
  reply.data()["matches"] = std::move(matches);
  reply.data()["mean_distance"] = comparison.mean_distance;
  return Status::Ok();
}

std::string Phrase(const DependencyTree& tree, int object) {
  const Mention& first = tree.mentions[tree.objects[object].mentions[0]];
  return first.pronoun ? tree.words[first.noun].form : tree.objects[object].attributes.Describe();
}

}  // namespace

StatusOr<Perceived> Perceive(Session& session, Candidates from, Space space, bool needs_discourse) {
  const bool gt_boxes = from == Candidates::kTrueBoxes;
  ELS_ASSIGN_OR_RETURN(loaded, LoadedMap(session));
  const FeatureMap& map = *loaded;
  Perceived p;
  ELS_ASSIGN_OR_RETURN(what, session.what_model_for(map, space));
  ELS_ASSIGN_OR_RETURN(where, session.where_model(space));
  p.what = what;
  p.where = where;
  if (gt_boxes) {
    for (const Object& o : session.scene().objects()) p.candidates.push_back(o.box);
    if (p.candidates.empty()) return FailedPrecondition("--boxes gt needs a scene (\"scene load\", \"scene generate\")");
  } else {
    for (const Proposal& proposal : ProposeBoxes(map)) p.candidates.push_back(proposal.box);
  }
  if (space == Space::k2d) {
    ELS_ASSIGN_OR_RETURN(read, ReadInImage(p.candidates, session.last_view()->camera, session.last_view()->rgb));
    p.read = std::move(read);
  } else {
    p.read = ReadInMap(p.candidates, map);
    if (session.camera_frame()) p.options.view = session.last_view()->camera;  // a non-empty map has one
  }
  p.options.discourse = NearestCandidates(session.discourse().boxes, p.candidates);
  if (needs_discourse && p.options.discourse.empty())
    return InvalidArgument(session.discourse().boxes.empty()
                               ? "\"it\" refers to nothing: nothing has been grounded yet (ground a phrase first)"
                               : "\"it\" (" + session.discourse().phrase + ") is not among the " +
                                     (gt_boxes ? "scene's boxes" : "map's proposals") + " any more");
  return p;
}

StatusOr<Candidates> BoxesFlag(const Args& args) {
  ELS_ASSIGN_OR_RETURN(boxes, args.Text("--boxes", "proposals"));
  if (boxes != "proposals" && boxes != "gt") return args.Error("--boxes is \"proposals\" or \"gt\", got \"" + boxes + "\"");
  return boxes == "gt" ? Candidates::kTrueBoxes : Candidates::kProposals;
}

namespace {

Status GroundTree(Session& session, const DependencyTree& tree, Candidates from, Space space, Reply& reply) {
  const bool gt_boxes = from == Candidates::kTrueBoxes, flat = space == Space::k2d;
  if (tree.kind != UtteranceKind::kReferringExpression)
    return InvalidArgument("only a referring expression (\"the ... \") can be grounded");
  ELS_ASSIGN_OR_RETURN(perceived, Perceive(session, from, space, SaysItFromBefore(tree)));
  const std::vector<Box>& candidates = perceived.candidates;
  const std::vector<Box>& rects = perceived.read.rects;
  StatusOr<Grounding> found = Ground(tree, perceived.read.boxes, perceived.read.features, *perceived.what,
                                     *perceived.where, perceived.options);
  ELS_RETURN_IF_ERROR(found.status());
  const Grounding& grounding = *found;
  const char* kind = gt_boxes ? "scene object" : "proposal";
  const int referent = grounding.referent;
  const std::string said = PhraseText(tree, tree.target);
  reply.data()["boxes"] = nlohmann::json::array();
  if (grounding.ranked.empty()) {
    if (!grounding.problem.empty()) {
      reply.Line("nothing fits: " + grounding.problem);
      reply.data()["problem"] = grounding.problem;
    } else {
      reply.Line(Format("nothing in the map fits: no %s is \"%s\" by D_A (%.1f or more) with every stated relation "
                        "holding by D_S (0.5 or more)", kind, said.c_str(), grounding.plural ? 0.5 : 0.4));
    }
    reply.data()["found"] = false;
    return Status::Ok();
  }
  const Assignment& best = grounding.ranked[0];
  auto describe = [&](const Assignment& a) {
    for (size_t o = 0; o < tree.objects.size(); ++o) {
      if (a.boxes[o] < 0) continue;
      reply.Line(Format("  \"%s\" -> %s %d: D_A %.3f", Phrase(tree, static_cast<int>(o)).c_str(), kind, a.boxes[o] + 1,
                        a.unary[o]));
    }
    for (size_t r = 0; r < tree.relations.size(); ++r) {
      const Relation& rel = tree.relations[r];
      if (a.pairwise[r] <= 0) continue;
      const int s = a.boxes[tree.mentions[rel.subject].object], o = a.boxes[tree.mentions[rel.object].object];
      if (IsSuperlative(rel.name) && s >= 0 && o >= 0) {
        reply.Line(Format("  %s %s %s: %.2f apart on the ground", Phrase(tree, tree.mentions[rel.subject].object).c_str(),
                          rel.name.c_str(), Phrase(tree, tree.mentions[rel.object].object).c_str(),
                          (candidates[s].center - candidates[o].center).head<2>().norm()));
        continue;
      }
      reply.Line(Format("  %s %s %s: %s %.3f", Phrase(tree, tree.mentions[rel.subject].object).c_str(), rel.name.c_str(),
                        Phrase(tree, tree.mentions[rel.object].object).c_str(),
                        SameAttribute(rel.name).empty() ? "D_S" : "D_A alike", a.pairwise[r]));
    }
  };
  if (grounding.ambiguous) {
    const Assignment& second = grounding.ranked[1];
    reply.Line(Format("\"%s\" is ambiguous: %s %d (score %.3f) or %s %d (score %.3f); which one is meant?",
                      said.c_str(), kind, best.boxes[referent] + 1, best.score, kind,
                      second.boxes[referent] + 1, second.score));
    reply.data()["ambiguous"] = true;
    reply.data()["candidates"] = {best.boxes[referent] + 1, second.boxes[referent] + 1};
    return Status::Ok();
  }
  const std::vector<int> chosen = grounding.plural ? grounding.members : std::vector<int>{best.boxes[referent]};
  auto box_line = [&](int j) {
    if (flat) {
      const Box& rect = rects[j];
      reply.Line(Format("  rectangle: centre %.1f %.1f, size %.1f %.1f (pixels of the last loaded view)",
                        rect.center.x(), rect.center.y(), 2 * rect.half_extents.x(), 2 * rect.half_extents.y()));
      return;
    }
    const Box& box = candidates[j];
    reply.Line(Format("  box: centre %.3f %.3f %.3f, size %.3f %.3f %.3f, yaw %.1f (world frame)", box.center.x(),
                      box.center.y(), box.center.z(), 2 * box.half_extents.x(), 2 * box.half_extents.y(),
                      2 * box.half_extents.z(), box.yaw_rad * 180 / M_PI));
  };
  if (grounding.plural) {
    std::string list;
    for (int j : chosen) list += (list.empty() ? "" : ", ") + std::to_string(j + 1);
    reply.Line(Format("\"%s\" are %zu %s%s: %s%s", said.c_str(), chosen.size(), kind, chosen.size() == 1 ? "" : "s",
                      list.c_str(), flat ? " (2D baseline)" : ""));
    for (size_t i = 0; i < chosen.size(); ++i) {
      reply.Line(Format("  %s %d, score %.3f", kind, chosen[i] + 1, i < grounding.ranked.size() ? grounding.ranked[i].score : 0.0));
      box_line(chosen[i]);
    }
    describe(best);
  } else {
    reply.Line(Format("\"%s\" is %s %d, score %.3f%s", said.c_str(), kind, best.boxes[referent] + 1, best.score,
                      flat ? " (2D baseline)" : ""));
    box_line(best.boxes[referent]);
    describe(best);
    if (grounding.ranked.size() > 1)
      reply.Line(Format("  next best: %s %d, score %.3f", kind, grounding.ranked[1].boxes[referent] + 1,
                        grounding.ranked[1].score));
  }
  Session::Discourse discourse{{}, said};
  nlohmann::json indices = nlohmann::json::array();
  for (int j : chosen) {
    indices.push_back(j + 1);
    if (flat) {
      const Box& rect = rects[j];
      reply.data()["boxes"].push_back({{"center", {rect.center.x(), rect.center.y()}},
                                       {"size", {2 * rect.half_extents.x(), 2 * rect.half_extents.y()}}});
    } else {
      reply.data()["boxes"].push_back(BoxJson(candidates[j]));
    }
    discourse.boxes.push_back(candidates[j]);
  }
  if (chosen.size() == 1) {
    if (flat) reply.data()["rect"] = reply.data()["boxes"][0];
    else reply.data()["box"] = reply.data()["boxes"][0];
  }
  if (!flat) session.set_referent(candidates[chosen[0]]);
  session.set_discourse(std::move(discourse));
  reply.data()["found"] = true;
  reply.data()["score"] = best.score;
  reply.data()["index"] = best.boxes[referent] + 1;
  reply.data()["indices"] = std::move(indices);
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

Status GroundCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(from, BoxesFlag(args));
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  StatusOr<DependencyTree> tree = ParseUtterance(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), "ground: " + tree.status().message());
  return GroundTree(session, *tree, from, space, reply);
}

}  // namespace

Status GroundUtterance(Session& session, const DependencyTree& tree, Reply& reply) {
  return GroundTree(session, tree, Candidates::kProposals, Space::k3d, reply);
}

void AddGroundCommands(std::vector<Command>& t) {
  t.push_back({"ground", "TEXT", 1, 1000,
               {{"--boxes", "", "proposals|gt", "candidates: proposals from the map (default) or the scene's true boxes"},
                kSpaceFlag},
               "find the box a referring expression means in the loaded map (what and where detectors)", GroundCommand});
  t.push_back({"what", "N", 1, 1, {}, "the what detector's probability of each word for proposal N of the map", What});
  t.push_back({"compare", "", 0, 0, {},
               "match the imagined scene's objects (their drawn appearance) to distinct proposals of the map, nearest in features",
               Compare});
}

}  // namespace els
