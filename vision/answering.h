// Answering a question (lang/question.h) from the candidates of a map or an
// image: each part is grounded (vision/grounding.h) the way a question reads
// it (a phrase that names one object keeps its best member; the referent of
// "how many" and "is there" is a set), then counted, tested for members, or
// its attribute read by D_A (the value of highest probability).
//
// How sure: the answer is worked out again with every threshold (D_A's,
// D_S's) kThresholdShift stricter and looser. The confidence is the share of
// the three readings that agree with it, times, for an attribute, D_A's
// margin: the top value's probability over the sum of the top two. The answer
// is "I cannot tell" (`cannot_tell`, no `text`) when a phrase it rests on is
// ambiguous between candidates that answer differently, or when D_A's two
// likeliest values are within kTossUp of each other. A false premise (a phrase
// that names one object fits none, or nothing is the thing asked about) is
// `problem`, with no answer. Deterministic; thread-safe.
#pragma once

#include <string>
#include <vector>

#include "lang/question.h"
#include "lang/base/status.h"
#include "vision/grounding.h"

namespace els {

inline constexpr double kThresholdShift = 0.15;
inline constexpr double kTossUp = 0.8;  // second value's probability at least this share of the top's

/// One candidate the answer rests on.
struct Evidence {
  int part = 0;          // the question's part
  int candidate = -1;
  std::string role;      // "counted", "asked about", or the phrase it is ("the red cylinder")
  double score = 0;      // its grounding score
  std::string reading;   // D_A's likeliest values: "large red metal cube"
  double probability = 0;  // D_A's probability of the answer's value (query, compare); else 0
};

struct Answer {
  std::string text;        // yes, no, an integer, or a colour, shape, size or material; "" if none
  bool cannot_tell = false;
  std::string problem;     // a false premise: why there is no answer
  std::string doubt;       // why it is unsure ("a stricter reading says 2"), or why it cannot tell
  double confidence = 0;   // 0 to 1
  std::vector<Evidence> evidence;
  std::vector<int> referents;  // what the question was about (the first part's referent or members)
};

StatusOr<Answer> AnswerQuestion(const Question& question, const std::vector<Box>& candidates,
                                const std::vector<Eigen::VectorXf>& features, const WhatModel& what,
                                const WhereModel& where, const GroundingOptions& options);

}  // namespace els
