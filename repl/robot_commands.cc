// robot reset|status|snapshot, do, place
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "control/instruction.h"
#include "control/placement.h"
#include "control/reach.h"
#include "control/table_world.h"
#include "repl/command.h"
#include "vision/feature_map.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "world/arm_world.h"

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

// The table the tool reaches pointing down, at the height it lets go of the
// held object on the table (or --height), as a map and as areas.
Status ReachCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  const Scene scene = world->CurrentScene();
  double release = 0.4;  // with nothing held: a small cube's
  if (world->held() >= 0) {
    const Object& held = scene.object(world->held());
    release = InScene(*world, world->ToolPose().translation()).z() - held.box.center.z() + held.box.half_extents.z() +
              kReleaseGap;
  }
  ELS_ASSIGN_OR_RETURN(height, args.Number("--height", release, 0, 20));
  ELS_ASSIGN_OR_RETURN(step, args.Number("--step", 0.25, 0.05, 2));
  ELS_ASSIGN_OR_RETURN(map, MeasureReach(session.chain(), world->setup(), height, step, world->JointPositions(),
                                          [] { return Session::interrupted(); }));
  const ArmSetup& setup = world->setup();
  const double table_m2 = (setup.table_hi - setup.table_lo).prod() * setup.scale_m * setup.scale_m;
  const double covered = map.Covered(kWorkspaceLo, kWorkspaceHi);
  reply.Line(Format("the tool reaches, pointing down at %.2f units (%.1f cm) over the table: %.3f m^2 of its %.3f m^2; "
                    "%.0f%% of the goal workspace (x %.1f to %.1f, y %.1f to %.1f)",
                    height, height * setup.scale_m * 100, map.AreaM2(), table_m2, 100 * covered, kWorkspaceLo.x(),
                    kWorkspaceHi.x(), kWorkspaceLo.y(), kWorkspaceHi.y()));
  reply.Line("  # reached, . not, in the goal workspace; + and ' ' outside it; +y (away from the viewer) up");
  auto inside = [](const Eigen::Vector2d& p) {
    return (p.array() >= kWorkspaceLo.array() - 1e-9).all() && (p.array() <= kWorkspaceHi.array() + 1e-9).all();
  };
  nlohmann::json rows = nlohmann::json::array();
  for (int iy = map.ny - 1; iy >= 0; --iy) {
    std::string row;
    for (int ix = 0; ix < map.nx; ++ix) {
      const bool in = inside(map.lo + step * Eigen::Vector2d(ix, iy));
      row += map.At(ix, iy) ? (in ? '#' : '+') : (in ? '.' : ' ');
    }
    reply.Line(Format("  %6.2f |", map.lo.y() + step * iy) + row + "|");
    rows.push_back(row);
  }
  reply.data()["height"] = height;
  reply.data()["area_m2"] = map.AreaM2();
  reply.data()["table_m2"] = table_m2;
  reply.data()["workspace_covered"] = covered;
  reply.data()["map"] = std::move(rows);
  return Status::Ok();
}

