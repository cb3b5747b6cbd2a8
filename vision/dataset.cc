#include "vision/dataset.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lang/base/file.h"
#include "lang/base/format.h"
#include "lang/base/json_text.h"
#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/tree_text.h"
#include "vision/camera.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "world/generator.h"
#include "world/random.h"
#include "world/relations.h"
#include "world/scene_json.h"

namespace els {
namespace {

Status MakeDirectory(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) return IoError(InFile(path, "cannot create the directory: " + error.message()));
  return Status::Ok();
}

// splitmix64: scene seeds that differ in every bit from one dataset seed.
uint64_t SceneSeed(uint64_t seed, int scene) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<uint64_t>(scene) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string NounPhrase(const Object& o) { return "a " + o.Description(); }

// Up to `count` descriptions of pairs, each with one relation that holds.
StatusOr<nlohmann::json> Descriptions(const Scene& scene, int count, Rng& rng) {
  nlohmann::json list = nlohmann::json::array();
  if (scene.size() < 2) return list;
  for (int k = 0; k < count; ++k) {
    const int i = rng.Index(static_cast<int>(scene.size()));
    int j = rng.Index(static_cast<int>(scene.size()) - 1);
    if (j >= i) ++j;
    const std::vector<std::string> holding = RelationsBetween(scene, i, j);
    if (holding.empty()) continue;
    const std::string& relation = holding[rng.Index(static_cast<int>(holding.size()))];
    const std::string text = NounPhrase(scene.object(i)) + " is " + std::string(RelationPhrase(relation)) + " " +
                             NounPhrase(scene.object(j)) + ".";
    ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(text));
    list.push_back({{"text", text}, {"tree", TreeToText(tree)}, {"subject", i + 1}, {"object", j + 1},
                    {"relation", relation}});
  }
  return list;
}

// A folder for the dataset `o`: a new or empty one, or one that holds the
// same dataset (its dataset.json is this run's) to resume or to add a shard.
Status ClaimFolder(const std::string& dir, const DatasetOptions& o) {
  std::error_code error;
  if (!std::filesystem::exists(dir, error) || std::filesystem::is_empty(dir, error)) return MakeDirectory(dir);
  if (!std::filesystem::is_directory(dir, error)) return InvalidArgument(InFile(dir, "is not a folder"));
  const std::string manifest = dir + "/dataset.json";
  StatusOr<std::string> old = ReadFile(manifest);
  if (!old.ok())
    return FailedPrecondition(InFile(dir, "is not empty and holds no dataset (dataset.json); choose a new folder"));
  if (*old != DatasetJson(o))
    return FailedPrecondition(InFile(dir, "holds another dataset (" + manifest +
                                              " differs from these options); choose a new folder or remove it"));
  if (!o.resume && o.shards == 1)
    return FailedPrecondition(InFile(dir, "already holds this dataset; add --resume to keep its complete scenes "
                                          "and write the rest"));
  return Status::Ok();
}

}  // namespace

std::string ElevationName(double elevation_deg) {
  const double whole = std::round(elevation_deg);
  return whole == elevation_deg ? Format("el%02d", static_cast<int>(whole)) : Format("el%g", elevation_deg);
}

std::string DatasetJson(const DatasetOptions& o) {
  const nlohmann::json doc = {{"format", "els-dataset"},
                              {"version", 1},
                              {"scenes", o.scenes},
                              {"train", o.train},
                              {"azimuths", o.azimuths},
                              {"elevations", std::vector<double>(o.elevation_list.begin(), o.elevation_list.begin() + o.elevations)},
                              {"azimuth_offset_deg", o.azimuth_offset_deg},
                              {"size", {o.width, o.height}},
                              {"descriptions", o.descriptions},
                              {"bowl_fraction", o.bowl_fraction},
                              {"style", o.random_style ? "random" : "default"},
                              {"seed", o.seed}};
  return JsonText(doc);
}

