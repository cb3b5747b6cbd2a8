// render, snapshot
#include <set>

#include "lang/base/file.h"
#include "repl/command.h"
#include "vision/feature_map.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"

namespace els {
namespace {

StatusOr<View> ParseView(const Args& args, const char* flag, const std::string& text) {
  StatusOr<std::pair<double, double>> pair = ParsePair(text);
  if (!pair.ok()) return args.Error(std::string(flag) + " expects " + pair.status().message());
  const View view{pair->first, pair->second};
  Status s = CheckView(view);
  if (!s.ok()) return args.Error("view \"" + text + "\": " + s.message());
  return view;
}

Status RenderCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(prefix, args.Text("--output", ""));
  ELS_ASSIGN_OR_RETURN(view_text, args.Text("--view", "0,30"));
  ELS_ASSIGN_OR_RETURN(view, ParseView(args, "--view", view_text));
  ELS_ASSIGN_OR_RETURN(size, SizeFlag(args, "320x240"));
  const Framing framing = FrameScene(session.scene(), static_cast<double>(size.first) / size.second);
  ELS_ASSIGN_OR_RETURN(distance, args.Number("--distance", framing.distance_m, 0.5, 100));
  const Camera camera = CameraForView(view, framing.target, distance, size.first, size.second);
  ELS_ASSIGN_OR_RETURN(renderer, session.renderer());
  Frame frame;
  ELS_RETURN_IF_ERROR(renderer->Render(session.scene(), camera, frame));
  const std::string rgb = prefix + "_rgb.png", depth = prefix + "_depth.png",
                    mask = prefix + "_mask.png", cam = prefix + "_camera.json";
  std::vector<std::string> files = {rgb, depth, mask, cam};
  if (args.Has("--exr")) files.push_back(prefix + "_depth.exr");
  // All or none: a new colour image beside an old mask would be one view no more.
  for (const std::string& f : files) ELS_RETURN_IF_ERROR(CheckWritable(f));
  ELS_RETURN_IF_ERROR(WriteRgbPng(frame.rgb, rgb));
  ELS_RETURN_IF_ERROR(WriteDepthPng(frame.depth, depth));
  if (args.Has("--exr")) ELS_RETURN_IF_ERROR(WriteDepthExr(frame.depth, files.back()));
  ELS_RETURN_IF_ERROR(WriteMaskPng(frame.mask, mask));
  ELS_RETURN_IF_ERROR(WriteFile(cam, CameraToJson(camera, kDepthScale)));
  std::set<int> visible;
  for (uint8_t id : frame.mask.pixels)
    if (id != 0) visible.insert(id);
  std::string listed;
  for (const std::string& f : files) listed += (listed.empty() ? "" : ", ") + f;
  reply.Line("wrote " + listed);
  reply.Line(Format("%dx%d, view %g,%g, distance %.2f m; %zu of %zu objects visible", size.first, size.second,
                    view.azimuth_deg, view.elevation_deg, distance, visible.size(), session.scene().size()));
  reply.data()["files"] = files;
  reply.data()["width"] = size.first;
  reply.data()["height"] = size.second;
  reply.data()["view"] = {view.azimuth_deg, view.elevation_deg};
  reply.data()["distance_m"] = distance;
  reply.data()["visible"] = std::vector<int>(visible.begin(), visible.end());
  return Status::Ok();
}

Status Snapshot(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  std::vector<std::string> texts = args.Values("--views");
  if (texts.empty()) texts = {"0,30", "90,30", "180,30", "270,30"};
  std::vector<View> views;
  for (const std::string& t : texts) {
    ELS_ASSIGN_OR_RETURN(view, ParseView(args, "--views", t));
    views.push_back(view);
  }
  ELS_ASSIGN_OR_RETURN(size, SizeFlag(args, "320x240"));
  // A sheet the shell could not read back is not made.
  if (views.size() > static_cast<size_t>(kMaxSheetViews))
    return args.Error(Format("--views: %zu views; a sheet holds at most %d", views.size(), kMaxSheetViews));
  const ImageExtent sheet_extent = SheetExtent(static_cast<int>(views.size()), {size.first, size.second});
  if (static_cast<long long>(sheet_extent.width) * sheet_extent.height > kMaxImagePixels)
    return args.Error(Format("%zu views of %dx%d make a %dx%d sheet, past %lld pixels (4096x4096); use a smaller --size",
                             views.size(), size.first, size.second, sheet_extent.width, sheet_extent.height,
                             kMaxImagePixels));
  const bool predicted = args.Has("--predicted");
  if (static_cast<int>(args.Has("--map")) + args.Has("--imagined") + predicted > 1)
    return args.Error("--map, --imagined and --predicted: choose one");
  Grnn* grnn = nullptr;
  if (predicted) {
    grnn = session.lifting_grnn();
    if (!grnn) return FailedPrecondition("the GRNN has lifted no view: \"load rgb RGB CAMERA --lifting learned\" first");
    if (2 * views.size() > static_cast<size_t>(kMaxSheetViews))
      return args.Error(Format("--views: %zu views, each predicted and true; a sheet holds at most %d", views.size(),
                               kMaxSheetViews));
  }
  const FeatureMap* voxels = nullptr;  // drawn instead of the scene
  if (args.Has("--map")) {
    ELS_ASSIGN_OR_RETURN(loaded, LoadedMap(session));
    voxels = loaded;
  } else if (args.Has("--imagined")) {
    ELS_ASSIGN_OR_RETURN(canvas, ImaginedMap(session));
    voxels = canvas;
  }
  const bool of_map = voxels != nullptr;
  const double aspect = static_cast<double>(size.first) / size.second;
  const Framing framing = of_map || (predicted && session.scene().empty()) ? FrameMap(voxels ? *voxels : session.map(), aspect)
                                                                        : FrameScene(session.scene(), aspect);
  Renderer* renderer = nullptr;
  if (!of_map && !(predicted && session.scene().empty())) {
    ELS_ASSIGN_OR_RETURN(created, session.renderer());
    renderer = created;
  }
  std::vector<ImageRgb8> tiles;
  std::vector<std::string> labels;
  Frame frame;
  for (const View& view : views) {
    if (Session::interrupted()) return Interrupted();
    const Camera camera = CameraForView(view, framing.target, framing.distance_m, size.first, size.second);
    const std::string label = Format("az %g el %g", view.azimuth_deg, view.elevation_deg);
    if (predicted) {
      ELS_ASSIGN_OR_RETURN(image, grnn->Predict(session.learned_views(), camera));
      tiles.push_back(ScaledNearest(image, size.first, size.second));
      labels.push_back("predicted " + label);
      if (session.scene().empty()) continue;
      labels.push_back("true " + label);
      ELS_RETURN_IF_ERROR(renderer->Render(session.scene(), camera, frame));
      tiles.push_back(frame.rgb);
      continue;
    }
    if (of_map) {
      tiles.push_back(RenderMap(*voxels, camera));
    } else {
      ELS_RETURN_IF_ERROR(renderer->Render(session.scene(), camera, frame));
      tiles.push_back(frame.rgb);
    }
    // The grounded box is in the loaded cameras' world, not the imagined canvas.
    if (session.referent() && !args.Has("--imagined")) DrawBox(tiles.back(), *session.referent(), camera, {40, 255, 40});
    labels.push_back(label);
  }
  ELS_ASSIGN_OR_RETURN(sheet, ContactSheet(tiles, labels));
  ELS_RETURN_IF_ERROR(WriteRgbPng(sheet, path));
  reply.Line(Format("wrote %s (%zu view%s%s, %dx%d)", path.c_str(), views.size(), views.size() == 1 ? "" : "s",
                    !predicted                ? ""
                    : session.scene().empty() ? " predicted by the GRNN"
                                              : " predicted by the GRNN, each beside the scene's true render",
                    sheet.width, sheet.height));
  reply.data()["path"] = path;
  reply.data()["views"] = texts;
  reply.data()["width"] = sheet.width;
  reply.data()["height"] = sheet.height;
  return Status::Ok();
}

}  // namespace

