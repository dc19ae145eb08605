// String, list and type builtins (OpenSCAD 2021.01 semantics, including its warnings).
#include "r3d/lang/evaluator.h"
#include "r3d/lang/utf8.h"
#include "r3d/math/saturate.h"

#include <cmath>

namespace r3d::lang {
namespace {

Value count_warning(FunctionCall& c) {
  c.warn(c.args.name + "() number of parameters does not match");
  return {};
}

Value b_len(FunctionCall& c) {
  if (c.size() != 1) return count_warning(c);
  const Value& v = c.arg(0);
  if (v.is_vector()) return Value::number(double(v.as_vector().size()));
  if (v.is_string()) return Value::number(double(utf8_length(v.as_string())));
  c.warn("len() parameter could not be converted");
  return {};
}

Value b_concat(FunctionCall& c) {
  ValueList out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Value& v = c.arg(i);
    if (v.is_vector()) out.insert(out.end(), v.as_vector().begin(), v.as_vector().end());
    else out.push_back(v);
  }
  return Value::vector(std::move(out));
}

bool get_vec2(const Value& v, double& a, double& b) {
  if (!v.is_vector() || v.as_vector().size() != 2) return false;
  const auto& e = v.as_vector();
  if (!e[0].is_number() || !e[1].is_number()) return false;
  a = e[0].as_number();
  b = e[1].as_number();
  return true;
}

Value b_lookup(FunctionCall& c) {
  if (c.size() != 2) return count_warning(c);
  if (!c.arg(0).is_number() || !std::isfinite(c.arg(0).as_number())) {
    c.ev.step_through(c.args.loc, c.arg(0));  // printed
    c.warn("lookup(" + c.arg(0).to_echo() + ", ...) first argument is not a number");
    return {};
  }
  const double p = c.arg(0).as_number();
  if (!c.arg(1).is_vector()) return {};
  const auto& table = c.arg(1).as_vector();
  double low_p, low_v, high_p, high_v;
  if (table.empty() || !table[0].is_vector() || table[0].as_vector().size() < 2 ||
      !get_vec2(table[0], low_p, low_v))
    return {};
  high_p = low_p;
  high_v = low_v;
  for (std::size_t i = 1; i < table.size(); ++i) {
    double tp, tv;
    if (!get_vec2(table[i], tp, tv)) continue;
    if (tp <= p && (tp > low_p || low_p > p)) {
      low_p = tp;
      low_v = tv;
    }
    if (tp >= p && (tp < high_p || high_p < p)) {
      high_p = tp;
      high_v = tv;
    }
  }
  if (p <= low_p) return Value::number(high_v);
  if (p >= high_p) return Value::number(low_v);
  const double f = (p - low_p) / (high_p - low_p);
  return Value::number(high_v * f + low_v * (1 - f));
}

Value b_str(FunctionCall& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += c.arg(i).to_str();
  return Value::string(std::move(s));
}

void append_chr(const Value& v, std::string& out) {
  auto code = [&](double d) {
    if (!std::isfinite(d)) return;
    const long long cp = saturate<long long>(d);
    if (cp > 0 && cp < 0x110000 && !(cp >= 0xd800 && cp < 0xe000)) out += utf8_encode(unsigned(cp));
  };
  switch (v.type()) {
    case Value::Type::number: code(v.as_number()); break;
    case Value::Type::vector:
      for (const auto& e : v.as_vector()) append_chr(e, out);
      break;
    case Value::Type::range: {
      const Range& r = v.as_range();
      const std::uint32_t n = r.count();
      if (n < 10000)
        for (std::uint32_t i = 0; i < n; ++i) code(r.at(i));
      break;
    }
    default: break;
  }
}

Value b_chr(FunctionCall& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.ev.step_through(c.args.loc, c.arg(i));  // nested lists all the way, codes or not
    append_chr(c.arg(i), s);
  }
  return Value::string(std::move(s));
}