StatusOr<DatasetSummary> GenerateDataset(const std::string& dir, const DatasetOptions& o) {
  if (o.scenes < 1 || o.train < 0 || o.train > o.scenes)
    return InvalidArgument("a dataset needs at least one scene and at most as many training scenes as scenes");
  if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
    return InvalidArgument("shard " + std::to_string(o.shard) + " of " + std::to_string(o.shards) + " does not exist");
  if (o.elevations < 1 || o.elevations > static_cast<int>(o.elevation_list.size()))
    return InvalidArgument("asked for " + std::to_string(o.elevations) + " elevations of " +
                           std::to_string(o.elevation_list.size()));
  for (size_t e = 0; e < o.elevation_list.size(); ++e) {
    ELS_RETURN_IF_ERROR(CheckView(View{o.azimuth_offset_deg, o.elevation_list[e]}));
    for (size_t f = 0; f < e; ++f)
      if (ElevationName(o.elevation_list[f]) == ElevationName(o.elevation_list[e]))
        return InvalidArgument(Format("elevations %g and %g would both be named %s", o.elevation_list[f],
                                      o.elevation_list[e], ElevationName(o.elevation_list[e]).c_str()));
  }
  ELS_RETURN_IF_ERROR(ClaimFolder(dir, o));
  ELS_RETURN_IF_ERROR(MakeDirectory(dir + "/train"));
  ELS_RETURN_IF_ERROR(MakeDirectory(dir + "/test"));
  ELS_RETURN_IF_ERROR(WriteFile(dir + "/dataset.json", DatasetJson(o)));
  ELS_ASSIGN_OR_RETURN(renderer, CreateRenderer());
  DatasetSummary summary;
  Frame frame;
  const int total = (o.scenes - o.shard + o.shards - 1) / o.shards;
  for (int s = o.shard; s < o.scenes; s += o.shards) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d", s);
    const std::string split_dir = dir + (s < o.train ? "/train/" : "/test/");
    const std::string scene_dir = split_dir + name;
    // Each scene is written aside and renamed in whole: a folder named like
    // a scene is a complete one, which a resumed run keeps.
    std::error_code error;
    if (std::filesystem::exists(scene_dir, error)) {
      ++summary.kept;
      if (o.progress) o.progress(summary.scenes + summary.kept, total);
      continue;
    }
    const std::string partial = split_dir + "." + name + ".partial";
    std::filesystem::remove_all(partial, error);  // left by a killed run
    ELS_RETURN_IF_ERROR(MakeDirectory(partial));
    const uint64_t seed = SceneSeed(o.seed, s);
    Rng rng(seed);
    GeneratorOptions generator;
    generator.num_objects = 3 + rng.Index(kMaxObjects - 2);  // CLEVR's 3 to 10
    generator.bowl_fraction = o.bowl_fraction;
    generator.interrupted = o.interrupted;
    // Ten objects do not always fit CLEVR's rules: then the next seeds.
    StatusOr<Scene> generated = GenerateScene(generator, seed);
    for (int attempt = 1; !generated.ok() && generated.status().code() == StatusCode::kFailedPrecondition &&
                          attempt < 20;
         ++attempt)
      generated = GenerateScene(generator, SceneSeed(seed, attempt));
    if (!generated.ok()) return generated.status();
    const Scene& scene = *generated;
    ELS_RETURN_IF_ERROR(SaveScene(scene, partial + "/scene.json"));
    ELS_ASSIGN_OR_RETURN(descriptions, Descriptions(scene, o.descriptions, rng));
    ELS_RETURN_IF_ERROR(WriteFile(partial + "/descriptions.json", DumpJson(descriptions, 1) + "\n"));
    summary.descriptions += static_cast<int>(descriptions.size());
    const Framing framing = FrameScene(scene, static_cast<double>(o.width) / o.height);
    Rng style_rng(SceneSeed(seed, -1));  // its own stream: the scenes do not change with it
    for (int e = 0; e < o.elevations; ++e) {
      for (int a = 0; a < o.azimuths; ++a) {
        if (o.interrupted && o.interrupted()) return Interrupted();
        const View view{360.0 * a / o.azimuths + o.azimuth_offset_deg, o.elevation_list[e]};
        const Camera camera = CameraForView(view, framing.target, framing.distance_m, o.width, o.height);
        renderer->SetStyle(o.random_style ? RandomRenderStyle(style_rng) : RenderStyle{});
        ELS_RETURN_IF_ERROR(renderer->Render(scene, camera, frame));
        char stem[48];
        std::snprintf(stem, sizeof stem, "/az%03d_", static_cast<int>(std::lround(view.azimuth_deg)));
        const std::string prefix = partial + stem + ElevationName(view.elevation_deg) + "_";
        ELS_RETURN_IF_ERROR(WriteRgbPng(frame.rgb, prefix + "rgb.png"));
        ELS_RETURN_IF_ERROR(WriteDepthPng(frame.depth, prefix + "depth.png"));
        ELS_RETURN_IF_ERROR(WriteMaskPng(frame.mask, prefix + "mask.png"));
        ELS_RETURN_IF_ERROR(WriteFile(prefix + "camera.json", CameraToJson(camera, kDepthScale)));
        ++summary.views;
      }
    }
    if (std::rename(partial.c_str(), scene_dir.c_str()) != 0)
      return IoError(InFile(scene_dir, std::string("cannot move the scene in: ") + std::strerror(errno)));
    ++summary.scenes;
    if (o.progress) o.progress(summary.scenes + summary.kept, total);
  }
  return summary;
}

