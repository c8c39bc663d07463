// The parser: accepted spellings and their normalised text, precedence and
// associativity, and errors that give the column and what was expected.
#include "lexer.hpp"
#include "spec.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using mfal::plugins::stl::FormulaError;
using mfal::plugins::stl::Spec;

const std::vector<std::string> kParserSignals = {"x", "y", "momentum"};

std::string normalised(const std::string &formula, double time_step = 0.5,
                       const std::vector<std::string> &signals = kParserSignals) {
  return Spec(formula, signals, time_step).text();
}

std::string error_of(const std::string &formula, double time_step = 0.0) {
  try {
    Spec(formula, kParserSignals, time_step);
  } catch (const FormulaError &e) {
    return e.what();
  }
  return "no error";
}

TEST(StlParser, NormalisedText) {
  EXPECT_EQ(normalised("G[0,400](abs(x)<=1 && abs(momentum)<1)"), "always[0,400] (abs(x) <= 1 and abs(momentum) < 1)");
  EXPECT_EQ(normalised("F x > 0 || !(y < 1)"), "eventually x > 0 or not y < 1");
  EXPECT_EQ(normalised("always[0s,2.5s] x > 0"), "always[0,5] x > 0");
  EXPECT_EQ(normalised("always[2,inf] x > 0"), "always[2,inf] x > 0");
  EXPECT_EQ(normalised("always[0,inf] x > 0"), "always x > 0");
  EXPECT_EQ(normalised("x > 0 U[1,3] y > 0 "), "x > 0 until[1,3] y > 0");
  EXPECT_EQ(normalised("-(x - 1) >= 2 * (y + 1)"), "-(x - 1) >= 2 * (y + 1)");
  EXPECT_EQ(normalised("x - (y - 1) > 0"), "x - (y - 1) > 0");
  EXPECT_EQ(normalised("(x - y) - 1 > 0"), "x - y - 1 > 0");
  EXPECT_EQ(normalised("x > 9 * pi / 180"), "x > 0.15707963267948966");
  EXPECT_EQ(normalised("x > -0.6 - 0.1"), "x > -0.7");
  EXPECT_EQ(normalised("x > 1e-5"), "x > 1e-05");
  EXPECT_EQ(normalised("x\n  >\t2"), "x > 2");
  // Whole numbers written out, as the ARCH thresholds read: 120, 4750, not 1.2e+02.
  EXPECT_EQ(normalised("x < 120 and y < 4750 and momentum > -3000"), "x < 120 and y < 4750 and momentum > -3000");
  EXPECT_EQ(normalised("x < 1e20"), "x < 1e+20");
}

TEST(StlParser, PrecedenceAndAssociativity) {
  // Unary operators bind tighter than and/or/until.
  EXPECT_EQ(normalised("not x > 0 and y > 0"), "not x > 0 and y > 0");
  EXPECT_EQ(normalised("always x > 0 or y > 0"), "always x > 0 or y > 0");
  EXPECT_EQ(normalised("always (x > 0 or y > 0)"), "always (x > 0 or y > 0)");
  // and binds tighter than or, or tighter than implies.
  EXPECT_EQ(normalised("x > 0 or y > 0 and x < 1"), "x > 0 or y > 0 and x < 1");
  EXPECT_EQ(normalised("(x > 0 or y > 0) and x < 1"), "(x > 0 or y > 0) and x < 1");
  EXPECT_EQ(normalised("x > 0 or y > 0 -> x < 1"), "x > 0 or y > 0 implies x < 1");
  // implies and until are right-associative.
  EXPECT_EQ(normalised("x > 1 -> y > 2 -> x < 0"), "x > 1 implies y > 2 implies x < 0");
  EXPECT_EQ(normalised("(x > 1 -> y > 2) -> x < 0"), "(x > 1 implies y > 2) implies x < 0");
  EXPECT_EQ(normalised("x > 1 U y > 2 U x < 0"), "x > 1 until y > 2 until x < 0");
  EXPECT_EQ(normalised("(x > 1 U y > 2) U x < 0"), "(x > 1 until y > 2) until x < 0");
  // until binds tighter than and.
  EXPECT_EQ(normalised("x > 1 and y > 2 until x < 0"), "x > 1 and y > 2 until x < 0");
  EXPECT_EQ(normalised("(x > 1 and y > 2) until x < 0"), "(x > 1 and y > 2) until x < 0");
}

TEST(StlParser, SignalNames) {
  // Quoted names reach signals that clash with keywords or hold odd characters.
  EXPECT_EQ(normalised("\"F\" > 0 and \"leg 0\" < 1", 0, {"F", "leg 0"}), "\"F\" > 0 and \"leg 0\" < 1");
  // pi is the constant unless the trace has a signal of that name.
  const Spec with_pi("pi > 3", {"pi"}, 0);
  const double row[] = {10};
  EXPECT_EQ(with_pi.robustness(row, 1, nullptr), 7);
}