Value b_ord(FunctionCall& c) {
  if (c.size() == 0) return {};
  if (c.size() > 1) {
    c.warn("ord() called with " + std::to_string(c.size()) + " arguments, only 1 argument expected");
    return {};
  }
  if (!c.arg(0).is_string()) {
    c.ev.step_through(c.args.loc, c.arg(0));  // printed
    c.warn("ord() argument " + c.arg(0).to_echo() + " is not of type string");
    return {};
  }
  const std::string& s = c.arg(0).as_string();
  if (s.empty()) return {};
  return Value::number(double(utf8_decode_first(s)));
}

// ---- search() ----

ValueList search_string_in_string(const std::string& find, const std::string& table, unsigned num) {
  ValueList ret;
  const auto fc = utf8_chars(find);
  const auto tc = utf8_chars(table);
  for (const auto& f : fc) {
    unsigned matches = 0;
    ValueList res;
    for (std::size_t j = 0; j < tc.size(); ++j) {
      if (f != tc[j]) continue;
      ++matches;
      if (num == 1) {
        ret.push_back(Value::number(double(j)));
        break;
      }
      res.push_back(Value::number(double(j)));
      if (num > 1 && matches >= num) break;
    }
    if (num == 0 || num > 1) ret.push_back(Value::vector(std::move(res)));
  }
  return ret;
}

ValueList search_string_in_vector(FunctionCall& c, const std::string& find, const ValueList& table, unsigned num,
                                  unsigned col) {
  ValueList ret;
  for (const auto& f : utf8_chars(find)) {
    unsigned matches = 0;
    ValueList res;
    for (std::size_t j = 0; j < table.size(); ++j) {
      const bool row_ok = table[j].is_vector() && table[j].as_vector().size() > col;
      if (!row_ok) {
        c.ev.step_through(c.args.loc, table[j]);  // printed
        c.warn("Invalid entry in search vector at index " + std::to_string(j) +
               ", required number of values in the entry: " + std::to_string(col + 1) +
               ". Invalid entry: " + table[j].to_echo());
        return {};
      }
      const Value& e = table[j].as_vector()[col];
      // OpenSCAD compares with the first character of the entry's string form (a list's is
      // "[", whatever it holds: not printed, it may be huge).
      const std::string text = e.is_vector() ? std::string("[") : e.to_str();
      const std::string first = text.empty() ? std::string() : utf8_chars(text)[0];
      if (f != first) continue;
      ++matches;
      if (num == 1) {
        ret.push_back(Value::number(double(j)));
        break;
      }
      res.push_back(Value::number(double(j)));
      if (num > 1 && matches >= num) break;
    }
    if (matches == 0) c.warn("search term not found: \"" + f + "\"");
    if (num == 0 || num > 1) ret.push_back(Value::vector(std::move(res)));
  }
  return ret;
}

bool search_match(const Value& find, const Value& entry, unsigned col) {
  if (col == 0 && find == entry) return true;
  return entry.is_vector() && col < entry.as_vector().size() && find == entry.as_vector()[col];
}