Status Reset(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(distractors, args.Int("--distractors", 0, 0, 4));
  ELS_ASSIGN_OR_RETURN(hand, args.Text("--hand", "cube"));
  if (hand != "cube" && hand != "empty") return args.Error("--hand is \"cube\" or \"empty\", not \"" + hand + "\"");
  ELS_ASSIGN_OR_RETURN(robot, session.robot());
  ELS_ASSIGN_OR_RETURN(world,
                       MakeTableWorld(*robot, session.chain(), {seed, static_cast<int>(distractors), hand == "empty"}));
  world->Step(24);
  session.ReplaceScene(world->CurrentScene(), "robot reset");
  session.set_referent(std::nullopt);
  session.set_discourse({});  // a new table: nothing on it was named
  reply.Line(Format("the %s at a table with a small red cube %s a large green bowl and %s (seed %llu)",
                    robot->name.c_str(), hand == "empty" ? "beside" : "held over",
                    Count(static_cast<size_t>(distractors), "distractor").c_str(),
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

}  // namespace

StatusOr<InstructionModels> InstructionModelsFor(Session& session, Space space) {
  InstructionModels models;
  ELS_ASSIGN_OR_RETURN(what, session.what_model());
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  ELS_ASSIGN_OR_RETURN(placement, session.where_model(space));
  models.what = what;
  models.where = where;
  models.placement = placement;
  return models;
}

Status FollowInstruction(Session& session, const DependencyTree& tree, const DoOptions& options, Reply& reply) {
  ELS_RETURN_IF_ERROR(CheckInstruction(tree));
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  ELS_ASSIGN_OR_RETURN(models, InstructionModelsFor(session, options.space));
  if (!options.frames.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.frames, error);
    if (error) return NotFound("cannot make the frames folder " + options.frames + ": " + error.message());
  }
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  InstructionOptions follow;
  follow.space = options.space;
  follow.seed = session.seed();
  follow.camera_frame = session.camera_frame();
  follow.interrupted = [] { return Session::interrupted(); };
  follow.discourse = session.discourse().boxes;
  const std::string before = session.discourse().phrase;
  if (!options.quiet) follow.say = [&session](const std::string& line) { session.Say(line); };
  int frame = 0;
  const Camera camera = RobotCamera();
  follow.after_step = [&]() -> Status {
    if (options.frames.empty()) return Status::Ok();
    ELS_ASSIGN_OR_RETURN(image, Picture(session, *world, camera));
    return WriteRgbPng(image, Format("%s/frame_%04d.png", options.frames.c_str(), frame++));
  };
  FeatureMap map(RobotMapGrid());
  InstructionReport report;
  const Status followed = FollowInstruction(*world, session.chain(), *renderer, tree, models, follow, map, report);
  // The session sees what was perceived and the world as it is, whatever happened.
  if (!report.rgb.pixels.empty()) {
    session.SetMap(std::move(map));
    session.set_last_view({report.camera, std::move(report.rgb)});
  }
  if (!report.perceived.empty()) {
    session.set_referent(report.anchor);
    session.set_scene(world->CurrentScene());
  }
  ELS_RETURN_IF_ERROR(followed);
  // A next "it" is what was moved.
  session.set_discourse({{report.placed}, tree.mentions[tree.target].pronoun ? before : PhraseText(tree, tree.target)});
  const bool flat = options.space == Space::k2d;
  reply.data()["perceived"] = report.perceived;
  reply.data()["steps"] = report.steps;
  reply.Line(Format("%s: %s (%s planner)", report.check.success ? "success" : "failure", report.check.verdict.c_str(),
                    Name(options.space)));
  reply.data()["success"] = report.check.success;
  reply.data()["verdict"] = report.check.verdict;
  reply.data()["relation"] = report.relation;
  reply.data()["space"] = flat ? "2d" : "3d";
  const Eigen::Vector3d& p = report.final_position;
  reply.data()["final_position"] = {p.x(), p.y(), p.z()};  // scene units
  const Eigen::Vector3d& p_m = report.final_position_m;
  reply.data()["final_position_m"] = {p_m.x(), p_m.y(), p_m.z()};  // the table frame, metres
  const Eigen::Vector3d& goal = report.placement.goal;
  reply.data()["goal"] = {goal.x(), goal.y(), goal.z()};
  reply.data()["plan_ms"] = report.placement.plan_seconds * 1000;  // wall times: JSON only, so text output stays the same
  reply.data()["seconds"] = report.seconds;
  reply.data()["costs"] = report.placement.costs;
  if (!options.frames.empty()) {
    reply.Line(Format("wrote %d frames to %s", frame, options.frames.c_str()));
    reply.data()["frames"] = frame;
  }
  return Status::Ok();
}

namespace {

Status Do(Session& session, const Args& args, Reply& reply) {
  DoOptions options;
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  options.space = space;
  ELS_ASSIGN_OR_RETURN(frames, args.Text("--frames", ""));
  options.frames = frames;
  StatusOr<DependencyTree> tree = ReadTree(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), tree.status().message());
  return FollowInstruction(session, *tree, options, reply);
}

}  // namespace

void AddRobotCommands(std::vector<Command>& t) {
  t.push_back({"robot reset", "", 0, 0,
               {{"--seed", "", "S", "where the bowl and distractors go (default: the session's seed)"},
                {"--distractors", "", "N", "CLEVR objects besides the cube and bowl, 0 to 4 (default 0)"},
                {"--hand", "", "cube|empty", "what the fingers hold at the start: the red cube (default) or nothing, the cube on the table"}},
               "set up the KUKA iiwa's table: the red cube held over the green bowl; it becomes the scene", Reset});
  t.push_back({"robot status", "", 0, 0, {}, "the arm's joints, tool pose, grip and the objects on the table",
               StatusCommand});
  t.push_back({"robot reach", "", 0, 0,
               {{"--height", "", "Z", "the tool's height over the table, scene units (default: where it lets go of the held object)"},
                {"--step", "", "S", "scene units between the points tried, 0.05 to 2 (default 0.25)"}},
               "map the table the tool reaches pointing down (pose IK at each point), against the goal workspace",
               ReachCommand});
  t.push_back({"robot snapshot", "FILE", 1, 1,
               {{"--view", "", "AZ,EL", "view the table from here (default: the robot's camera)"},
                {"--size", "", "WxH", "image size (default 480x320)"}},
               "write a PNG of the table and the arm (the arm drawn as its links)", Snapshot});
  const std::vector<FlagSpec> flags = {
      kSpaceFlag, {"--frames", "", "DIR", "write a PNG of the robot camera's view after every control step"}};
  t.push_back({"do", "TEXT", 1, 1000, flags,
               "carry out an instruction with the arm: perceive, ground, draw a goal, plan by iLQR on learned dynamics, execute",
               Do});
  t.push_back({"place", "TEXT", 1, 1000, flags, "the same as do", Do});
}

}  // namespace els