TEST(StlParser, ErrorsGiveColumnAndExpectation) {
  struct Case {
    const char *formula;
    double time_step;
    const char *message;
  };
  const Case cases[] = {
      {"x <= ", 0, "formula:1:6: expected a signal, a number, 'abs', 'not', a temporal operator or '(', found the end of the formula"},
      {"always[0,400] (abs(x) <= 1 and abs(y) < 1", 0, "formula:1:42: expected ')' to close the '(' at column 15, found the end of the formula"},
      {"abs(x <= 1) > 0", 0, "formula:1:5: expected a numeric expression inside abs(), found the formula 'x <= 1'"},
      {"always x", 0, "formula:1:9: expected a comparison (<, <=, >, >=, ==) after the expression 'x', found the end of the formula"},
      {"speed > 1", 0, "formula:1:1: unknown signal 'speed'; the trace has x, y, momentum"},
      {"x > 0 and abs(velocity) < 1", 0, "formula:1:15: unknown signal 'velocity'; the trace has x, y, momentum"},
      {"always[0 4] x > 0", 0, "formula:1:10: expected ',' between the bounds of the interval, found '4'"},
      {"always[0,4 x > 0", 0, "formula:1:12: expected ']' to close the interval, found 'x'"},
      {"always[4,2] x > 0", 0, "formula:1:7: the interval is empty: from step 4 to step 2"},
      {"always[0,1.5] x > 0", 0, "formula:1:10: a bound in steps must be a whole number (write seconds as '1.5s')"},
      {"always[0s,2s] x > 0", 0, "formula:1:9: bounds in seconds need the trace's time step, and it is unknown"},
      {"always[0.1s,0.15s] x > 0", 0.2, "formula:1:7: the interval is empty: from step 1 to step 0"},
      {"always[inf,2] x > 0", 0, "formula:1:8: the lower bound must be finite"},
      {"eventually[-1,2] x > 0", 0, "formula:1:12: expected the lower bound (a number of steps, seconds like '2.5s', or 'inf'), found '-'"},
      {"x * y > 0", 0, "formula:1:3: a product needs a constant factor: 'x' and 'y' both depend on signals"},
      {"x / y > 0", 0, "formula:1:3: can only divide by a constant, not by 'y'"},
      {"x / (1 - 1) > 0", 0, "formula:1:3: division by zero"},
      {"x = 1", 0, "formula:1:3: expected a comparison operator; write '==' for equality"},
      {"x > 1 y", 0, "formula:1:7: expected an operator or the end of the formula, found 'y'"},
      {"x $ 1", 0, "formula:1:3: unexpected character '$'"},
      {"0 < x < 1", 0, "formula:1:7: comparisons do not chain: write 'a <= x and x <= b'"},
      {"(x > 1) + 1 > 0", 0, "formula:1:1: expected a numeric expression before '+', found the formula 'x > 1'"},
      {"x > 0 and\n  y >", 0, "formula:2:6: expected a signal, a number, 'abs', 'not', a temporal operator or '(', found the end of the formula"},
      {"\"x > 0", 0, "formula:1:1: unterminated quoted signal name"},
      {"x > 1e999", 0, "formula:1:5: number '1e999' is too large"},
      {"not x", 0, "formula:1:6: expected a comparison (<, <=, >, >=, ==) after the expression 'x', found the end of the formula"},
      {"x > 0 until", 0, "formula:1:12: expected a signal, a number, 'abs', 'not', a temporal operator or '(', found the end of the formula"},
      {"", 0, "formula:1:1: expected a signal, a number, 'abs', 'not', a temporal operator or '(', found the end of the formula"},
      {"abs x > 0", 0, "formula:1:5: expected '(' after 'abs', found 'x'"},
  };
  for (const auto &c : cases) EXPECT_EQ(error_of(c.formula, c.time_step), c.message) << c.formula;
}

TEST(StlParser, ColumnsCountCharactersNotBytes) {
  try {
    Spec("\"θ\" > 0 and y ≤ 1", {"θ", "y"}, 0);
    FAIL();
  } catch (const FormulaError &e) {
    EXPECT_STREQ(e.what(), "formula:1:15: unexpected character '≤'");
  }
}

TEST(StlParser, ErrorCarriesLineAndColumn) {
  try {
    Spec("x > 0 and\n  y > 0 or )", kParserSignals, 0);
    FAIL();
  } catch (const FormulaError &e) {
    EXPECT_EQ(e.line, 2u);
    EXPECT_EQ(e.column, 12u);
  }
}

}  // namespace
