// load rgbd, load rgb, map show|clear|export, propose
#include <algorithm>
#include <cmath>
#include <map>

#include "lang/base/file.h"
#include "repl/command.h"
#include "vision/dataset.h"
#include "vision/detection_eval.h"
#include "vision/feature_map.h"
#include "vision/flat_space.h"
#include "vision/ground_lifting.h"
#include "vision/image_io.h"
#include "vision/proposals.h"
#include "world/intersection.h"

namespace els {
namespace {

Status LoadRgbd(Session& session, const Args& args, Reply& reply) {
  const std::vector<std::string>& p = args.positional();
  const std::string &rgb_path = p[0], &depth_path = p[1], &camera_path = p[2];
  ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(camera_path));
  ELS_ASSIGN_OR_RETURN(camera, CameraFromJson(camera_text, camera_path));
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(rgb_path));
  ELS_ASSIGN_OR_RETURN(depth, ReadDepth(depth_path, camera.depth_scale));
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
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(rgb_path));
  FeatureMap& map = session.map();
  if (rgb.width != camera.camera.width || rgb.height != camera.camera.height)
    return InvalidArgument(Format("%s is %dx%d but %s is for %dx%d images; the map keeps its %s", rgb_path.c_str(),
                                  rgb.width, rgb.height, camera_path.c_str(), camera.camera.width, camera.camera.height,
                                  Count(map.views(), "view").c_str()));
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

// How many pixels of the view show object i, and the numbers (1-based, as
// "scene show" gives them) of the objects of its colour it touches in the
// image (what the colour lifting cannot part).
std::pair<int, std::vector<int>> SeenBeside(const LoadedView& view, int i) {
  const ImageMask& mask = view.mask;
  const uint8_t id = static_cast<uint8_t>(i + 1);
  int pixels = 0;
  std::vector<int> beside;
  auto touch = [&](int u, int v) {
    if (u < 0 || v < 0 || u >= mask.width || v >= mask.height) return;
    const int j = mask.at(u, v) - 1;
    if (j < 0 || j == i || static_cast<size_t>(j) >= view.scene.size()) return;
    if (view.scene.object(j).color != view.scene.object(i).color) return;
    if (std::find(beside.begin(), beside.end(), j + 1) == beside.end()) beside.push_back(j + 1);
  };
  for (int v = 0; v < mask.height; ++v)
    for (int u = 0; u < mask.width; ++u) {
      if (mask.at(u, v) != id) continue;
      ++pixels;
      touch(u + 1, v), touch(u - 1, v), touch(u, v + 1), touch(u, v - 1);
    }
  std::sort(beside.begin(), beside.end());
  return {pixels, beside};
}

