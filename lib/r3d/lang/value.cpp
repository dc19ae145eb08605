#include "r3d/lang/value.h"

#include "r3d/lang/number_format.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace r3d::lang {

std::uint32_t Range::count() const {
  if (std::isnan(begin) || std::isnan(end) || std::isnan(step)) return 0;
  if (step < 0) {
    if (begin < end) return 0;
  } else if (begin > end) {
    return 0;
  }
  if (begin == end || std::isinf(step)) return 1;
  if (std::isinf(begin) || std::isinf(end) || step == 0) return std::numeric_limits<std::uint32_t>::max();
  // nextafter: a result just below a whole number still counts that number (OpenSCAD).
  const double steps = std::nextafter(std::fabs((end - begin) / step), std::numeric_limits<double>::max());
  if (steps >= double(std::numeric_limits<std::uint32_t>::max())) return std::numeric_limits<std::uint32_t>::max();
  return static_cast<std::uint32_t>(steps) + 1;
}

bool Value::truthy() const {
  switch (type()) {
    case Type::undef: return false;
    case Type::boolean: return as_bool();
    case Type::number: return as_number() != 0;  // nan is true, as in OpenSCAD
    case Type::string: return !as_string().empty();
    case Type::vector: return !as_vector().empty();
    case Type::range: return true;
    case Type::function: return true;
  }
  return false;
}

bool Value::get_number(double& out) const {
  if (!is_number()) return false;
  out = as_number();
  return true;
}

bool Value::get_vec3(double& x, double& y, double& z, double default_z) const {
  if (!is_vector()) return false;
  const auto& v = as_vector();
  if (v.size() < 2 || v.size() > 3) return false;
  double a, b, c = default_z;
  if (!v[0].get_number(a) || !v[1].get_number(b)) return false;
  if (v.size() == 3 && !v[2].get_number(c)) return false;
  x = a;
  y = b;
  z = c;
  return true;
}

std::string Value::to_echo() const {
  switch (type()) {
    case Type::undef: return "undef";
    case Type::boolean: return as_bool() ? "true" : "false";
    case Type::number: return format_number(as_number());
    case Type::string: return "\"" + as_string() + "\"";
    case Type::vector: {
      std::string s = "[";
      const auto& v = as_vector();
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += ", ";
        s += v[i].to_echo();
      }
      return s + "]";
    }
    case Type::range: {
      const Range& r = as_range();
      return "[" + format_number(r.begin) + " : " + format_number(r.step) + " : " + format_number(r.end) + "]";
    }
    case Type::function: {
      const Expr* lit = as_function().literal;
      return "function(" + to_source(lit->params) + ") " + to_source(*lit->items[0]);
    }
  }
  return "";
}

Value Value::vector(ValueList items) {
  std::uint32_t deepest = 0;
  for (const auto& e : items) deepest = std::max(deepest, e.depth());
  Value v;
  v.v_ = std::make_shared<const List>(List{std::move(items), deepest == UINT32_MAX ? deepest : deepest + 1});
  return v;
}

std::uint64_t Value::deep_count(std::uint64_t cap) const {
  if (is_string()) return std::max<std::uint64_t>(1, as_string().size());
  if (!is_vector()) return 1;
  std::uint64_t n = 1;
  for (const auto& e : as_vector()) {
    if (n > cap) break;
    n += e.deep_count(cap - n);
  }
  return n;
}

std::string Value::to_str() const { return is_string() ? as_string() : to_echo(); }

const char* Value::type_name() const {
  static const char* names[] = {"undefined", "bool", "number", "string", "vector", "range", "function"};
  return names[int(type())];
}

bool operator==(const Value& a, const Value& b) {
  if (a.type() != b.type()) return false;
  switch (a.type()) {
    case Value::Type::undef: return true;
    case Value::Type::boolean: return a.as_bool() == b.as_bool();
    case Value::Type::number: return a.as_number() == b.as_number();
    case Value::Type::string: return a.as_string() == b.as_string();
    case Value::Type::vector: {
      const auto& x = a.as_vector();
      const auto& y = b.as_vector();
      if (x.size() != y.size()) return false;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] != y[i]) return false;
      return true;
    }
    case Value::Type::range: {
      const Range& x = a.as_range();
      const Range& y = b.as_range();
      // As OpenSCAD 2021.01: ranges with no values are equal ([2:1:0] == [5:1:3]); others
      // when begin, step and the number of values are ([1:1:3] == [1:1:3.5]).
      const std::uint32_t nx = x.count(), ny = y.count();
      if (nx == 0 || ny == 0) return nx == ny;
      return x.begin == y.begin && x.step == y.step && nx == ny;
    }
    case Value::Type::function: return &a.as_function() == &b.as_function();
  }
  return false;
}

}  // namespace r3d::lang
