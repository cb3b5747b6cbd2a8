// help, set, source, quit.
#include "lang/base/file.h"
#include "lang/base/suggest.h"
#include "repl/command.h"

namespace els {
namespace {

Status Help(Session& session, const Args& args, Reply& reply) {
  if (args.positional().empty()) {
    size_t width = 0;
    for (const Command& c : Commands()) width = std::max(width, c.name.size());
    nlohmann::json list = nlohmann::json::array();
    std::string_view topic;
    for (const Command& c : Commands()) {
      if (c.topic != topic) reply.Line(std::string(c.topic) + ":");
      topic = c.topic;
      reply.Line(Format("  %-*s  %.*s", static_cast<int>(width), std::string(c.name).c_str(),
                        static_cast<int>(c.summary.size()), c.summary.data()));
      list.push_back({{"name", c.name}, {"topic", c.topic}, {"usage", Usage(c)}, {"summary", c.summary}});
    }
    reply.Line("Type \"help COMMAND\" for its arguments, \"help TOPIC\" for a topic's; a line may hold several commands split by ';' (a part that starts with no command goes on the text before it).");
    reply.Line("A line that starts with no command is an utterance (\"a red cube is left of a ball\"); see \"help parse\".");
    reply.data()["commands"] = std::move(list);
    return Status::Ok();
  }
  std::string topic;
  for (const std::string& w : args.positional()) topic += (topic.empty() ? "" : " ") + w;
  std::vector<std::string> names, group;
  for (const Command& c : Commands()) {
    names.emplace_back(c.name);
    if (names.back() != c.topic && std::find(names.begin(), names.end(), c.topic) == names.end())
      names.emplace_back(c.topic);
    if (c.name.starts_with(topic + " ") || c.topic == topic) group.emplace_back(c.name);
  }
  for (const Command& c : Commands()) {
    if (c.name != topic) continue;
    reply.Line("usage: " + Usage(c));
    reply.Line("  " + std::string(c.summary));
    nlohmann::json flags = nlohmann::json::array();
    for (const FlagSpec& f : c.flags) {
      std::string left(f.name);
      if (!f.alias.empty()) left = std::string(f.alias) + ", " + left;
      if (!f.value.empty()) left.append(" ").append(f.value);
      reply.Line(Format("  %-22s %.*s", left.c_str(), static_cast<int>(f.help.size()), f.help.data()));
      flags.push_back({{"name", f.name}, {"value", f.value}, {"help", f.help}});
    }
    reply.data()["name"] = c.name;
    reply.data()["usage"] = Usage(c);
    reply.data()["summary"] = c.summary;
    reply.data()["flags"] = std::move(flags);
    return Status::Ok();
  }
  if (!group.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const Command& c : Commands()) {
      if (!c.name.starts_with(topic + " ") && c.topic != topic) continue;
      reply.Line("  " + Usage(c));
      reply.Line("      " + std::string(c.summary));
      list.push_back({{"name", c.name}, {"usage", Usage(c)}, {"summary", c.summary}});
    }
    reply.data()["commands"] = std::move(list);
    return Status::Ok();
  }
  return args.Error("no command \"" + topic + "\"" + DidYouMean(topic, names));
}

Status Set(Session& session, const Args& args, Reply& reply) {
  const std::vector<std::string>& p = args.positional();
  const char* frame = session.camera_frame() ? "camera" : "world";
  if (p.empty()) {
    reply.Line("seed " + std::to_string(session.seed()));
    reply.Line(std::string("frame ") + frame);
    reply.data()["seed"] = session.seed();
    reply.data()["frame"] = frame;
    return Status::Ok();
  }
  const std::vector<std::string> settings = {"seed", "frame"};
  if (p[0] != "seed" && p[0] != "frame")
    return args.Error("unknown setting \"" + p[0] + "\"" + DidYouMean(p[0], settings));
  if (p.size() != 2) return args.Error(p[0] == "seed" ? "usage: set seed N" : "usage: set frame world|camera");
  if (p[0] == "frame") {
    if (p[1] != "world" && p[1] != "camera")
      return args.Error("frame is \"world\" (left = -x) or \"camera\" (as seen from the loaded view), got \"" +
                        p[1] + "\"");
    session.set_camera_frame(p[1] == "camera");
    reply.Line("frame " + p[1]);
    reply.data()["frame"] = p[1];
    return Status::Ok();
  }
  std::optional<long long> seed = ParseInt(p[1]);
  if (!seed || *seed < 0) return args.Error("seed expects a non-negative integer, got \"" + p[1] + "\"");
  session.set_seed(static_cast<uint64_t>(*seed));
  reply.Line("seed " + std::to_string(session.seed()));
  reply.data()["seed"] = session.seed();
  return Status::Ok();
}

Status Source(Session& session, const Args& args, Reply& reply) {
  constexpr int kMaxDepth = 16;
  const std::string& path = args.positional()[0];
  if (session.source_depth() >= kMaxDepth)
    return args.Error("scripts nest deeper than " + std::to_string(kMaxDepth) + " (does " + path +
                      " source itself?)");
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  Status s = session.RunScript(text, path);
  // The failing command has reported itself; say where the script stopped.
  if (!s.ok()) return Status(s.code(), "source: " + path + " stopped at " + s.message());
  return Status::Ok();
}

Status Quit(Session& session, const Args& args, Reply& reply) {
  session.request_quit();
  return Status::Ok();
}

}  // namespace

