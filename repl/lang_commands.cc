// parse, and utterances typed without a command.
#include <cctype>
#include <cstdio>

#include "lang/conllu.h"
#include "lang/base/file.h"
#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/tree_text.h"
#include "lang/steps.h"
#include "repl/command.h"
#include "vision/flat_space.h"
#include "vision/what_generator.h"
#include "world/affordance.h"
#include "world/imagination.h"
#include "world/relations.h"

namespace els {

StatusOr<DependencyTree> ReadTree(std::string_view text) {
  if (LooksLikeConllu(text)) return TreeFromConllu(text);
  if (LooksLikeTreeText(text)) return TreeFromText(text);
  return ParseUtterance(text);
}

StatusOr<std::vector<DependencyTree>> ReadSteps(std::string_view text) {
  const std::vector<std::string> steps =
      LooksLikeConllu(text) || LooksLikeTreeText(text) ? std::vector<std::string>{std::string(text)} : SplitSteps(text);
  std::vector<DependencyTree> trees;
  for (size_t k = 0; k < steps.size(); ++k) {
    StatusOr<DependencyTree> tree = ReadTree(steps[k]);
    if (!tree.ok() && steps.size() > 1) {
      // The step's columns are the utterance's: point into all of it.
      std::string message = tree.status().message();
      int column = 0, taken = 0;
      if (std::sscanf(message.c_str(), "column %d: %n", &column, &taken) == 1 && taken > 0)
        message = PointAt(text, column, message.substr(taken, message.find('\n') - taken));
      return Status(tree.status().code(), Format("step %zu of %zu: ", k + 1, steps.size()) + message);
    }
    if (!tree.ok()) return tree.status();
    trees.push_back(*std::move(tree));
  }
  return trees;
}

nlohmann::json ProgramJson(const std::vector<ProgramStep>& program) {
  nlohmann::json steps = nlohmann::json::array();
  for (const ProgramStep& s : program) steps.push_back({{"function", s.function}, {"inputs", s.inputs}});
  return steps;
}

namespace {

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

// The tree as text lines and JSON: canonical form, objects, relations; an
// "it" from before the utterance is what the session last grounded.
void Show(const DependencyTree& t, const Session& session, Reply& reply) {
  const std::string text = TreeToText(t);
  Lines(text, reply);
  std::string objects = std::to_string(t.objects.size()) + (t.objects.size() == 1 ? " object:" : " objects:");
  nlohmann::json jobjects = nlohmann::json::array();
  for (size_t o = 0; o < t.objects.size(); ++o) {
    const ObjectEntry& e = t.objects[o];
    const Mention& first = t.mentions[e.mentions[0]];
    objects += (o ? ", " : " ") + std::to_string(o + 1) + " ";
    nlohmann::json jobject = {{"id", o + 1}, {"attributes", Json(e.attributes)}};
    if (first.outside) {
      const std::string& before = session.discourse().phrase;
      objects += "\"" + t.words[first.noun].form + "\" = " + (before.empty() ? "nothing yet" : "\"" + before + "\"");
      jobject["refers_to"] = before.empty() ? nlohmann::json(nullptr) : nlohmann::json(before);
    } else {
      objects += first.plural && first.ordinal == 0 ? "set of " + e.attributes.Describe() : e.attributes.Describe();
      if (first.ordinal > 0)
        objects += Format(" (the %s from the %s)", std::string(OrdinalWord(first.ordinal)).c_str(),
                          first.from.empty() ? "left" : first.from.c_str());
      if (first.count > 0) objects += Format(" (%d)", first.count);
    }
    if (e.mentions.size() > 1) objects += " (" + std::to_string(e.mentions.size()) + " mentions)";
    nlohmann::json mentions = nlohmann::json::array();
    for (int m : e.mentions) mentions.push_back(m + 1);
    jobject["mentions"] = std::move(mentions);
    jobjects.push_back(std::move(jobject));
  }
  reply.Line(objects);
  std::string relations = std::to_string(t.relations.size()) + (t.relations.size() == 1 ? " relation:" : " relations:");
  nlohmann::json jrelations = nlohmann::json::array();
  static const char* kRoles[] = {"modifier", "predicate", "goal"};
  for (size_t r = 0; r < t.relations.size(); ++r) {
    const Relation& rel = t.relations[r];
    const int a = t.mentions[rel.subject].object + 1, b = t.mentions[rel.object].object + 1;
    relations += (r ? rel.alternative ? " or " : ", " : " ") + std::to_string(a) + " " + rel.name + " " + std::to_string(b);
    jrelations.push_back({{"name", rel.name}, {"subject", a}, {"object", b}, {"role", kRoles[static_cast<int>(rel.role)]},
                          {"alternative", rel.alternative}});
  }
  if (!t.relations.empty()) reply.Line(relations);
  nlohmann::json nodes = nlohmann::json::array();
  for (size_t w = 0; w < t.words.size(); ++w) {
    const Word& word = t.words[w];
    nodes.push_back({{"id", w + 1}, {"word", word.form}, {"role", word.deprel}, {"head", word.head + 1}, {"upos", word.upos}});
  }
  nlohmann::json mentions = nlohmann::json::array();
  for (const Mention& m : t.mentions) {
    nlohmann::json j = {{"object", m.object + 1}, {"definite", m.definite}, {"head", m.noun + 1}, {"plural", m.plural}};
    if (m.count > 0) j["count"] = m.count;
    if (m.ordinal > 0) j["ordinal"] = {{"rank", m.ordinal}, {"from", m.from.empty() ? "left" : m.from}};
    if (m.other) j["other"] = true;
    if (m.pronoun) j["pronoun"] = m.outside ? "before the utterance" : "in the utterance";
    mentions.push_back(std::move(j));
  }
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
    if (t.goal >= 0) d["goal"] = t.relations[t.goal].name;
  }
}

// A question: its kind and program, then each part's tree.
Status ShowQuestion(const Question& q, Session& session, Reply& reply) {
  std::string kind(Name(q.kind));
  if (!q.attribute.empty()) kind += " " + q.attribute;
  if (!q.value.empty()) kind += " " + q.value;
  if (!q.comparison.empty()) kind += " " + q.comparison;
  reply.Line("question: " + kind);
  const std::vector<ProgramStep> program = QuestionProgram(q);
  reply.Line("program: " + ProgramText(program));
  nlohmann::json parts = nlohmann::json::array();
  for (size_t i = 0; i < q.parts.size(); ++i) {
    Reply part;
    Show(q.parts[i], session, part);
    for (const std::string& line : part.lines()) reply.Line((q.parts.size() > 1 ? Format("part %zu: ", i + 1) : "") + line);
    parts.push_back(part.data());
  }
  reply.data()["kind"] = "question";
  reply.data()["question"] = Name(q.kind);
  if (!q.attribute.empty()) reply.data()["attribute"] = q.attribute;
  if (!q.value.empty()) reply.data()["value"] = q.value;
  if (!q.comparison.empty()) reply.data()["comparison"] = q.comparison;
  reply.data()["program"] = ProgramJson(program);
  reply.data()["parts"] = std::move(parts);
  return Status::Ok();
}

Status Parse(Session& session, const Args& args, Reply& reply) {
  std::string text = JoinedPositional(args);
  ELS_ASSIGN_OR_RETURN(file, args.Text("--file", ""));
  if (!file.empty()) {
    if (!text.empty()) return args.Error("takes either text or --file, not both");
    ELS_ASSIGN_OR_RETURN(contents, ReadFile(file));
    if (contents.find_first_not_of(" \t\r\n") == std::string::npos)
      return args.Error(InFile(file, "is empty; it should hold an utterance, a tree or CoNLL-U"));
    text = contents;
  }
  if (text.empty()) return args.Error("needs an utterance, a tree, or --file FILE");
  if (LooksLikeQuestion(text) && !args.Has("--conllu") && !args.Has("--attachments")) {
    StatusOr<Question> question = ParseQuestion(text);
    if (question.ok()) return ShowQuestion(*question, session, reply);
    if (!ReadTree(text).ok()) return Status(question.status().code(), "parse: " + question.status().message());
  }
  StatusOr<DependencyTree> tree = ReadTree(text);
  if (!tree.ok()) return Status(tree.status().code(), "parse: " + tree.status().message());
  if (args.Has("--conllu")) {
    // The text shows CoNLL-U only; the JSON keeps the whole tree as well.
    const std::string conllu = TreeToConllu(*tree, text);
    Reply tree_reply;
    Show(*tree, session, tree_reply);
    Lines(conllu, reply);
    reply.data() = tree_reply.data();
    reply.data()["conllu"] = conllu;
  } else {
    Show(*tree, session, reply);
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

// A 2D baseline canvas: rectangles in the reference image, not a scene.
void ShowFlat(const Scene& canvas, Reply& reply) {
  reply.Line(Count(canvas.size(), "rectangle") +
             " in the reference image (metres of the image plane at the origin; x right, y up)");
  reply.Line("  #  size   color   material shape       x       y   half-width half-height");
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < canvas.size(); ++i) {
    const Object& o = canvas.object(i);
    const Box& b = o.box;
    reply.Line(Format("%3zu  %-6s %-7s %-8s %-8s %7.3f %7.3f   %.3f %.3f", i + 1, Name(o.size).data(),
                      Name(o.color).data(), Name(o.material).data(), Name(o.shape).data(), b.center.x(), b.center.y(),
                      b.half_extents.x(), b.half_extents.y()));
    list.push_back({{"description", o.Description()},
                    {"center", {b.center.x(), b.center.y()}},
                    {"half_extents", {b.half_extents.x(), b.half_extents.y()}}});
  }
  reply.data()["canvas_2d"] = std::move(list);
}

// Imagines a description into the session's scene (3D) or prints its flat
// canvas (2D); with several samples, each from the next seed, the first
// becomes the scene.
Status ImagineTree(Session& session, const DependencyTree& tree, uint64_t seed, int samples, Space space,
                   Reply& reply) {
  const bool flat = space == Space::k2d;
  ELS_ASSIGN_OR_RETURN(where, session.where_model(space));
  ELS_ASSIGN_OR_RETURN(sizes, session.size_model(space));
  int held = 0;
  nlohmann::json all = nlohmann::json::array();  // with several samples
  auto collect = [&](const char* key) {
    if (samples == 1) return;
    all.push_back(std::move(reply.data()[key]));
    reply.data().erase(key);
  };
  for (int k = 0; k < samples; ++k) {
    if (samples > 1) reply.Line(Format("sample %d of %d (seed %llu):", k + 1, samples,
                                       static_cast<unsigned long long>(seed + k)));
    if (flat) {
      ELS_ASSIGN_OR_RETURN(canvas, ImagineFlat(tree, *where, *sizes, seed + k));
      if (k == 0) reply.Line("imagined in 2D (the scene is unchanged):");
      ShowFlat(canvas, reply);
      collect("canvas_2d");
      continue;
    }
    ImagineOptions options;
    options.seed = seed + k;
    ELS_ASSIGN_OR_RETURN(imagined, Imagine(tree, *where, *sizes, options));
    std::string replaced;
    if (k == 0) {
      replaced = session.ReplaceScene(imagined.scene, "imagine");
      // Appearance, when G_A is at hand: each drawn object as it was drawn.
      Session::Imagined appearance;
      StatusOr<const WhatGenerator*> generator = session.what_generator();
      Rng rng(options.seed);
      for (size_t i = 0; generator.ok() && i < imagined.scene.size(); ++i) {
        const Object& o = imagined.scene.object(i);
        const Attributes drawn{std::string(Name(o.shape)), std::string(Name(o.color)), std::string(Name(o.size)),
                               std::string(Name(o.material))};
        StatusOr<Eigen::VectorXf> f = (*generator)->Sample(drawn, rng);
        if (!f.ok()) break;
        appearance.phrases.push_back(tree.objects[i].attributes);
        appearance.appearance.push_back(*f);
        appearance.boxes.push_back(o.box);
      }
      session.set_imagined(std::move(appearance));
    }
    reply.Line(Format("imagined %zu object%s (%d offset%s drawn from G_S)", imagined.scene.size(),
                      imagined.scene.size() == 1 ? "" : "s", imagined.samples, imagined.samples == 1 ? "" : "s"));
    if (!replaced.empty()) reply.Line(replaced);
    if (imagined.crowded > 0)
      reply.Line(Format("%d object%s still overlap%s another after %d tries", imagined.crowded,
                        imagined.crowded == 1 ? "" : "s", imagined.crowded == 1 ? "s" : "", options.max_tries));
    ShowScene(imagined.scene, reply, "scene");
    collect("scene");
    for (const Relation& r : tree.relations)
      held += Holds(r.name, imagined.scene.object(tree.mentions[r.subject].object),
                    imagined.scene.object(tree.mentions[r.object].object));
    if (samples == 1) {
      reply.data()["samples"] = imagined.samples;
      reply.data()["crowded"] = imagined.crowded;
    }
  }
  if (samples > 1) reply.data()[flat ? "canvases_2d" : "scenes"] = std::move(all);
  if (samples > 1 && !flat) {
    const size_t total = tree.relations.size() * static_cast<size_t>(samples);
    reply.Line(Format("%d samples: the rule says %d of %zu stated relations hold; the first is now the scene", samples,
                      held, total));
    reply.data()["relations_held"] = held;
    reply.data()["relations_stated"] = total;
  }
  return Status::Ok();
}

Status ImagineCommand(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(seed, SeedFlag(session, args));
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  ELS_ASSIGN_OR_RETURN(samples, args.Int("--samples", 1, 1, 100));
  StatusOr<DependencyTree> tree = ReadTree(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), "imagine: " + tree.status().message());
  return ImagineTree(session, *tree, seed, static_cast<int>(samples), space, reply);
}

std::string RelationText(const DependencyTree& t, int r) {
  const Relation& rel = t.relations[r];
  return t.objects[t.mentions[rel.subject].object].attributes.Describe() + " " + std::string(RelationPhrase(rel.name)) +
         " " + t.objects[t.mentions[rel.object].object].attributes.Describe();
}

// Judges a description; in 3D the (best) canvas becomes the scene.
Status JudgeTree(Session& session, const DependencyTree& tree, const AffordOptions& options, Space space,
                 Reply& reply) {
  const bool flat = space == Space::k2d;
  ELS_ASSIGN_OR_RETURN(canvas_space, CanvasSpaceOf(session, space, options));
  ELS_ASSIGN_OR_RETURN(judged, Afford(tree, canvas_space, options));
  reply.data()["affordable"] = judged.affordable;
  reply.data()["tries"] = judged.tries;
  const char* in = flat ? " in 2D" : "";
  if (judged.affordable) {
    reply.Line(Format("affordable%s: canvas %d of at most %d satisfies all %zu relations", in, judged.tries,
                      options.max_tries, tree.relations.size()));
  } else {
    reply.Line(Format("impossible%s: no canvas of %d satisfies all %zu relations (the best satisfies %d)", in,
                      judged.tries, tree.relations.size(), judged.best_satisfied));
    nlohmann::json conflict = nlohmann::json::array();
    reply.Line("these relations conflict:");
    for (int r : judged.conflict) {
      const std::string words = RelationText(tree, r);
      reply.Line("  " + words);
      conflict.push_back(words);
    }
    reply.data()["conflict"] = std::move(conflict);
  }
  if (flat) {
    reply.Line(judged.affordable ? "the canvas (the scene is unchanged):" : "the best canvas (the scene is unchanged):");
    ShowFlat(judged.best, reply);
    return Status::Ok();
  }
  const std::string replaced = session.ReplaceScene(judged.best, "afford");
  if (!replaced.empty()) reply.Line(replaced);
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
  ELS_ASSIGN_OR_RETURN(min_probability, args.Number("--min-probability", options.min_probability, 0.5, 0.99));
  options.min_probability = min_probability;
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  StatusOr<DependencyTree> tree = ReadTree(JoinedPositional(args));
  if (!tree.ok()) return Status(tree.status().code(), "afford: " + tree.status().message());
  return JudgeTree(session, *tree, options, space, reply);
}

Status Utterance(Session& session, const Args& args, Reply& reply) {
  const std::string& text = args.positional()[0];
  if (LooksLikeQuestion(text)) {
    StatusOr<Question> question = ParseQuestion(text);
    if (question.ok()) return AskUtterance(session, *question, reply);
    if (!ReadTree(text).ok()) return Status(question.status().code(), "ask: " + question.status().message());
  }
  if (SplitSteps(text).size() > 1) {
    StatusOr<std::vector<DependencyTree>> steps = ReadSteps(text);
    if (!steps.ok()) return Status(steps.status().code(), "utterance: " + steps.status().message());
    return FollowInstructions(session, *steps, DoOptions{}, reply);
  }
  StatusOr<DependencyTree> tree = ReadTree(text);
  if (!tree.ok()) return Status(tree.status().code(), "utterance: " + tree.status().message());
  if (tree->kind == UtteranceKind::kDescription) {  // imagined and judged
    AffordOptions options;
    options.seed = session.seed();
    return JudgeTree(session, *tree, options, Space::k3d, reply);
  }
  if (tree->kind == UtteranceKind::kReferringExpression) return GroundUtterance(session, *tree, reply);
  return FollowInstructions(session, std::span(&*tree, 1), DoOptions{}, reply);
}

}  // namespace

