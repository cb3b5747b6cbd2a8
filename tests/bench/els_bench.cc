// Benchmarks: scene generation, rendering, PNG encoding, command dispatch.
// Startup to prompt is timed by scripts/bench (a whole process).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "control/placement.h"
#include "control/table_world.h"
#include "lang/base/file.h"
#include "lang/parser.h"
#include "lang/question.h"
#include "repl/session.h"
#include "vision/answering.h"
#include "vision/feature_map.h"
#include "vision/ground_lifting.h"
#include "vision/grnn.h"
#include "vision/grounding.h"
#include "vision/image_io.h"
#include "vision/proposals.h"
#include "vision/renderer.h"
#include "vision/what_model.h"
#include "world/generator.h"
#include "tests/world/test_models.h"
#include "world/affordance.h"
#include "world/imagination.h"
#include "world/intersection.h"
#include "world/random.h"
#include "world/where_model.h"
#include "tests/temp_path.h"

namespace els {
namespace {

// A session that reads the source tree's models and robot.
SessionOptions InSourceTree() {
  SessionOptions options;
  options.home = ELS_SOURCE_DIR;
  return options;
}

void BM_GenerateScene10(benchmark::State& state) {
  GeneratorOptions options;
  options.num_objects = 10;
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(GenerateScene(options, seed++));
}
BENCHMARK(BM_GenerateScene10)->Unit(benchmark::kMillisecond);

void BM_CgalInterpenetration(benchmark::State& state) {
  const Box a{{0, 0, 0.5}, {0.5, 0.5, 0.5}, 0.3}, b{{0.6, 0.2, 0.5}, {0.4, 0.4, 0.4}, 1.0};
  for (auto _ : state) benchmark::DoNotOptimize(Interpenetrate(a, b));
}
BENCHMARK(BM_CgalInterpenetration)->Unit(benchmark::kMicrosecond);

void BM_CgalIntersectionVolume(benchmark::State& state) {
  const Box a{{0, 0, 0.5}, {0.5, 0.5, 0.5}, 0.3}, b{{0.6, 0.2, 0.5}, {0.4, 0.4, 0.4}, 1.0};
  for (auto _ : state) benchmark::DoNotOptimize(IntersectionVolume(a, b));
}
BENCHMARK(BM_CgalIntersectionVolume)->Unit(benchmark::kMicrosecond);

Scene SixObjects() {
  GeneratorOptions options;
  options.num_objects = 6;
  return GenerateScene(options, 7).value();
}

void BM_Render256(benchmark::State& state) {
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const Scene scene = SixObjects();
  const Camera camera = CameraForView({30, 40}, Eigen::Vector3d::Zero(), 12, 256, 256);
  Frame frame;
  for (auto _ : state) {
    if (!renderer->Render(scene, camera, frame).ok()) state.SkipWithError("render failed");
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render256)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same under a random style: soft shadows (a depth map from the key light first).
void BM_Render256Shadowed(benchmark::State& state) {
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  Rng rng(1);
  renderer->SetStyle(RandomRenderStyle(rng));
  const Scene scene = SixObjects();
  const Camera camera = CameraForView({30, 40}, Eigen::Vector3d::Zero(), 12, 256, 256);
  Frame frame;
  for (auto _ : state) {
    if (!renderer->Render(scene, camera, frame).ok()) state.SkipWithError("render failed");
  }
}
BENCHMARK(BM_Render256Shadowed)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePng256(benchmark::State& state) {
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  Frame frame;
  (void)renderer->Render(SixObjects(), CameraForView({30, 40}, Eigen::Vector3d::Zero(), 12, 256, 256), frame);
  for (auto _ : state) benchmark::DoNotOptimize(EncodeRgbPng(frame.rgb));
}
BENCHMARK(BM_EncodePng256)->Unit(benchmark::kMillisecond);

// The six objects seen from (30, 40), width x height.
Frame SixObjectsView(int width = 320, int height = 240) {
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  Frame frame;
  (void)renderer->Render(SixObjects(), CameraForView({30, 40}, Eigen::Vector3d::Zero(), 12, width, height), frame);
  return frame;
}

// "load rgbd" without the file reading: fusing one 320x240 RGB-D view into
// the 160x160x40 feature map, and proposing boxes from it.
void BM_FuseRgbd320(benchmark::State& state) {
  const Frame frame = SixObjectsView();
  FeatureMap map;
  for (auto _ : state) {
    map.Clear();
    benchmark::DoNotOptimize(map.Fuse(frame.rgb, frame.depth, frame.camera));
  }
}
BENCHMARK(BM_FuseRgbd320)->Unit(benchmark::kMillisecond);

// "load rgb" without the file reading: lifting one 320x240 colour image by
// the ground plane (regions, shape fits), then fusing it.
void BM_LiftRgb320(benchmark::State& state) {
  const Frame frame = SixObjectsView();
  FeatureMap map;
  for (auto _ : state) {
    map.Clear();
    benchmark::DoNotOptimize(FuseFromGround(map, frame.rgb, frame.camera));
  }
}
BENCHMARK(BM_LiftRgb320)->Unit(benchmark::kMillisecond);

// The same view at 1920x1440, which is subsampled to 480x360 first.
void BM_LiftRgb1920(benchmark::State& state) {
  const Frame frame = SixObjectsView(1920, 1440);
  FeatureMap map;
  for (auto _ : state) {
    map.Clear();
    benchmark::DoNotOptimize(FuseFromGround(map, frame.rgb, frame.camera));
  }
}
BENCHMARK(BM_LiftRgb1920)->Unit(benchmark::kMillisecond);

// The worst kind of image for the lifting: 8x8 blocks of random colours (a
// thousand regions, none like the ground), 320x240.
void BM_LiftRgb320Blocks(benchmark::State& state) {
  Frame frame = SixObjectsView();
  Rng rng(5);
  for (int v = 0; v < frame.rgb.height; v += 8)
    for (int u = 0; u < frame.rgb.width; u += 8) {
      const int colour[3] = {static_cast<int>(rng.Uniform(0, 256)), static_cast<int>(rng.Uniform(0, 256)),
                             static_cast<int>(rng.Uniform(0, 256))};
      for (int y = v; y < std::min(v + 8, frame.rgb.height); ++y)
        for (int x = u; x < std::min(u + 8, frame.rgb.width); ++x)
          for (int c = 0; c < 3; ++c) frame.rgb.at(x, y, c) = static_cast<uint8_t>(colour[c]);
    }
  for (auto _ : state) benchmark::DoNotOptimize(DepthFromGround(frame.rgb, frame.camera));
}
BENCHMARK(BM_LiftRgb320Blocks)->Unit(benchmark::kMillisecond);

// The GRNN's inference of one 320x240 colour view (resized to the model's
// 64x64) into its 32x32x16 grid's occupancy, untrained weights; 2 threads.
void BM_GrnnLift320(benchmark::State& state) {
  const Frame frame = SixObjectsView();
  auto grnn = Grnn::Create(GrnnOptions{.threads = 2}).value();
  const GrnnView view{frame.rgb, frame.depth, frame.camera};
  for (auto _ : state) benchmark::DoNotOptimize(grnn->Occupancy(std::span(&view, 1)));
}
BENCHMARK(BM_GrnnLift320)->Unit(benchmark::kMillisecond)->UseRealTime();

// One training step of the GRNN at batch 4, each two 320x240 views in and a
// third out; 1 thread, as `train grnn` runs by default.
void BM_GrnnTrainStep(benchmark::State& state) {
  std::vector<GrnnView> views;
  for (double az : {0.0, 120.0, 240.0}) {
    std::unique_ptr<Renderer> renderer = CreateRenderer().value();
    Frame frame;
    (void)renderer->Render(SixObjects(), CameraForView({az, 40}, Eigen::Vector3d::Zero(), 12, 320, 240), frame);
    views.push_back({frame.rgb, frame.depth, frame.camera});
  }
  const std::vector<GrnnExample> batch(4, GrnnExample{{views[0], views[1]}, views[2], {}});
  auto grnn = Grnn::Create(GrnnOptions{}).value();
  for (auto _ : state) benchmark::DoNotOptimize(grnn->Train(batch));
}
BENCHMARK(BM_GrnnTrainStep)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Propose(benchmark::State& state) {
  const Frame frame = SixObjectsView();
  FeatureMap map;
  (void)map.Fuse(frame.rgb, frame.depth, frame.camera);
  for (auto _ : state) benchmark::DoNotOptimize(ProposeBoxes(map));
}
BENCHMARK(BM_Propose)->Unit(benchmark::kMillisecond);

// A typed referring expression in a session with one loaded 320x240 view:
// proposals, D_A crops of each, the search, the reply (shipped models).
void BM_SessionGround(benchmark::State& state) {
  const std::string dir = TempPath("els_bench_ground");
  std::filesystem::create_directories(dir);
  Session session(InSourceTree());
  for (const std::string& line : {std::string("scene generate --seed 7"), "render --view 30,40 --size 320x240 -o " + dir + "/v",
                                  "load rgbd " + dir + "/v_rgb.png " + dir + "/v_depth.png " + dir + "/v_camera.json",
                                  std::string("ground the purple cube right of the gray cube")})
    if (!session.Run(line).ok()) state.SkipWithError(("failed: " + line).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(session.Run("ground the purple cube right of the gray cube"));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionGround)->Unit(benchmark::kMillisecond);

// Planning one placement on a seeded table (true boxes): the G_S goal and
// its reach checks, rollouts in copies of the world, the fit and iLQR.
void BM_PlanPlacement(benchmark::State& state) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  const WhereModel where =
      WhereModel::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/where.json").value(), "where.json").value();
  auto world = MakeTableWorld(robot, chain, TableWorldOptions{3, 2}).value();
  const Scene scene = world->CurrentScene();
  TableView seen;
  seen.object = scene.object(0).box;
  seen.anchor = scene.object(1).box;
  seen.anchor_is_bowl = true;
  const ToolController tool(*world, chain, 0);
  for (auto _ : state) {
    StatusOr<PlacementPlan> plan = PlanPlacement(tool, "left", seen, where, PlacementOptions{});
    if (!plan.ok()) state.SkipWithError(plan.status().message().c_str());
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_PlanPlacement)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole typed instruction: robot camera render, fusion, grounding, goal,
// learned dynamics, iLQR, execution in Bullet, release and the verdict.
void BM_SessionInstruction(benchmark::State& state) {
  Session session(InSourceTree());
  for (auto _ : state) {
    state.PauseTiming();
    if (!session.Run("robot reset --seed 3 --distractors 2").ok()) state.SkipWithError("robot reset failed");
    state.ResumeTiming();
    benchmark::DoNotOptimize(session.Run("put the red cube left of the green bowl"));
  }
}
BENCHMARK(BM_SessionInstruction)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The same with the cube on the table: perceive, ground, grasp and lift,
// then plan, carry, release, settle, and the verdict seen again.
void BM_SessionPickAndPlace(benchmark::State& state) {
  Session session(InSourceTree());
  for (auto _ : state) {
    state.PauseTiming();
    if (!session.Run("robot reset --seed 3 --distractors 2 --hand empty").ok()) state.SkipWithError("robot reset failed");
    state.ResumeTiming();
    if (!session.Run("put the red cube left of the green bowl").ok()) state.SkipWithError("the instruction failed");
  }
}
BENCHMARK(BM_SessionPickAndPlace)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The whole "load rgbd" command on a 320x240 view into the session's map:
// reading two PNGs and the camera file, fusing, counting for the reply.
void BM_SessionLoadRgbd(benchmark::State& state) {
  const std::string dir = TempPath("els_bench_load");
  std::filesystem::create_directories(dir);
  Session session(InSourceTree());
  const std::string load = "load rgbd " + dir + "/v_rgb.png " + dir + "/v_depth.png " + dir + "/v_camera.json";
  for (const std::string& line : {std::string("scene generate --seed 7"), "render --view 30,40 --size 320x240 -o " + dir + "/v", load})
    if (!session.Run(line).ok()) state.SkipWithError(("failed: " + line).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(session.Run(load));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionLoadRgbd)->Unit(benchmark::kMillisecond);

// 30 words: the yardstick for a typed description.
void BM_Parse30Words(benchmark::State& state) {
  const char* text =
      "a large red metal cube is to the left of a small blue rubber sphere and behind a green cylinder, "
      "the green cylinder is right of the small blue sphere";
  for (auto _ : state) benchmark::DoNotOptimize(ParseUtterance(text));
}
BENCHMARK(BM_Parse30Words)->Unit(benchmark::kMicrosecond);

// Three hops, ordinals and relative clauses, as CLEVR-Ref+ writes them.
constexpr char kThreeHop[] =
    "The first one of the cube(s) from left that are behind the small thing that is left of the red sphere that is "
    "in front of the second one of the metal object(s) from right";

void BM_ParseThreeHop(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ParseUtterance(kThreeHop));
}
BENCHMARK(BM_ParseThreeHop)->Unit(benchmark::kMicrosecond);

// Ten objects (seed 3) seen from (0, 40) at 320x240, fused; their true
// boxes; the shipped D_A and D_S.
struct FusedTen {
  FusedTen() {
    GeneratorOptions options;
    options.num_objects = 10;
    const Scene scene = GenerateScene(options, 3).value();
    Frame frame;
    (void)CreateRenderer().value()->Render(scene, camera, frame);
    (void)map.Fuse(frame.rgb, frame.depth, frame.camera);
    for (const Object& o : scene.objects()) boxes.push_back(o.box);
  }
  const Camera camera = CameraForView({0, 40}, Eigen::Vector3d::Zero(), 12, 320, 240);
  FeatureMap map;
  std::vector<Box> boxes;
  const std::string models = std::string(ELS_SOURCE_DIR) + "/models/";
  const WhatModel what = WhatModel::FromJson(ReadFile(models + "what.json").value(), "what.json").value();
  const WhereModel where = WhereModel::FromJson(ReadFile(models + "where.json").value(), "where.json").value();
};

// Grounding the three-hop expression over ten boxes of a fused view: their
// D_A crops, D_S for every pair of each relation, the ordinals (shipped models).
void BM_GroundThreeHop(benchmark::State& state) {
  const FusedTen f;
  const DependencyTree tree = ParseUtterance(kThreeHop).value();
  GroundingOptions options;
  options.view = f.camera;
  for (auto _ : state) benchmark::DoNotOptimize(Ground(tree, f.boxes, f.map, f.what, f.where, options));
}
BENCHMARK(BM_GroundThreeHop)->Unit(benchmark::kMillisecond);

// A three-hop question over the ten boxes of a fused view, as CLEVR's
// generator writes it (its answer: gray): parsing, the crops' D_A features,
// the answer read three times (nominal, stricter, looser), the evidence
// (shipped models).
constexpr char kThreeHopQuestion[] =
    "What color is the large thing that is behind the blue sphere that is right of the purple cylinder that is left "
    "of the yellow cylinder?";

void BM_AskThreeHop(benchmark::State& state) {
  const FusedTen f;
  GroundingOptions options;
  options.view = f.camera;
  for (auto _ : state) {
    const Question question = ParseQuestion(kThreeHopQuestion).value();
    const CandidateReadings read = ReadInMap(f.boxes, f.map);
    benchmark::DoNotOptimize(AnswerQuestion(question, f.boxes, read.features, f.what, f.where, options));
  }
}
BENCHMARK(BM_AskThreeHop)->Unit(benchmark::kMillisecond);

// The same question typed at the shell over one loaded 320x240 view: the
// proposals as well, and the reply.
void BM_SessionAskThreeHop(benchmark::State& state) {
  const std::string dir = TempPath("els_bench_ask");
  std::filesystem::create_directories(dir);
  Session session(InSourceTree());
  for (const std::string& line : {std::string("scene generate --objects 10 --seed 3"),
                                  "render --view 0,40 --size 320x240 -o " + dir + "/v",
                                  "load rgbd " + dir + "/v_rgb.png " + dir + "/v_depth.png " + dir + "/v_camera.json"})
    if (!session.Run(line).ok()) state.SkipWithError(("failed: " + line).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(session.Run(kThreeHopQuestion));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionAskThreeHop)->Unit(benchmark::kMillisecond);

void BM_SessionParseCommand(benchmark::State& state) {
  Session session(InSourceTree());
  for (auto _ : state)
    benchmark::DoNotOptimize(session.Run("parse a large red metal cube is to the left of a small blue rubber sphere"));
}
BENCHMARK(BM_SessionParseCommand)->Unit(benchmark::kMicrosecond);


constexpr char kFourObjects[] =
    "a red cube is left of a blue sphere, a green cylinder is behind the blue sphere, "
    "a yellow cube is right of the green cylinder";

void BM_Imagine4(benchmark::State& state) {
  const DependencyTree tree = ParseUtterance(kFourObjects).value();
  const WhereModel& model = TestWhereModel();  // trained before the clock starts
  const SizeModel& sizes = TestSizeModel();
  ImagineOptions options;
  for (auto _ : state) {
    ++options.seed;
    benchmark::DoNotOptimize(Imagine(tree, model, sizes, options));
  }
}
BENCHMARK(BM_Imagine4)->Unit(benchmark::kMillisecond);

// A typed description imagined and compared with one loaded 320x240 view:
// imagining, G_A's draws, painting the canvas, proposals, the crops of both
// maps, the assignment, the reply (shipped models).
void BM_SessionImagineCompare(benchmark::State& state) {
  const std::string dir = TempPath("els_bench_compare");
  std::filesystem::create_directories(dir);
  Session session(InSourceTree());
  const std::string imagine = std::string("imagine ") + kFourObjects;
  for (const std::string& line : {imagine, "render --view 30,40 --size 320x240 -o " + dir + "/v",
                                  "load rgbd " + dir + "/v_rgb.png " + dir + "/v_depth.png " + dir + "/v_camera.json"})
    if (!session.Run(line).ok()) state.SkipWithError(("failed: " + line).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(session.Run(imagine + "; compare"));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_SessionImagineCompare)->Unit(benchmark::kMillisecond);

// afford on 4 objects: an affordable description, and an impossible one
// (200 canvases, then the search for a minimal conflict).
void BM_Afford4(benchmark::State& state) {
  const DependencyTree tree = ParseUtterance(state.range(0) ? kFourObjects
      : "a red cube is left of a blue sphere, the blue sphere is left of a green cylinder, "
        "the green cylinder is left of the red cube, a yellow cube is behind the red cube").value();
  const WhereModel& model = TestWhereModel();  // trained before the clock starts
  const SizeModel& sizes = TestSizeModel();
  AffordOptions options;
  for (auto _ : state) {
    ++options.seed;
    benchmark::DoNotOptimize(Afford(tree, model, sizes, options));
  }
}
BENCHMARK(BM_Afford4)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_SessionShow(benchmark::State& state) {
  Session session(InSourceTree());
  (void)session.Run("scene generate --seed 3");
  for (auto _ : state) benchmark::DoNotOptimize(session.Run("scene show"));
}
BENCHMARK(BM_SessionShow)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace els

BENCHMARK_MAIN();
