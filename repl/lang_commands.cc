// parse, and utterances typed without a command.
#include <cctype>

#include "lang/conllu.h"
#include "lang/file.h"
#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/tree_text.h"
#include "repl/command.h"
#include "world/affordance.h"
#include "world/imagination.h"

namespace els {
namespace {

StatusOr<DependencyTree> ReadTree(std::string_view text) {
  if (LooksLikeConllu(text)) return TreeFromConllu(text);
  if (LooksLikeTreeText(text)) return TreeFromText(text);
  return ParseUtterance(text);
}

void Lines(const std::string& text, Reply& reply) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    reply.Line(text.substr(start, end - start));
    start = end + 1;
  }
}

nlohmann::json Json(const Attributes& a) {
  nlohmann::json j = nlohmann::json::object();
  if (!a.shape.empty()) j["shape"] = a.shape;
  if (!a.color.empty()) j["color"] = a.color;
  if (!a.size.empty()) j["size"] = a.size;
  if (!a.material.empty()) j["material"] = a.material;
  return j;
}

// The tree as text lines and JSON: canonical form, objects, relations.
void Show(const DependencyTree& t, Reply& reply) {
  const std::string text = TreeToText(t);
  Lines(text, reply);
  std::string objects = std::to_string(t.objects.size()) + (t.objects.size() == 1 ? " object:" : " objects:");
  nlohmann::json jobjects = nlohmann::json::array();
  for (size_t o = 0; o < t.objects.size(); ++o) {
    const ObjectEntry& e = t.objects[o];
    objects += (o ? ", " : " ") + std::to_string(o + 1) + " " + e.attributes.Describe();
    if (e.mentions.size() > 1) objects += " (" + std::to_string(e.mentions.size()) + " mentions)";
    nlohmann::json mentions = nlohmann::json::array();
    for (int m : e.mentions) mentions.push_back(m + 1);
    jobjects.push_back({{"id", o + 1}, {"attributes", Json(e.attributes)}, {"mentions", mentions}});
  }
  reply.Line(objects);
  std::string relations = std::to_string(t.relations.size()) + (t.relations.size() == 1 ? " relation:" : " relations:");
  nlohmann::json jrelations = nlohmann::json::array();
  static const char* kRoles[] = {"modifier", "predicate", "goal"};
  for (size_t r = 0; r < t.relations.size(); ++r) {
    const Relation& rel = t.relations[r];
    const int a = t.mentions[rel.subject].object + 1, b = t.mentions[rel.object].object + 1;
    relations += (r ? ", " : " ") + std::to_string(a) + " " + rel.name + " " + std::to_string(b);
    jrelations.push_back({{"name", rel.name}, {"subject", a}, {"object", b}, {"role", kRoles[static_cast<int>(rel.role)]}});
  }
  if (!t.relations.empty()) reply.Line(relations);
  nlohmann::json nodes = nlohmann::json::array();
  for (size_t w = 0; w < t.words.size(); ++w) {
    const Word& word = t.words[w];
    nodes.push_back({{"id", w + 1}, {"word", word.form}, {"role", word.deprel}, {"head", word.head + 1}, {"upos", word.upos}});
  }
  nlohmann::json mentions = nlohmann::json::array();
  for (const Mention& m : t.mentions)
    mentions.push_back({{"object", m.object + 1}, {"definite", m.definite}, {"head", m.noun + 1}});
  nlohmann::json& d = reply.data();
  d["kind"] = Name(t.kind);
  d["tree"] = text;
  d["objects"] = std::move(jobjects);
  d["relations"] = std::move(jrelations);
  d["mentions"] = std::move(mentions);
  d["nodes"] = std::move(nodes);
  if (t.kind == UtteranceKind::kInstruction) {
    d["verb"] = t.verb;
    d["target"] = t.mentions[t.target].object + 1;
    d["goal"] = t.relations[t.goal].name;
  }
}

