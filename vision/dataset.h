// Training and test data: CLEVR-like scenes rendered from many views, with
// descriptions of the relations that truly hold.
//
// Scene s of a dataset of N is made from its own seed (the dataset's seed
// and s; seeds derived from it if its objects do not fit), so every shard of
// a sharded run writes exactly the files one run would. A scene has 3 to 10
// objects. Scenes 0 .. train-1 go to DIR/train/, the rest to DIR/test/; scene
// s lives in DIR/SPLIT/NNNNNN/, written as DIR/SPLIT/.NNNNNN.partial/ and
// renamed once complete, and DIR/dataset.json holds the options
// (DatasetJson; the same for every shard):
//   scene.json                      the els scene (world/scene_json.h)
//   descriptions.json               [{"text", "tree", "subject", "object", "relation"}]
//   azAAA_elEE_{rgb,depth,mask}.png and azAAA_elEE_camera.json, one set per view
//                                   (elEE as ElevationName writes it)
// A description names two objects ("a small red metal cube is left of a
// large blue rubber sphere.", the paper's training condition) and one
// relation that holds between them by world/relations.h.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/image.h"
#include "world/scene.h"

namespace els {

struct DatasetOptions {
  int scenes = 1200;             // in all
  int train = 800;               // the first `train` scenes are training scenes
  int azimuths = 12;             // evenly spaced from 0 degrees
  int elevations = 4;            // the first of `elevation_list`
  std::vector<double> elevation_list = {12, 20, 40, 60};  // degrees
  double azimuth_offset_deg = 0;  // added to every azimuth (novel views)
  int width = 128, height = 128;
  int descriptions = 4;          // per scene
  double bowl_fraction = 0;      // share of objects that are bowls (world/generator.h)
  bool random_style = false;     // each view in a RandomRenderStyle (vision/render_style.h), else the default
  int shard = 0, shards = 1;     // this run makes scenes s with s % shards == shard
  uint64_t seed = 0;
  bool resume = false;           // write into a folder that holds this dataset, keeping its complete scenes
  std::function<void(int done, int total)> progress;  // after each scene; may be empty
  std::function<bool()> interrupted;                  // polled between views; may be empty
};

struct DatasetSummary {
  int scenes = 0, views = 0, descriptions = 0;  // written by this run
  int kept = 0;                                 // complete scenes a resumed run found
};

/// Writes the dataset into `dir`, which must be new, empty, or hold the same
/// dataset (its dataset.json equal to DatasetJson(options)) with `resume`
/// set or with shards > 1. FailedPrecondition otherwise, before writing.
StatusOr<DatasetSummary> GenerateDataset(const std::string& dir, const DatasetOptions& options);

/// "el20" for 20 degrees, "el20.5" for 20.5: a view's name part.
std::string ElevationName(double elevation_deg);

/// The options that decide a dataset's contents, as DIR/dataset.json.
std::string DatasetJson(const DatasetOptions& options);

/// One rendered view of a dataset scene: DIR/STEM_{rgb,depth,mask}.png and
/// STEM_camera.json, with STEM like "az030_el40".
struct ViewFiles {
  std::string scene_dir, stem;
};

/// The views of the scenes in `split_dir` (at most `max_scenes` scenes, in
/// name order; views in name order, only `stems` when it is not empty).
StatusOr<std::vector<ViewFiles>> ListViews(const std::string& split_dir, const std::vector<std::string>& stems,
                                           int max_scenes);

struct LoadedView {
  Scene scene;
  CameraFile camera;
  ImageRgb8 rgb;
  ImageDepth depth;
  ImageMask mask;
  /// Scene objects with at least `min_pixels` pixels in the mask.
  std::vector<int> Visible(int min_pixels = 30) const;
};

StatusOr<LoadedView> LoadView(const ViewFiles& view);

}  // namespace els
