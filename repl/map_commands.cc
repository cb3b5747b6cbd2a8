// load rgbd, load rgb, map show|clear|export, propose
#include <algorithm>
#include <cmath>

#include "lang/base/file.h"
#include "repl/command.h"
#include "vision/feature_map.h"
#include "vision/ground_lifting.h"
#include "vision/image_io.h"
#include "vision/learned_map.h"
#include "vision/proposals.h"

namespace els {
namespace {

// The --lifting flag: `other` (the rules or geometric fusion) or "learned";
// the map takes views of one kind.
StatusOr<bool> LearnedLifting(Session& session, const Args& args, const std::string& other) {
  ELS_ASSIGN_OR_RETURN(lifting, args.Text("--lifting", other));
  if (lifting != other && lifting != "learned")
    return args.Error("--lifting expects " + other + " or learned, got \"" + lifting + "\"");
  const bool learned = lifting == "learned";
  if (!learned && args.Has("--weights")) return args.Error("--weights is for --lifting learned");
  const bool has_learned = !session.learned_views().empty(), has_other = session.map().views() > 0 && !has_learned;
  if (learned && has_other)
    return FailedPrecondition("the map holds views fused without the GRNN; \"map clear\" first, or load this one with --lifting " + other);
  if (!learned && has_learned)
    return FailedPrecondition("the map holds views the GRNN lifted; \"map clear\" first, or load this one with --lifting learned");
  return learned;
}

// Lifts every view so far with this one by the GRNN and paints the map.
Status LiftLearned(Session& session, const Args& args, GrnnView view, const std::string& what, Reply& reply) {
  const bool rgbd = !view.depth.pixels.empty();
  const int width = view.rgb.width, height = view.rgb.height;
  ELS_ASSIGN_OR_RETURN(weights, args.Text("--weights", session.ModelPath(rgbd ? "grnn_rgbd.pt" : "grnn_rgb.pt")));
  ELS_ASSIGN_OR_RETURN(grnn, session.grnn(weights, rgbd));
  // The view joins the others only once it lifts; a failure leaves the map's.
  std::vector<GrnnView>& views = session.learned_views();
  views.push_back(std::move(view));
  StatusOr<std::vector<float>> occupancy = grnn->Occupancy(views);
  if (!occupancy.ok()) {
    views.pop_back();
    return occupancy.status();
  }
  GrnnOptions options;
  options.depth_input = rgbd;
  PaintFromGrnn(session.map(), options, *occupancy, views);
  session.set_last_view({views.back().camera, views.back().rgb});
  const FeatureMap& map = session.map();
  const FeatureMap::Counts counts = map.Count();
  reply.Line(Format("lifted %s (%dx%d) by the GRNN (%s)%s: the map has %s, %zu voxels occupied, %zu seen free",
                    what.c_str(), width, height, weights.c_str(),
                    map.views() > 1 ? ", every view of the map together" : "", Count(map.views(), "view").c_str(),
                    counts.occupied, counts.free));
  reply.data()["views"] = map.views();
  reply.data()["occupied"] = counts.occupied;
  reply.data()["free"] = counts.free;
  reply.data()["lifting"] = "learned";
  return Status::Ok();
}

Status LoadRgbd(Session& session, const Args& args, Reply& reply) {
  const std::vector<std::string>& p = args.positional();
  const std::string &rgb_path = p[0], &depth_path = p[1], &camera_path = p[2];
  ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(camera_path));
  ELS_ASSIGN_OR_RETURN(camera, CameraFromJson(camera_text, camera_path));
  const ImageExtent extent{camera.camera.width, camera.camera.height};
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(rgb_path, extent, camera_path));
  ELS_ASSIGN_OR_RETURN(depth, ReadDepth(depth_path, camera.depth_scale, extent, camera_path));
  ELS_ASSIGN_OR_RETURN(learned, LearnedLifting(session, args, "geometric"));
  if (learned) return LiftLearned(session, args, {rgb, depth, camera.camera}, rgb_path, reply);
  FeatureMap& map = session.map();
  Status fused = map.Fuse(rgb, depth, camera.camera);
  if (!fused.ok())
    return Status(fused.code(), rgb_path + ", " + depth_path + ", " + camera_path + ": " + fused.message() +
                                    "; the map keeps its " + Count(map.views(), "view"));
  session.set_last_view({camera.camera, rgb});
  const FeatureMap::Counts counts = map.Count();
  reply.Line(Format("fused %s (%dx%d) into the map: %s; %zu voxels occupied, %zu seen free", rgb_path.c_str(),
                    rgb.width, rgb.height, Count(map.views(), "view").c_str(), counts.occupied, counts.free));
  reply.data()["views"] = map.views();
  reply.data()["occupied"] = counts.occupied;
  reply.data()["free"] = counts.free;
  return Status::Ok();
}

