#include "r3d/lang/operators.h"

#include <cmath>

namespace r3d::lang {
namespace {

using T = Value::Type;

std::string undefined_op(const char* op, const Value& a, const Value& b) {
  return std::string("undefined operation (") + a.type_name() + " " + op + " " + b.type_name() + ")";
}

// Element-wise + and - (to the shorter length), recursive.
Value add_sub(bool add, const Value& a, const Value& b, std::string& w) {
  if (a.is_number() && b.is_number())
    return Value::number(add ? a.as_number() + b.as_number() : a.as_number() - b.as_number());
  if (a.is_vector() && b.is_vector()) {
    const auto& x = a.as_vector();
    const auto& y = b.as_vector();
    ValueList out;
    out.reserve(std::min(x.size(), y.size()));
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) out.push_back(add_sub(add, x[i], y[i], w));
    return Value::vector(std::move(out));
  }
  w = undefined_op(add ? "+" : "-", a, b);
  return {};
}

Value scale_vector(const ValueList& v, const Value& n, bool num_first, std::string& w);

Value mul_scalar(const Value& a, const Value& b, std::string& w) {
  if (a.is_number() && b.is_number()) return Value::number(a.as_number() * b.as_number());
  if (a.is_vector() && b.is_number()) return scale_vector(a.as_vector(), b, false, w);
  if (a.is_number() && b.is_vector()) return scale_vector(b.as_vector(), a, true, w);
  w = undefined_op("*", a, b);
  return {};
}

Value scale_vector(const ValueList& v, const Value& n, bool num_first, std::string& w) {
  ValueList out;
  out.reserve(v.size());
  std::string ignored;  // OpenSCAD is silent about elements that are not numbers
  for (const auto& e : v) out.push_back(num_first ? mul_scalar(n, e, ignored) : mul_scalar(e, n, ignored));
  (void)w;
  return Value::vector(std::move(out));
}

Value vec_mat(const ValueList& vec, const ValueList& mat, std::string& w) {
  ValueList out;
  const std::size_t cols = mat[0].is_vector() ? mat[0].as_vector().size() : 0;
  for (std::size_t i = 0; i < cols; ++i) {
    double r = 0;
    for (std::size_t j = 0; j < vec.size(); ++j) {
      if (!mat[j].is_vector() || mat[j].as_vector().size() != cols) {
        w = "Matrix must be rectangular. Problem at row " + std::to_string(j);
        return {};
      }
      const Value& m = mat[j].as_vector()[i];
      if (!vec[j].is_number() || !m.is_number()) {
        w = std::string("Values must be numbers in vector * matrix (") + vec[j].type_name() + "*" + m.type_name() + ")";
        return {};
      }
      r += vec[j].as_number() * m.as_number();
    }
    out.push_back(Value::number(r));
  }
  return Value::vector(std::move(out));
}

Value mat_vec(const ValueList& mat, const ValueList& vec, std::string& w) {
  ValueList out;
  for (std::size_t i = 0; i < mat.size(); ++i) {
    if (!mat[i].is_vector() || mat[i].as_vector().size() != vec.size()) {
      w = "Matrix must be rectangular. Problem at row " + std::to_string(i);
      return {};
    }
    double r = 0;
    const auto& row = mat[i].as_vector();
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (!row[j].is_number() || !vec[j].is_number()) {
        w = std::string("Values must be numbers in matrix * vector (") + row[j].type_name() + "*" + vec[j].type_name() + ")";
        return {};
      }
      r += row[j].as_number() * vec[j].as_number();
    }
    out.push_back(Value::number(r));
  }
  return Value::vector(std::move(out));
}

Value multiply(const Value& a, const Value& b, std::string& w) {
  if (!(a.is_vector() && b.is_vector())) return mul_scalar(a, b, w);
  const auto& x = a.as_vector();
  const auto& y = b.as_vector();
  if (x.empty() || y.empty()) {
    w = undefined_op("*", a, b);
    return {};
  }
  const bool xn = x[0].is_number(), yn = y[0].is_number();
  const bool xv = x[0].is_vector(), yv = y[0].is_vector();
  if (xn && yn) {
    if (x.size() != y.size()) {
      w = "vector*vector requires matching lengths (" + std::to_string(x.size()) + " != " + std::to_string(y.size()) + ")";
      return {};
    }
    double r = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!x[i].is_number() || !y[i].is_number()) {
        w = std::string("Invalid type found in vector dot product. (") + x[i].type_name() + "*" + y[i].type_name() + ")";
        return {};
      }
      r += x[i].as_number() * y[i].as_number();
    }
    return Value::number(r);
  }
  if (xv && yn) {
    if (x[0].as_vector().size() != y.size()) {
      w = "Matrix*Vector requires matching lengths (" + std::to_string(x[0].as_vector().size()) + " != " + std::to_string(y.size()) + ")";
      return {};
    }
    return mat_vec(x, y, w);
  }
  if (xn && yv) {
    if (x.size() != y.size()) {
      w = "Vector*Matrix requires matching lengths (" + std::to_string(x.size()) + " != " + std::to_string(y.size()) + ")";
      return {};
    }
    return vec_mat(x, y, w);
  }
  if (xv && yv) {
    if (x[0].as_vector().size() != y.size()) {
      w = "Matrix*Matrix requires matching lengths (" + std::to_string(x[0].as_vector().size()) + " != " + std::to_string(y.size()) + ")";
      return {};
    }
    ValueList out;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!x[i].is_vector() || x[i].as_vector().size() != y.size()) {
        w = "Matrix must be rectangular. Problem at row " + std::to_string(i);
        return {};
      }
      Value row = vec_mat(x[i].as_vector(), y, w);
      if (row.is_undef()) return {};
      out.push_back(std::move(row));
    }
    return Value::vector(std::move(out));
  }
  w = undefined_op("*", a, b);
  return {};
}

