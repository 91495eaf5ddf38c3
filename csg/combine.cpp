#include "csg/combine.h"

#include <vector>

namespace pss {

namespace {

bool combined_state(CsgOp op, int inside_count, int n) {
  return op == CsgOp::Intersection ? inside_count == n : inside_count > 0;
}

}  // namespace

void combine_crossings(CsgOp op, std::span<const CrossingList* const> children, CrossingList& out,
                       CombineScratch& scratch) {
  const int n = static_cast<int>(children.size());
  out.crossings.clear();
  std::vector<size_t>& cursor = scratch.cursor;
  std::vector<char>& inside = scratch.inside;
  std::vector<char>& at_this_t = scratch.at_this_t;
  cursor.assign(static_cast<size_t>(n), 0);
  inside.assign(static_cast<size_t>(n), 0);
  at_this_t.assign(static_cast<size_t>(n), 0);
  int inside_count = 0;
  for (int i = 0; i < n; ++i) {
    inside[static_cast<size_t>(i)] = children[static_cast<size_t>(i)]->inside_at_start;
    inside_count += inside[static_cast<size_t>(i)];
  }
  out.inside_at_start = combined_state(op, inside_count, n);

  for (;;) {
    // Smallest next t over all children.
    double t = kInfinity;
    bool any = false;
    for (int i = 0; i < n; ++i) {
      const auto& c = children[static_cast<size_t>(i)]->crossings;
      if (cursor[static_cast<size_t>(i)] < c.size()) {
        any = true;
        t = std::min(t, c[cursor[static_cast<size_t>(i)]].t);
      }
    }
    if (!any) break;
    // Which children have a crossing exactly at t (coincident surfaces).
    int coincident_inside = 0;
    for (int i = 0; i < n; ++i) {
      const auto& c = children[static_cast<size_t>(i)]->crossings;
      const size_t k = cursor[static_cast<size_t>(i)];
      at_this_t[static_cast<size_t>(i)] = k < c.size() && c[k].t == t;
      if (at_this_t[static_cast<size_t>(i)]) coincident_inside += inside[static_cast<size_t>(i)];
    }
    // Others strictly inside at t: children inside now and not crossing at t.
    const int strictly_inside = inside_count - coincident_inside;
    int crossing_here = 0;
    for (int i = 0; i < n; ++i) crossing_here += at_this_t[static_cast<size_t>(i)];
    for (int i = 0; i < n; ++i) {
      if (!at_this_t[static_cast<size_t>(i)]) continue;
      const auto& c = children[static_cast<size_t>(i)]->crossings;
      size_t& k = cursor[static_cast<size_t>(i)];
      // Keep or drop by the others' state just before t (strict: coincident ones are out).
      bool keep = true;
      if (op == CsgOp::Merge) keep = strictly_inside == 0;
      if (op == CsgOp::Intersection) keep = crossing_here == 1 && strictly_inside == n - 1;
      // A child may report several crossings at the same t (a tangent ray): take them all.
      while (k < c.size() && c[k].t == t) {
        const bool now_inside = c[k].inside_after;
        inside_count += int(now_inside) - inside[static_cast<size_t>(i)];
        inside[static_cast<size_t>(i)] = now_inside;
        if (keep) {
          out.crossings.push_back(c[k]);
          out.crossings.back().inside_after = combined_state(op, inside_count, n);
        }
        ++k;
      }
    }
  }
}

}  // namespace pss