Status LoadRgb(Session& session, const Args& args, Reply& reply) {
  const std::string &rgb_path = args.positional()[0], &camera_path = args.positional()[1];
  ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(camera_path));
  ELS_ASSIGN_OR_RETURN(camera, CameraFromJson(camera_text, camera_path));
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(rgb_path, {camera.camera.width, camera.camera.height}, camera_path));
  ELS_ASSIGN_OR_RETURN(learned, LearnedLifting(session, args, "rules"));
  if (learned) return LiftLearned(session, args, {rgb, ImageDepth(), camera.camera}, rgb_path, reply);
  FeatureMap& map = session.map();
  ELS_ASSIGN_OR_RETURN(depth, FuseFromGround(map, rgb, camera.camera));
  session.set_last_view({camera.camera, rgb});
  size_t lifted = 0;
  for (float d : depth.pixels) lifted += d > 0;
  const FeatureMap::Counts counts = map.Count();
  const std::string at = depth.width == rgb.width ? "" : Format(", at %dx%d", depth.width, depth.height);
  reply.Line(Format("lifted %s (%dx%d%s) by the ground plane: %.0f%% of its pixels got a depth; the map has %s, %zu "
                    "voxels occupied, %zu seen free",
                    rgb_path.c_str(), rgb.width, rgb.height, at.c_str(), 100.0 * lifted / depth.pixels.size(),
                    Count(map.views(), "view").c_str(), counts.occupied, counts.free));
  reply.data()["views"] = map.views();
  reply.data()["occupied"] = counts.occupied;
  reply.data()["free"] = counts.free;
  return Status::Ok();
}

Status MapShow(Session& session, const Args&, Reply& reply) {
  const FeatureMap& map = session.map();
  const MapGrid& g = map.grid();
  const FeatureMap::Counts counts = map.Count();
  const Eigen::Vector3d high = g.min_corner + g.voxel_m * Eigen::Vector3d(g.nx, g.ny, g.nz);
  reply.Line(Format("map: %dx%dx%d voxels of %.2f m over x %.1f..%.1f, y %.1f..%.1f, z %.1f..%.1f (world frame)", g.nx,
                    g.ny, g.nz, g.voxel_m, g.min_corner.x(), high.x(), g.min_corner.y(), high.y(), g.min_corner.z(),
                    high.z()));
  reply.Line(Format("%s fused; %zu occupied, %zu seen free, %zu unknown", Count(map.views(), "view").c_str(),
                    counts.occupied, counts.free, counts.unknown));
  reply.Line("channels: surface (views that put a surface there), free (views that saw through), mean colour, inside (views whose lifted shape holds it)");
  reply.data()["views"] = map.views();
  reply.data()["occupied"] = counts.occupied;
  reply.data()["free"] = counts.free;
  reply.data()["unknown"] = counts.unknown;
  reply.data()["voxel_m"] = g.voxel_m;
  return Status::Ok();
}

Status MapClear(Session& session, const Args&, Reply& reply) {
  session.clear_map();
  reply.Line("the map is empty");
  return Status::Ok();
}

Status MapExport(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  const FeatureMap* canvas = nullptr;
  if (args.Has("--imagined")) {
    ELS_ASSIGN_OR_RETURN(painted, ImaginedMap(session));
    canvas = painted;
  }
  const FeatureMap& map = canvas ? *canvas : session.map();
  ELS_RETURN_IF_ERROR(WriteFile(path, map.ToPly()));
  const size_t n = map.Count().occupied;
  reply.Line(Format("wrote %s (%s, coloured)", path.c_str(), Count(n, "point").c_str()));
  reply.data()["path"] = path;
  reply.data()["points"] = n;
  return Status::Ok();
}

Status Propose(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(map, LoadedMap(session));
  const std::vector<Proposal> proposals = ProposeBoxes(*map);
  reply.Line(Count(proposals.size(), "proposal") + " (metres, degrees; world frame of the loaded cameras)");
  if (!proposals.empty()) reply.Line("  #  score       x       y       z     yaw   half-extents  voxels");
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < proposals.size(); ++i) {
    const Box& b = proposals[i].box;
    reply.Line(Format("%3zu  %.3f %7.3f %7.3f %7.3f %7.1f   %.3f %.3f %.3f %6d", i + 1, proposals[i].score, b.center.x(),
                      b.center.y(), b.center.z(), b.yaw_rad * 180 / M_PI, b.half_extents.x(), b.half_extents.y(),
                      b.half_extents.z(), proposals[i].voxels));
    list.push_back({{"score", proposals[i].score}, {"box", BoxJson(b)}});
  }
  reply.data()["proposals"] = std::move(list);
  return Status::Ok();
}

}  // namespace

void AddMapCommands(std::vector<Command>& t) {
  t.push_back({"load rgbd", "RGB DEPTH CAMERA", 3, 3,
               {{"--lifting", "", "geometric|learned", "fuse the depth as measured (default), or lift every view by the GRNN"},
                {"--weights", "", "FILE", "the GRNN's weights (default models/grnn_rgbd.pt)"}},
               "fuse an RGB-D view (8-bit RGB PNG, 16-bit PNG or float EXR depth, camera JSON as \"render\" writes) into the map",
               LoadRgbd});
  t.push_back({"load rgb", "RGB CAMERA", 2, 2,
               {{"--lifting", "", "rules|learned", "lift by the ground plane and shape fits (default), or by the GRNN"},
                {"--weights", "", "FILE", "the GRNN's weights (default models/grnn_rgb.pt)"}},
               "fuse a colour image alone into the map, lifted by the camera and the ground plane (objects rest on z = 0)",
               LoadRgb});
  t.push_back({"map show", "", 0, 0, {}, "the 3D feature map: grid, views fused, occupied/free/unknown voxels", MapShow});
  t.push_back({"map clear", "", 0, 0, {}, "empty the map", MapClear});
  t.push_back({"map export", "FILE", 1, 1,
               {{"--imagined", "", "", "the last imagined scene's canvas (G_A's appearance painted) instead of the map"}},
               "write the occupied voxels as coloured points (PLY)", MapExport});
  t.push_back({"propose", "", 0, 0, {},
               "amodal 3D boxes of the objects in the map, with scores", Propose});
}

}  // namespace els
