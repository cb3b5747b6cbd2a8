// train grnn: the learned lifting's view-prediction training (vision/grnn.h).
#include <chrono>
#include <filesystem>
#include <map>

#include "lang/base/file.h"
#include "lang/base/format.h"
#include "repl/command.h"
#include "vision/dataset.h"
#include "vision/grnn.h"
#include "world/random.h"

namespace els {
namespace {

// The views of each scene of a split, loaded (colour and camera).
StatusOr<std::vector<std::vector<GrnnView>>> LoadScenes(const std::string& split_dir, int max_scenes) {
  ELS_ASSIGN_OR_RETURN(files, ListViews(split_dir, {}, max_scenes));
  std::map<std::string, std::vector<GrnnView>> by_scene;
  for (const ViewFiles& f : files) {
    if (Session::interrupted()) return Interrupted();
    ELS_ASSIGN_OR_RETURN(view, LoadView(f));
    by_scene[f.scene_dir].push_back({std::move(view.rgb), view.camera.camera});
  }
  std::vector<std::vector<GrnnView>> scenes;
  for (auto& [dir, views] : by_scene)
    if (views.size() >= 3) scenes.push_back(std::move(views));
  if (scenes.empty()) return FailedPrecondition(split_dir + ": no scene with 3 views or more (\"dataset generate\" makes them)");
  return scenes;
}

// Two views of a scene in, a third out, drawn by `rng`.
GrnnExample Draw(const std::vector<std::vector<GrnnView>>& scenes, Rng& rng) {
  const std::vector<GrnnView>& views = scenes[rng.Index(scenes.size())];
  const size_t n = views.size(), t = rng.Index(n), a = (t + 1 + rng.Index(n - 1)) % n;
  size_t b = (t + 1 + rng.Index(n - 1)) % n;
  if (b == a) b = (a + 1) % n == t ? (a + 2) % n : (a + 1) % n;
  return {{views[a], views[b]}, views[t]};
}

Status TrainGrnn(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(data, args.Text("--data", ""));
  if (data.empty()) return args.Error("--data DIR names a dataset (\"dataset generate DIR\")");
  ELS_ASSIGN_OR_RETURN(steps, args.Int("--steps", 200, 1, 10000000));
  ELS_ASSIGN_OR_RETURN(minutes, args.Number("--minutes", 0, 0, 100000));
  ELS_ASSIGN_OR_RETURN(batch, args.Int("--batch", 2, 1, 64));
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(every, args.Int("--every", 50, 1, 1000000));
  ELS_ASSIGN_OR_RETURN(out, args.Text("--out", "grnn.pt"));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_RETURN_IF_ERROR(CheckWritable(out));
  if (!std::filesystem::is_regular_file(data + "/dataset.json"))
    return NotFound(data + ": not a dataset (no dataset.json; \"dataset generate DIR\" makes one)");
  ELS_ASSIGN_OR_RETURN(train, LoadScenes(data + "/train", static_cast<int>(scenes)));
  ELS_ASSIGN_OR_RETURN(test, LoadScenes(data + "/test", static_cast<int>(scenes)));
  GrnnOptions options;
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(grnn, Grnn::Create(options));
  Rng rng(seed), held_rng(seed + 1);
  std::vector<GrnnExample> held_out;
  for (int k = 0; k < 8; ++k) held_out.push_back(Draw(test, held_rng));
  ELS_ASSIGN_OR_RETURN(first, grnn->Loss(held_out));
  session.Say(Format("%lld parameters; %zu training scenes, %zu test scenes; held-out view L1 %.4f before training",
                     static_cast<long long>(grnn->Parameters()), train.size(), test.size(), first));
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  double last = first;
  long long done = 0;
  while (done < steps && (minutes <= 0 || elapsed() < minutes * 60) && !Session::interrupted()) {
    std::vector<GrnnExample> examples;
    for (long long b = 0; b < batch; ++b) examples.push_back(Draw(train, rng));
    ELS_ASSIGN_OR_RETURN(loss, grnn->Train(examples));
    ++done;
    session.Progress("training steps", static_cast<int>(done), static_cast<int>(steps));
    if (done % every == 0 || done == steps) {
      ELS_ASSIGN_OR_RETURN(held, grnn->Loss(held_out));
      last = held;
      session.Say(Format("step %lld: train L1 %.4f, held-out L1 %.4f", done, loss, held));
    }
  }
  ELS_RETURN_IF_ERROR(grnn->Save(out));
  reply.Line(Format("%s %lld steps: held-out view L1 %.4f, before them L1 %.4f; wrote %s",
                    done < steps ? "stopped after" : "trained", done, last, first, out.c_str()));
  reply.data()["steps"] = done;
  reply.data()["held_out_l1"] = last;
  reply.data()["held_out_l1_before"] = first;
  reply.data()["seconds"] = elapsed();
  return Status::Ok();
}

}  // namespace

void AddGrnnCommands(std::vector<Command>& t) {
  t.push_back({"train grnn", "", 0, 0,
               {{"--data", "", "DIR", "a dataset (dataset generate): its train/ and test/ scenes"},
                {"--steps", "", "N", "optimiser steps (default 200)"},
                {"--minutes", "", "M", "stop after M minutes too (default: no limit)"},
                {"--batch", "", "B", "examples a step, each two views in and a third out (default 2)"},
                {"--scenes", "", "N", "only the first N scenes of each split"},
                {"--every", "", "N", "report the held-out loss every N steps (default 50)"},
                {"--out", "", "FILE", "the weights (default grnn.pt), written through a temporary file"},
                {"--seed", "", "S", "random seed (default: the session's)"}},
               "train the GRNN (the learned lifting, in progress) by predicting held-out views", TrainGrnn});
}

}  // namespace els