StatusOr<uint64_t> SeedFlag(const Session& session, const Args& args) {
  ELS_ASSIGN_OR_RETURN(seed, args.Int("--seed", static_cast<long long>(session.seed()), 0,
                                      std::numeric_limits<long long>::max()));
  return static_cast<uint64_t>(seed);
}

StatusOr<Space> SpaceFlag(const Args& args) {
  const StatusOr<std::string> space = args.Text("--space", "3d");  // not moved out: GCC 12 warns on a moved short string
  if (!space.ok()) return space.status();
  if (*space == "2d") return Space::k2d;
  if (*space == "3d") return Space::k3d;
  return args.Error("--space takes 3d or 2d, got \"" + *space + "\"");
}

StatusOr<const FeatureMap*> LoadedMap(Session& session) {
  if (session.map().views() == 0) return FailedPrecondition("the map is empty; \"load rgbd RGB DEPTH CAMERA\" fills it");
  return &session.map();
}

StatusOr<const FeatureMap*> ImaginedMap(Session& session) {
  if (session.imagined().appearance.empty())
    return FailedPrecondition("nothing imagined with appearance yet: \"imagine\" a description (G_A needs "
                              "what_generator.json)");
  return &session.imagined_map();
}

EvalHooks Hooks(Session& session) {
  return {[&session](std::string_view label, int done, int total) { session.Progress(label, done, total); },
          [] { return Session::interrupted(); },
          {}};
}

nlohmann::json BoxJson(const Box& b) {
  return {{"center", {b.center.x(), b.center.y(), b.center.z()}},
          {"size", {2 * b.half_extents.x(), 2 * b.half_extents.y(), 2 * b.half_extents.z()}},
          {"yaw", b.yaw_rad}};
}

std::string Count(size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string JoinedPositional(const Args& args) {
  std::string text;
  for (const std::string& w : args.positional()) text += (text.empty() ? "" : " ") + w;
  return text;
}

void AddSessionCommands(std::vector<Command>& t) {
  t.push_back({"help", "[COMMAND]", 0, 2, {}, "list the commands, or show how to use one", Help});
  t.push_back({"set", "[seed N | frame world|camera]", 0, 2, {},
               "show the settings, or set one (seed: of every random step; frame: how spatial words are read)", Set});
  t.push_back({"source", "FILE", 1, 1, {}, "run the commands of a script file in this session", Source});
  t.push_back({"quit", "", 0, 0, {}, "leave the shell (also: exit, Ctrl-D)", Quit});
  t.push_back({"exit", "", 0, 0, {}, "leave the shell", Quit});
}

}  // namespace els
