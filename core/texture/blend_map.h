// Maps from a pattern value to what blends: color_map, pigment_map, normal_map, slope_map,
// texture_map. POV-Ray's rules: entries sorted by value; below the first entry the first
// item, above the last the last item; between two entries a linear blend; two entries at
// the same value make a sharp step.
#pragma once

#include <vector>

namespace pss {

template <class T>
struct BlendMap {
  struct Entry {
    double value;
    T item;
  };
  std::vector<Entry> entries;  // sorted by value (the parser sorts stably, as POV-Ray does)

  // The two entries around v and the weight of the upper one (0 when v is at or below the
  // first entry or the two are the same entry).
  void lookup(double v, const T*& lower, const T*& upper, double& w) const {
    const size_t n = entries.size();
    size_t i = 0;
    while (i < n && entries[i].value <= v) ++i;  // first entry above v
    if (i == 0) {
      lower = upper = &entries[0].item;
      w = 0;
    } else if (i == n) {
      lower = upper = &entries[n - 1].item;
      w = 0;
    } else {
      const Entry& a = entries[i - 1];
      const Entry& b = entries[i];
      lower = &a.item;
      upper = &b.item;
      const double span = b.value - a.value;
      w = span > 0 ? (v - a.value) / span : 0;
    }
  }
};

}  // namespace pss
