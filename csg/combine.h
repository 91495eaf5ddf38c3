// Boolean combination of crossing lists by one linear sweep over the children's sorted lists,
// with POV-Ray's semantics (shape/csg.cpp):
//   union        keeps every crossing of every child (internal surfaces stay visible);
//   merge        keeps a child's crossing only where no other child is inside;
//   intersection keeps a child's crossing only where every other child is inside.
// (difference = intersection with the later children inverted; inverse flips each child.)
// POV-Ray's inside tests are strict: a point on a child's surface is outside it. So where two
// children cross at exactly the same t, neither counts as inside the other there.
#pragma once

#include <span>

#include "core/crossing.h"

namespace pss {

enum class CsgOp { Union, Merge, Intersection };

// Combines `children` (each sorted, each with its start state) into `out`.
void combine_crossings(CsgOp op, std::span<const CrossingList* const> children, CrossingList& out);

}  // namespace pss
