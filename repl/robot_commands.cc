// robot reset|status|snapshot|eval, do, place
#include <chrono>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "control/placement.h"
#include "control/table_perception.h"
#include "control/table_world.h"
#include "lang/lexicon.h"
#include "repl/command.h"
#include "vision/feature_map.h"
#include "vision/flat_space.h"
#include "vision/grounding.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "vision/what_model.h"
#include "world/arm_world.h"
#include "world/where_model.h"

namespace els {
namespace {

StatusOr<ArmWorld*> Table(Session& session) {
  if (session.arm_world() == nullptr) return FailedPrecondition("there is no robot yet: \"robot reset\" sets up its table");
  return session.arm_world();
}

Eigen::Vector3d InScene(const ArmWorld& world, const Eigen::Vector3d& p_W) { return p_W / world.setup().scale_m; }

// The world drawn from `camera`, with the arm as orange segments over it.
StatusOr<ImageRgb8> Picture(Session& session, const ArmWorld& world, const Camera& camera) {
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  Frame frame;
  ELS_RETURN_IF_ERROR(renderer->Render(world.CurrentScene(), camera, frame));
  // Each link a 5 cm band at its distance from the camera (the iiwa is 13 cm
  // wide; thinner, the table stays visible: the arm is drawn over it).
  const std::vector<Eigen::Vector3d> joints = world.JointOrigins();
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  for (size_t i = 0; i + 1 < joints.size(); ++i) {
    const Eigen::Vector3d a = InScene(world, joints[i]), b = InScene(world, joints[i + 1]);
    const double depth = std::max(0.1, (X_CW * ((a + b) / 2)).z());
    const int width = std::clamp(static_cast<int>(0.05 / world.setup().scale_m * camera.fx / depth), 2, 40);
    DrawSegment(frame.rgb, a, b, camera, {255, 120, 0}, width);
  }
  // The fingers: two prongs either side of the tool point, across its x axis.
  const Eigen::Isometry3d X_WT = world.ToolPose();
  const Eigen::Vector3d tip = InScene(world, X_WT.translation());
  const Eigen::Vector3d side = X_WT.linear().col(1) * (world.held() >= 0 ? 0.4 : 0.6);
  for (double sign : {-1.0, 1.0})
    DrawSegment(frame.rgb, tip + sign * side + Eigen::Vector3d(0, 0, 0.3), tip + sign * side - Eigen::Vector3d(0, 0, 0.5),
                camera, {90, 90, 90}, 3);
  return frame.rgb;
}

void ShowStatus(const ArmWorld& world, Reply& reply) {
  const Eigen::VectorXd q = world.JointPositions();
  std::string joints;
  for (int i = 0; i < q.size(); ++i) joints += Format("%s%.1f", i ? " " : "", q[i] * 180 / M_PI);
  reply.Line("joints (degrees): " + joints);
  const Eigen::Isometry3d X_WT = world.ToolPose();
  const Eigen::Vector3d p = X_WT.translation();
  const Eigen::Vector3d s = InScene(world, p);
  reply.Line(Format("tool: (%.3f, %.3f, %.3f) m, (%.2f, %.2f, %.2f) in scene units, yaw %.1f degrees, pointing %s", p.x(),
                    p.y(), p.z(), s.x(), s.y(), s.z(), ToolYaw(X_WT) * 180 / M_PI,
                    X_WT.linear()(2, 2) < -0.99 ? "down" : "off vertical"));
  const Scene scene = world.CurrentScene();
  reply.Line(world.held() >= 0 ? "holding object " + std::to_string(world.held() + 1) + ", the " +
                                     scene.object(world.held()).Description()
                               : "holding nothing");
  std::vector<double> q_deg(q.data(), q.data() + q.size());
  for (double& v : q_deg) v *= 180 / M_PI;
  reply.data()["joints_deg"] = q_deg;
  reply.data()["tool_m"] = {p.x(), p.y(), p.z()};
  reply.data()["held"] = world.held() + 1;
  ShowScene(scene, reply);
}

Status Reset(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(distractors, args.Int("--distractors", 0, 0, 4));
  ELS_ASSIGN_OR_RETURN(robot, session.robot());
  ELS_ASSIGN_OR_RETURN(world, MakeTableWorld(*robot, session.chain(), {seed, static_cast<int>(distractors)}));
  world->Step(24);
  session.set_scene(world->CurrentScene());
  session.set_referent(std::nullopt);
  reply.Line(Format("the %s at a table with a small red cube held over a large green bowl and %s (seed %llu)",
                    robot->name.c_str(), Count(static_cast<size_t>(distractors), "distractor").c_str(),
                    static_cast<unsigned long long>(seed)));
  ShowStatus(*world, reply);
  session.set_arm_world(std::move(world));
  return Status::Ok();
}

Status StatusCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  ShowStatus(*world, reply);
  return Status::Ok();
}

StatusOr<Camera> SnapshotCamera(const Args& args) {
  ELS_ASSIGN_OR_RETURN(size, SizeFlag(args, "480x320"));
  ELS_ASSIGN_OR_RETURN(view_text, args.Text("--view", ""));
  if (view_text.empty() && !args.Has("--size")) return RobotCamera();
  View view{0, 30};
  if (!view_text.empty()) {
    StatusOr<std::pair<double, double>> pair = ParsePair(view_text);
    if (!pair.ok()) return args.Error("--view expects " + pair.status().message());
    view = {pair->first, pair->second};
    Status s = CheckView(view);
    if (!s.ok()) return args.Error("view \"" + view_text + "\": " + s.message());
  }
  return CameraForView(view, Eigen::Vector3d(0, 3, 4), 30, size.first, size.second);  // the table and the arm
}

Status Snapshot(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  const std::string& path = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(camera, SnapshotCamera(args));
  ELS_ASSIGN_OR_RETURN(image, Picture(session, *world, camera));
  if (session.referent()) DrawBox(image, *session.referent(), camera, {40, 255, 40});
  ELS_RETURN_IF_ERROR(WriteRgbPng(image, path));
  reply.Line(Format("wrote %s (%dx%d)", path.c_str(), image.width, image.height));
  reply.data()["path"] = path;
  return Status::Ok();
}

// The instruction's object and anchor, found by perception in one RGB-D
// image of the robot's camera.
struct Grounded {
  TableView seen;
  int anchor_truth = -1;  // the simulator's object the anchor box is (for the verdict)
  double object_score = 0, anchor_score = 0;
  std::string line;  // what was perceived, for the user
};

StatusOr<Grounded> Perceive(Session& session, ArmWorld& world, const DependencyTree& tree) {
  const Relation& goal = tree.relations[tree.goal];
  const int object = tree.mentions[tree.target].object, anchor = tree.mentions[goal.object].object;
  if (world.held() < 0) return FailedPrecondition("the gripper holds nothing to place");
  // Render the table from the robot's camera and lift it into the map.
  const Camera camera = RobotCamera();
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  Frame frame;
  ELS_RETURN_IF_ERROR(renderer->Render(world.CurrentScene(), camera, frame));
  FeatureMap& map = session.NewMap(RobotMapGrid());
  ELS_RETURN_IF_ERROR(map.Fuse(frame.rgb, frame.depth, camera));
  session.set_last_view({camera, frame.rgb});
  const Eigen::Isometry3d X_WT = world.ToolPose();
  ELS_ASSIGN_OR_RETURN(sight, SeeTable(map, InScene(world, X_WT.translation()), ToolYaw(X_WT),
                                       kGripOpening / world.setup().scale_m));
  // Ground the two phrases jointly, without the goal (it does not hold yet).
  DependencyTree refexp = tree;
  refexp.kind = UtteranceKind::kReferringExpression;
  refexp.relations.erase(refexp.relations.begin() + tree.goal);
  std::vector<Box> candidates{sight.held};
  for (const Proposal& p : sight.proposals) candidates.push_back(p.box);
  ELS_ASSIGN_OR_RETURN(what, session.what_model());
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  GroundingOptions options;
  if (session.camera_frame()) options.view = camera;
  std::vector<Eigen::VectorXf> features{sight.held_features};
  for (const Proposal& p : sight.proposals) features.push_back(CropFeatures(map, p.box));
  ELS_ASSIGN_OR_RETURN(grounding, Ground(refexp, candidates, features, *what, *where, options));
  auto phrase = [&](int o) { return "\"the " + tree.objects[o].attributes.Describe() + "\""; };
  if (grounding.ranked.empty())
    return FailedPrecondition("nothing on the table fits " + phrase(object) + " and " + phrase(anchor) +
                              " (D_A 0.4 or more for each, in the robot camera's view)");
  // Either phrase may be the ambiguous one: ground with each as the referent.
  refexp.target = goal.object;
  ELS_ASSIGN_OR_RETURN(by_anchor, Ground(refexp, candidates, features, *what, *where, options));
  auto candidate = [](int i) { return i == 0 ? std::string("the box in the gripper") : Format("proposal %d", i); };
  for (const Grounding* g : {&grounding, &by_anchor})
    if (g->ambiguous) {
      const int o = g->referent;
      const Assignment &a = g->ranked[0], &b = g->ranked[1];
      return FailedPrecondition(Format("%s is ambiguous: %s (score %.3f) or %s (score %.3f); which one is meant?",
                                       phrase(o).c_str(), candidate(a.boxes[o]).c_str(), a.score,
                                       candidate(b.boxes[o]).c_str(), b.score));
    }
  const Assignment& best = grounding.ranked[0];
  if (best.boxes[object] != 0)
    return FailedPrecondition(phrase(object) + " is on the table, not in the gripper; the arm places only what it holds");
  Grounded g;
  g.seen.object = sight.held;
  g.seen.anchor = candidates[best.boxes[anchor]];
  g.seen.anchor_is_bowl = tree.objects[anchor].attributes.shape == "bowl";
  for (size_t i = 1; i < candidates.size(); ++i)
    if (static_cast<int>(i) != best.boxes[anchor]) g.seen.others.push_back(candidates[i]);
  g.object_score = best.unary[object];
  g.anchor_score = best.unary[anchor];
  // The simulator's object under the anchor's box, for the verdict only.
  const Scene truth = world.CurrentScene();
  double nearest = 1e9;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (truth.object(i).box.center - g.seen.anchor.center).head<2>().norm();
    if (static_cast<int>(i) != world.held() && d < nearest) nearest = d, g.anchor_truth = static_cast<int>(i);
  }
  if (nearest > 0.5)
    return FailedPrecondition(phrase(anchor) + " was grounded where the table has no object");
  const Eigen::Vector3d& a = g.seen.anchor.center;
  g.line = Format("perceived: %s in the gripper (D_A %.3f); %s at (%.2f, %.2f) (D_A %.3f) among %zu proposals",
                  phrase(object).c_str(), g.object_score, phrase(anchor).c_str(), a.x(), a.y(), g.anchor_score,
                  sight.proposals.size());
  session.set_referent(g.seen.anchor);
  return g;
}

}  // namespace

