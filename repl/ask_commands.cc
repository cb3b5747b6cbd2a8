// ask: questions answered from the loaded map; ask --eval.
#include <filesystem>

#include "lang/question.h"
#include "repl/command.h"
#include "repl/eval/question_eval.h"
#include "vision/answering.h"

namespace els {
namespace {

Status AskQuestion(Session& session, const Question& question, Candidates from, Space space, bool why, Reply& reply) {
  bool outside = false;
  for (const DependencyTree& part : question.parts) outside = outside || SaysItFromBefore(part);
  ELS_ASSIGN_OR_RETURN(perceived, Perceive(session, from, space, outside));
  ELS_ASSIGN_OR_RETURN(answer, AnswerQuestion(question, perceived.read.boxes, perceived.read.features, *perceived.what,
                                              *perceived.where, perceived.options));
  const char* kind = from == Candidates::kTrueBoxes ? "scene object" : "proposal";
  if (!answer.problem.empty()) {
    reply.Line("no answer: " + answer.problem + " (a false premise, or the map misses it)");
  } else if (answer.cannot_tell) {
    reply.Line("I cannot tell: " + answer.doubt);
  } else {
    reply.Line(Format("%s (confidence %.2f%s%s)", answer.text.c_str(), answer.confidence,
                      answer.doubt.empty() ? "" : "; ", answer.doubt.c_str()));
  }
  nlohmann::json evidence = nlohmann::json::array();
  for (const Evidence& e : answer.evidence) {
    const Box& box = perceived.candidates[e.candidate];
    std::string line = Format("  %s %d, %s: %s at (%.2f, %.2f), score %.2f", kind, e.candidate + 1, e.role.c_str(),
                              e.reading.c_str(), box.center.x(), box.center.y(), e.score);
    if (e.probability > 0) line += Format(", D_A %s %.2f", question.attribute.c_str(), e.probability);
    if (why) reply.Line(line);
    nlohmann::json j = {{"part", e.part + 1}, {"index", e.candidate + 1}, {"role", e.role}, {"reading", e.reading},
                        {"score", e.score}, {"box", BoxJson(box)}};
    if (e.probability > 0) j["probability"] = e.probability;
    evidence.push_back(std::move(j));
  }
  reply.data()["kind"] = Name(question.kind);
  if (!answer.text.empty()) reply.data()["answer"] = answer.text;
  reply.data()["cannot_tell"] = answer.cannot_tell;
  if (!answer.problem.empty()) reply.data()["problem"] = answer.problem;
  if (!answer.doubt.empty()) reply.data()["doubt"] = answer.doubt;
  reply.data()["confidence"] = answer.confidence;
  reply.data()["program"] = ProgramJson(QuestionProgram(question));
  reply.data()["evidence"] = std::move(evidence);
  // What the question was about is what a later "it" names.
  if (!answer.referents.empty()) {
    const DependencyTree& part = question.parts[0];
    Session::Discourse discourse{{}, PhraseText(part, part.target)};
    for (int j : answer.referents) discourse.boxes.push_back(perceived.candidates[j]);
    if (answer.referents.size() == 1 && space == Space::k3d) session.set_referent(discourse.boxes[0]);
    session.set_discourse(std::move(discourse));
  }
  return Status::Ok();
}

void PrintTallies(const std::vector<std::string>& names, const std::vector<QuestionTally>& tallies,
                  const char* key, Reply& reply) {
  for (size_t i = 0; i < names.size(); ++i) {
    const QuestionTally& t = tallies[i];
    reply.Line(Format("  %-16s %5d of %5d right (%.3f); cannot tell %d, no answer %d", names[i].c_str(), t.right,
                      t.total, t.Accuracy(), t.cannot_tell, t.no_answer));
    reply.data()[key][names[i]] = {{"right", t.right}, {"total", t.total}, {"accuracy", t.Accuracy()},
                                   {"cannot_tell", t.cannot_tell}, {"no_answer", t.no_answer}};
  }
}

Status EvalQuestions(Session& session, const Args& args, Reply& reply) {
  ELS_ASSIGN_OR_RETURN(path, args.Text("--eval", ""));
  ELS_ASSIGN_OR_RETURN(from, BoxesFlag(args));
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  const Sensing sensing = args.Has("--rgb") ? Sensing::kRgb : Sensing::kRgbd;
  ELS_ASSIGN_OR_RETURN(what, session.what_model(space, sensing));
  ELS_ASSIGN_OR_RETURN(where, session.where_model(space));
  std::error_code error;
  const bool dir = std::filesystem::is_directory(path, error);
  QuestionEval result;
  if (dir) {
    ELS_ASSIGN_OR_RETURN(scenes, args.Int("--scenes", 1000000, 1, 1000000));
    ELS_ASSIGN_OR_RETURN(views, ListViews(path, {}, static_cast<int>(scenes)));
    QuestionEvalOptions options;
    options.space = space;
    options.sensing = sensing;
    options.candidates = from;
    ELS_ASSIGN_OR_RETURN(evaluated, EvaluateDatasetQuestions(views, options, *what, *where, Hooks(session)));
    result = std::move(evaluated);
  } else {
    if (space == Space::k2d || from == Candidates::kTrueBoxes)
      return args.Error("a question file beside CLEVR renders is answered in 3D from proposals only "
                        "(--space 2d and --boxes gt need a dataset split: --eval DIR)");
    ELS_ASSIGN_OR_RETURN(evaluated, EvaluateClevrQuestions(path, sensing, *what, *where, Hooks(session)));
    result = std::move(evaluated);
  }
  if (args.Has("--wrong"))
    for (const std::string& line : result.wrong) reply.Line(line);
  PrintTallies(result.families, result.by_family, "families", reply);
  PrintTallies(result.types, result.by_type, "types", reply);
  const QuestionTally& all = result.all;
  reply.Line(Format("questions %s: %d of %d right (%.3f) over %d views, %s from %s, %s%s; cannot tell %d, no answer %d, "
                    "unparsed %d",
                    path.c_str(), all.right, all.total, all.Accuracy(), result.views,
                    space == Space::k2d ? "2D (the baseline)" : "3D",
                    from == Candidates::kTrueBoxes ? "true boxes" : "proposals",
                    sensing == Sensing::kRgb ? "colour alone" : "RGB-D",
                    dir ? ", world directions" : ", words as seen from each camera", all.cannot_tell, all.no_answer,
                    result.unparsed));
  reply.data()["right"] = all.right;
  reply.data()["total"] = all.total;
  reply.data()["accuracy"] = all.Accuracy();
  reply.data()["unparsed"] = result.unparsed;
  reply.data()["views"] = result.views;
  return Status::Ok();
}

Status AskCommand(Session& session, const Args& args, Reply& reply) {
  if (args.Has("--eval")) {
    if (!args.positional().empty()) return args.Error("--eval FILE|DIR takes no question");
    return EvalQuestions(session, args, reply);
  }
  ELS_ASSIGN_OR_RETURN(from, BoxesFlag(args));
  ELS_ASSIGN_OR_RETURN(space, SpaceFlag(args));
  const std::string text = JoinedPositional(args);
  if (text.empty()) return args.Error("needs a question, or --eval FILE|DIR");
  StatusOr<Question> question = ParseQuestion(text);
  if (!question.ok()) return Status(question.status().code(), "ask: " + question.status().message());
  return AskQuestion(session, *question, from, space, args.Has("--why"), reply);
}

}  // namespace

Status AskUtterance(Session& session, const Question& question, Reply& reply) {
  return AskQuestion(session, question, Candidates::kProposals, Space::k3d, false, reply);
}

void AddAskCommands(std::vector<Command>& t) {
  t.push_back({"ask", "[TEXT]", 0, 1000,
               {{"--why", "", "", "print the candidates the answer rests on, with D_A's reading and scores"},
                {"--boxes", "", "proposals|gt", "candidates: proposals from the map (default) or the scene's true boxes"},
                kSpaceFlag,
                {"--eval", "", "FILE|DIR", "answer a file of CLEVR questions (image TAB family TAB answer TAB question) "
                                         "beside its renders, or questions made on a dataset split's views"},
                {"--rgb", "", "", "with --eval: fuse each view from colour alone"},
                {"--scenes", "", "N", "with --eval DIR: the first N scenes"},
                {"--wrong", "", "", "with --eval: list every question answered wrong"}},
               "answer a question about the loaded map: how many, what color, is there, the same size, more than",
               AskCommand});
}

}  // namespace els