StatusOr<CanvasSpace> CanvasSpaceOf(Session& session, Space space, const AffordOptions& options) {
  ELS_ASSIGN_OR_RETURN(where, session.where_model(space));
  ELS_ASSIGN_OR_RETURN(sizes, session.size_model(space));
  return space == Space::k2d ? Space2d(*where, *sizes, options.min_probability) : Space3d(*where, *sizes, options.min_probability);
}

bool IsUtteranceStart(std::string_view first_word) {
  if (first_word.starts_with("(")) return true;
  std::string lower(first_word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.ends_with("'s")) lower.resize(lower.size() - 2);  // "what's", "there's"
  return LookUp(lower).has_value();
}

const Command& UtteranceCommand() {
  static const Command row{"utterance", "TEXT", 1, 1, {}, "an utterance typed without a command", Utterance};
  return row;
}

bool IsUtterance(std::string_view text) {
  return LooksLikeQuestion(text) ? ParseQuestion(text).ok() || ReadTree(text).ok() : ReadTree(text).ok();
}

bool IsIncompleteUtterance(std::string_view text) {
  if (LooksLikeQuestion(text) && ParseQuestion(text).status().code() == StatusCode::kIncomplete) return true;
  return ReadTree(text).status().code() == StatusCode::kIncomplete;
}

