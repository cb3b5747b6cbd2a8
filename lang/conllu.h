// CoNLL-U, the Universal Dependencies format: one word per line with ten
// tab-separated fields (ID FORM LEMMA UPOS XPOS FEATS HEAD DEPREL DEPS MISC).
//
// els writes its trees in this form and reads them back, so trees from an
// external dependency parser that follows the same conventions can be fed
// in: nouns head their noun phrases (det, amod); a relation phrase is the
// case marker of its noun, multi-word ones joined by "fixed"; a noun that a
// relation phrase attaches to another noun is its nmod (or conj, after a
// copula clause's first predicate); copula clauses have their first
// predicate noun as head, with nsubj and cop; an instruction's verb is the
// root with obj and obl. Co-reference is resolved as for typed input.
#pragma once

#include <string>
#include <string_view>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"

namespace els {

/// `text` is the utterance for the "# text =" comment line.
std::string TreeToConllu(const DependencyTree& tree, std::string_view text);

/// Reads one sentence of CoNLL-U; errors name the line.
StatusOr<DependencyTree> TreeFromConllu(std::string_view conllu);

/// True when `text` looks like CoNLL-U: a "#" comment, a tab, or several
/// lines that each start with a word number (its fields may still be wrong).
bool LooksLikeConllu(std::string_view text);

}  // namespace els
