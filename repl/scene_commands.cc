// scene generate | show | clear | save | load | import-clevr | check | settle
#include <cmath>
#include <numbers>

#include "lang/lexicon.h"
#include "repl/command.h"
#include "world/clevr.h"
#include "world/generator.h"
#include "world/intersection.h"
#include "world/physics.h"
#include "world/relations.h"
#include "world/scene_json.h"

namespace els {
namespace {

double Degrees(double rad) { return rad * 180 / std::numbers::pi; }

// Yaw for display, in (-180, 180].
double YawDegrees(double rad) {
  const double d = std::remainder(Degrees(rad), 360.0);
  return d == -180 ? 180 : d;
}

nlohmann::json SceneData(const Scene& scene) {
  return nlohmann::json::parse(SceneToJson(scene))["objects"];
}

void Summarize(const Scene& scene, Reply& reply, const std::string& what) {
  reply.Line(what);
  reply.data()["objects"] = SceneData(scene);
}

Status Generate(Session& session, const Args& args, Reply& reply) {
  GeneratorOptions options;
  ELS_ASSIGN_OR_RETURN(n, args.Int("--objects", 6, 1, kMaxObjects));
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  options.num_objects = static_cast<int>(n);
  options.interrupted = [] { return Session::interrupted(); };
  ELS_ASSIGN_OR_RETURN(scene, GenerateScene(options, seed));
  session.ReplaceScene(scene, "scene generate");
  reply.data()["seed"] = seed;
  Summarize(session.scene(), reply, Format("generated %s (seed %llu)", Count(scene.size(), "object").c_str(),
                                                 static_cast<unsigned long long>(seed)));
  return Status::Ok();
}

Status Show(Session& session, const Args& args, Reply& reply) {
  ShowScene(session.scene(), reply);
  return Status::Ok();
}

Status Clear(Session& session, const Args& args, Reply& reply) {
  session.ReplaceScene(Scene(), "scene clear");
  Summarize(session.scene(), reply, "the scene is empty");
  return Status::Ok();
}

Status Undo(Session& session, const Args& args, Reply& reply) {
  const std::optional<std::string> back = session.UndoScene();
  if (!back) return FailedPrecondition("no command has replaced the scene yet");
  Summarize(session.scene(), reply, *back + ", " + Count(session.scene().size(), "object"));
  return Status::Ok();
}

Status Save(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  ELS_RETURN_IF_ERROR(SaveScene(session.scene(), path));
  reply.Line("saved " + Count(session.scene().size(), "object") + " to " + path);
  reply.data()["path"] = path;
  reply.data()["count"] = session.scene().size();
  return Status::Ok();
}

Status Load(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(scene, LoadScene(path));
  session.ReplaceScene(std::move(scene), "scene load");
  reply.data()["path"] = path;
  Summarize(session.scene(), reply, "loaded " + Count(session.scene().size(), "object") + " from " + path);
  return Status::Ok();
}

Status ImportClevr(Session& session, const Args& args, Reply& reply) {
  const std::string& path = args.positional()[0];
  ELS_ASSIGN_OR_RETURN(index, args.Int("--index", 0, 0, std::numeric_limits<int>::max()));
  ELS_ASSIGN_OR_RETURN(scene, ImportClevrScene(path, static_cast<int>(index)));
  session.ReplaceScene(std::move(scene), "scene import-clevr");
  reply.data()["path"] = path;
  reply.data()["index"] = index;
  Summarize(session.scene(), reply,
            Format("imported %s from %s, scene %lld", Count(session.scene().size(), "object").c_str(), path.c_str(), index));
  return Status::Ok();
}

Status Check(Session& session, const Args& args, Reply& reply) {
  const Scene& scene = session.scene();
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t i = 0; i < scene.size(); ++i) {
    for (size_t j = i + 1; j < scene.size(); ++j) {
      if (Session::interrupted()) return Interrupted();
      const double depth = PenetrationDepth(scene.object(i).box, scene.object(j).box);
      if (depth <= 0) continue;
      const double volume = IntersectionVolume(scene.object(i).box, scene.object(j).box);
      reply.Line(Format("objects %zu and %zu interpenetrate: %.4f m^3 shared, %.3f m deep", i + 1, j + 1,
                        volume, depth));
      pairs.push_back({{"a", i + 1}, {"b", j + 1}, {"volume_m3", volume}, {"depth_m", depth}});
    }
  }
  if (pairs.empty()) reply.Line("no interpenetration among " + Count(scene.size(), "object"));
  reply.data()["interpenetrating"] = std::move(pairs);
  return Status::Ok();
}

Status Relations(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(margin, args.Number("--margin", kRelationMargin, 0, 10));
  const Scene& scene = session.scene();
  nlohmann::json all = nlohmann::json::array();
  for (size_t i = 0; i < scene.size(); ++i) {
    if (Session::interrupted()) return Interrupted();
    std::string line = Format("%3zu %-28s", i + 1, scene.object(i).Description().c_str());
    for (const std::string& name : RelationNames()) {
      std::string objects;
      for (size_t j = 0; j < scene.size(); ++j) {
        if (j == i || !Holds(name, scene.object(i), scene.object(j), margin)) continue;
        objects.append(" ").append(std::to_string(j + 1));
        all.push_back({{"subject", i + 1}, {"object", j + 1}, {"name", name}});
      }
      if (!objects.empty()) line.append("  ").append(name).append(objects);
    }
    reply.Line(line);
  }
  if (scene.empty()) reply.Line("the scene is empty");
  reply.data()["margin_m"] = margin;
  reply.data()["relations"] = std::move(all);
  return Status::Ok();
}

Status Settle(Session& session, const Args& args, Reply& reply) {
  SettleOptions options;
  ELS_ASSIGN_OR_RETURN(seconds, args.Number("--seconds", 2.0, 0.01, 60));
  options.seconds = seconds;
  options.interrupted = [] { return Session::interrupted(); };
  ELS_ASSIGN_OR_RETURN(result, els::Settle(session.scene(), options));
  Scene settled = session.scene();
  nlohmann::json objects = nlohmann::json::array();
  size_t moved = 0;
  for (size_t i = 0; i < result.objects.size(); ++i) {
    const SettledObject& s = result.objects[i];
    settled.SetBox(i, s.box);
    const bool did_move = s.displacement_m > 0.005 || s.tipped;
    if (did_move) {
      ++moved;
      reply.Line(Format("object %zu moved %.3f m%s", i + 1, s.displacement_m,
                        s.tipped ? Format(" and tipped over by %.0f degrees (its box stays upright)",
                                          Degrees(s.tilt_rad)).c_str() : ""));
    }
    objects.push_back({{"index", i + 1}, {"displacement_m", s.displacement_m},
                       {"tilt_deg", Degrees(s.tilt_rad)}, {"tipped", s.tipped}});
  }
  reply.Line(Format("%s after %.2f s of simulation; %zu of %zu objects moved more than 5 mm",
                    result.at_rest() ? "at rest" : "still moving", seconds, moved, settled.size()));
  session.ReplaceScene(std::move(settled), "scene settle");
  reply.data()["at_rest"] = result.at_rest();
  reply.data()["seconds"] = seconds;
  reply.data()["settled"] = std::move(objects);
  return Status::Ok();
}

}  // namespace

