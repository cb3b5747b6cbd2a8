#include "repl/session.h"

#include <algorithm>
#include <filesystem>

#include "lang/base/file.h"
#include "lang/base/json_text.h"
#include "lang/base/lines.h"
#include "lang/lexicon.h"
#include "lang/base/quote.h"
#include "lang/base/suggest.h"
#include "repl/command.h"
#include "control/kinematic_chain.h"
#include "world/arm_world.h"
#include "world/robot.h"
#include "vision/renderer.h"
#include "vision/feature_map.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {

std::atomic<bool> Session::interrupted_{false};

std::span<const Command> Commands() {
  static const std::vector<Command> table = [] {
    std::vector<Command> t;
    auto add = [&t](std::string_view topic, void (*rows)(std::vector<Command>&)) {
      const size_t first = t.size();
      rows(t);
      for (size_t i = first; i < t.size(); ++i)
        if (t[i].topic.empty()) t[i].topic = topic;
    };
    add("session", AddSessionCommands);
    add("language", AddLangCommands);
    add("scene", AddSceneCommands);
    add("scene", AddRenderCommands);
    add("perception", AddMapCommands);
    add("perception", AddGroundCommands);
    add("perception", AddAskCommands);
    add("robot", AddRobotCommands);
    add("training", AddDatasetCommands);
    add("training", AddGrnnCommands);
    add("training", AddWhereCommands);
    add("evaluation", AddEvalCommands);
    // Grouped for help: rows of a topic together, in the order added.
    static constexpr std::string_view topics[] = {"session", "language", "scene", "perception",
                                                  "robot", "training", "evaluation"};
    std::stable_sort(t.begin(), t.end(), [](const Command& a, const Command& b) {
      return std::find(std::begin(topics), std::end(topics), a.topic) <
             std::find(std::begin(topics), std::end(topics), b.topic);
    });
    return t;
  }();
  return table;
}

std::string Usage(const Command& c) {
  std::string usage(c.name);
  if (!c.positional.empty()) usage.append(" ").append(c.positional);
  for (const FlagSpec& f : c.flags) {
    usage.append(f.required ? " " : " [").append(f.alias.empty() ? f.name : f.alias);
    if (!f.value.empty()) usage.append(" ").append(f.value);
    if (!f.required) usage.append("]");
  }
  return usage;
}

namespace {

std::vector<std::string> Names() {
  std::vector<std::string> names;
  for (const Command& c : Commands()) names.emplace_back(c.name);
  return names;
}

// The row whose name is the longest match of the leading words, and how
// many words it took; or an error with suggestions.
StatusOr<std::pair<const Command*, size_t>> Find(const std::vector<std::string>& words) {
  for (size_t n : {2, 1}) {
    if (words.size() < n) continue;
    std::string name = words[0];
    if (n == 2) name += " " + words[1];
    for (const Command& c : Commands())
      if (c.name == name) return std::pair<const Command*, size_t>(&c, n);
  }
  // A known group ("scene") with an unknown sub-command?
  std::vector<std::string> group;
  for (const Command& c : Commands())
    if (c.name.starts_with(words[0] + " ")) group.emplace_back(c.name);
  if (!group.empty()) {
    if (words.size() < 2)
      return InvalidArgument(Quote(words[0]) + " needs a sub-command; see \"help " + words[0] + "\"");
    // Suggest by the sub-command word alone: "scene lod" is near "load", not "show".
    std::vector<std::string> subs;
    for (const std::string& g : group) subs.push_back(g.substr(words[0].size() + 1));
    std::vector<std::string> near = Closest(words[1], subs, 2);
    for (std::string& n : near) n = words[0] + " " + n;
    return InvalidArgument("unknown command " + Quote(words[0] + " " + words[1]) + DidYouMeanText(near));
  }
  // A sub-command typed alone ("clear" for "scene clear", "map clear").
  std::vector<std::string> whole;
  for (const Command& c : Commands())
    if (c.name.ends_with(" " + words[0])) whole.emplace_back(c.name);
  const std::string suggestion = whole.empty() ? DidYouMean(words[0], Names()) : DidYouMeanText(whole);
  return InvalidArgument("unknown command " + Quote(words[0]) + suggestion + "; type \"help\" for the list");
}

}  // namespace