Value divide(const Value& a, const Value& b, std::string& w) {
  if (a.is_number() && b.is_number()) return Value::number(a.as_number() / b.as_number());
  if (a.is_vector() && b.is_number()) {
    ValueList out;
    for (const auto& e : a.as_vector()) out.push_back(divide(e, b, w));
    return Value::vector(std::move(out));
  }
  if (a.is_number() && b.is_vector()) {
    ValueList out;
    for (const auto& e : b.as_vector()) out.push_back(divide(a, e, w));
    return Value::vector(std::move(out));
  }
  w = undefined_op("/", a, b);
  return {};
}

// Returns -1 (a < b), 1 (a > b), 0 (neither) or 2 (not comparable). Vectors compare
// lexicographically (an element pair of different types makes them not comparable), as
// OpenSCAD 2021.01 does.
int compare_numbers(double x, double y) { return x < y ? -1 : (y < x ? 1 : 0); }

int compare(const Value& a, const Value& b) {
  if (a.type() != b.type()) return 2;
  switch (a.type()) {
    case T::number: return compare_numbers(a.as_number(), b.as_number());
    case T::boolean: return int(a.as_bool()) - int(b.as_bool());
    case T::string: {
      int c = a.as_string().compare(b.as_string());
      return c < 0 ? -1 : (c > 0 ? 1 : 0);
    }
    case T::range: {
      // OpenSCAD 2021.01: an empty range is below any other and equal to every empty one;
      // others compare as (begin, step, number of values).
      const Range& x = a.as_range();
      const Range& y = b.as_range();
      const std::uint32_t nx = x.count(), ny = y.count();
      if (nx == 0 || ny == 0) return compare_numbers(nx, ny);
      if (int c = compare_numbers(x.begin, y.begin)) return c;
      if (int c = compare_numbers(x.step, y.step)) return c;
      return compare_numbers(nx, ny);
    }
    case T::vector: {
      const auto& x = a.as_vector();
      const auto& y = b.as_vector();
      for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        int c = compare(x[i], y[i]);
        if (c != 0) return c;
      }
      return x.size() < y.size() ? -1 : (x.size() > y.size() ? 1 : 0);
    }
    default:
      return 2;
  }
}

Value unary(Op op, const Value& a, std::string& w) {
  if (op == Op::logical_not) return Value::boolean(!a.truthy());
  if (a.is_number()) return Value::number(-a.as_number());
  if (a.is_vector()) {
    ValueList out;
    out.reserve(a.as_vector().size());
    std::string ignored;
    for (const auto& e : a.as_vector()) out.push_back(unary(op, e, ignored));
    return Value::vector(std::move(out));
  }
  w = std::string("undefined operation (-") + a.type_name() + ")";
  return {};
}

}  // namespace

std::uint64_t binary_cost(Op op, const Value& a, const Value& b, std::uint64_t cap) {
  if (op == Op::mul && a.is_vector() && b.is_vector() && !a.as_vector().empty() && !b.as_vector().empty() &&
      a.as_vector()[0].is_vector() && b.as_vector()[0].is_vector() && b.as_vector()[0].as_vector().size()) {
    const double n = double(a.as_vector().size()) * double(b.as_vector().size()) *
                     double(b.as_vector()[0].as_vector().size());
    return n > double(cap) ? cap + 1 : std::uint64_t(n);
  }
  const std::uint64_t na = a.deep_count(cap);
  return na > cap ? na : na + b.deep_count(cap - na);
}

namespace {

Value binary(Op op, const Value& a, const Value& b, std::string& w) {
  switch (op) {
    case Op::add: return add_sub(true, a, b, w);
    case Op::sub: return add_sub(false, a, b, w);
    case Op::mul: return multiply(a, b, w);
    case Op::div: return divide(a, b, w);
    case Op::mod:
      if (a.is_number() && b.is_number()) return Value::number(std::fmod(a.as_number(), b.as_number()));
      w = undefined_op("%", a, b);
      return {};
    case Op::pow:
      if (a.is_number() && b.is_number()) return Value::number(std::pow(a.as_number(), b.as_number()));
      w = undefined_op("^", a, b);
      return {};
    case Op::eq: return Value::boolean(a == b);
    case Op::ne: return Value::boolean(a != b);
    case Op::lt:
    case Op::le:
    case Op::gt:
    case Op::ge: {
      if (a.is_number() && b.is_number()) {
        double x = a.as_number(), y = b.as_number();
        bool r = op == Op::lt ? x < y : op == Op::le ? x <= y : op == Op::gt ? x > y : x >= y;
        return Value::boolean(r);
      }
      int c = compare(a, b);
      if (c == 2) {
        w = undefined_op(op_text(op), a, b);
        return {};
      }
      bool r = op == Op::lt ? c < 0 : op == Op::le ? c <= 0 : op == Op::gt ? c > 0 : c >= 0;
      return Value::boolean(r);
    }
    default:
      break;
  }
  return {};
}

}  // namespace

// One message per operation, the last of a nested one's (the element that made it undef).
Value unary_op(Op op, const Value& a, Diagnostics& diagnostics) {
  std::string w;
  Value r = unary(op, a, w);
  if (!w.empty()) diagnostics.warn(std::move(w));
  return r;
}

Value binary_op(Op op, const Value& a, const Value& b, Diagnostics& diagnostics) {
  std::string w;
  Value r = binary(op, a, b, w);
  if (!w.empty()) diagnostics.warn(std::move(w));
  return r;
}

}  // namespace r3d::lang
