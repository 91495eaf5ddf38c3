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
#include <vector>

#include "core/crossing.h"

namespace pss {

enum class CsgOp { Union, Merge, Intersection };

// The sweep's per-child state (cursor, inside, crossing at this t), kept from call to call by
// the caller (a thread's scratch) so the sweep allocates nothing once warm.
struct CombineScratch {
  std::vector<size_t> cursor;
  std::vector<char> inside;
  std::vector<char> at_this_t;
};

// Combines `children` (each sorted, each with its start state) into `out`.
void combine_crossings(CsgOp op, std::span<const CrossingList* const> children, CrossingList& out,
                       CombineScratch& scratch);

}  // namespace pss