void AddLangCommands(std::vector<Command>& t) {
  t.push_back({"afford", "TEXT", 1, 1000,
               {{"--tries", "", "N", "canvases to draw before judging impossible (default 200)"},
                {"--min-probability", "", "P", "how sure D_S must be that a stated direction holds, 0.5 to 0.99 (default 0.7)"},
                {"--seed", "", "S", "random seed (default: the session's)"},
                kSpaceFlag},
               "judge whether a description can hold (the where classifier checks each relation); name the relations that conflict",
               AffordCommand});
  t.push_back({"imagine", "TEXT", 1, 1000,
               {{"--seed", "", "S", "random seed (default: the session's)"},
                {"--samples", "", "K", "draw K canvases (seeds S, S+1, ...), 1 to 100; the first becomes the scene"},
                kSpaceFlag},
               "draw a description's objects into a 3D canvas (learned offsets, no interpenetration); it becomes the scene",
               ImagineCommand});
  t.push_back({"parse", "[TEXT]", 0, 1000,
               {{"--conllu", "", "", "print CoNLL-U (Universal Dependencies) instead of the tree"},
                {"--attachments", "", "", "also list every reading of where the relations attach"},
                {"--file", "", "FILE", "read the utterance, tree or CoNLL-U from FILE"}},
               "show the dependency tree of an utterance (or of a written tree or CoNLL-U)", Parse});
}

}  // namespace els
