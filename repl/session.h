// Session: all the state of one els shell, and the commands that change it.
//
// The REPL, batch scripts and tests all drive a Session the same way: one
// line at a time through Run(). Output goes through the injected sinks, so
// nothing here touches stdout. The renderer is created on first use (startup
// stays fast). Not thread-safe; Interrupt() alone may be called from a signal
// handler.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "repl/args.h"
#include "vision/camera.h"
#include "vision/grnn.h"
#include "vision/image.h"
#include "vision/sensing.h"
#include "world/scene.h"
#include "world/space.h"

namespace els {

class ArmWorld;
class FeatureMap;
struct MapGrid;
class KinematicChain;
class Renderer;
struct Robot;
class WhereModel;
class SizeModel;
class WhatModel;
class WhatGenerator;

struct SessionOptions {
  bool json = false;        // one JSON object per command instead of text
  bool keep_going = false;  // scripts go on after a failed command
  bool echo = false;        // a script's lines (not those it sources) printed as "els> LINE" before their output
  std::function<void(std::string_view)> out;  // command output, whole lines
  std::function<void(std::string_view)> err;  // error messages, whole lines
  // Redraws one status line (a terminal's progress bar); without it, long
  // commands print plain progress lines to `out` instead (not in JSON mode).
  std::function<void(std::string_view)> progress_bar;
  // The folder that holds models/ and world/robots/ (the source tree; els
  // finds it from where its binary is). $ELS_MODELS and $ELS_ROBOT override.
  std::string home;
};

class Session {
 public:
  explicit Session(SessionOptions options);
  ~Session();

  /// Runs the commands on one typed line. `where` ("file:12") prefixes
  /// errors; an empty `where` means interactive. In JSON mode each command
  /// prints one object, errors included. Returns the first failure.
  Status Run(std::string_view line, std::string_view where = "");

  /// Runs a script line by line; stops at the first failure unless
  /// keep_going. Errors are printed as "NAME:LINE: message" when they happen;
  /// the returned Status, OK only if every command succeeded, holds just
  /// "NAME:LINE" of the first failure.
  Status RunScript(std::string_view text, const std::string& name);
  /// The same, for lines as they arrive (piped input): `next_line` returns
  /// each in turn, nullopt at the end. A Ctrl-C stops the script with
  /// Interrupted, during a command that polls for it or not.
  Status RunScript(const std::function<std::optional<std::string_view>()>& next_line, const std::string& name);

  /// True when `text` stops where more must follow: inside a quote, or an
  /// utterance (typed, or after "parse") that ends after "and", "a red", ...
  /// The REPL then asks for a continuation line.
  bool NeedsMore(std::string_view text) const;

  /// Whole lines that complete `line_prefix` up to the end of its next word:
  /// command names, and in an utterance the words of the lexicon.
  std::vector<std::string> Complete(std::string_view line_prefix) const;

  /// Asks the running command to stop soon; async-signal-safe.
  static void Interrupt() { interrupted_.store(true); }
  static bool interrupted() { return interrupted_.load(); }
  static void ClearInterrupt() { interrupted_.store(false); }
  bool quit_requested() const { return quit_; }

