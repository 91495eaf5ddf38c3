// Arrays: array literals with their initializers, subscripts (read, #declare A[i] = ...,
// #ifdef (A[i])), dimensions() and dimension_size(). POV-Ray's rules, measured with 3.7: an
// array holds one kind of value (the first element given sets it), an element is unset until
// given, a subscript is truncated to a whole number, and `#declare B = A` copies the array.
#include <cmath>
#include <cstdio>

#include "parser/evaluator.h"

namespace pss {

namespace {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", std::isnan(v) ? std::fabs(v) : v);
  return buf;
}

std::string plural(size_t n, const std::string& word) {
  if (n == 1) return "1 " + word;
  if (word.back() == 'y') return std::to_string(n) + " " + word.substr(0, word.size() - 1) + "ies";
  return std::to_string(n) + " " + word + "s";
}

// The subscripts of a chain A[i][j]... in order, and its root expression.
const Expr& index_chain(const Expr& e, std::vector<const Expr*>& subs) {
  const Expr* at = &e;
  while (at->kind == ExprKind::Index) {
    subs.insert(subs.begin(), at->args[1].get());
    at = at->args[0].get();
  }
  return *at;
}

}  // namespace

void Evaluator::count_array_work(const FileLoc& loc, long long elements) {
  constexpr long long kMaxArrayWork = 50000000;
  array_work_ += elements;
  if (array_work_ > kMaxArrayWork)
    throw_error(loc, "scene made or copied more than " + std::to_string(kMaxArrayWork) + " array elements in total");
}

Value Evaluator::eval_array(const Expr& e) {
  const size_t ndims = static_cast<size_t>(e.number);
  auto a = std::make_shared<ArrayValue>();
  a->mixed = e.text == "mixed";
  long long total = 1;
  for (size_t i = 0; i < ndims; ++i) {
    const double n = eval_float(*e.args[i]);
    if (!(n >= 1 && n <= static_cast<double>(ArrayValue::kMaxElements)))
      throw_error(e.args[i]->loc, "an array dimension must be a number from 1 to " +
                                      std::to_string(ArrayValue::kMaxElements) + ", found " + number_text(n));
    a->dims.push_back(static_cast<int>(n));
    total *= a->dims.back();
    if (total > ArrayValue::kMaxElements)
      throw_error(e.loc, "this array would have more than " + std::to_string(ArrayValue::kMaxElements) +
                             " elements");
  }
  count_array_work(e.loc, total);
  a->elements.resize(static_cast<size_t>(total));
  if (e.args.size() > ndims) {
    size_t next = 0;
    fill_array(*e.args[ndims], *a, 0, next);
  }
  Value v = Value::of(ValueKind::Array);
  v.array = std::move(a);
  return v;
}

// An initializer gives every element: one list per dimension, as many entries as its size.
void Evaluator::fill_array(const Expr& list, ArrayValue& a, size_t dim, size_t& next) {
  const size_t want = static_cast<size_t>(a.dims[dim]);
  if (list.args.size() != want)
    throw_error(list.loc, "this initializer has " + plural(list.args.size(), "entry") + " where the array's dimension " +
                              std::to_string(dim + 1) + " has " + plural(want, "element"));
  const bool last = dim + 1 == a.dims.size();
  for (const ExprPtr& entry : list.args) {
    if (last && entry->kind == ExprKind::List)
      throw_error(entry->loc, "an array element expected here, found '{' (the array has " +
                                  plural(a.dims.size(), "dimension") + ")");
    if (!last && entry->kind != ExprKind::List)
      throw_error(entry->loc, "'{' expected for dimension " + std::to_string(dim + 2) + " of the array");
    if (last) {
      count_work(entry->loc);
      put_element(a, next++, eval(*entry), entry->loc);
    } else {
      fill_array(*entry, a, dim + 1, next);
    }
  }
}

void Evaluator::put_element(ArrayValue& a, size_t index, Value v, const FileLoc& loc) {
  if (!a.mixed && a.element_kind && !same_element_kind(*a.element_kind, v.kind))
    throw_error(loc, std::string("this array holds ") + kind_name(*a.element_kind) + " in each element and cannot hold " +
                         kind_name(v.kind) + " (a POV-Ray array holds one kind of value; 'array mixed' holds any)");
  if (!a.element_kind) a.element_kind = v.kind;
  store(a.elements[index], std::move(v), loc);
}

std::vector<double> Evaluator::subscript_values(const std::vector<const Expr*>& subs) {
  std::vector<double> out;
  for (const Expr* s : subs) out.push_back(eval_float(*s));
  return out;
}