Session::Session(SessionOptions options) : options_(std::move(options)) {
  if (!options_.out) options_.out = [](std::string_view) {};
  if (!options_.err) options_.err = [](std::string_view) {};
}

Session::~Session() = default;

FeatureMap& Session::map() {
  if (!map_) map_ = std::make_unique<FeatureMap>();
  return *map_;
}

std::string Session::ReplaceScene(Scene scene, std::string_view by) {
  const size_t before = scene_.size();
  replaced_ = std::move(scene_);
  replaced_by_ = by;
  undone_ = false;
  scene_ = std::move(scene);
  if (before == 0) return "";
  return Format("\"%.*s\" replaced the scene of %s (\"scene undo\" brings it back)", static_cast<int>(by.size()),
                by.data(), Count(before, "object").c_str());
}

std::optional<std::string> Session::UndoScene() {
  if (!replaced_) return std::nullopt;
  std::swap(scene_, *replaced_);
  undone_ = !undone_;
  return (undone_ ? "the scene from before \"" : "the scene \"") + replaced_by_ + (undone_ ? "\" is back" : "\" made is back");
}

void Session::SetMap(FeatureMap map) {
  clear_map();
  map_ = std::make_unique<FeatureMap>(std::move(map));
}

void Session::clear_map() {
  map_.reset();
  learned_views_.clear();
  last_view_.reset();
  referent_.reset();
  discourse_ = {};
}

StatusOr<Renderer*> Session::renderer() {
  if (!renderer_) {
    ELS_ASSIGN_OR_RETURN(created, CreateRenderer());
    renderer_ = std::move(created);
  }
  return renderer_.get();
}

namespace {

std::string ModelsDir(const std::string& home) {
  const char* env = std::getenv("ELS_MODELS");
  return env ? std::string(env) : home + "/models";
}

template <typename Model>
StatusOr<const Model*> LoadModel(std::unique_ptr<Model>& slot, const std::string& home, const std::string& name) {
  if (!slot) {
    const std::string path = ModelsDir(home) + "/" + name;
    StatusOr<std::string> text = ReadFile(path);
    if (!text.ok())
      return Status(text.status().code(), text.status().message() + " (scripts/train-models builds it)");
    ELS_ASSIGN_OR_RETURN(model, Model::FromJson(*text, path));
    slot = std::make_unique<Model>(std::move(model));
  }
  return slot.get();
}

}  // namespace

std::string Session::ModelPath(const std::string& name) const { return ModelsDir(options_.home) + "/" + name; }

StatusOr<Grnn*> Session::grnn(const std::string& weights, bool depth_input) {
  if (!grnn_ || grnn_weights_ != weights || grnn_depth_input_ != depth_input) {
    if (!std::filesystem::is_regular_file(weights))
      return NotFound(weights + ": no GRNN weights there (\"train grnn --out FILE\" writes them; name them with --weights)");
    GrnnOptions options;
    options.depth_input = depth_input;
    options.threads = 2;
    ELS_ASSIGN_OR_RETURN(created, Grnn::Create(options));
    ELS_RETURN_IF_ERROR(created->Load(weights));
    grnn_ = std::move(created);
    grnn_weights_ = weights;
    grnn_depth_input_ = depth_input;
  }
  return grnn_.get();
}

StatusOr<const WhereModel*> Session::where_model(Space space) {
  const bool flat = space == Space::k2d;
  return LoadModel(where_models_[flat], options_.home, flat ? "where2d.json" : "where.json");
}

StatusOr<const WhatModel*> Session::what_model(Space space, Sensing sensing, bool learned) {
  if (space == Space::k2d) return LoadModel(what_models_[2], options_.home, "what2d.json");
  if (learned && sensing == Sensing::kRgb) return LoadModel(what_models_[4], options_.home, "what_grnn_rgb.json");
  if (learned) return LoadModel(what_models_[3], options_.home, "what_grnn.json");
  if (sensing == Sensing::kRgb) return LoadModel(what_models_[1], options_.home, "what_rgb.json");
  return LoadModel(what_models_[0], options_.home, "what.json");
}