void ShowScene(const Scene& scene, Reply& reply, const char* key) {
  reply.data()[key] = SceneData(scene);
  if (scene.empty()) {
    reply.Line("the scene is empty; try \"scene generate\" or \"scene load FILE\"");
    return;
  }
  reply.Line(Count(scene.size(), "object") + " (metres, degrees; x right, y behind, z up)");
  reply.Line("  #  size   color   material shape       x       y       z     yaw   half-extents");
  for (size_t i = 0; i < scene.size(); ++i) {
    const Object& o = scene.object(i);
    const Box& b = o.box;
    reply.Line(Format("%3zu  %-6s %-7s %-8s %-8s %7.3f %7.3f %7.3f %7.1f   %.3f %.3f %.3f", i + 1,
                      Name(o.size).data(), Name(o.color).data(), Name(o.material).data(), Name(o.shape).data(),
                      b.center.x(), b.center.y(), b.center.z(), YawDegrees(b.yaw_rad), b.half_extents.x(),
                      b.half_extents.y(), b.half_extents.z()));
  }
}

void AddSceneCommands(std::vector<Command>& t) {
  t.push_back({"scene generate", "", 0, 0,
               {{"--objects", "", "N", "how many objects, 1 to 10 (default 6)"},
                {"--seed", "", "S", "random seed (default: the session's, see \"set seed\")"}},
               "make a random CLEVR-like scene (CLEVR's placement rules, CGAL-checked)", Generate});
  t.push_back({"scene show", "", 0, 0, {}, "list the objects: attributes, position, yaw, box", Show});
  t.push_back({"scene clear", "", 0, 0, {}, "remove every object", Clear});
  t.push_back({"scene undo", "", 0, 0, {},
               "bring back the scene the last command replaced (imagine, afford, generate, load, ...); again: redo", Undo});
  t.push_back({"scene save", "FILE", 1, 1, {}, "write the scene as els scene JSON", Save});
  t.push_back({"scene load", "FILE", 1, 1, {}, "read a scene written by \"scene save\"", Load});
  t.push_back({"scene import-clevr", "FILE", 1, 1,
               {{"--index", "", "I", "which scene of the file's \"scenes\" array (default 0)"}},
               "read a scene from an official CLEVR scenes JSON file", ImportClevr});
  t.push_back({"scene check", "", 0, 0, {}, "list pairs of objects that interpenetrate (exact, CGAL)", Check});
  t.push_back({"scene relations", "", 0, 0,
               {{"--margin", "", "M", "how far past the other a centre must be, metres (default 0.2)"}},
               "list which spatial relations hold between the objects (\"1 left 2\": 1 is left of 2)",
               Relations});
  t.push_back({"scene settle", "", 0, 0,
               {{"--seconds", "", "T", "simulated time, 0.01 to 60 (default 2)"}},
               "let the objects fall and come to rest under gravity (Bullet)", Settle});
}

}  // namespace els
