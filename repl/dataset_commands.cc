// dataset generate
#include <cmath>
#include <cstdlib>

#include "repl/command.h"
#include "lang/base/file.h"
#include "repl/eval/afford_sets.h"
#include "vision/dataset.h"
#include "world/generator.h"

namespace els {
namespace {

Status Generate(Session& session, const Args& args, Reply& reply) {
  const std::string& dir = args.positional()[0];
  DatasetOptions o;
  ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1200, 1, 1000000));
  o.scenes = static_cast<int>(scenes);
  o.train = static_cast<int>(std::lround(2.0 * o.scenes / 3));
  std::vector<std::string> elevations = args.Values("--elevations");
  if (!elevations.empty()) {
    o.elevation_list.clear();
    for (const std::string& text : elevations) {
      char* end = nullptr;
      const double e = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(e >= 0 && e < 90))
        return args.Error("--elevations expects degrees in [0, 90), got \"" + text + "\"");
      o.elevation_list.push_back(e);
    }
  }
  ELS_ASSIGN_OR_RETURN(views, args.Text("--views", Format("12x%zu", o.elevation_list.size())));
  StatusOr<std::pair<int, int>> grid = ParseSize(views, 360);
  if (!grid.ok() || grid->second > static_cast<int>(o.elevation_list.size()))
    return args.Error(Format("--views expects AZIMUTHSxELEVATIONS, from 1x1 to 360x%zu, got \"", o.elevation_list.size()) +
                      views + "\"");
  o.azimuths = grid->first;
  o.elevations = grid->second;
  ELS_ASSIGN_OR_RETURN(offset, args.Number("--azimuth-offset", 0, -360, 360));
  o.azimuth_offset_deg = offset;
  ELS_ASSIGN_OR_RETURN(size, SizeFlag(args, "128x128"));
  o.width = size.first;
  o.height = size.second;
  ELS_ASSIGN_OR_RETURN(bowls, args.Number("--bowls", 0, 0, 1));
  o.bowl_fraction = bowls;
  ELS_ASSIGN_OR_RETURN(style, args.Text("--style", "fixed"));
  if (style != "fixed" && style != "random") return args.Error("--style takes fixed or random, got \"" + style + "\"");
  o.random_style = style == "random";
  ELS_ASSIGN_OR_RETURN(descriptions, args.Int("--descriptions", 4, 0, 100));
  o.descriptions = static_cast<int>(descriptions);
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  o.seed = seed;
  ELS_ASSIGN_OR_RETURN(shard_text, args.Text("--shard", "0/1"));
  const size_t slash = shard_text.find('/');
  std::optional<long long> k, n;
  if (slash != std::string::npos) {
    k = ParseInt(std::string_view(shard_text).substr(0, slash));
    n = ParseInt(std::string_view(shard_text).substr(slash + 1));
  }
  if (!k || !n || *n < 1 || *n > 10000 || *k < 0 || *k >= *n)
    return args.Error("--shard expects K/N with 0 <= K < N, got \"" + shard_text + "\"");
  o.shard = static_cast<int>(*k);
  o.shards = static_cast<int>(*n);
  o.resume = args.Has("--resume");
  o.progress = [&](int done, int total) { session.Progress("scenes", done, total); };
  o.interrupted = [] { return Session::interrupted(); };
  ELS_ASSIGN_OR_RETURN(summary, GenerateDataset(dir, o));
  reply.Line(Format("wrote %d scene%s to %s (%d views, %d descriptions)%s; scenes 0-%d are train/, %d-%d test/",
                    summary.scenes, summary.scenes == 1 ? "" : "s", dir.c_str(), summary.views, summary.descriptions,
                    summary.kept ? Format(", kept %d complete", summary.kept).c_str() : "", o.train - 1, o.train,
                    o.scenes - 1));
  reply.data()["dir"] = dir;
  reply.data()["scenes"] = summary.scenes;
  reply.data()["views"] = summary.views;
  reply.data()["descriptions"] = summary.descriptions;
  reply.data()["kept"] = summary.kept;
  reply.data()["train"] = o.train;
  reply.data()["test"] = o.scenes - o.train;
  return Status::Ok();
}

Status AffordSet(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  AffordSetOptions o;
  ELS_ASSIGN_OR_RETURN(count, args.Int("--count", 60, 2, 100000));
  o.count = static_cast<int>(count);
  ELS_ASSIGN_OR_RETURN(objects, args.Text("--objects", "5-8"));
  const size_t dash = objects.find('-');
  const std::optional<long long> lo = ParseInt(std::string_view(objects).substr(0, dash));
  const std::optional<long long> hi =
      dash == std::string::npos ? lo : ParseInt(std::string_view(objects).substr(dash + 1));
  if (!lo || !hi || *lo < 3 || *hi > kMaxObjects || *lo > *hi)
    return args.Error(Format("--objects expects MIN-MAX from 3 to %d, got \"%s\"", kMaxObjects, objects.c_str()));
  o.min_objects = static_cast<int>(*lo);
  o.max_objects = static_cast<int>(*hi);
  ELS_ASSIGN_OR_RETURN(per_object, args.Int("--per-object", 2, 1, 9));
  o.per_object = static_cast<int>(per_object);
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  o.seed = seed;
  ELS_ASSIGN_OR_RETURN(lines, MakeAffordSet(o));
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  ELS_RETURN_IF_ERROR(WriteFile(path, text));
  reply.Line(Format("wrote %zu labelled descriptions of %d to %d objects to %s (half affordable)", lines.size(),
                    o.min_objects, o.max_objects, path.c_str()));
  reply.data()["path"] = path;
  reply.data()["count"] = lines.size();
  return Status::Ok();
}

}  // namespace

void AddDatasetCommands(std::vector<Command>& t) {
  t.push_back({"dataset generate", "DIR", 1, 1,
               {{"--scenes", "", "N", "how many scenes; the first two thirds train (default 1200)"},
                {"--views", "", "AxE", "azimuths (evenly) x the first E elevations (default 12x4)"},
                {"--bowls", "", "P", "the share of objects that are bowls, 0 to 1 (default 0: CLEVR's shapes)"},
                {"--style", "", "fixed|random", "random: each view with its own lights, colour grade and cube bevel (default fixed)"},
                {"--elevations", "", "DEG ...", "the elevations (default 12 20 40 60; e.g. 30 50 for novel views)"},
                {"--azimuth-offset", "", "DEG", "added to every azimuth (default 0; e.g. 15 for novel views)"},
                {"--size", "", "WxH", "image size (default 128x128)"},
                {"--descriptions", "", "D", "two-object descriptions per scene (default 4)"},
                {"--seed", "", "S", "random seed (default: the session's)"},
                {"--shard", "", "K/N", "make only scenes s with s % N == K (default 0/1)"},
                {"--resume", "", "", "DIR holds this dataset (same options): keep its complete scenes, write the rest"}},
               "write rendered scenes and true descriptions to train and test on", Generate});
  t.push_back({"dataset afford", "FILE", 1, 1,
               {{"--count", "", "N", "how many descriptions, half affordable (default 60)"},
                {"--objects", "", "MIN-MAX", "objects per description, 3 to 10 (default 5-8)"},
                {"--per-object", "", "K", "relations each object states to objects named before it (default 2)"},
                {"--seed", "", "S", "random seed (default: the session's)"}},
               "write labelled descriptions of generated scenes for \"eval afford\": true relations, or a cycle",
               AffordSet});
}

}  // namespace els
