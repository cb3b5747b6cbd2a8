// The canonical text form of a dependency tree: readable, stable, and read
// back exactly (text -> tree -> text is the identity).
//
//   (description
//     (is (np 1 a red cube) (front (np 2 a blue cylinder)))
//     (np 3 a small sphere (left (np 1 the red cube))))
//   (refexp (np 1 the blue cube (right (np 2 the yellow sphere))))
//   (instruction put (np 1 the red cube) (left (np 2 the green bowl)))
//
// (np ID WORDS... RELATIONS...) is a noun phrase: the object it names (ids
// count from 1 in order of first mention), its words, then the relations
// that modify it; (NAME NP) is a relation with its canonical name; (is NP
// RELATION...) is a clause with a copula.
#pragma once

#include <string>
#include <string_view>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"

namespace els {

/// The canonical text, one clause per line.
std::string TreeToText(const DependencyTree& tree);

/// Reads the canonical text; errors point at the column.
StatusOr<DependencyTree> TreeFromText(std::string_view text);

/// True when `text` looks like a canonical tree (starts with "(").
bool LooksLikeTreeText(std::string_view text);

}  // namespace els