StatusOr<std::vector<ViewFiles>> ListViews(const std::string& split_dir, const std::vector<std::string>& stems,
                                           int max_scenes) {
  ELS_ASSIGN_OR_RETURN(dirs, SplitSceneDirs(split_dir));
  if (static_cast<int>(dirs.size()) > max_scenes) dirs.resize(static_cast<size_t>(max_scenes));
  std::vector<ViewFiles> views;
  for (const auto& dir : dirs) {
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.size() <= 12 || !name.ends_with("_camera.json")) continue;
      const std::string stem = name.substr(0, name.size() - 12);
      if (stems.empty() || std::find(stems.begin(), stems.end(), stem) != stems.end()) found.push_back(stem);
    }
    std::sort(found.begin(), found.end());
    for (const std::string& stem : found) views.push_back({dir, stem});
  }
  if (views.empty()) return NotFound(InFile(split_dir, stems.empty() ? "no rendered views" : "none of the views asked for"));
  return views;
}

std::vector<int> LoadedView::Visible(int min_pixels) const {
  std::vector<int> pixels(scene.size() + 1, 0);
  for (uint8_t id : mask.pixels)
    if (id > 0 && id <= scene.size()) ++pixels[id];
  std::vector<int> visible;
  for (size_t i = 0; i < scene.size(); ++i)
    if (pixels[i + 1] >= min_pixels) visible.push_back(static_cast<int>(i));
  return visible;
}

StatusOr<LoadedView> LoadView(const ViewFiles& view) {
  LoadedView loaded;
  const std::string base = view.scene_dir + "/" + view.stem;
  ELS_ASSIGN_OR_RETURN(scene, LoadScene(view.scene_dir + "/scene.json"));
  loaded.scene = std::move(scene);
  ELS_ASSIGN_OR_RETURN(camera_text, ReadFile(base + "_camera.json"));
  ELS_ASSIGN_OR_RETURN(camera, CameraFromJson(camera_text, base + "_camera.json"));
  loaded.camera = camera;
  const ImageExtent extent{camera.camera.width, camera.camera.height};
  const std::string camera_path = base + "_camera.json";
  ELS_ASSIGN_OR_RETURN(rgb, ReadRgbPng(base + "_rgb.png", extent, camera_path));
  loaded.rgb = std::move(rgb);
  ELS_ASSIGN_OR_RETURN(depth, ReadDepth(base + "_depth.png", camera.depth_scale, extent, camera_path));
  loaded.depth = std::move(depth);
  ELS_ASSIGN_OR_RETURN(mask, ReadMaskPng(base + "_mask.png", extent, camera_path));
  loaded.mask = std::move(mask);
  return loaded;
}

}  // namespace els
