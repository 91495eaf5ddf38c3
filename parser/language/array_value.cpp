#include "parser/language/array_value.h"

namespace pss {

std::shared_ptr<ArrayValue> ArrayValue::deep_copy() const {
  auto copy = std::make_shared<ArrayValue>();
  copy->dims = dims;
  copy->mixed = mixed;
  copy->element_kind = element_kind;
  copy->elements.reserve(elements.size());
  for (const auto& e : elements) {
    if (!e) {
      copy->elements.emplace_back();
      continue;
    }
    auto v = std::make_shared<Value>(*e);
    if (v->kind == ValueKind::Array && v->array) v->array = v->array->deep_copy();
    copy->elements.push_back(std::move(v));
  }
  return copy;
}

bool same_element_kind(ValueKind a, ValueKind b) {
  auto vectorish = [](ValueKind k) { return k == ValueKind::Vector || k == ValueKind::Color; };
  return a == b || (vectorish(a) && vectorish(b));
}

}  // namespace pss