Value b_search(FunctionCall& c) {
  if (c.size() < 2) return count_warning(c);
  const Value& find = c.arg(0);
  const Value& table = c.arg(1);
  auto to_uint = [](const Value& v) -> unsigned {
    if (!v.is_number() || !(v.as_number() >= 0)) return 0;
    return v.as_number() > 4e9 ? 4000000000u : unsigned(v.as_number());
  };
  const unsigned num = c.size() > 2 ? to_uint(c.arg(2)) : 1;
  const unsigned col = c.size() > 3 ? to_uint(c.arg(3)) : 0;
  static const ValueList kEmpty;
  const ValueList& rows = table.is_vector() ? table.as_vector() : kEmpty;
  // EvalOptions::max_steps: each term meets each row (and may match them all).
  const double terms = find.is_vector() ? double(find.as_vector().size()) : find.is_string() ? double(find.as_string().size()) : 1;
  const double against = table.is_string() ? double(table.as_string().size()) : double(rows.size());
  c.ev.step(c.args.loc, saturate<std::uint64_t>(terms * against));
  ValueList ret;
  if (find.is_number()) {
    unsigned matches = 0;
    for (std::size_t j = 0; j < rows.size(); ++j) {
      if (!search_match(find, rows[j], col)) continue;
      ret.push_back(Value::number(double(j)));
      if (num != 0 && ++matches >= num) break;
    }
  } else if (find.is_string()) {
    if (table.is_string()) ret = search_string_in_string(find.as_string(), table.as_string(), num);
    else ret = search_string_in_vector(c, find.as_string(), rows, num, col);
  } else if (find.is_vector()) {
    for (const auto& f : find.as_vector()) {
      unsigned matches = 0;
      ValueList res;
      for (std::size_t j = 0; j < rows.size(); ++j) {
        if (!search_match(f, rows[j], col)) continue;
        ++matches;
        if (num == 1) {
          ret.push_back(Value::number(double(j)));
          break;
        }
        res.push_back(Value::number(double(j)));
        if (num > 1 && matches >= num) break;
      }
      if ((num == 1 && matches == 0) || num == 0 || num > 1) ret.push_back(Value::vector(std::move(res)));
    }
  } else {
    return {};
  }
  return Value::vector(std::move(ret));
}

// ---- types, versions, modules ----

Value type_test(FunctionCall& c, Value::Type t) {
  if (c.size() != 1) return count_warning(c);
  const Value& v = c.arg(0);
  if (t == Value::Type::number) return Value::boolean(v.is_number() && !std::isnan(v.as_number()));
  return Value::boolean(v.type() == t);
}
Value b_is_undef(FunctionCall& c) { return type_test(c, Value::Type::undef); }
Value b_is_num(FunctionCall& c) { return type_test(c, Value::Type::number); }
Value b_is_string(FunctionCall& c) { return type_test(c, Value::Type::string); }
Value b_is_list(FunctionCall& c) { return type_test(c, Value::Type::vector); }
Value b_is_bool(FunctionCall& c) { return type_test(c, Value::Type::boolean); }
Value b_is_function(FunctionCall& c) { return type_test(c, Value::Type::function); }

Value b_version(FunctionCall&) { return Value::vector({Value::number(2021), Value::number(1), Value::number(0)}); }

Value b_version_num(FunctionCall& c) {
  Value v = c.size() == 0 ? b_version(c) : c.arg(0);
  double y, m, d;
  if (!v.get_vec3(y, m, d, 0)) return {};
  return Value::number(y * 10000 + m * 100 + d);
}

Value b_parent_module(FunctionCall& c) {
  const auto& stack = c.ev.module_stack();
  double d = 1;
  if (c.size() == 1) {
    if (!c.arg(0).is_number()) return {};
    d = c.arg(0).as_number();
  } else if (c.size() > 1) {
    return count_warning(c);
  }
  const double n = std::trunc(d);
  if (n < 0) {
    c.warn("Negative parent module index (" + Value::number(n).to_echo() + ") not allowed");
    return {};
  }
  if (n >= double(stack.size())) {
    c.warn("Parent module index (" + Value::number(n).to_echo() +
           ") greater than the number of modules on the stack");
    return {};
  }
  return Value::string(stack[stack.size() - 1 - std::size_t(n)]);
}

}  // namespace

void add_list_functions(Builtins& b) {
  auto& f = b.functions;
  f["len"] = b_len;
  f["concat"] = b_concat;
  f["lookup"] = b_lookup;
  f["str"] = b_str;
  f["chr"] = b_chr;
  f["ord"] = b_ord;
  f["search"] = b_search;
  f["is_undef"] = b_is_undef;
  f["is_num"] = b_is_num;
  f["is_string"] = b_is_string;
  f["is_list"] = b_is_list;
  f["is_bool"] = b_is_bool;
  f["is_function"] = b_is_function;
  f["version"] = b_version;
  f["version_num"] = b_version_num;
  f["parent_module"] = b_parent_module;
}

}  // namespace r3d::lang