Status Parse(Session& session, const Args& args, Reply& reply) {
  std::string text = JoinedPositional(args);
  ELS_ASSIGN_OR_RETURN(file, args.Text("--file", ""));
  if (!file.empty()) {
    if (!text.empty()) return args.Error("takes either text or --file, not both");
    ELS_ASSIGN_OR_RETURN(contents, ReadFile(file));
    text = contents;
  }
  if (text.empty()) return args.Error("needs an utterance, a tree, or --file FILE");
  StatusOr<DependencyTree> tree = ReadTree(text);
  if (!tree.ok()) return Status(tree.status().code(), "parse: " + tree.status().message());
  if (args.Has("--conllu")) {
    // The text shows CoNLL-U only; the JSON keeps the whole tree as well.
    const std::string conllu = TreeToConllu(*tree, text);
    Reply tree_reply;
    Show(*tree, tree_reply);
    Lines(conllu, reply);
    reply.data() = tree_reply.data();
    reply.data()["conllu"] = conllu;
  } else {
    Show(*tree, reply);
  }
  if (args.Has("--attachments")) {
    const std::vector<DependencyTree> readings = AlternativeReadings(*tree);
    reply.Line(std::to_string(readings.size()) + (readings.size() == 1 ? " reading" : " readings") +
               " of the relations' attachments:");
    nlohmann::json list = nlohmann::json::array();
    for (size_t i = 0; i < readings.size(); ++i) {
      const std::string t = TreeToText(readings[i]);
      std::string one_line;
      for (char c : t) {
        if (c == '\n') continue;
        if (!(c == ' ' && !one_line.empty() && one_line.back() == ' ')) one_line += c;
      }
      reply.Line(std::to_string(i + 1) + ". " + one_line);
      list.push_back(t);
    }
    reply.data()["readings"] = std::move(list);
  }
  return Status::Ok();
}

// Imagines a description into the session's scene; prints it.
Status ImagineTree(Session& session, const DependencyTree& tree, uint64_t seed, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  ImagineOptions options;
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(imagined, Imagine(tree, *where, options));
  session.set_scene(imagined.scene);
  reply.Line(Format("imagined %zu object%s (%d offset%s drawn from G_S)", imagined.scene.size(),
                    imagined.scene.size() == 1 ? "" : "s", imagined.samples, imagined.samples == 1 ? "" : "s"));
  if (imagined.crowded > 0)
    reply.Line(Format("%d object%s still overlap%s another after %d tries", imagined.crowded,
                      imagined.crowded == 1 ? "" : "s", imagined.crowded == 1 ? "s" : "", options.max_tries));
  ShowScene(session.scene(), reply, "scene");
  reply.data()["samples"] = imagined.samples;
  reply.data()["crowded"] = imagined.crowded;
  return Status::Ok();
}

Status ImagineCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  StatusOr<DependencyTree> tree = ReadTree(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), "imagine: " + tree.status().message());
  return ImagineTree(session, *tree, seed, reply);
}

std::string RelationText(const DependencyTree& t, int r) {
  const Relation& rel = t.relations[r];
  return t.objects[t.mentions[rel.subject].object].attributes.Describe() + " " + std::string(RelationPhrase(rel.name)) +
         " " + t.objects[t.mentions[rel.object].object].attributes.Describe();
}

// The affordability of each `label<TAB>description` line of FILE.
Status AffordEval(Session& session, const std::string& path, const AffordOptions& options, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  int right = 0, total = 0, line_number = 0;
  size_t start = 0;
  nlohmann::json wrong = nlohmann::json::array();
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (line.empty()) continue;
    const size_t tab = line.find('\t');
    const std::string label = line.substr(0, tab);
    if (tab == std::string::npos || (label != "affordable" && label != "impossible"))
      return Corrupt(path + ":" + std::to_string(line_number) + ": expected affordable|impossible TAB description");
    StatusOr<DependencyTree> tree = ParseUtterance(line.substr(tab + 1));
    if (!tree.ok()) return Status(tree.status().code(), path + ":" + std::to_string(line_number) + ": " + tree.status().message());
    if (Session::interrupted()) return Interrupted();
    ELS_ASSIGN_OR_RETURN(judged, Afford(*tree, *where, options));
    ++total;
    if (judged.affordable == (label == "affordable")) {
      ++right;
    } else {
      reply.Line(Format("%s:%d: judged %s, labelled %s", path.c_str(), line_number,
                        judged.affordable ? "affordable" : "impossible", label.c_str()));
      wrong.push_back(line_number);
    }
  }
  reply.Line(Format("3D affordability: %d of %d right (%.1f%%) on %s", right, total, total ? 100.0 * right / total : 0.0,
                    path.c_str()));
  reply.data()["right"] = right;
  reply.data()["total"] = total;
  reply.data()["wrong_lines"] = std::move(wrong);
  return Status::Ok();
}

