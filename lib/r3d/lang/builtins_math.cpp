// Math builtins, with OpenSCAD 2021.01's argument checks and warnings.
#include "r3d/math/degree_trig.h"
#include "r3d/lang/evaluator.h"
#include "r3d/lang/operators.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace r3d::lang {
namespace {

Value count_warning(FunctionCall& c) {
  c.warn(c.args.name + "() number of parameters does not match");
  return {};
}
Value convert_warning(FunctionCall& c) {
  c.warn(c.args.name + "() parameter could not be converted");
  return {};
}

template <double (*F)(double)>
Value unary_math(FunctionCall& c) {
  if (c.size() != 1) return count_warning(c);
  if (!c.arg(0).is_number()) return convert_warning(c);
  return Value::number(F(c.arg(0).as_number()));
}

double fabs_(double x) { return std::fabs(x); }
double sign_(double x) { return x < 0 ? -1.0 : (x > 0 ? 1.0 : 0.0); }
double round_(double x) { return std::round(x); }
double ceil_(double x) { return std::ceil(x); }
double floor_(double x) { return std::floor(x); }
double sqrt_(double x) { return std::sqrt(x); }
double exp_(double x) { return std::exp(x); }
double ln_(double x) { return std::log(x); }

Value b_atan2(FunctionCall& c) {
  if (c.size() != 2) return count_warning(c);
  if (!c.arg(0).is_number() || !c.arg(1).is_number()) return convert_warning(c);
  return Value::number(atan2_degrees(c.arg(0).as_number(), c.arg(1).as_number()));
}

Value b_pow(FunctionCall& c) {
  if (c.size() != 2) return count_warning(c);
  if (!c.arg(0).is_number() || !c.arg(1).is_number()) return convert_warning(c);
  return Value::number(std::pow(c.arg(0).as_number(), c.arg(1).as_number()));
}

Value b_log(FunctionCall& c) {
  if (c.size() != 1 && c.size() != 2) return count_warning(c);
  if (!c.arg(0).is_number()) return convert_warning(c);
  double base = 10.0, x = c.arg(0).as_number();
  if (c.size() == 2) {
    if (!c.arg(1).is_number()) return convert_warning(c);
    base = x;
    x = c.arg(1).as_number();
  }
  return Value::number(std::log(x) / std::log(base));
}

bool value_less(const Value& a, const Value& b) {
  Diagnostics ignored;  // incomparable values are not less (min, max, sort)
  return binary_op(Op::lt, a, b, ignored).truthy();
}

Value min_max(FunctionCall& c, bool is_min) {
  if (c.size() == 0) return count_warning(c);
  const Value& v0 = c.arg(0);
  if (c.size() == 1 && v0.is_vector() && !v0.as_vector().empty()) {
    c.ev.step_through(c.args.loc, v0);  // lists compare element by element
    const auto& v = v0.as_vector();
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (is_min ? value_less(v[i], v[best]) : value_less(v[best], v[i])) best = i;
    }
    return v[best];
  }
  if (!v0.is_number()) return convert_warning(c);
  double r = v0.as_number();
  for (std::size_t i = 1; i < c.size(); ++i) {
    if (!c.arg(i).is_number()) return convert_warning(c);
    const double x = c.arg(i).as_number();
    if (is_min ? x < r : x > r) r = x;
  }
  return Value::number(r);
}
Value b_min(FunctionCall& c) { return min_max(c, true); }
Value b_max(FunctionCall& c) { return min_max(c, false); }

Value b_norm(FunctionCall& c) {
  if (c.size() != 1) return count_warning(c);
  if (!c.arg(0).is_vector()) return {};
  double sum = 0;
  for (const auto& v : c.arg(0).as_vector()) {
    if (!v.is_number()) {
      c.warn("Incorrect arguments to norm()");
      return {};
    }
    sum += v.as_number() * v.as_number();
  }
  return Value::number(std::sqrt(sum));
}

Value b_cross(FunctionCall& c) {
  if (c.size() != 2) {
    c.warn("Invalid number of parameters for cross()");
    return {};
  }
  if (!c.arg(0).is_vector() || !c.arg(1).is_vector()) {
    c.warn("Invalid type of parameters for cross()");
    return {};
  }
  const auto& a = c.arg(0).as_vector();
  const auto& b = c.arg(1).as_vector();
  auto num = [](const Value& v) { return v.is_number() ? v.as_number() : 0.0; };
  if (a.size() == 2 && b.size() == 2) return Value::number(num(a[0]) * num(b[1]) - num(a[1]) * num(b[0]));
  if (a.size() != 3 || b.size() != 3) {
    c.warn("Invalid vector size of parameter for cross()");
    return {};
  }
  for (int i = 0; i < 3; ++i) {
    if (!a[i].is_number() || !b[i].is_number()) {
      c.warn("Invalid value in parameter vector for cross()");
      return {};
    }
    if (std::isnan(a[i].as_number()) || std::isnan(b[i].as_number())) {
      c.warn("Invalid value (NaN) in parameter vector for cross()");
      return {};
    }
    if (std::isinf(a[i].as_number()) || std::isinf(b[i].as_number())) {
      c.warn("Invalid value (INF) in parameter vector for cross()");
      return {};
    }
  }
  const double x = num(a[1]) * num(b[2]) - num(a[2]) * num(b[1]);
  const double y = num(a[2]) * num(b[0]) - num(a[0]) * num(b[2]);
  const double z = num(a[0]) * num(b[1]) - num(a[1]) * num(b[0]);
  return Value::vector({Value::number(x), Value::number(y), Value::number(z)});
}

