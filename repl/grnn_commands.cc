// train grnn: the learned lifting's view-prediction training (vision/grnn.h).
#include <chrono>
#include <filesystem>
#include <map>
#include <span>

#include "lang/base/file.h"
#include "lang/base/format.h"
#include "lang/base/number.h"
#include "repl/command.h"
#include "vision/dataset.h"
#include "vision/feature_map.h"
#include "vision/grnn.h"
#include "vision/ground_lifting.h"
#include "vision/image_io.h"
#include "vision/learned_map.h"
#include "vision/snapshot.h"
#include "world/random.h"

namespace els {
namespace {

struct SceneViews {
  Scene scene;
  std::vector<GrnnView> views;
  std::vector<float> solid;  // GrnnExample::solid, where training reads the objects' solids
};

// The views of the scenes of a split that belong to `rank` of `ranks`
// (scene number s with s % ranks == rank, as `dataset generate --shard`
// writes them), loaded with colour, depth and camera; those of fewer than
// `min_views` views are left out.
StatusOr<std::vector<SceneViews>> LoadScenes(const std::string& split_dir, int max_scenes, const GrnnGroup& group,
                                             size_t min_views) {
  ELS_ASSIGN_OR_RETURN(files, ListViews(split_dir, {}, max_scenes));
  std::map<std::string, SceneViews> by_scene;
  for (const ViewFiles& f : files) {
    const std::optional<long long> number = ParseInt(std::filesystem::path(f.scene_dir).filename().string());
    if (!number || *number % group.ranks != group.rank) continue;
    if (Session::interrupted()) return Interrupted();
    ELS_ASSIGN_OR_RETURN(view, LoadView(f));
    SceneViews& scene = by_scene[f.scene_dir];
    scene.scene = std::move(view.scene);
    scene.views.push_back({std::move(view.rgb), std::move(view.depth), view.camera.camera});
  }
  std::vector<SceneViews> scenes;
  for (auto& [dir, scene] : by_scene)
    if (scene.views.size() >= min_views) scenes.push_back(std::move(scene));
  if (scenes.empty())
    return FailedPrecondition(split_dir + Format(": no scene with %zu views or more", min_views) +
                              (group.ranks > 1 ? Format(" in shard %d/%d", group.rank, group.ranks) : std::string()) +
                              " (\"dataset generate\" makes them)");
  return scenes;
}

// Training draws one view in to this many; its held-out examples have two.
constexpr size_t kMaxInputs = 3, kHeldOutInputs = 2;

// `inputs` views of a scene in (fewer than its views), another out, drawn by
// `rng`; the scene's index.
std::pair<GrnnExample, size_t> Draw(std::span<const SceneViews> scenes, size_t inputs, Rng& rng) {
  const size_t scene = rng.Index(scenes.size());
  const std::vector<GrnnView>& views = scenes[scene].views;
  const size_t n = views.size(), t = rng.Index(n);
  std::vector<size_t> chosen{t};
  GrnnExample example{{}, views[t], scenes[scene].solid};
  for (size_t k = 0; k < inputs; ++k) {
    size_t v = (t + 1 + rng.Index(n - 1)) % n;
    while (std::find(chosen.begin(), chosen.end(), v) != chosen.end()) v = (v + 1) % n;
    chosen.push_back(v);
    example.inputs.push_back(views[v]);
  }
  return {std::move(example), scene};
}

// Which voxels of the GRNN's grid lie inside the scene's objects.
std::vector<bool> TrueOccupancy(const GrnnOptions& o, const Scene& scene) {
  std::vector<Solid> solids;
  for (const Object& object : scene.objects()) solids.push_back({object.shape, object.box});
  return SolidVoxels(o, solids);
}

// The held-out examples and what is true of them.
struct HeldOut {
  std::vector<GrnnExample> examples;
  std::vector<std::vector<bool>> occupied;
};

// Which of `p` are over `threshold`.
std::vector<bool> Over(const std::vector<float>& p, float threshold) {
  std::vector<bool> over(p.size());
  for (size_t i = 0; i < p.size(); ++i) over[i] = p[i] > threshold;
  return over;
}

// Voxels set in both and in either, pooled over examples.
struct Overlap {
  size_t both = 0, either = 0;
  void Add(const std::vector<bool>& a, const std::vector<bool>& b) {
    for (size_t i = 0; i < a.size(); ++i) {
      both += a[i] && b[i];
      either += a[i] || b[i];
    }
  }
  double Iou() const { return either ? static_cast<double>(both) / static_cast<double>(either) : 0; }
};

struct Measured {
  GrnnLoss loss;
  double iou = 0;  // voxels over 0.5 against those inside objects, pooled
};

StatusOr<Measured> Measure(Grnn& grnn, const HeldOut& held) {
  ELS_ASSIGN_OR_RETURN(loss, grnn.Loss(held.examples));
  Overlap overlap;
  for (size_t k = 0; k < held.examples.size(); ++k) {
    ELS_ASSIGN_OR_RETURN(p, grnn.Occupancy(held.examples[k].inputs));
    overlap.Add(Over(p, 0.5f), held.occupied[k]);
  }
  return Measured{loss, overlap.Iou()};
}

Status CheckDataset(const std::string& data) {
  if (!std::filesystem::is_regular_file(data + "/dataset.json"))
    return NotFound(data + ": not a dataset (no dataset.json; \"dataset generate DIR\" makes one)");
  return Status::Ok();
}

StatusOr<GrnnGroup> GroupFlags(const Args& args) {
  GrnnGroup g;
  ELS_ASSIGN_OR_RETURN(ranks, args.Int("--ranks", 1, 1, 1024));
  ELS_ASSIGN_OR_RETURN(rank, args.Int("--rank", 0, 0, 1023));
  ELS_ASSIGN_OR_RETURN(master, args.Text("--master", "127.0.0.1:29500"));
  if (rank >= ranks) return args.Error(Format("--rank is from 0 to --ranks - 1 (%lld), got %lld", ranks - 1, rank));
  const size_t colon = master.rfind(':');
  const std::optional<long long> port =
      colon == std::string::npos ? std::nullopt : ParseInt(std::string_view(master).substr(colon + 1));
  if (colon == 0 || !port || *port < 1 || *port > 65535)
    return args.Error("--master expects HOST:PORT (rank 0's address, and a free port), got \"" + master + "\"");
  g.rank = static_cast<int>(rank);
  g.ranks = static_cast<int>(ranks);
  g.host = master.substr(0, colon);
  g.port = static_cast<int>(*port);
  return g;
}

Status TrainGrnn(Session& session, const Args& args, Reply& reply) {
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", ""));
  if (data.empty()) return args.Error("--data DIR names a dataset (\"dataset generate DIR\")");
  ELS_ASSIGN_OR_RETURN(steps, args.Int("--steps", 200, 1, 10000000));
  ELS_ASSIGN_OR_RETURN(minutes, args.Number("--minutes", 0, 0, 100000));
  ELS_ASSIGN_OR_RETURN(batch, args.Int("--batch", 2, 1, 64));
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(every, args.Int("--every", 50, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(threads, args.Int("--threads", 1, 1, 64));
  ELS_ASSIGN_OR_RETURN(out, args.Text("--out", "grnn.pt"));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(group, GroupFlags(args));
  if (args.Has("--rgb") && args.Has("--rgbd")) return args.Error("--rgb and --rgbd are the two kinds of input: give one");
  const bool resume = args.Has("--resume");
  if (resume && group.ranks > 1) return args.Error("--resume goes on in one process (a group cannot resume yet)");
  const bool writes = group.rank == 0;
  if (writes) ELS_RETURN_IF_ERROR(CheckWritable(out));
  if (resume && !std::filesystem::is_regular_file(out))
    return NotFound(out + ": no weights to resume (train without --resume first, or name them with --out)");
  ELS_RETURN_IF_ERROR(CheckDataset(data));
  ELS_ASSIGN_OR_RETURN(train, LoadScenes(data + "/train", static_cast<int>(scenes), group, kMaxInputs + 1));
  ELS_ASSIGN_OR_RETURN(test, LoadScenes(data + "/test", static_cast<int>(scenes), group, kHeldOutInputs + 1));
  GrnnOptions options;
  options.seed = seed;
  options.threads = static_cast<int>(threads);
  options.depth_input = args.Has("--rgbd");
  if (!args.Has("--views-only"))
    for (SceneViews& scene : train)
      for (bool in : TrueOccupancy(options, scene.scene)) scene.solid.push_back(in ? 1.0f : 0.0f);
  ELS_ASSIGN_OR_RETURN(grnn, Grnn::Create(options));
  if (resume) ELS_RETURN_IF_ERROR(grnn->Load(out));
  const std::string who = group.ranks > 1 ? Format("rank %d of %d: ", group.rank, group.ranks) : "";
  if (group.ranks > 1) {
    session.Say(Format("%swaiting for %d ranks at %s:%d", who.c_str(), group.ranks, group.host.c_str(), group.port));
    ELS_RETURN_IF_ERROR(grnn->Join(group));
  }
  const nlohmann::json earlier = nlohmann::json::parse(grnn->recipe(), nullptr, false);
  // The recipe of the weights written: this run's, after the one resumed.
  auto save = [&]() -> Status {
    if (!writes) return Status::Ok();
    nlohmann::json recipe = Recipe(args, data, started);
    if (resume && earlier.is_object()) recipe["before"] = earlier;
    grnn->set_recipe(recipe.dump());
    return grnn->Save(out);
  };
  const long long done_before = grnn->steps();
  if (done_before >= steps)
    return FailedPrecondition(Format("%s has trained %lld steps already (--steps is the total)", out.c_str(), done_before));
  Rng rng(seed + 1000003 * static_cast<uint64_t>(group.rank)), held_rng(seed + 1);
  // A resumed run draws on where the first left off.
  // One to three views in, so that the model lifts a single view (as the
  // evaluations do) and joins several (as load does).
  auto draw = [&] { return Draw(train, 1 + rng.Index(kMaxInputs), rng).first; };
  for (long long k = 0; k < done_before * batch; ++k) draw();
  HeldOut held;
  for (int k = 0; k < 8; ++k) {
    auto [example, scene] = Draw(test, kHeldOutInputs, held_rng);
    held.examples.push_back(std::move(example));
    held.occupied.push_back(TrueOccupancy(options, test[scene].scene));
  }
  ELS_ASSIGN_OR_RETURN(first, Measure(*grnn, held));
  session.Say(Format("%s%lld parameters; %zu training scenes, %zu test scenes; held-out view L1 %.4f, depth %.3f m, "
                     "occupancy IoU %.3f %s",
                     who.c_str(), static_cast<long long>(grnn->Parameters()), train.size(), test.size(), first.loss.rgb,
                     first.loss.depth, first.iou, resume ? Format("after %lld steps", done_before).c_str() : "before training"));
  const auto loop_started = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_started).count(); };
  Measured last = first;
  long long done = done_before;
  for (;;) {
    const bool mine = done >= steps || (minutes > 0 && elapsed() >= minutes * 60) || Session::interrupted();
    ELS_ASSIGN_OR_RETURN(stop, grnn->AnyStops(mine));
    if (stop) break;
    std::vector<GrnnExample> examples;
    for (long long b = 0; b < batch; ++b) examples.push_back(draw());
    ELS_ASSIGN_OR_RETURN(loss, grnn->Train(examples));
    ++done;
    session.Progress("training steps", static_cast<int>(done), static_cast<int>(steps));
    if (done % every == 0 || done == steps) {
      ELS_ASSIGN_OR_RETURN(m, Measure(*grnn, held));
      last = m;
      session.Say(Format("%sstep %lld: train L1 %.4f, depth %.3f m; held-out L1 %.4f, depth %.3f m, occupancy IoU %.3f",
                         who.c_str(), done, loss.rgb, loss.depth, m.loss.rgb, m.loss.depth, m.iou));
      ELS_RETURN_IF_ERROR(save());
    }
  }
  ELS_RETURN_IF_ERROR(save());
  reply.Line(Format("%s%s %lld steps: held-out view L1 %.4f, depth %.3f m, occupancy IoU %.3f (before them L1 %.4f, "
                    "depth %.3f m, occupancy IoU %.3f); %s",
                    who.c_str(), done < steps ? "stopped after" : "trained", done - done_before, last.loss.rgb,
                    last.loss.depth, last.iou, first.loss.rgb, first.loss.depth, first.iou,
                    writes ? ("wrote " + out).c_str() : "rank 0 writes the weights"));
  reply.data()["steps"] = done;
  reply.data()["held_out_l1"] = last.loss.rgb;
  reply.data()["held_out_depth_l1"] = last.loss.depth;
  reply.data()["held_out_occupancy_iou"] = last.iou;
  reply.data()["held_out_l1_before"] = first.loss.rgb;
  reply.data()["seconds"] = elapsed();
  return Status::Ok();
}

// The voxels of the GRNN's grid whose centre `map` holds occupied, or
// inside a shape it lifted.
std::vector<bool> MapOccupancy(const GrnnOptions& o, const FeatureMap& map) {
  const MapGrid& g = map.grid();
  std::vector<bool> occupied;
  for (int z = 0; z < o.grid_z; ++z)
    for (int y = 0; y < o.grid_xy; ++y)
      for (int x = 0; x < o.grid_xy; ++x) {
        const Eigen::Vector3d q = (GrnnVoxelCentre(o, x, y, z) - g.min_corner) / g.voxel_m;
        const int i = static_cast<int>(q.x()), j = static_cast<int>(q.y()), k = static_cast<int>(q.z());
        bool in = false;
        if (i >= 0 && j >= 0 && k >= 0 && i < g.nx && j < g.ny && k < g.nz) {
          const size_t v = map.Index(i, j, k);
          in = map.occupied(v) || map.inside(v) > 0;
        }
        occupied.push_back(in);
      }
  return occupied;
}


// The learned lifting beside the rules and RGB-D fusion, on a dataset's
// test scenes: the same views in, occupancy against the true objects.
Status EvalGrnn(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", ""));
  if (data.empty()) return args.Error("--data DIR names a dataset (\"dataset generate DIR\")");
  ELS_ASSIGN_OR_RETURN(weights, args.Text("--weights", ""));
  if (weights.empty()) return args.Error("--weights FILE names a GRNN's weights (\"train grnn\" writes them)");
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(per_scene, args.Int("--examples", 4, 1, 1000));
  ELS_ASSIGN_OR_RETURN(inputs, args.Int("--inputs", 2, 1, 15));
  ELS_ASSIGN_OR_RETURN(threads, args.Int("--threads", 2, 1, 64));
  ELS_ASSIGN_OR_RETURN(pictures_dir, args.Text("--pictures", ""));
  ELS_ASSIGN_OR_RETURN(pictures, args.Int("--picture-count", 8, 0, 1000000));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_RETURN_IF_ERROR(CheckDataset(data));
  if (!std::filesystem::is_regular_file(weights)) return NotFound(weights + ": no such file");
  if (!pictures_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(pictures_dir, error);
    if (error) return IoError(pictures_dir + ": cannot make the folder: " + error.message());
  }
  GrnnOptions options;
  options.threads = static_cast<int>(threads);
  options.depth_input = args.Has("--rgbd");
  ELS_ASSIGN_OR_RETURN(grnn, Grnn::Create(options));
  ELS_RETURN_IF_ERROR(grnn->Load(weights));
  ELS_ASSIGN_OR_RETURN(test, LoadScenes(data + "/test", static_cast<int>(scenes), GrnnGroup{}, static_cast<size_t>(inputs) + 1));
  Rng rng(seed);
  Overlap learned, rules, geometric;
  GrnnLoss loss;
  const size_t total = test.size() * static_cast<size_t>(per_scene);
  size_t done = 0;
  for (const SceneViews& scene : test) {
    const std::vector<bool> truth = TrueOccupancy(options, scene.scene);
    for (long long k = 0; k < per_scene; ++k) {
      if (Session::interrupted()) return Interrupted();
      GrnnExample example = Draw(std::span(&scene, 1), static_cast<size_t>(inputs), rng).first;
      ELS_ASSIGN_OR_RETURN(l, grnn->Loss(std::span(&example, 1)));
      loss.rgb += l.rgb / static_cast<double>(total);
      loss.depth += l.depth / static_cast<double>(total);
      ELS_ASSIGN_OR_RETURN(p, grnn->Occupancy(example.inputs));
      learned.Add(Over(p, 0.5f), truth);
      if (!pictures_dir.empty() && done < static_cast<size_t>(pictures)) {
        ELS_ASSIGN_OR_RETURN(predicted, grnn->Predict(example.inputs, example.target.camera));
        std::vector<ImageRgb8> tiles;
        for (const GrnnView& v : example.inputs) tiles.push_back(ScaledNearest(v.rgb, 128, 128));
        tiles.push_back(ScaledNearest(predicted, 128, 128));
        tiles.push_back(ScaledNearest(example.target.rgb, 128, 128));
        std::vector<std::string> labels(example.inputs.size(), "in");
        labels.insert(labels.end(), {"predicted", "true"});
        ELS_ASSIGN_OR_RETURN(sheet, ContactSheet(tiles, labels));
        ELS_RETURN_IF_ERROR(WriteRgbPng(sheet, Format("%s/example%03zu.png", pictures_dir.c_str(), done)));
      }
      FeatureMap lifted, fused;
      for (const GrnnView& view : example.inputs) {
        ELS_ASSIGN_OR_RETURN(depth, FuseFromGround(lifted, view.rgb, view.camera));
        (void)depth;
        ELS_RETURN_IF_ERROR(fused.Fuse(view.rgb, view.depth, view.camera));
      }
      rules.Add(MapOccupancy(options, lifted), truth);
      geometric.Add(MapOccupancy(options, fused), truth);
      session.Progress("examples", static_cast<int>(++done), static_cast<int>(total));
    }
  }
  const nlohmann::json recipe = nlohmann::json::parse(grnn->recipe(), nullptr, false);
  reply.Line(Format("%s: %lld steps%s", weights.c_str(), static_cast<long long>(grnn->steps()),
                    recipe.is_object() && recipe.contains("command")
                        ? (", the last by \"" + recipe["command"].get<std::string>() + "\"").c_str()
                        : ""));
  reply.Line(Format("%zu test scenes, %zu examples (%s in, another predicted), against the objects:", test.size(),
                    total, Count(static_cast<size_t>(inputs), "view").c_str()));
  reply.Line(Format("  %-24s occupancy IoU %.3f; held-out view L1 %.4f, depth %.3f m",
                    options.depth_input ? "learned (GRNN, RGB-D)" : "learned (GRNN, colour)", learned.Iou(), loss.rgb,
                    loss.depth));
  reply.Line(Format("  %-24s occupancy IoU %.3f", "rules (load rgb)", rules.Iou()));
  reply.Line(Format("  %-24s occupancy IoU %.3f (surfaces only: it fills no insides)", "geometric (RGB-D)", geometric.Iou()));
  if (!pictures_dir.empty())
    reply.Line(Format("wrote %zu pictures to %s: the views in, the view predicted, the true view",
                      std::min(total, static_cast<size_t>(pictures)), pictures_dir.c_str()));
  reply.data()["examples"] = total;
  reply.data()["steps"] = grnn->steps();
  if (recipe.is_object()) reply.data()["recipe"] = recipe;
  reply.data()["learned_iou"] = learned.Iou();
  reply.data()["rules_iou"] = rules.Iou();
  reply.data()["geometric_iou"] = geometric.Iou();
  reply.data()["held_out_l1"] = loss.rgb;
  reply.data()["held_out_depth_l1"] = loss.depth;
  return Status::Ok();
}

}  // namespace

void AddGrnnCommands(std::vector<Command>& t) {
  t.push_back({"train grnn", "", 0, 0,
               {{"--data", "", "DIR", "a dataset (dataset generate): its train/ and test/ scenes"},
                {"--rgb", "", "", "lift colour alone (the default)"},
                {"--rgbd", "", "", "lift colour and depth"},
                {"--steps", "", "N", "optimiser steps in all (default 200)"},
                {"--minutes", "", "M", "stop after M minutes too (default: no limit)"},
                {"--batch", "", "B", "examples a step (a rank), each one to three views in and another out (default 2)"},
                {"--scenes", "", "N", "only the first N scenes of each split"},
                {"--every", "", "N", "measure on held-out views and write the weights every N steps (default 50)"},
                {"--out", "", "FILE", "the weights (default grnn.pt), written through a temporary file"},
                {"--resume", "", "", "go on from the weights in --out, to --steps in all"},
                {"--views-only", "", "", "learn occupancy from the views alone, not from the training scenes' solids"},
                {"--threads", "", "N", "libtorch's threads (default 1)"},
                {"--ranks", "", "N", "train as one of N processes that average their gradients (default 1)"},
                {"--rank", "", "R", "this process's rank, 0 to N-1; it trains on scenes s with s % N == R"},
                {"--master", "", "HOST:PORT", "where rank 0 meets the others (default 127.0.0.1:29500)"},
                {"--seed", "", "S", "random seed (default: the session's)"}},
               "train the GRNN (the learned lifting, in progress) by predicting held-out views, and from the training scenes' solids", TrainGrnn});
  t.push_back({"eval grnn", "", 0, 0,
               {{"--data", "", "DIR", "a dataset (dataset generate): its test/ scenes"},
                {"--weights", "", "FILE", "the GRNN's weights (train grnn)"},
                {"--rgbd", "", "", "the weights lift colour and depth"},
                {"--scenes", "", "N", "only the first N test scenes"},
                {"--examples", "", "K", "examples a scene (default 4)"},
                {"--inputs", "", "N", "views in an example, beside the one predicted (default 2)"},
                {"--threads", "", "N", "libtorch's threads (default 2)"},
                {"--pictures", "", "DIR", "write the first examples as pictures: the views in, the prediction, the truth"},
                {"--picture-count", "", "N", "how many pictures (default 8)"},
                {"--seed", "", "S", "random seed (default: the session's)"}},
               "the GRNN's occupancy beside the rules' (load rgb) and RGB-D fusion's, on held-out scenes", EvalGrnn});
}

}  // namespace els
