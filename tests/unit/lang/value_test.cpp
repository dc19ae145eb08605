#include "r3d/lang/number_format.h"
#include "r3d/lang/operators.h"
#include "r3d/lang/value.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace r3d::lang;

TEST_CASE("numbers print as OpenSCAD 2021.01 prints them", "[lang][value]") {
  // Each expectation was produced by `openscad -o x.echo` (Debian's 2021.01).
  struct Case {
    double v;
    const char* s;
  };
  const Case cases[] = {
      {0, "0"},          {-0.0, "0"},          {1, "1"},
      {-1.5, "-1.5"},    {0.1, "0.1"},         {1.0 / 3, "0.333333"},
      {1000000, "1e+6"}, {123456, "123456"},   {1234567, "1.23457e+6"},
      {1234565, "1.23457e+6"},  // ties round away from zero (double-conversion)
      {1234575, "1.23458e+6"},  {123456.5, "123457"}, {999999.5, "1e+6"},
      {9999995, "1e+7"}, {99999.95, "99999.9"}, {0.0001, "0.0001"},
      {0.00001, "0.00001"}, {0.000001, "1e-6"}, {1.234e-6, "1.234e-6"},
      {1e21, "1e+21"},   {1e100, "1e+100"},   {-1e-100, "-1e-100"},
      {2.0 / 3 * 1e-7, "6.66667e-8"}, {5e-324, "4.94066e-324"}, {1.7976931348623157e308, "1.79769e+308"},
      {20210100, "2.02101e+7"}, {0.1 + 0.2, "0.3"}, {3.6288e6, "3.6288e+6"},
      {12345.678, "12345.7"}, {100000, "100000"}, {1e-5 * 3, "0.00003"},
  };
  for (const auto& c : cases) {
    INFO(c.s);
    CHECK(format_number(c.v) == c.s);
  }
  CHECK(format_number(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(format_number(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(format_number(std::nan("")) == "nan");
}

TEST_CASE("echo and str forms of values", "[lang][value]") {
  Value v = Value::vector({Value::number(1), Value::string("a"), Value::vector({}), Value(), Value::boolean(true)});
  CHECK(v.to_echo() == "[1, \"a\", [], undef, true]");
  CHECK(v.to_str() == "[1, \"a\", [], undef, true]");
  CHECK(Value::string("x\"y").to_echo() == "\"x\"y\"");  // OpenSCAD does not escape
  CHECK(Value::string("x").to_str() == "x");
  CHECK(Value::range({0, 2, 10}).to_echo() == "[0 : 2 : 10]");
}

TEST_CASE("truthiness and equality", "[lang][value]") {
  CHECK_FALSE(Value().truthy());
  CHECK_FALSE(Value::number(0).truthy());
  CHECK(Value::number(std::nan("")).truthy());  // OpenSCAD: nan is true
  CHECK_FALSE(Value::string("").truthy());
  CHECK(Value::string(" ").truthy());
  CHECK_FALSE(Value::vector({}).truthy());
  CHECK(Value::vector({Value::number(0)}).truthy());
  CHECK(Value::range({1, 1, 0}).truthy());
  CHECK(Value::number(1) != Value::boolean(true));
  CHECK(Value::vector({Value::number(1), Value::vector({Value::number(2)})}) ==
        Value::vector({Value::number(1), Value::vector({Value::number(2)})}));
  CHECK(Value::number(std::nan("")) != Value::number(std::nan("")));
  CHECK(Value() == Value());
}

TEST_CASE("ranges count values as OpenSCAD does", "[lang][value]") {
  CHECK(Range{0, 1, 3}.count() == 4);
  CHECK(Range{0, 0.3, 1}.count() == 4);
  CHECK(Range{0, 0.1, 1}.count() == 11);  // nextafter keeps the end despite rounding
  CHECK(Range{5, -1, 1}.count() == 5);
  CHECK(Range{1, 2, 0}.count() == 0);
  CHECK(Range{0, -1, 3}.count() == 0);
  CHECK(Range{2, 1, 2}.count() == 1);
}

TEST_CASE("operators: vector arithmetic and matrix products", "[lang][value]") {
  auto vec = [](std::initializer_list<double> xs) {
    ValueList l;
    for (double x : xs) l.push_back(Value::number(x));
    return Value::vector(l);
  };
  r3d::Diagnostics w;
  // The messages warned since the last look, without a place (the evaluator adds it).
  auto said = [&w, seen = std::size_t(0)]() mutable {
    std::vector<std::string> out;
    const std::vector<r3d::Diagnostic> all = w.all();
    for (; seen < all.size(); ++seen) {
      CHECK_FALSE(all[seen].loc.known());
      out.push_back(all[seen].message);
    }
    return out;
  };
  using Said = std::vector<std::string>;
  CHECK(binary_op(Op::add, vec({1, 2}), vec({1, 2, 3}), w) == vec({2, 4}));  // shorter length
  CHECK(binary_op(Op::mul, vec({1, 2}), vec({3, 4}), w) == Value::number(11));
  Value m = Value::vector({vec({1, 2}), vec({3, 4})});
  CHECK(binary_op(Op::mul, m, vec({1, 1}), w) == vec({3, 7}));
  CHECK(binary_op(Op::mul, vec({1, 1}), m, w) == vec({4, 6}));
  CHECK(binary_op(Op::mul, m, m, w) == Value::vector({vec({7, 10}), vec({15, 22})}));
  CHECK(binary_op(Op::div, Value::number(2), vec({1, 2}), w) == vec({2, 1}));
  CHECK(binary_op(Op::mod, Value::number(-5), Value::number(3), w) == Value::number(-2));
  CHECK(binary_op(Op::pow, Value::number(2), Value::number(10), w) == Value::number(1024));
  CHECK(said().empty());
  CHECK(binary_op(Op::add, Value::number(1), Value(), w).is_undef());
  CHECK(said() == Said{"undefined operation (number + undefined)"});
  CHECK(binary_op(Op::lt, vec({1, 2}), vec({1, 3}), w) == Value::boolean(true));
  CHECK(binary_op(Op::lt, Value::string("abc"), Value::string("abd"), w) == Value::boolean(true));
  CHECK(binary_op(Op::gt, Value::boolean(true), Value::boolean(false), w) == Value::boolean(true));
  CHECK(binary_op(Op::lt, Value::boolean(true), Value::number(2), w).is_undef());
  CHECK(said() == Said{"undefined operation (bool < number)"});
  CHECK(binary_op(Op::mul, vec({1, 2}), vec({1, 2, 3}), w).is_undef());
  CHECK(said() == Said{"vector*vector requires matching lengths (2 != 3)"});
  // A nested operation warns once, for the last element that did not fit.
  const Value words = Value::vector({Value::number(1), Value::string("a"), Value::boolean(true)});
  CHECK(binary_op(Op::add, words, words, w) == Value::vector({Value::number(2), Value(), Value()}));
  CHECK(said() == Said{"undefined operation (bool + bool)"});
  CHECK(unary_op(Op::neg, Value::string("a"), w).is_undef());
  CHECK(said() == Said{"undefined operation (-string)"});
}