StatusOr<const WhatModel*> Session::what_model_for(const FeatureMap& map, Space space) {
  return what_model(space, map.lifted_only() ? Sensing::kRgb : Sensing::kRgbd, map.learned());
}

StatusOr<const WhatGenerator*> Session::what_generator() {
  return LoadModel(what_generator_, options_.home, "what_generator.json");
}

void Session::set_imagined(Imagined imagined) {
  imagined_ = std::move(imagined);
  imagined_map_.reset();
}

const FeatureMap& Session::imagined_map() {
  if (!imagined_map_) {
    // A grid of the perceived map's voxels around the boxes' crops, at most
    // 16 x 16 x 3 m (a long chain of relations may reach further: cut off).
    MapGrid grid;
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
    for (const Box& b : imagined_.boxes) {
      const double across = b.half_extents.head<2>().norm();
      const Eigen::Vector3d reach = 1.1 * Eigen::Vector3d(across, across, b.half_extents.z());
      low = low.cwiseMin(b.center - reach);
      high = high.cwiseMax(b.center + reach);
    }
    low.z() = std::min(low.z(), 0.0);
    grid.min_corner = (low / grid.voxel_m).array().floor() * grid.voxel_m;
    const Eigen::Vector3i n = ((high - grid.min_corner) / grid.voxel_m).array().ceil().cast<int>() + 1;
    grid.nx = std::min(n.x(), 320), grid.ny = std::min(n.y(), 320), grid.nz = std::min(n.z(), 60);
    imagined_map_ = std::make_unique<FeatureMap>(grid);
    for (size_t k = 0; k < imagined_.appearance.size(); ++k)
      PaintCrop(imagined_.appearance[k], imagined_.boxes[k], *imagined_map_);
  }
  return *imagined_map_;
}

StatusOr<const SizeModel*> Session::size_model(Space space) {
  const bool flat = space == Space::k2d;
  return LoadModel(size_models_[flat], options_.home, flat ? "size2d.json" : "size.json");
}

StatusOr<const Robot*> Session::robot() {
  if (!robot_) {
    const char* env = std::getenv("ELS_ROBOT");
    ELS_ASSIGN_OR_RETURN(robot, LoadUrdf(env ? std::string(env) : options_.home + "/world/robots/iiwa7.urdf"));
    robot_ = std::make_unique<Robot>(std::move(robot));
    chain_ = std::make_unique<KinematicChain>(ChainOf(*robot_));
  }
  return robot_.get();
}

void Session::set_arm_world(std::unique_ptr<ArmWorld> world) { arm_world_ = std::move(world); }

void Session::Say(std::string_view line) {
  if (!options_.json) options_.out(line);
}

void Session::Progress(std::string_view what, int done, int total) {
  if (options_.progress_bar) {
    const int width = 30, filled = total > 0 ? width * done / total : width;
    options_.progress_bar(Format("[%s%s] %d/%d %.*s", std::string(filled, '#').c_str(),
                                 std::string(width - filled, '.').c_str(), done, total,
                                 static_cast<int>(what.size()), what.data()));
    if (done == total) options_.progress_bar("");
    return;
  }
  if (options_.json || total <= 0) return;
  if (done == total || 10 * done / total != 10 * (done - 1) / total)
    options_.out(Format("%d/%d %.*s", done, total, static_cast<int>(what.size()), what.data()));
}

void Session::ReportError(std::string_view command, const Status& status, std::string_view where) {
  const std::string message = where.empty() ? "error: " + status.message()
                                            : std::string(where) + ": " + status.message();
  if (options_.json) {
    nlohmann::json j;
    j["command"] = command;
    j["ok"] = false;
    j["error"] = status.message();
    if (!where.empty()) j["where"] = where;
    options_.out(DumpJson(j));
  }
  options_.err(message);
}

