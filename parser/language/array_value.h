// POV-Ray arrays: `array[N][M]...` of up to five dimensions, each element unset until given.
// An element is a slot of its own (a shared Value), so a macro argument `A[i]` can alias it as
// POV-Ray passes array elements by reference.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parser/values.h"

namespace pss {

struct ArrayValue {
  static constexpr size_t kMaxDimensions = 5;       // POV-Ray 3.7's limit
  static constexpr long long kMaxElements = 4000000;  // 64 MB of slots: a bound on hostile sizes

  std::vector<int> dims;
  bool mixed = false;  // `array mixed` (POV-Ray 3.8): elements of any kinds
  std::vector<std::shared_ptr<Value>> elements;  // row-major; null: not yet given

  // The kind every element has (POV-Ray arrays hold one kind): that of the first element given.
  std::optional<ValueKind> element_kind;
  // A copy whose elements are copies (nested arrays too): what #declare B = A makes.
  std::shared_ptr<ArrayValue> deep_copy() const;
};

// Kinds an array of one kind may mix: a colour is a vector with components named.
bool same_element_kind(ValueKind a, ValueKind b);

}  // namespace pss