StatusOr<std::pair<int, int>> SizeFlag(const Args& args, const char* fallback) {
  ELS_ASSIGN_OR_RETURN(text, args.Text("--size", fallback));
  StatusOr<std::pair<int, int>> size = ParseSize(text, kMaxRenderSide);
  if (!size.ok()) return args.Error("--size expects " + size.status().message());
  return *size;
}

void AddRenderCommands(std::vector<Command>& t) {
  t.push_back({"render", "", 0, 0,
               {{"--output", "-o", "PREFIX", "write PREFIX_rgb.png, _depth.png (mm), _mask.png, _camera.json", true},
                {"--view", "", "AZ,EL", "azimuth and elevation in degrees (default 0,30)"},
                {"--size", "", "WxH", "image size in pixels (default 320x240)"},
                {"--distance", "", "M", "camera distance from the scene centre (default: fit)"},
                {"--exr", "", "", "also write PREFIX_depth.exr (32-bit float metres)"}},
               "render the scene off-screen (OSMesa): colour, depth, instance mask, camera", RenderCommand});
  t.push_back({"snapshot", "FILE", 1, 1,
               {{"--views", "", "AZ,EL ...", "views to show (default 0,30 90,30 180,30 270,30)"},
                {"--size", "", "WxH", "size of each view (default 320x240)"},
                {"--map", "", "", "show the 3D feature map's occupied voxels instead of the scene"},
                {"--imagined", "", "", "show the last imagined scene's canvas: G_A's appearance painted into voxels"},
                {"--predicted", "", "", "show what the GRNN predicts from each view (load rgb --lifting learned), beside the scene's render"}},
               "write one PNG with several labelled views of the scene (or of the map), the last grounded box in green",
               Snapshot});
}

}  // namespace els