// AP at IoU 0.5 of the proposals from single views of a dataset split's
// scenes: in 3D, and projected into the view.
Status EvaluateProposals(Session& session, const Args& args, const std::string& split, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(limit, args.Int("--scenes", 1000000, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(views, ListViews(split, args.Values("--views"), static_cast<int>(limit)));
  const bool list_misses = args.Has("--misses");
  std::vector<Detection> in_3d, in_2d;
  int positives = 0, images = 0;
  nlohmann::json misses = nlohmann::json::array();
  std::vector<std::string> miss_lines;
  std::map<std::string, int> misses_by_elevation;  // "el12" -> count
  ELS_RETURN_IF_ERROR(FuseEachView(session, views, "propose --eval", args.Has("--rgb"), [&](const LoadedView& view, const FeatureMap& map) {
    const ViewFiles& files = views[images];  // views are visited in order; `images` counts those done
    std::vector<Box> truth, truth_rects;
    for (int i : view.Visible()) {
      truth.push_back(view.scene.object(i).box);
      truth_rects.push_back(ImageRect(view.scene.object(i).box, view.camera.camera));
    }
    std::vector<Box> boxes, rects;
    std::vector<double> scores;
    for (const Proposal& p : ProposeBoxes(map)) {
      boxes.push_back(p.box);
      rects.push_back(ImageRect(p.box, view.camera.camera));
      scores.push_back(p.score);
    }
    if (list_misses) {
      const std::string scene_name = files.scene_dir.substr(files.scene_dir.find_last_of('/') + 1);
      const std::string elevation = files.stem.substr(files.stem.find("_el") + 1);
      for (int i : view.Visible()) {
        const Object& object = view.scene.object(i);
        double best = 0;
        for (const Box& b : boxes) best = std::max(best, Iou3d(b, object.box));
        if (best >= 0.5) continue;
        ++misses_by_elevation[elevation];
        const auto [pixels, beside] = SeenBeside(view, i);
        std::string next_to;
        for (int j : beside) next_to += Format("%s %d", next_to.empty() ? ", beside" : ",", j);
        if (!beside.empty()) next_to += " of its colour";
        miss_lines.push_back(Format("  %s %s object %d, %s at (%.2f, %.2f): %d pixels%s, best IoU %.2f",
                                    scene_name.c_str(), files.stem.c_str(), i + 1, object.Description().c_str(),
                                    object.box.center.x(), object.box.center.y(), pixels, next_to.c_str(), best));
        misses.push_back({{"scene", scene_name}, {"view", files.stem}, {"object", i + 1},
                          {"description", object.Description()}, {"pixels", pixels}, {"beside", beside},
                          {"best_iou", best}});
      }
    }
    const std::vector<Detection> d3 = MatchDetections(boxes, scores, truth, Iou3d, 0.5);
    const std::vector<Detection> d2 = MatchDetections(rects, scores, truth_rects, Iou2d, 0.5);
    in_3d.insert(in_3d.end(), d3.begin(), d3.end());
    in_2d.insert(in_2d.end(), d2.begin(), d2.end());
    positives += static_cast<int>(truth.size());
    ++images;
    return Status::Ok();
  }));
  const double ap3 = AveragePrecision(in_3d, positives), ap2 = AveragePrecision(in_2d, positives);
  auto recall = [positives](const std::vector<Detection>& d) {
    return static_cast<double>(std::count_if(d.begin(), d.end(), [](const Detection& x) { return x.true_positive; })) /
           positives;
  };
  reply.Line(Format("proposals from one %s: AP@0.5 %.3f in 3D, %.3f projected to 2D (recall %.3f, %.3f)",
                    args.Has("--rgb") ? "RGB view lifted by the ground plane" : "RGB-D view", ap3,
                    ap2, recall(in_3d), recall(in_2d)));
  reply.Line(Format("over %d views of %s: %d objects in view, %zu proposals", images, split.c_str(), positives,
                    in_3d.size()));
  reply.data()["ap_3d"] = ap3;
  reply.data()["ap_2d"] = ap2;
  reply.data()["views"] = images;
  reply.data()["objects"] = positives;
  reply.data()["proposals"] = in_3d.size();
  if (list_misses) {
    std::string by = misses_by_elevation.empty() ? "" : ":";
    for (const auto& [elevation, n] : misses_by_elevation)
      by += Format(" %s %d", elevation.c_str(), n);
    reply.Line(Format("missed %zu of %d objects (no proposal at IoU 0.5)%s", misses.size(), positives, by.c_str()));
    for (const std::string& line : miss_lines) reply.Line(line);
    reply.data()["misses"] = std::move(misses);
  }
  return Status::Ok();
}

Status Propose(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(split, args.Text("--eval", ""));
  if (!split.empty()) return EvaluateProposals(session, args, split, reply);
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
  t.push_back({"load rgbd", "RGB DEPTH CAMERA", 3, 3, {},
               "fuse an RGB-D view (8-bit RGB PNG, 16-bit PNG or float EXR depth, camera JSON as \"render\" writes) into the map",
               LoadRgbd});
  t.push_back({"load rgb", "RGB CAMERA", 2, 2, {},
               "fuse a colour image alone into the map, lifted by the camera and the ground plane (objects rest on z = 0)",
               LoadRgb});
  t.push_back({"map show", "", 0, 0, {}, "the 3D feature map: grid, views fused, occupied/free/unknown voxels", MapShow});
  t.push_back({"map clear", "", 0, 0, {}, "empty the map", MapClear});
  t.push_back({"map export", "FILE", 1, 1,
               {{"--imagined", "", "", "the last imagined scene's canvas (G_A's appearance painted) instead of the map"}},
               "write the occupied voxels as coloured points (PLY)", MapExport});
  t.push_back({"propose", "", 0, 0,
               {{"--eval", "", "DIR", "instead: AP@0.5 (3D, 2D) of proposals from each view of a dataset split DIR"},
                {"--views", "", "STEM ...", "with --eval: only these views (e.g. az030_el40)"},
                {"--scenes", "", "N", "with --eval: only the first N scenes"},
                {"--rgb", "", "", "with --eval: lift each view from its colour image alone (as load rgb)"},
                {"--misses", "", "", "with --eval: count by elevation and list the objects no proposal overlaps at IoU 0.5 (numbered as \"scene show\" does)"}},
               "amodal 3D boxes of the objects in the map, with scores", Propose});
}

}  // namespace els