Status Session::Run(std::string_view line, std::string_view where) {
  ClearInterrupt();  // a Ctrl-C before this line was typed is not for it
  return RunLine(line, where);
}

std::string Session::UtteranceOf(const CommandLine& line) const {
  StatusOr<std::pair<const Command*, size_t>> found = Find(line.words);
  if (!found.ok()) return IsUtteranceStart(line.words[0]) ? line.text : "";
  const Command& command = *found->first;
  if (std::string_view(command.positional).find("TEXT") == std::string_view::npos) return "";
  const std::vector<std::string> rest(line.words.begin() + static_cast<long>(found->second), line.words.end());
  StatusOr<Args> args = Args::Parse(command.name, rest, command.flags);
  return args.ok() ? JoinedPositional(*args) : "";
}

Status Session::RunLine(std::string_view line, std::string_view where) {
  StatusOr<std::vector<CommandLine>> commands = SplitCommands(line);
  if (!commands.ok()) {
    ReportError("", commands.status(), where);
    return commands.status();
  }
  // "Find the cube; the balls behind it": a part after ';' that starts with
  // no command goes on the text before it when the two parse as one.
  for (size_t i = 1; i < commands->size();) {
    CommandLine& before = (*commands)[i - 1];
    const CommandLine& part = (*commands)[i];
    if ((Find(part.words).ok() && !IsUtterance(part.text)) || !IsUtterance(UtteranceOf(before) + "; " + part.text)) {
      ++i;
      continue;
    }
    before.text += "; " + part.text;
    before.words.back() += ";";
    before.words.insert(before.words.end(), part.words.begin(), part.words.end());
    commands->erase(commands->begin() + static_cast<long>(i));
  }
  for (const CommandLine& command : *commands) {
    // A Ctrl-C during a command that does not poll stops what follows it.
    if (interrupted()) {
      ReportError(command.words[0], Status(StatusCode::kInterrupted, "interrupted (Ctrl-C) before " +
                                                                         Quote(command.text)), where);
      return Interrupted();
    }
    Status s = RunCommand(command, where);
    if (!s.ok()) return s;
    if (quit_) break;
  }
  return Status::Ok();
}

Status Session::RunCommand(const CommandLine& line, std::string_view where) {
  const std::vector<std::string>& words = line.words;
  StatusOr<std::pair<const Command*, size_t>> found = Find(words);
  // "set" is a command and an instruction verb: a line that parses as an
  // utterance is one.
  // A line that ends with "?" is a question ("what color are the cubes?": not "what N").
  const bool utterance = IsUtteranceStart(words[0]) &&
                         (!found.ok() || IsUtterance(line.text) || line.text.ends_with("?"));
  if (!found.ok() && !utterance) {
    ReportError(words[0], found.status(), where);
    return found.status();
  }
  const Command& command = utterance ? UtteranceCommand() : *found->first;
  const std::vector<std::string> rest(words.begin() + (utterance ? 0 : static_cast<long>(found->second)), words.end());
  Status status;
  Reply reply;
  StatusOr<Args> args = utterance ? Args::Utterance(line.text) : Args::Parse(command.name, rest, command.flags);
  if (!args.ok()) {
    status = args.status();
  } else {
    const int n = static_cast<int>(args->positional().size());
    if (n > command.max_positional && command.max_positional > 1) {
      std::string what(command.positional);  // "[TEXT]": "TEXT"
      std::erase(what, '['), std::erase(what, ']');
      status = InvalidArgument(Format("%.*s: %s has %d words; at most %d are read", static_cast<int>(command.name.size()),
                                      command.name.data(), what.c_str(), n, command.max_positional));
    } else if (n < command.min_positional || n > command.max_positional) {
      status = InvalidArgument(std::string(command.name) + ": expected " +
                               (command.max_positional == 0 ? std::string("no arguments")
                                                            : "arguments " + std::string(command.positional)) +
                               ", got " + std::to_string(n) + "; usage: " + Usage(command));
    } else {
      status = command.handler(*this, *args, reply);
      const std::string prefix = std::string(command.name) + ":";
      if (!status.ok() && !status.message().starts_with(prefix))
        status = Status(status.code(), prefix + " " + status.message());
    }
  }
  if (!status.ok()) {
    ReportError(command.name, status, where);
    return status;
  }
  if (options_.json) {
    nlohmann::json j;
    j["command"] = command.name;
    j["ok"] = true;
    for (auto& [key, value] : reply.data().items()) j[key] = value;
    options_.out(DumpJson(j));
  } else {
    for (const std::string& line : reply.lines()) options_.out(line);
  }
  return Status::Ok();
}

