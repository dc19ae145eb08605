// Values of the scene language: undef, bool, number, string, vector, range, function.
// Cheap to copy (strings, vectors and functions are shared and immutable).
#pragma once

#include "r3d/lang/ast.h"

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace r3d::lang {

class Value;
struct Scope;
using ValueList = std::vector<Value>;

// [begin : step : end], OpenSCAD's RangeType.
struct Range {
  double begin = 0, step = 1, end = 0;
  // Number of values (OpenSCAD's numValues: 0 for a range that goes the wrong way,
  // UINT32_MAX for an infinite one).
  std::uint32_t count() const;
  double at(std::uint32_t i) const { return begin + step * i; }
};

// A function literal with the scope it closes over.
struct FunctionValue {
  const Expr* literal = nullptr;   // ExprKind::function_literal (params, body)
  ExprPtr keep;                    // keeps the literal's tree alive
  std::shared_ptr<Scope> closure;
};

class Value {
 public:
  enum class Type { undef, boolean, number, string, vector, range, function };

  Value() = default;
  static Value boolean(bool b) { Value v; v.v_ = b; return v; }
  static Value number(double d) { Value v; v.v_ = d; return v; }
  static Value string(std::string s) { Value v; v.v_ = std::make_shared<const std::string>(std::move(s)); return v; }
  static Value vector(ValueList items);
  static Value range(Range r) { Value v; v.v_ = std::make_shared<const Range>(r); return v; }
  static Value function(FunctionValue f) { Value v; v.v_ = std::make_shared<const FunctionValue>(std::move(f)); return v; }

  Type type() const { return Type(v_.index()); }
  bool is_undef() const { return type() == Type::undef; }
  bool is_bool() const { return type() == Type::boolean; }
  bool is_number() const { return type() == Type::number; }
  bool is_string() const { return type() == Type::string; }
  bool is_vector() const { return type() == Type::vector; }
  bool is_range() const { return type() == Type::range; }
  bool is_function() const { return type() == Type::function; }

  bool as_bool() const { return std::get<bool>(v_); }
  double as_number() const { return std::get<double>(v_); }
  const std::string& as_string() const { return *std::get<StringPtr>(v_); }
  const ValueList& as_vector() const { return std::get<VectorPtr>(v_)->items; }
  // How many lists deep this one goes, itself included (0: not a list). Printing, comparing
  // and freeing a list recurse that deep, so the evaluator refuses lists nested too deep.
  std::uint32_t depth() const { return is_vector() ? std::get<VectorPtr>(v_)->depth : 0; }
  const Range& as_range() const { return *std::get<RangePtr>(v_); }
  const FunctionValue& as_function() const { return *std::get<FunctionPtr>(v_); }

  // OpenSCAD's truthiness: false, 0, "", [] and undef are false (nan and ranges are true).
  bool truthy() const;
  // A number, or nullopt-like failure: returns false when not a number.
  bool get_number(double& out) const;
  // [x, y] or [x, y, z] of numbers (z = default_z for two), OpenSCAD's getVec3.
  bool get_vec3(double& x, double& y, double& z, double default_z) const;

  // str(): strings raw, everything else as echo prints it.
  std::string to_str() const;
  // echo(): strings in double quotes (not escaped, as OpenSCAD 2021.01).
  std::string to_echo() const;
  // "undef", "bool", "number", "string", "vector", "range", "function" (for messages).
  const char* type_name() const;
  // The values a walk through this one meets, nested lists all the way (a string counts its
  // bytes), counted up to a little past `cap`: lists may share rows, so one made in n steps
  // can hold n * n numbers. What printing, comparing or an operator on it costs.
  std::uint64_t deep_count(std::uint64_t cap) const;

  friend bool operator==(const Value& a, const Value& b);
  friend bool operator!=(const Value& a, const Value& b) { return !(a == b); }

 private:
  using StringPtr = std::shared_ptr<const std::string>;
  struct List {
    ValueList items;
    std::uint32_t depth;
  };
  using VectorPtr = std::shared_ptr<const List>;
  using RangePtr = std::shared_ptr<const Range>;
  using FunctionPtr = std::shared_ptr<const FunctionValue>;
  std::variant<std::monostate, bool, double, StringPtr, VectorPtr, RangePtr, FunctionPtr> v_;
};

}  // namespace r3d::lang