Status FollowInstruction(Session& session, const DependencyTree& tree, bool flat, const std::string& frames,
                         bool quiet, Reply& reply) {
  if (tree.kind != UtteranceKind::kInstruction)
    return InvalidArgument("not an instruction (\"put the red cube left of the green bowl\"); a " +
                           std::string(Name(tree.kind)) + " goes to " +
                           (tree.kind == UtteranceKind::kDescription ? "afford" : "ground"));
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  const std::string relation = tree.relations[tree.goal].name;
  ELS_ASSIGN_OR_RETURN(where, session.where_model(flat));
  if (!where->Knows(relation) && relation != "in")
    return FailedPrecondition(Format("the arm cannot put something \"%s\" another: the %s where model has not learned it",
                                     std::string(RelationPhrase(relation)).c_str(), flat ? "2D" : "3D"));
  if (!frames.empty()) {
    std::error_code error;
    std::filesystem::create_directories(frames, error);
    if (error) return NotFound("cannot make the frames folder " + frames + ": " + error.message());
  }
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(grounded, Perceive(session, *world, tree));
  if (!quiet) session.Say(grounded.line);
  ToolController tool(*world, session.chain(), world->held());
  const int object = world->held();
  PlacementOptions options;
  options.flat = flat;
  options.seed = session.seed();
  options.interrupted = [] { return Session::interrupted(); };
  std::vector<std::string> said;
  options.progress = [&](const std::string& line) {
    if (!quiet) session.Say("  " + line);
    said.push_back(line);
  };
  int frame = 0;
  const Camera camera = RobotCamera();
  options.after_step = [&]() -> Status {
    if (frames.empty()) return Status::Ok();
    ELS_ASSIGN_OR_RETURN(image, Picture(session, *world, camera));
    return WriteRgbPng(image, Format("%s/frame_%04d.png", frames.c_str(), frame++));
  };
  StatusOr<PlacementReport> placed = PlaceHeldObject(tool, relation, grounded.seen, *where, options);
  session.set_scene(world->CurrentScene());  // the world as it is, whatever happened
  ELS_RETURN_IF_ERROR(placed.status());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const PlacementCheck check = CheckPlacement(*world, object, grounded.anchor_truth, relation);
  reply.data()["perceived"] = grounded.line;
  reply.data()["steps"] = said;
  const Eigen::Vector3d final_position = world->CurrentScene().object(object).box.center;
  reply.Line(Format("%s: %s (%s planner)", check.success ? "success" : "failure", check.verdict.c_str(),
                    flat ? "2D" : "3D"));
  reply.data()["success"] = check.success;
  reply.data()["verdict"] = check.verdict;
  reply.data()["relation"] = relation;
  reply.data()["space"] = flat ? "2d" : "3d";
  reply.data()["final_position"] = {final_position.x(), final_position.y(), final_position.z()};  // scene units
  const Eigen::Vector3d final_m = world->ObjectPosition(object);
  reply.data()["final_position_m"] = {final_m.x(), final_m.y(), final_m.z()};  // the table frame, metres
  reply.data()["goal"] = {placed->goal.x(), placed->goal.y(), placed->goal.z()};
  reply.data()["plan_ms"] = placed->plan_seconds * 1000;  // wall times: JSON only, so text output stays the same
  reply.data()["seconds"] = seconds;
  reply.data()["costs"] = placed->costs;
  if (!frames.empty()) {
    reply.Line(Format("wrote %d frames to %s", frame, frames.c_str()));
    reply.data()["frames"] = frame;
  }
  return Status::Ok();
}