  // State, for the command handlers and tests.
  const Scene& scene() const { return scene_; }
  /// Follows the world the scene is of (the robot's table) as it moves.
  void set_scene(Scene scene) { scene_ = std::move(scene); }
  /// A command `by` makes `scene` the scene; the one it replaces is kept for
  /// UndoScene. Returns a line saying what was replaced, empty if nothing was.
  std::string ReplaceScene(Scene scene, std::string_view by);
  /// Swaps the scene with the one the last ReplaceScene replaced (again:
  /// back), and says which is back; nullopt when there is none.
  std::optional<std::string> UndoScene();
  uint64_t seed() const { return seed_; }
  /// Spatial words as seen from the last loaded camera ("set frame camera").
  bool camera_frame() const { return camera_frame_; }
  void set_camera_frame(bool on) { camera_frame_ = on; }
  void set_seed(uint64_t seed) { seed_ = seed; }
  void request_quit() { quit_ = true; }
  bool json() const { return options_.json; }
  /// The renderer, created on first call.
  StatusOr<Renderer*> renderer();
  /// The 3D feature map that "load" fuses views into, created on first call.
  FeatureMap& map();
  /// Replaces the map with `map` (last view and referent cleared).
  void SetMap(FeatureMap map);
  /// The last view fused into the map: its camera ("set frame camera") and
  /// colour image (the 2D baseline grounds in it). Empty before any.
  struct LastView {
    Camera camera;
    ImageRgb8 rgb;
  };
  const std::optional<LastView>& last_view() const { return last_view_; }
  void set_last_view(LastView view) { last_view_ = std::move(view); }
  void clear_map();
  /// The box the last "ground" found, drawn by "snapshot"; cleared with the map.
  const std::optional<Box>& referent() const { return referent_; }
  void set_referent(std::optional<Box> box) { referent_ = box; }
  /// What a later "it" or "them" names (SHRDLU's discourse history): the
  /// boxes, world frame, that the last "ground" found and the phrase that
  /// named them. Cleared with the map.
  struct Discourse {
    std::vector<Box> boxes;
    std::string phrase;
  };
  const Discourse& discourse() const { return discourse_; }
  void set_discourse(Discourse discourse) { discourse_ = std::move(discourse); }
  /// The learned models, each read on first call from $ELS_MODELS (by
  /// default the models/ folder of the home): where.json and
  /// size.json for 3D, where2d.json and size2d.json for the 2D baseline.
  StatusOr<const WhereModel*> where_model(Space space = Space::k3d);
  StatusOr<const SizeModel*> size_model(Space space = Space::k3d);
  /// The what detector D_A: what.json for maps of RGB-D views, what_rgb.json
  /// for maps lifted from colour alone; of maps the GRNN lifted (`learned`),
  /// what_grnn.json and what_grnn_rgb.json; in 2D, what2d.json (it reads the
  /// image, whatever the sensing).
  StatusOr<const WhatModel*> what_model(Space space = Space::k3d, Sensing sensing = Sensing::kRgbd,
                                        bool learned = false);
  /// D_A for `map`: by how its views were lifted.
  StatusOr<const WhatModel*> what_model_for(const FeatureMap& map, Space space = Space::k3d);
  /// The GRNN of the learned lifting, with the weights of `weights` (read
  /// on first use and when another file or input is asked for), and the
  /// views it has lifted into the map (cleared with the map).
  StatusOr<Grnn*> grnn(const std::string& weights, bool depth_input);
  std::vector<GrnnView>& learned_views() { return learned_views_; }
  /// The GRNN that lifted the map's views, or null when it lifted none.
  Grnn* lifting_grnn() { return learned_views_.empty() ? nullptr : grnn_.get(); }
  /// Where a shipped model lives: $ELS_MODELS or the home's models/.
  std::string ModelPath(const std::string& name) const;
  /// The what generator G_A, from what_generator.json.
  StatusOr<const WhatGenerator*> what_generator();
  /// The appearance G_A drew for each object of the last imagined scene,
  /// with the phrase that described it and its box, for "compare".
  struct Imagined {
    std::vector<Attributes> phrases;
    std::vector<Eigen::VectorXf> appearance;
    std::vector<Box> boxes;
  };
  const Imagined& imagined() const { return imagined_; }
  void set_imagined(Imagined imagined);
  /// The last imagined scene's canvas as a feature map: each appearance
  /// painted at its box (PaintCrop). Built on first call after "imagine".
  const FeatureMap& imagined_map();
  /// The arm's URDF (the home's world/robots/iiwa7.urdf, or $ELS_ROBOT) and its chain,
  /// read on first call.
  StatusOr<const Robot*> robot();
  const KinematicChain& chain() const { return *chain_; }
  /// The robot's table world ("robot reset"), or null before one.
  ArmWorld* arm_world() { return arm_world_.get(); }
  void set_arm_world(std::unique_ptr<ArmWorld> world);
  int source_depth() const { return source_depth_; }
  /// Reports progress `done` of `total` of a long command: every step on a
  /// progress bar, else a plain line at each tenth.
  void Progress(std::string_view what, int done, int total);
  /// A line printed while a long command runs (not in JSON mode).
  void Say(std::string_view line);

 private:
  // Run without clearing a pending Ctrl-C, for scripts.
  // The utterance a command line carries ("ground --boxes gt the cube":
  // "the cube"), or "" when it takes no text.
  std::string UtteranceOf(const CommandLine& line) const;
  Status RunLine(std::string_view line, std::string_view where);
  Status RunCommand(const CommandLine& line, std::string_view where);
  void ReportError(std::string_view command, const Status& status, std::string_view where);

  SessionOptions options_;
  Scene scene_;
  std::optional<Scene> replaced_;  // the scene before the last ReplaceScene
  std::string replaced_by_;
  bool undone_ = false;  // the scene is the one from before replaced_by_
  uint64_t seed_ = 0;
  bool camera_frame_ = false;
  bool quit_ = false;
  int source_depth_ = 0;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<FeatureMap> map_;
  std::unique_ptr<Grnn> grnn_;
  std::string grnn_weights_;
  bool grnn_depth_input_ = false;
  std::vector<GrnnView> learned_views_;
  std::optional<LastView> last_view_;
  std::optional<Box> referent_;
  Discourse discourse_;
  std::unique_ptr<WhereModel> where_models_[2];  // 3D, 2D
  std::unique_ptr<SizeModel> size_models_[2];
  std::unique_ptr<WhatModel> what_models_[5];  // RGB-D, colour alone, 2D, learned RGB-D, learned colour
  std::unique_ptr<WhatGenerator> what_generator_;
  Imagined imagined_;
  std::unique_ptr<FeatureMap> imagined_map_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<KinematicChain> chain_;
  std::unique_ptr<ArmWorld> arm_world_;
  static std::atomic<bool> interrupted_;
};

}  // namespace els
