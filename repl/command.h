// Internal to repl/: the command table and what a handler fills in.
//
// Each command is one row: its name (one or two words), its positional
// arguments and flags, a one-line summary and its handler. help, "did you
// mean", completion and argument checking all read this table.
#pragma once

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/instruction.h"
#include "lang/base/format.h"
#include "lang/dependency_tree.h"
#include "lang/question.h"
#include "repl/args.h"
#include "repl/session.h"
#include "repl/eval/view_fusion.h"
#include "vision/dataset.h"
#include "vision/feature_map.h"
#include "vision/grounding.h"
#include "world/affordance.h"
#include "world/box.h"

namespace els {

/// What a command prints: text lines, and the same facts as JSON fields.
class Reply {
 public:
  void Line(std::string text) { lines_.push_back(std::move(text)); }
  nlohmann::json& data() { return data_; }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
  nlohmann::json data_ = nlohmann::json::object();
};

using Handler = Status (*)(Session& session, const Args& args, Reply& reply);

struct Command {
  std::string_view name;        // "scene generate"
  std::string_view positional;  // "FILE", "[COMMAND]", "" (for usage)
  int min_positional = 0;
  int max_positional = 0;
  std::vector<FlagSpec> flags;
  std::string_view summary;
  Handler handler;
  std::string_view topic = {};  // help's group; set by Commands() unless a row names its own
};

/// Every command, in the order help lists them: by topic (session,
/// language, scene, perception, robot, training, evaluation).
std::span<const Command> Commands();

/// "scene generate [--objects N] [--seed S]".
std::string Usage(const Command& command);

// Rows contributed by each file of handlers.
void AddDatasetCommands(std::vector<Command>& table);
void AddGrnnCommands(std::vector<Command>& table);
void AddEvalCommands(std::vector<Command>& table);
void AddGroundCommands(std::vector<Command>& table);
void AddLangCommands(std::vector<Command>& table);
void AddMapCommands(std::vector<Command>& table);
void AddSessionCommands(std::vector<Command>& table);
void AddWhereCommands(std::vector<Command>& table);
void AddAskCommands(std::vector<Command>& table);
void AddSceneCommands(std::vector<Command>& table);
void AddRenderCommands(std::vector<Command>& table);
void AddRobotCommands(std::vector<Command>& table);

/// The objects of `scene` as a table, as "scene show" prints them, and as
/// JSON under `key`.
void ShowScene(const Scene& scene, Reply& reply, const char* key = "objects");

/// A line that starts with no command name but with a word of the lexicon
/// (or "(" of a written tree) is an utterance.
bool IsUtteranceStart(std::string_view first_word);
/// The row that runs a typed utterance; its argument is the whole text.
const Command& UtteranceCommand();
/// True when the text parses as an utterance; when it stops where more
/// must follow.
bool IsUtterance(std::string_view text);
bool IsIncompleteUtterance(std::string_view text);

/// An utterance, a written tree or CoNLL-U, parsed.
StatusOr<DependencyTree> ReadTree(std::string_view text);
/// The instructions of `text` (lang/steps.h), each read by ReadTree; an
/// error names the step.
StatusOr<std::vector<DependencyTree>> ReadSteps(std::string_view text);
/// A question's program as JSON: [{"function": ..., "inputs": [...]}, ...].
nlohmann::json ProgramJson(const std::vector<ProgramStep>& program);
/// What grounding and asking choose among: the candidates (the map's
/// proposals or the scene's true boxes), what is read of them (crops of the
/// map, or for the 2D baseline the last view's image rectangles), the
/// models, and the options: words as seen from the last view after "set
/// frame camera", the discourse's candidates for an "it" from before.
struct Perceived {
  std::vector<Box> candidates;
  CandidateReadings read;
  GroundingOptions options;
  const WhatModel* what = nullptr;
  const WhereModel* where = nullptr;
};
/// `needs_discourse`: an error when the discourse names none of the candidates.
StatusOr<Perceived> Perceive(Session& session, Candidates from, Space space, bool needs_discourse);
/// --boxes proposals|gt.
StatusOr<Candidates> BoxesFlag(const Args& args);
/// Answers a question typed at the prompt.
Status AskUtterance(Session& session, const Question& question, Reply& reply);
/// Grounds a referring expression typed at the prompt.
Status GroundUtterance(Session& session, const DependencyTree& tree, Reply& reply);
/// How "do" reports as it goes.
struct DoOptions {
  Space space = Space::k3d;
  std::string frames;  // a folder for a PNG per control step; empty: none
  std::string video;   // an MP4 of the same pictures; empty: none
  bool arm_in_view = false;  // as InstructionOptions
  bool quiet = false;  // no progress lines
};
/// The models an instruction needs, its planner in `space`.
StatusOr<InstructionModels> InstructionModelsFor(Session& session, Space space);
/// Carries out instructions with the robot, one after another ("do"); each
/// perceives the table again.
Status FollowInstructions(Session& session, std::span<const DependencyTree> steps, const DoOptions& options,
                          Reply& reply);

/// How canvases of `space` are drawn and judged, with the session's models.
StatusOr<CanvasSpace> CanvasSpaceOf(Session& session, Space space, const AffordOptions& options);
/// --seed S, or the session's seed ("set seed").
StatusOr<uint64_t> SeedFlag(const Session& session, const Args& args);

/// What a trained model carries of how it was made: the command, the
/// dataset's options (DATA/dataset.json), the source commit
/// ($ELS_SOURCE_COMMIT, as scripts/train-models sets it) and the wall time
/// since `started`.
nlohmann::json Recipe(const Args& args, const std::string& data, std::chrono::steady_clock::time_point started);
/// --size WxH (each side 1..4096), or `fallback`.
StatusOr<std::pair<int, int>> SizeFlag(const Args& args, const char* fallback);
/// --space 3d|2d (default 3d).
StatusOr<Space> SpaceFlag(const Args& args);
/// The --space flag's row of a command's flag table.
inline constexpr FlagSpec kSpaceFlag{"--space", "", "3d|2d", "3d (default), or 2d: the paper's baseline in one reference view"};
/// The session's feature map, or FailedPrecondition when no view is loaded.
StatusOr<const FeatureMap*> LoadedMap(Session& session);
/// The last imagined scene's canvas map; an error before "imagine".
StatusOr<const FeatureMap*> ImaginedMap(Session& session);
/// The evaluation harnesses' progress (the session's) and Ctrl-C.
EvalHooks Hooks(Session& session);
/// Hooks(session), and with --lifting learned [--weights FILE] a `lift`
/// that lifts each view by the GRNN (the default weights by `sensing`).
StatusOr<EvalHooks> LiftingHooks(Session& session, const Args& args, Sensing sensing);
inline constexpr FlagSpec kLiftingFlag{"--lifting", "", "rules|geometric|learned",
                                       "learned: lift each view by the GRNN (default: the rules with --rgb, else its depth)"};
inline constexpr FlagSpec kWeightsFlag{"--weights", "", "FILE",
                                       "the GRNN's weights (default models/grnn_rgb.pt, with RGB-D grnn_rgbd.pt)"};
/// {"center": [x, y, z], "size": [sx, sy, sz], "yaw": rad}.
nlohmann::json BoxJson(const Box& box);
/// "1 object", "3 objects".
std::string Count(size_t n, const char* noun);
/// The positional words joined by spaces (a typed utterance).
std::string JoinedPositional(const Args& args);

}  // namespace els