namespace {

Status Do(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
  ELS_ASSIGN_OR_RETURN(frames, args.Text("--frames", ""));
  StatusOr<DependencyTree> tree = ReadTree(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), tree.status().message());
  return FollowInstruction(session, *tree, flat, frames, false, reply);
}

// The paper's Table 3: seven relations x N seeded tables, 3D and 2D.
Status Eval(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(trials, args.Int("--trials", 5, 1, 100));
  ELS_ASSIGN_OR_RETURN(distractors, args.Int("--distractors", 2, 0, 4));
  std::vector<bool> spaces{false, true};
  if (args.Has("--space")) {
    ELS_ASSIGN_OR_RETURN(flat, FlatFlag(args));
    spaces = {flat};
  }
  static const char* kRelations[] = {"left", "left-behind", "left-front", "right", "right-behind", "right-front", "in"};
  ELS_ASSIGN_OR_RETURN(robot, session.robot());
  reply.Line(Format("%-13s%s", "relation", spaces.size() == 2 ? "     3D     2D" : spaces[0] ? "     2D" : "     3D"));
  int total[2] = {0, 0};
  const uint64_t seed = session.seed();
  nlohmann::json table = nlohmann::json::object();
  double slowest = 0;
  for (const char* relation : kRelations) {
    std::string row = Format("%-13s", relation);
    for (bool flat : spaces) {
      int successes = 0;
      for (int t = 0; t < trials; ++t) {
        if (Session::interrupted()) return Interrupted();
        ELS_ASSIGN_OR_RETURN(world, MakeTableWorld(*robot, session.chain(), {seed + static_cast<uint64_t>(t),
                                                                             static_cast<int>(distractors)}));
        world->Step(24);
        session.set_arm_world(std::move(world));
        const std::string text = "put the red cube " + std::string(RelationPhrase(relation)) + " the green bowl";
        ELS_ASSIGN_OR_RETURN(tree, ReadTree(text));
        Reply trial;
        const auto started = std::chrono::steady_clock::now();
        Status s = FollowInstruction(session, tree, flat, "", true, trial);
        slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        if (s.code() == StatusCode::kInterrupted) return s;
        const bool success = s.ok() && trial.data()["success"].get<bool>();
        successes += success;
        session.Say(Format("  %s %s trial %d: %s", flat ? "2D" : "3D", relation, t + 1,
                           s.ok() ? trial.data()["verdict"].get<std::string>().c_str() : s.message().c_str()));
      }
      total[flat] += successes;
      row += Format("  %5s", Format("%d/%d", successes, static_cast<int>(trials)).c_str());
      table[relation][flat ? "2d" : "3d"] = successes;
    }
    reply.Line(row);
  }
  std::string sum = Format("%-13s", "all");
  for (bool flat : spaces) sum += Format("  %5s", Format("%d/%d", total[flat], static_cast<int>(7 * trials)).c_str());
  reply.Line(sum);
  reply.Line(Format("paper: 31/35 (3D) vs 11/35 (2D); seeds %llu..%llu, %lld distractors",
                    static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed + trials - 1),
                    static_cast<long long>(distractors)));
  reply.data()["slowest_seconds"] = slowest;
  reply.data()["table"] = std::move(table);
  reply.data()["trials"] = trials;
  return Status::Ok();
}

}  // namespace