// The subscripts are evaluated before the array is looked up (subscript_values): a macro in
// a subscript may redeclare the array, and nothing may run between finding it and using it.
Evaluator::Slot& Evaluator::element_slot(ArrayValue& a, const std::vector<const Expr*>& subs,
                                         const std::vector<double>& values, const std::string& root_name,
                                         const FileLoc& loc) {
  if (subs.size() != a.dims.size())
    throw_error(loc, "'" + root_name + "' has " + plural(a.dims.size(), "dimension") + ", found " +
                         plural(subs.size(), "subscript"));
  size_t flat = 0;
  for (size_t d = 0; d < subs.size(); ++d) {
    const double s = values[d];
    if (s < 0) throw_error(subs[d]->loc, "negative array subscript " + number_text(s) + " of '" + root_name + "'");
    if (!(s < a.dims[d]))
      throw_error(subs[d]->loc, "array subscript " + number_text(s) + " out of range: dimension " +
                                    std::to_string(d + 1) + " of '" + root_name + "' has size " +
                                    std::to_string(a.dims[d]) + " (subscripts 0 to " +
                                    std::to_string(a.dims[d] - 1) + ")");
    flat = flat * static_cast<size_t>(a.dims[d]) + static_cast<size_t>(s);
  }
  return a.elements[flat];
}

Evaluator::Slot& Evaluator::indexed_slot(const Expr& e, Value& holder) {
  std::vector<const Expr*> subs;
  const Expr& root = index_chain(e, subs);
  const Value* base = nullptr;
  if (root.kind != ExprKind::Ident) holder = eval(root);
  const std::vector<double> values = subscript_values(subs);
  if (root.kind == ExprKind::Ident) {
    base = lookup(root.text);
    if (!base) throw_error(root.loc, "unknown identifier '" + root.text + "'");
  } else {
    base = &holder;
  }
  const std::string name = root.kind == ExprKind::Ident ? root.text : "the array";
  if (base->kind != ValueKind::Array)
    throw_error(e.loc, "'" + name + "' is " + kind_name(base->kind) + ", not an array");
  return element_slot(*base->array, subs, values, name, e.loc);
}

Value Evaluator::eval_index(const Expr& e) {
  Value holder;
  const Slot& s = indexed_slot(e, holder);
  if (!s) throw_error(e.loc, "array element used before it was given a value (uninitialized array element)");
  return *s;
}

void Evaluator::declare_element(const Item& it, Value v) {
  std::vector<const Expr*> subs;
  for (const ExprPtr& s : it.subscripts) subs.push_back(s.get());
  const std::vector<double> values = subscript_values(subs);
  Slot* slot = find_slot(it.word);
  if (!slot || !*slot) throw_error(it.loc, "unknown array '" + it.word + "'");
  Value& base = **slot;
  if (base.kind != ValueKind::Array)
    throw_error(it.loc, "'" + it.word + "' is " + kind_name(base.kind) + ", not an array");
  ArrayValue& a = *base.array;
  Slot& element = element_slot(a, subs, values, it.word, it.loc);
  put_element(a, static_cast<size_t>(&element - a.elements.data()), std::move(v), it.loc);
}

bool Evaluator::element_defined(const std::string& name, const std::vector<ExprPtr>& subs, const FileLoc& loc) {
  std::vector<const Expr*> s;
  for (const ExprPtr& x : subs) s.push_back(x.get());
  const std::vector<double> values = subscript_values(s);
  const Value* base = lookup(name);
  if (!base) return false;
  if (base->kind != ValueKind::Array) throw_error(loc, "'" + name + "' is " + kind_name(base->kind) + ", not an array");
  return element_slot(*base->array, s, values, name, loc) != nullptr;
}

// dimensions(A): how many; dimension_size(A, n): the size of dimension n (1-based; 0 past the
// last, as POV-Ray gives).
std::optional<Value> Evaluator::array_call(const Expr& e) {
  const std::string& n = e.text;
  if (n != "dimensions" && n != "dimension_size") return std::nullopt;
  const size_t want = n == "dimensions" ? 1 : 2;
  if (e.args.size() != want)
    throw_error(e.loc, "'" + n + "' takes " + plural(want, "argument") + ", found " + std::to_string(e.args.size()));
  const Value a = eval(*e.args[0]);
  if (a.kind != ValueKind::Array)
    throw_error(e.args[0]->loc, "'" + n + "' needs an array, found " + kind_name(a.kind));
  if (want == 1) return Value::number(static_cast<double>(a.array->dims.size()));
  const double d = eval_float(*e.args[1]);
  if (!(d >= 1 && d <= static_cast<double>(a.array->dims.size()))) return Value::number(0);
  return Value::number(a.array->dims[static_cast<size_t>(d) - 1]);
}

}  // namespace pss
