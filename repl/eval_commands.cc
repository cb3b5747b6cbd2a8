// eval afford|proposals|ground|clevr|robot: the harnesses of repl/eval/, printed.
#include "repl/command.h"
#include "repl/eval/afford_eval.h"
#include "repl/eval/clevr_eval.h"
#include "repl/eval/grounding_eval.h"
#include "repl/eval/proposal_eval.h"
#include "repl/eval/table3.h"
#include "world/arm_world.h"
#include "vision/grounding.h"
#include "vision/learned_map.h"
#include "vision/refexps.h"

namespace els {
namespace {

Sensing SensingFlag(const Args& args) { return args.Has("--rgb") ? Sensing::kRgb : Sensing::kRgbd; }

const char* ViewKind(Sensing sensing, const EvalHooks& hooks) {
  if (hooks.lift) return sensing == Sensing::kRgb ? "RGB view lifted by the GRNN" : "RGB-D view lifted by the GRNN";
  return sensing == Sensing::kRgb ? "RGB view lifted by the ground plane" : "RGB-D view";
}

// The views of the dataset split named by the first positional argument.
StatusOr<std::vector<ViewFiles>> SplitViews(const Args& args) {
  ELS_ASSIGN_OR_RETURN(limit, args.Int("--scenes", 1000000, 1, 1000000));
  return ListViews(args.positional()[0], args.Values("--views"), static_cast<int>(limit));
}

Status EvalAfford(Session& session, const Args& args, Reply& reply) {
  AffordOptions options;
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(tries, args.Int("--tries", options.max_tries, 1, 100000));
  options.max_tries = static_cast<int>(tries);
  ELS_ASSIGN_OR_RETURN(min_probability, args.Number("--min-probability", options.min_probability, 0.5, 0.99));
  options.min_probability = min_probability;
  std::vector<Space> spaces{Space::k3d, Space::k2d};
  if (args.Has("--space")) {
    ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
    spaces = {space};
  }
  const std::string& path = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(items, ReadLabelledDescriptions(path));
  for (Space space : spaces) {
    ELS_ASSIGN_OR_RETURN(canvas, CanvasSpaceOf(session, space, options));
    ELS_ASSIGN_OR_RETURN(result, EvaluateAffordability(items, canvas, options, Hooks(session)));
    const char* name = Name(space);
    size_t next = 0;
    for (int line : result.wrong_lines) {
      while (items[next].line != line) ++next;
      const bool label = items[next].affordable;
      reply.Line(Format("%s:%d: %s judged %s, labelled %s", path.c_str(), line, name,
                        label ? "impossible" : "affordable", label ? "affordable" : "impossible"));
    }
    const double canvases =
        result.judged_affordable ? static_cast<double>(result.canvases_to_affordable) / result.judged_affordable : 0;
    reply.Line(Format("%s affordability: %d of %d right (%.1f%%) on %s; %.1f canvases per affordable verdict, "
                      "%d per impossible one",
                      name, result.right, result.total, result.total ? 100.0 * result.right / result.total : 0.0,
                      path.c_str(), canvases, options.max_tries));
    reply.data()[space == Space::k2d ? "2d" : "3d"] = {{"right", result.right},
                                                       {"total", result.total},
                                                       {"wrong_lines", result.wrong_lines},
                                                       {"canvases_per_affordable", canvases}};
  }
  return Status::Ok();
}

Status EvalProposals(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(views, SplitViews(args));
  ProposalEvalOptions options;
  options.sensing = SensingFlag(args);
  options.list_misses = args.Has("--misses");
  ELS_ASSIGN_OR_RETURN(hooks, LiftingHooks(session, args, options.sensing));
  ELS_ASSIGN_OR_RETURN(result, EvaluateProposals(views, options, hooks));
  reply.Line(Format("proposals from one %s: AP@0.5 %.3f in 3D, %.3f projected to 2D (recall %.3f, %.3f)",
                    ViewKind(options.sensing, hooks), result.ap_3d, result.ap_2d, result.recall_3d, result.recall_2d));
  reply.Line(Format("over %d views of %s: %d objects in view, %zu proposals", result.views,
                    args.positional()[0].c_str(), result.objects, result.proposals));
  reply.data()["ap_3d"] = result.ap_3d;
  reply.data()["ap_2d"] = result.ap_2d;
  reply.data()["views"] = result.views;
  reply.data()["objects"] = result.objects;
  reply.data()["proposals"] = result.proposals;
  if (!options.list_misses) return Status::Ok();
  std::string by = result.misses_by_elevation.empty() ? "" : ":";
  for (const auto& [elevation, n] : result.misses_by_elevation) by += Format(" %s %d", elevation.c_str(), n);
  reply.Line(Format("missed %zu of %d objects (no proposal at IoU 0.5)%s", result.misses.size(), result.objects,
                    by.c_str()));
  nlohmann::json misses = nlohmann::json::array();
  for (const ProposalMiss& m : result.misses) {
    std::string next_to;
    for (int j : m.beside) next_to += Format("%s %d", next_to.empty() ? ", beside" : ",", j);
    if (!m.beside.empty()) next_to += " of its colour";
    reply.Line(Format("  %s %s object %d, %s at (%.2f, %.2f): %d pixels%s, best IoU %.2f", m.scene.c_str(),
                      m.view.c_str(), m.object, m.description.c_str(), m.x, m.y, m.pixels, next_to.c_str(),
                      m.best_iou));
    misses.push_back({{"scene", m.scene}, {"view", m.view}, {"object", m.object}, {"description", m.description},
                      {"pixels", m.pixels}, {"beside", m.beside}, {"best_iou", m.best_iou}});
  }
  reply.data()["misses"] = std::move(misses);
  return Status::Ok();
}

Status EvalGround(Session& session, const Args& args, Reply& reply) {
  GroundingEvalOptions options;
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  options.space = space;
  options.sensing = SensingFlag(args);
  ELS_ASSIGN_OR_RETURN(boxes, args.Text("--boxes", "proposals"));
  if (boxes != "proposals" && boxes != "gt") return args.Error("--boxes is \"proposals\" or \"gt\", got \"" + boxes + "\"");
  options.candidates = boxes == "gt" ? Candidates::kTrueBoxes : Candidates::kProposals;
  ELS_ASSIGN_OR_RETURN(hooks, LiftingHooks(session, args, options.sensing));
  if (hooks.lift && space == Space::k2d) return args.Error("--lifting learned lifts into the 3D map; the 2D baseline reads images");
  ELS_ASSIGN_OR_RETURN(what, session.what_model(space, options.sensing, static_cast<bool>(hooks.lift)));
  ELS_ASSIGN_OR_RETURN(where, session.where_model(space));
  ELS_ASSIGN_OR_RETURN(views, SplitViews(args));
  ELS_ASSIGN_OR_RETURN(result, EvaluateGrounding(views, options, *what, *where, hooks));
  const GroundingTally all = result.All();
  const struct {
    const char* name;
    const GroundingTally& tally;
  } rows[] = {{"attributes", result.attributes}, {"relations", result.relations}, {"all", all}};
  for (const auto& [name, t] : rows) {
    reply.Line(Format("  %-10s F1 %.3f (precision %.3f, recall %.3f) over %d expressions", name, t.F1(),
                      t.Precision(), t.Recall(), t.total));
    reply.data()[name] = {{"f1", t.F1()}, {"precision", t.Precision()}, {"recall", t.Recall()}, {"expressions", t.total}};
  }
  for (size_t f = 0; f < result.families.size(); ++f) {
    const GroundingTally& t = result.families[f];
    const std::string& name = RefexpFamilies()[f];
    reply.Line(Format("  %-12s F1 %.3f (precision %.3f, recall %.3f) over %d expressions", name.c_str(), t.F1(),
                      t.Precision(), t.Recall(), t.total));
    reply.data()["families"][name] = {{"f1", t.F1()}, {"precision", t.Precision()}, {"recall", t.Recall()},
                                      {"expressions", t.total}};
  }
  reply.Line(Format("  withheld   %d ambiguous, %d with nothing that fits", result.ambiguous, result.nothing_fits));
  reply.data()["withheld"] = {{"ambiguous", result.ambiguous}, {"nothing_fits", result.nothing_fits}};
  const GroundingOptions thresholds;
  const std::array<int, 5>& why = result.why;
  reply.Line(Format("  why nothing fits (first that holds): no box on the target %d, its D_A < %.1f %d, no box on the anchor %d, "
                    "its D_A < %.1f %d, D_S < %.1f %d",
                    why[0], thresholds.min_unary, why[1], why[2], thresholds.min_unary, why[3], thresholds.min_pairwise, why[4]));
  reply.data()["withheld"]["why"] = {{"target_unboxed", why[0]}, {"target_phrase", why[1]}, {"anchor_unboxed", why[2]},
                                     {"anchor_phrase", why[3]}, {"relation", why[4]}};
  reply.Line(Format("referential detection in %s from %s, one %s each: %zu views of %s",
                    space == Space::k2d ? "2D (the baseline; right: 2D IoU of 0.5)" : "3D",
                    options.candidates == Candidates::kTrueBoxes ? "true boxes" : "proposals", ViewKind(options.sensing, hooks),
                    views.size(), args.positional()[0].c_str()));
  if (space == Space::k2d) return Status::Ok();
  ELS_ASSIGN_OR_RETURN(invariance, MeasureViewInvariance(views, options.sensing, *what, hooks));
  if (!invariance) return Status::Ok();
  const ViewInvariance& v = *invariance;
  reply.Line(Format("  view invariance, views 180 degrees apart: cosine of crop features %.3f for the same object, "
                    "%.3f for different ones; of D_A's word probabilities %.3f and %.3f (%d objects)",
                    v.features_same, v.features_other, v.words_same, v.words_other, v.objects));
  reply.data()["invariance"] = {{"features_same", v.features_same}, {"features_other", v.features_other},
                                {"words_same", v.words_same}, {"words_other", v.words_other}};
  return Status::Ok();
}

Status EvalClevr(Session& session, const Args& args, Reply& reply) {
  const Sensing sensing = SensingFlag(args);
  ELS_ASSIGN_OR_RETURN(hooks, LiftingHooks(session, args, sensing));
  ELS_ASSIGN_OR_RETURN(what, session.what_model(Space::k3d, sensing, static_cast<bool>(hooks.lift)));
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  const std::string& dir = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(expressions, args.Text("--expressions", "refexps.tsv"));
  ELS_ASSIGN_OR_RETURN(result, EvaluateClevr(dir, expressions, sensing, *what, *where, hooks));
  for (const std::string& line : result.wrong) reply.Line(line);
  auto percent = [](int right, int total) { return total ? 100.0 * right / total : 0.0; };
  for (size_t f = 0; f < result.families.size(); ++f) {
    const auto [right, total] = result.family_counts[f];
    reply.Line(Format("  %-12s %3d of %3d (%.1f%%)", result.families[f].c_str(), right, total, percent(right, total)));
    reply.data()["families"][result.families[f]] = {{"right", right}, {"total", total}};
  }
  reply.Line(Format("grounding %s in %s: %d of %d right (%.1f%%), from proposals%s, words as seen from each camera",
                    expressions.c_str(), dir.c_str(), result.right, result.total, percent(result.right, result.total),
                    hooks.lift                  ? (sensing == Sensing::kRgb ? " of the colour images lifted by the GRNN"
                                                                            : " of the RGB-D images lifted by the GRNN")
                    : sensing == Sensing::kRgb ? " of the colour images lifted by the ground plane"
                                               : ""));
  reply.data()["right"] = result.right;
  reply.data()["total"] = result.total;
  return Status::Ok();
}

// The paper's Table 3: seven relations x N seeded tables, 3D and 2D.
Status EvalRobot(Session& session, const Args& args, Reply& reply) {
  Table3Options options;
  ELS_ASSIGN_OR_RETURN(trials, args.Int("--trials", 5, 1, 100));
  ELS_ASSIGN_OR_RETURN(distractors, args.Int("--distractors", 2, 0, 4));
  options.trials = static_cast<int>(trials);
  options.distractors = static_cast<int>(distractors);
  options.seed = session.seed();
  options.camera_frame = session.camera_frame();
  options.pick_and_place = args.Has("--pick");
  if (args.Has("--space")) {
    ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
    options.spaces = {space};
  }
  ELS_ASSIGN_OR_RETURN(robot, session.robot());
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  ELS_ASSIGN_OR_RETURN(models3d, InstructionModelsFor(session, Space::k3d));
  ELS_ASSIGN_OR_RETURN(models2d, InstructionModelsFor(session, Space::k2d));
  StatusOr<Table3> run = RunTable3(*robot, session.chain(), *renderer, models3d, models2d, options, Hooks(session),
                                   [&](const Table3Trial& t) {
    session.Say(Format("  %s%s%s %s trial %d: %s%s", t.group.c_str(), t.group.empty() ? "" : ", ", Name(t.space),
                       t.relation.c_str(), t.trial + 1, t.outcome.c_str(),
                       t.judged && t.perceived_success != t.success
                           ? Format(" [seen: %s: %s]", t.perceived_success ? "success" : "failure", t.perceived.c_str()).c_str()
                           : ""));
  });
  ELS_RETURN_IF_ERROR(run.status());
  Table3& table = *run;
  if (table.last_world) {
    session.set_scene(table.last_world->CurrentScene());
    session.set_arm_world(std::move(table.last_world));
  }
  std::string header = Format("%-18s", options.pick_and_place ? "moved / anchor" : "relation"),
              sum = Format("%-18s", "all");
  for (Space space : options.spaces) header += Format("       %s", Name(space));
  reply.Line(header);
  nlohmann::json rows = nlohmann::json::object();
  auto add_row = [&](const std::string& name, const std::function<std::pair<int, int>(Space)>& count) {
    std::string row = Format("%-18s", name.c_str());
    for (Space space : options.spaces) {
      const auto [n, of] = count(space);
      row += Format("  %7s", Format("%d/%d", n, of).c_str());
      rows[name][space == Space::k2d ? "2d" : "3d"] = n;
    }
    reply.Line(row);
  };
  if (options.pick_and_place) {
    for (Shape shape : options.shapes)
      for (const char* anchor : {" / bowl", " / object", " / on a cube"}) {
        const std::string group = std::string(Name(shape)) + anchor;
        add_row(group, [&](Space space) {
          return std::pair(table.GroupSuccesses(group, space), table.GroupTrials(group, space));
        });
      }
  } else {
    for (const std::string& relation : options.relations)
      add_row(relation, [&](Space space) { return std::pair(table.Successes(relation, space), options.trials); });
  }
  for (Space space : options.spaces) {
    const int all = table.Count([&](const Table3Trial& t) { return t.space == space; });
    sum += Format("  %7s", Format("%d/%d", table.Successes(space), all).c_str());
  }
  reply.Line(sum);
  std::string seen = "seen by perception:";
  for (Space space : options.spaces) {
    const int judged = table.Judged(space), agree = table.Agreements(space);
    const int perceived = table.Count([&](const Table3Trial& t) { return t.space == space && t.perceived_success; });
    seen += Format(" %s %d successes, agreeing with the simulator on %d of %d judged;", Name(space), perceived, agree,
                   judged);
    const char* key = space == Space::k2d ? "2d" : "3d";
    reply.data()["perceived_successes"][key] = perceived;
    reply.data()["agreements"][key] = agree;
    reply.data()["judged"][key] = judged;
  }
  seen.pop_back();
  reply.Line(seen);
  if (options.pick_and_place) {
    std::string failures = "grasp failures:";
    for (Space space : options.spaces) {
      failures += Format(" %s %d", Name(space), table.GraspFailures(space));
      reply.data()["grasp_failures"][space == Space::k2d ? "2d" : "3d"] = table.GraspFailures(space);
    }
    reply.Line(failures + Format("; seeds %llu..%llu, %d distractors", static_cast<unsigned long long>(options.seed),
                                 static_cast<unsigned long long>(options.seed + options.trials - 1),
                                 options.distractors));
  } else {
    reply.Line(Format("paper: 31/35 (3D) vs 11/35 (2D); seeds %llu..%llu, %d distractors",
                      static_cast<unsigned long long>(options.seed),
                      static_cast<unsigned long long>(options.seed + options.trials - 1), options.distractors));
  }
  reply.data()["slowest_seconds"] = table.slowest_seconds;
  reply.data()["table"] = std::move(rows);
  reply.data()["trials"] = options.trials;
  return Status::Ok();
}

constexpr FlagSpec kViewsFlag{"--views", "", "STEM ...", "only these views (e.g. az030_el40)"};
constexpr FlagSpec kScenesFlag{"--scenes", "", "N", "only the first N scenes"};
constexpr FlagSpec kRgbFlag{"--rgb", "", "", "lift each view from its colour image alone (as load rgb)"};

}  // namespace

StatusOr<EvalHooks> LiftingHooks(Session& session, const Args& args, Sensing sensing) {
  EvalHooks hooks = Hooks(session);
  const bool rgbd = sensing == Sensing::kRgbd;
  const std::string rules = rgbd ? "geometric" : "rules";
  ELS_ASSIGN_OR_RETURN(lifting, args.Text("--lifting", rules));
  if (lifting != rules && lifting != "learned")
    return args.Error("--lifting expects " + rules + " or learned, got \"" + lifting + "\"");
  if (lifting == rules) {
    if (args.Has("--weights")) return args.Error("--weights is for --lifting learned");
    return hooks;
  }
  ELS_ASSIGN_OR_RETURN(weights, args.Text("--weights", session.ModelPath(rgbd ? "grnn_rgbd.pt" : "grnn_rgb.pt")));
  ELS_ASSIGN_OR_RETURN(grnn, session.grnn(weights, rgbd));
  hooks.lift = [grnn, rgbd](const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, FeatureMap& map) -> Status {
    const GrnnView view{rgb, depth, camera};
    ELS_ASSIGN_OR_RETURN(occupancy, grnn->Occupancy(std::span(&view, 1)));
    GrnnOptions options;
    options.depth_input = rgbd;
    PaintFromGrnn(map, options, occupancy, std::span(&view, 1));
    return Status::Ok();
  };
  return hooks;
}

void AddEvalCommands(std::vector<Command>& t) {
  t.push_back({"eval afford", "FILE", 1, 1,
               {{"--tries", "", "N", "canvases to draw before judging impossible (default 200)"},
                {"--min-probability", "", "P", "how sure D_S must be that a stated direction holds, 0.5 to 0.99 (default 0.7)"},
                {"--seed", "", "S", "random seed (default: the session's)"},
                kSpaceFlag},
               "affordability accuracy on \"label<TAB>description\" lines (affordable|impossible), 3D and 2D",
               EvalAfford});
  t.push_back({"eval proposals", "DIR", 1, 1,
               {kViewsFlag, kScenesFlag, kRgbFlag, kLiftingFlag, kWeightsFlag,
                {"--misses", "", "", "count by elevation and list the objects no proposal overlaps at IoU 0.5 (numbered as \"scene show\" does)"}},
               "AP@0.5 of the 3D proposals (and projected to 2D) from each view of a dataset split alone",
               EvalProposals});
  t.push_back({"eval ground", "DIR", 1, 1,
               {{"--boxes", "", "proposals|gt", "candidates: proposals from each view (default) or the scene's true boxes"},
                kViewsFlag, kScenesFlag, kRgbFlag, kLiftingFlag, kWeightsFlag, kSpaceFlag},
               "referential detection F1 on expressions made from each view of a dataset split; view invariance",
               EvalGround});
  t.push_back({"eval clevr", "DIR", 1, 1,
               {kRgbFlag, kLiftingFlag, kWeightsFlag, {"--expressions", "", "FILE", "the expressions, in DIR or a path (default refexps.tsv; CLEVR-Ref+'s: refplus.tsv)"}},
               "grounding accuracy on official CLEVR renders (scenes.json, expressions, images and cameras), per family",
               EvalClevr});
  t.push_back({"eval robot", "", 0, 0,
               {{"--trials", "", "N", "seeded tables per relation (default 5; seeds S..S+N-1)"},
                {"--distractors", "", "N", "distractors on each table (default 2)"},
                {"--pick", "", "", "the pick-and-place table instead: a red cube, sphere and cylinder on the table, "
                                   "each picked up and put by each relation of the bowl and of another object"},
                kSpaceFlag},
               "the paper's Table 3: seven placement relations x N trials, 3D and 2D planners", EvalRobot});
}

}  // namespace els