void AddRobotCommands(std::vector<Command>& t) {
  t.push_back({"robot reset", "", 0, 0,
               {{"--seed", "", "S", "where the bowl and distractors go (default: the session's seed)"},
                {"--distractors", "", "N", "CLEVR objects besides the cube and bowl, 0 to 4 (default 0)"}},
               "set up the KUKA iiwa's table: the red cube held over the green bowl; it becomes the scene", Reset});
  t.push_back({"robot status", "", 0, 0, {}, "the arm's joints, tool pose, grip and the objects on the table",
               StatusCommand});
  t.push_back({"robot snapshot", "FILE", 1, 1,
               {{"--view", "", "AZ,EL", "view the table from here (default: the robot's camera)"},
                {"--size", "", "WxH", "image size (default 480x320)"}},
               "write a PNG of the table and the arm (the arm drawn as its links)", Snapshot});
  t.push_back({"robot eval", "", 0, 0,
               {{"--trials", "", "N", "seeded tables per relation (default 5; seeds S..S+N-1)"},
                {"--distractors", "", "N", "distractors on each table (default 2)"},
                kSpaceFlag},
               "the paper's Table 3: seven placement relations x N trials, 3D and 2D planners", Eval});
  const std::vector<FlagSpec> flags = {
      kSpaceFlag, {"--frames", "", "DIR", "write a PNG of the robot camera's view after every control step"}};
  t.push_back({"do", "TEXT", 1, 1000, flags,
               "carry out an instruction with the arm: perceive, ground, G_S goal, learned dynamics, iLQR, execute",
               Do});
  t.push_back({"place", "TEXT", 1, 1000, flags, "the same as do", Do});
}

}  // namespace els