Status Session::RunScript(std::string_view text, const std::string& name) {
  const std::vector<std::string_view> lines = SplitLines(text);
  size_t next = 0;
  return RunScript([&]() -> std::optional<std::string_view> {
    if (next == lines.size()) return std::nullopt;
    return lines[next++];
  }, name);
}

Status Session::RunScript(const std::function<std::optional<std::string_view>()>& next_line,
                          const std::string& name) {
  ++source_depth_;
  Status first;
  for (size_t number = 1; !quit_; ++number) {
    std::optional<std::string_view> line = next_line();
    if (!line) break;
    // A UTF-8 byte-order mark, as some editors start a file with.
    if (number == 1 && line->starts_with("\xEF\xBB\xBF")) line->remove_prefix(3);
    const std::string where = name + ":" + std::to_string(number);
    if (options_.echo && !options_.json && source_depth_ == 1) {
      StatusOr<std::vector<CommandLine>> commands = SplitCommands(*line);
      if (!commands.ok() || !commands->empty()) options_.out("els> " + std::string(*line));
    }
    Status s = RunLine(*line, where);
    if (!s.ok()) {
      if (first.ok()) first = Status(s.code(), where);
      if (!options_.keep_going || s.code() == StatusCode::kInterrupted) break;
    }
  }
  // Ctrl-C during the last command, or while the next line was awaited.
  if (interrupted() && first.code() != StatusCode::kInterrupted) {
    ReportError("", Status(StatusCode::kInterrupted, "interrupted (Ctrl-C); the script stops here"), name);
    first = Status(StatusCode::kInterrupted, name);
  }
  --source_depth_;
  return first;
}

bool Session::NeedsMore(std::string_view text) const {
  if (EndsInsideQuote(text)) return true;
  StatusOr<std::vector<CommandLine>> commands = SplitCommands(text);
  if (!commands.ok() || commands->empty()) return false;
  const CommandLine& last = commands->back();
  std::string utterance;
  if (last.words[0] == "parse") {
    for (size_t i = 1; i < last.words.size(); ++i)
      if (!last.words[i].starts_with("--")) utterance += (utterance.empty() ? "" : " ") + last.words[i];
  } else if (IsUtteranceStart(last.words[0])) {
    // A command's bare name ("set") is that command, not the start of an
    // instruction.
    if (last.words.size() == 1 && Find(last.words).ok()) return false;
    utterance = last.text;
  } else {
    return false;
  }
  return IsIncompleteUtterance(utterance);
}

std::vector<std::string> Session::Complete(std::string_view prefix) const {
  std::vector<std::string> words;
  for (const Command& c : Commands()) {
    if (!c.name.starts_with(prefix)) continue;
    // Complete up to the end of the next word only.
    const size_t space = c.name.find(' ', prefix.size());
    words.emplace_back(c.name.substr(0, space));
  }
  // In an utterance (or after "parse"), complete words of the lexicon.
  const size_t last_space = prefix.rfind(' ');
  const std::string_view first = prefix.substr(0, prefix.find(' '));
  if (words.empty() && last_space != std::string_view::npos &&
      (first == "parse" || (IsUtteranceStart(first) && first != "set"))) {
    const std::string_view stem = prefix.substr(last_space + 1);
    for (const std::string& w : KnownWords())
      if (w.starts_with(stem) && w.size() > 1) words.push_back(std::string(prefix.substr(0, last_space + 1)) + w);
  }
  std::sort(words.begin(), words.end());
  words.erase(std::unique(words.begin(), words.end()), words.end());
  return words;
}

}  // namespace els