// CPython's hash of a double modulo 2^31 - 1, which OpenSCAD uses to turn a rands() seed
// into the Mersenne Twister's seed (integers map to themselves).
std::int32_t hash_double(double v) {
  constexpr int kBits = 31;
  constexpr std::uint32_t kModulus = (std::uint32_t(1) << kBits) - 1;
  if (!std::isfinite(v)) {
    if (std::isinf(v)) return v > 0 ? 314159 : -314159;
    return 0;
  }
  int e;
  double m = std::frexp(v, &e);
  int sign = 1;
  if (m < 0) {
    sign = -1;
    m = -m;
  }
  std::uint32_t x = 0;
  while (m != 0) {
    x = ((x << 28) & kModulus) | x >> (kBits - 28);
    m *= 268435456.0;  // 2^28
    e -= 28;
    const auto y = static_cast<std::uint32_t>(m);
    m -= y;
    x += y;
    if (x >= kModulus) x -= kModulus;
  }
  e = e >= 0 ? e % kBits : kBits - 1 - ((-1 - e) % kBits);
  x = ((x << e) & kModulus) | x >> (kBits - e);
  x = x * std::uint32_t(sign);
  return static_cast<std::int32_t>(x);
}

Value b_rands(FunctionCall& c) {
  if (c.size() != 3 && c.size() != 4) return count_warning(c);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!c.arg(i).is_number()) return {};
  double lo = c.arg(0).as_number(), hi = c.arg(1).as_number();
  if (!std::isfinite(lo)) {
    c.warn("rands() range min cannot be infinite");
    lo = -std::numeric_limits<double>::max() / 2;
  }
  if (!std::isfinite(hi)) {
    c.warn("rands() range max cannot be infinite");
    hi = std::numeric_limits<double>::max() / 2;
  }
  if (hi < lo) std::swap(lo, hi);
  double count = std::fabs(c.arg(2).as_number());
  if (!std::isfinite(count)) {
    c.warn("rands() cannot create an infinite number of results");
    count = 1;
  }
  if (count > 1e8) {
    c.warn("rands() cannot create more than 100000000 results");
    return {};
  }
  const auto n = static_cast<std::size_t>(count);
  // EvalOptions::max_steps: the list counts by its length once made (call_builtin); one too
  // long for the steps left is refused before it is made (44 million numbers took 1.8 GB).
  if (n > c.ev.steps_left()) c.ev.step(c.args.loc, n);
  std::mt19937& rng = c.ev.rng();
  if (c.size() == 4) rng.seed(static_cast<std::uint32_t>(hash_double(c.arg(3).as_number())));
  ValueList out;
  out.reserve(n);
  if (lo >= hi) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(Value::number(lo));
  } else {
    std::uniform_real_distribution<double> dist(lo, hi);
    for (std::size_t i = 0; i < n; ++i) out.push_back(Value::number(dist(rng)));
  }
  return Value::vector(std::move(out));
}

}  // namespace

void add_math_functions(Builtins& b) {
  auto& f = b.functions;
  f["abs"] = unary_math<fabs_>;
  f["sign"] = unary_math<sign_>;
  f["sin"] = unary_math<sin_degrees>;
  f["cos"] = unary_math<cos_degrees>;
  f["tan"] = unary_math<tan_degrees>;
  f["asin"] = unary_math<asin_degrees>;
  f["acos"] = unary_math<acos_degrees>;
  f["atan"] = unary_math<atan_degrees>;
  f["atan2"] = b_atan2;
  f["round"] = unary_math<round_>;
  f["ceil"] = unary_math<ceil_>;
  f["floor"] = unary_math<floor_>;
  f["sqrt"] = unary_math<sqrt_>;
  f["exp"] = unary_math<exp_>;
  f["ln"] = unary_math<ln_>;
  f["log"] = b_log;
  f["pow"] = b_pow;
  f["min"] = b_min;
  f["max"] = b_max;
  f["norm"] = b_norm;
  f["cross"] = b_cross;
  f["rands"] = b_rands;
}

}  // namespace r3d::lang
