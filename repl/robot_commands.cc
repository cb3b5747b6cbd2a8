// robot reset|status|snapshot, do, place
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "control/arm_props.h"
#include "control/instruction.h"
#include "control/placement.h"
#include "control/reach.h"
#include "control/table_world.h"
#include "control/tool_control.h"
#include "repl/command.h"
#include "vision/feature_map.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "vision/video.h"
#include "world/arm_world.h"
#include "world/attributes.h"

namespace els {
namespace {

StatusOr<ArmWorld*> Table(Session& session) {
  if (session.arm_world() == nullptr) return FailedPrecondition("there is no robot yet: \"robot reset\" sets up its table");
  return session.arm_world();
}

Eigen::Vector3d InScene(const ArmWorld& world, const Eigen::Vector3d& p_W) { return p_W / world.setup().scale_m; }

// The world drawn from `camera`, with the arm, its fingers and the table.
StatusOr<ImageRgb8> Picture(Session& session, const ArmWorld& world, const Camera& camera) {
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  const std::vector<Prop> props = ArmProps(world);
  Frame frame;
  ELS_RETURN_IF_ERROR(renderer->Render(world.CurrentScene(), Stage{props, false}, camera, frame));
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
                    "%.0f%% of the goal workspace (x %g to %g, y %g to %g)",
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
  ELS_ASSIGN_OR_RETURN(shape_name, args.Text("--shape", "cube"));
  const std::optional<Shape> shape = ParseShape(shape_name);
  if (!shape || *shape == Shape::kBowl)
    return args.Error("--shape is cube, sphere or cylinder, not \"" + shape_name + "\"");
  if (*shape != Shape::kCube && hand != "empty")
    return args.Error("the hand holds a cube; a red " + shape_name + " starts on the table (--hand empty)");
  ELS_ASSIGN_OR_RETURN(robot, session.robot());
  TableWorldOptions table{seed, static_cast<int>(distractors), hand == "empty", *shape};
  ELS_ASSIGN_OR_RETURN(world, MakeTableWorld(*robot, session.chain(), table));
  world->Step(24);
  session.ReplaceScene(world->CurrentScene(), "robot reset");
  session.set_referent(std::nullopt);
  session.set_discourse({});  // a new table: nothing on it was named
  reply.Line(Format("the %s at a table with a small red %s %s a large green bowl and %s (seed %llu)",
                    robot->name.c_str(), std::string(Name(*shape)).c_str(), hand == "empty" ? "beside" : "held over",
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

namespace {

// One instruction of a "do": its verdict line and data.
Status FollowStep(Session& session, ArmWorld& world, const DependencyTree& tree, const DoOptions& options,
                  const std::function<Status()>& after_step, std::string& line, nlohmann::json& data) {
  ELS_ASSIGN_OR_RETURN(models, InstructionModelsFor(session, options.space));
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  InstructionOptions follow;
  follow.space = options.space;
  follow.seed = session.seed();
  follow.camera_frame = session.camera_frame();
  follow.interrupted = [] { return Session::interrupted(); };
  follow.discourse = session.discourse().boxes;
  const std::string before = session.discourse().phrase;
  if (!options.quiet) follow.say = [&session](const std::string& said) { session.Say(said); };
  follow.after_step = after_step;
  follow.arm_in_view = options.arm_in_view;
  FeatureMap map(RobotMapGrid());
  InstructionReport report;
  const Status followed = FollowInstruction(world, session.chain(), *renderer, tree, models, follow, map, report);
  // The session sees what was perceived and the world as it is, whatever happened.
  if (!report.rgb.pixels.empty()) {
    session.SetMap(std::move(map));
    session.set_last_view({report.camera, std::move(report.rgb)});
  }
  if (!report.perceived.empty()) {
    if (tree.goal >= 0) session.set_referent(report.anchor);
    session.set_scene(world.CurrentScene());
  }
  ELS_RETURN_IF_ERROR(followed);
  // A next "it" is what was moved.
  session.set_discourse({{report.placed}, tree.mentions[tree.target].pronoun ? before : PhraseText(tree, tree.target)});
  const bool flat = options.space == Space::k2d;
  line = Format("%s: %s", report.check.success ? "success" : "failure", report.check.verdict.c_str());
  if (tree.goal >= 0) line += Format(" (%s planner)", Name(options.space));
  line += Format("; seen: %s (%s)", report.seen.success ? "success" : "failure", report.seen.verdict.c_str());
  data["perceived"] = report.perceived;
  data["steps"] = report.steps;
  data["success"] = report.check.success;
  data["verdict"] = report.check.verdict;
  data["perceived_success"] = report.seen.success;
  data["perceived_verdict"] = report.seen.verdict;
  data["grasps"] = report.grasps;
  const Eigen::Vector3d& p = report.final_position;
  data["final_position"] = {p.x(), p.y(), p.z()};  // scene units
  const Eigen::Vector3d& p_m = report.final_position_m;
  data["final_position_m"] = {p_m.x(), p_m.y(), p_m.z()};  // the table frame, metres
  data["seconds"] = report.seconds;  // wall times: JSON only, so text output stays the same
  if (tree.goal < 0) return Status::Ok();
  data["relation"] = report.relation;
  data["space"] = flat ? "2d" : "3d";
  const Eigen::Vector3d& goal = report.placement.goal;
  data["goal"] = {goal.x(), goal.y(), goal.z()};
  data["plan_ms"] = report.placement.plan_seconds * 1000;
  data["costs"] = report.placement.costs;
  return Status::Ok();
}

}  // namespace

Status FollowInstructions(Session& session, std::span<const DependencyTree> steps, const DoOptions& options,
                          Reply& reply) {
  const size_t n = steps.size();
  auto step_error = [n](size_t k, const Status& s) {
    return n == 1 ? s : Status(s.code(), Format("step %zu of %zu: ", k + 1, n) + s.message());
  };
  for (size_t k = 0; k < n; ++k)
    if (Status s = CheckInstruction(steps[k]); !s.ok()) return step_error(k, s);
  ELS_ASSIGN_OR_RETURN(world, Table(session));
  if (!options.frames.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.frames, error);
    if (error) return NotFound("cannot make the frames folder " + options.frames + ": " + error.message());
  }
  std::unique_ptr<VideoSink> video;
  if (!options.video.empty()) {
    ELS_ASSIGN_OR_RETURN(sink, OpenVideo(options.video, 1 / kControlStep));
    video = std::move(sink);
  }
  // A picture from the robot camera, the arm in it, after every control step.
  int frame = 0;
  const Camera camera = RobotCamera();
  std::function<Status()> after_step;
  if (!options.frames.empty() || video)
    after_step = [&]() -> Status {
      ELS_ASSIGN_OR_RETURN(image, Picture(session, *world, camera));
      if (video) ELS_RETURN_IF_ERROR(video->Add(image));
      if (!options.frames.empty())
        ELS_RETURN_IF_ERROR(WriteRgbPng(image, Format("%s/frame_%04d.png", options.frames.c_str(), frame)));
      ++frame;
      return Status::Ok();
    };
  if (n == 1) {
    std::string line;
    ELS_RETURN_IF_ERROR(FollowStep(session, *world, steps[0], options, after_step, line, reply.data()));
    reply.Line(line);
  } else {
    // Each step's verdict is said as it comes: an error in a later step
    // keeps what the earlier ones did.
    nlohmann::json all = nlohmann::json::array();
    size_t succeeded = 0;
    for (size_t k = 0; k < n; ++k) {
      std::string line;
      nlohmann::json data = nlohmann::json::object();
      if (Status s = FollowStep(session, *world, steps[k], options, after_step, line, data); !s.ok())
        return step_error(k, s);
      session.Say(Format("step %zu of %zu: ", k + 1, n) + line);
      succeeded += data["success"].get<bool>();
      all.push_back(std::move(data));
    }
    reply.Line(Format("%zu of %zu steps succeeded", succeeded, n));
    reply.data()["success"] = succeeded == n;
    reply.data()["instructions"] = std::move(all);
  }
  if (!options.frames.empty()) {
    reply.Line(Format("wrote %d frames to %s", frame, options.frames.c_str()));
    reply.data()["frames"] = frame;
  }
  if (video) {
    ELS_RETURN_IF_ERROR(video->Finish());
    reply.Line(Format("wrote %s (%d frames, %.0f a second)", options.video.c_str(), video->frames(), 1 / kControlStep));
    reply.data()["video_frames"] = video->frames();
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
  ELS_ASSIGN_OR_RETURN(video, args.Text("--video", ""));
  options.video = video;
  options.arm_in_view = args.Has("--arm-in-view");
  ELS_ASSIGN_OR_RETURN(steps, ReadSteps(JoinedPositional(args)));
  return FollowInstructions(session, steps, options, reply);
}

// Decodes a video back, frame by frame, as a check of what "do --video" wrote.
Status VideoInfoCommand(Session&, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(info, ReadVideoInfo(path));
  reply.Line(Format("%s: %d frames decode, %dx%d, %.0f a second", path.c_str(), info.frames, info.width, info.height,
                    info.fps));
  reply.data()["frames"] = info.frames;
  reply.data()["width"] = info.width;
  reply.data()["height"] = info.height;
  reply.data()["fps"] = info.fps;
  return Status::Ok();
}

}  // namespace

void AddRobotCommands(std::vector<Command>& t) {
  t.push_back({"robot reset", "", 0, 0,
               {{"--seed", "", "S", "where the bowl and distractors go (default: the session's seed)"},
                {"--distractors", "", "N", "CLEVR objects besides the cube and bowl, 0 to 4 (default 0)"},
                {"--hand", "", "cube|empty", "what the fingers hold at the start: the red cube (default) or nothing, the cube on the table"},
                {"--shape", "", "cube|sphere|cylinder", "the small red object's shape (default cube; another only with --hand empty)"}},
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
               "write a PNG of the table, the arm and its fingers", Snapshot});
  const std::vector<FlagSpec> flags = {
      kSpaceFlag,
      {"--frames", "", "DIR", "write a PNG of the robot camera's view, the arm in it, after every control step"},
      {"--video", "", "FILE", "write those views as an MP4 video, 10 frames a second"},
      {"--arm-in-view", "", "", "perceive with the arm in the robot camera's image (off: the arm is masked out)"}};
  t.push_back({"do", "TEXT", 1, 1000, flags,
               "carry out an instruction with the arm: perceive, ground, draw a goal, plan by iLQR on learned dynamics, execute",
               Do});
  t.push_back({"place", "TEXT", 1, 1000, flags, "the same as do", Do});
  t.push_back({"video info", "FILE", 1, 1, {}, "decode a video (do --video) frame by frame: its frames, size and rate",
               VideoInfoCommand});
}

}  // namespace els