// Judges a description; the (best) canvas becomes the scene.
Status JudgeTree(Session& session, const DependencyTree& tree, const AffordOptions& options, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(where, session.where_model());
  ELS_ASSIGN_OR_RETURN(judged, Afford(tree, *where, options));
  reply.data()["affordable"] = judged.affordable;
  reply.data()["tries"] = judged.tries;
  if (judged.affordable) {
    reply.Line(Format("affordable: canvas %d of at most %d satisfies all %zu relations", judged.tries, options.max_tries,
                      tree.relations.size()));
  } else {
    reply.Line(Format("impossible: no canvas of %d satisfies all %zu relations (the best satisfies %d)", judged.tries,
                      tree.relations.size(), judged.best_satisfied));
    nlohmann::json conflict = nlohmann::json::array();
    reply.Line("these relations conflict:");
    for (int r : judged.conflict) {
      const std::string words = RelationText(tree, r);
      reply.Line("  " + words);
      conflict.push_back(words);
    }
    reply.data()["conflict"] = std::move(conflict);
  }
  session.set_scene(judged.best);
  reply.Line(judged.affordable ? "the canvas (now the scene):" : "the best canvas (now the scene):");
  ShowScene(session.scene(), reply, "scene");
  return Status::Ok();
}

Status AffordCommand(Session& session, const Args& args, Reply& reply) {
  AffordOptions options;
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  options.seed = seed;
  ELS_ASSIGN_OR_RETURN(tries, args.Int("--tries", options.max_tries, 1, 100000));
  options.max_tries = static_cast<int>(tries);
  ELS_ASSIGN_OR_RETURN(eval, args.Text("--eval", ""));
  const std::string text = JoinedPositional(args);
  if (!eval.empty()) {
    if (!text.empty()) return args.Error("takes either a description or --eval FILE, not both");
    return AffordEval(session, eval, options, reply);
  }
  if (text.empty()) return args.Error("needs a description, or --eval FILE");
  StatusOr<DependencyTree> tree = ReadTree(text);
  if (!tree.ok()) return Status(tree.status().code(), "afford: " + tree.status().message());
  return JudgeTree(session, *tree, options, reply);
}

Status Utterance(Session& session, const Args& args, Reply& reply) {
  const std::string& text = args.positional()[0];
  StatusOr<DependencyTree> tree = ReadTree(text);
  if (!tree.ok()) return Status(tree.status().code(), "utterance: " + tree.status().message());
  if (tree->kind == UtteranceKind::kDescription) {  // imagined and judged
    AffordOptions options;
    options.seed = session.seed();
    return JudgeTree(session, *tree, options, reply);
  }
  Show(*tree, reply);
  const char* missing = tree->kind == UtteranceKind::kReferringExpression
                            ? "grounding referring expressions is not built yet; this is the tree it will use"
                            : "following instructions with the arm is not built yet; this is the tree it will use";
  reply.Line(missing);
  reply.data()["not_built"] = missing;
  return Status::Ok();
}

}  // namespace

bool IsUtteranceStart(std::string_view first_word) {
  if (first_word.starts_with("(")) return true;
  std::string lower(first_word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return LookUp(lower).has_value();
}

const Command& UtteranceCommand() {
  static const Command row{"utterance", "TEXT", 1, 1, {}, "an utterance typed without a command", Utterance};
  return row;
}

bool IsUtterance(std::string_view text) { return ReadTree(text).ok(); }

bool IsIncompleteUtterance(std::string_view text) {
  return ReadTree(text).status().code() == StatusCode::kIncomplete;
}

void AddLangCommands(std::vector<Command>& t) {
  t.push_back({"afford", "[TEXT]", 0, 1000,
               {{"--tries", "", "N", "canvases to draw before judging impossible (default 200)"},
                {"--eval", "", "FILE", "judge each \"label<TAB>description\" line of FILE; print the accuracy"},
                {"--seed", "", "S", "random seed (default: the session's)"}},
               "judge whether a description can hold (3D, D_S checks); name the relations that conflict",
               AffordCommand});
  t.push_back({"imagine", "TEXT", 1, 1000, {{"--seed", "", "S", "random seed (default: the session's)"}},
               "draw a description's objects into a 3D canvas (G_S offsets, CGAL IoU); it becomes the scene",
               ImagineCommand});
  t.push_back({"parse", "[TEXT]", 0, 1000,
               {{"--conllu", "", "", "print CoNLL-U (Universal Dependencies) instead of the tree"},
                {"--attachments", "", "", "also list every reading of where the relations attach"},
                {"--file", "", "FILE", "read the utterance, tree or CoNLL-U from FILE"}},
               "show the dependency tree of an utterance (or of a written tree or CoNLL-U)", Parse});
}

}  // namespace els
