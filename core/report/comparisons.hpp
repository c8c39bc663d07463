// The comparisons a specification's predicate texts make ("y5 - y4 <=
// 4e+01", "abs(Pos - Ref) > 0.005 + 0.03 * abs(Ref)"), each side an
// arithmetic expression over a trace's signals and constants, so a chart
// can draw what the specification compares against what it compares it
// with. Read from the text alone, whatever the specification plugin: a
// side the report cannot read (a function other than abs, a name that is
// no signal) leaves its comparison out, and the report says nothing it
// cannot derive.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// + - * /, unary minus, abs(...) and parentheses over numbers and signals
// (a name that is no identifier in double quotes, as the STL plugin writes
// it: "\"leg 0\"").
class Expression {
 public:
  // Nothing when `tokens` is not one whole expression over `signals`.
  static std::optional<Expression> parse(const std::vector<std::string> &tokens, const std::vector<std::string> &signals);
  const std::string &text() const { return text_; }  // its tokens, spaced: "abs(Pos - Ref)"
  bool constant() const { return signals_.empty(); }
  const std::vector<size_t> &signals() const { return signals_; }  // indices into the signal names, once each
  // Its value on one row of the trace's signal values.
  double value(const std::vector<double> &row) const;
  // A lone signal ("x") or its absolute value ("abs(x)"): what a signal's
  // own chart can mark a constant bound on (both signs under abs).
  struct LoneSignal {
    size_t signal;
    bool absolute;
  };
  std::optional<LoneSignal> lone_signal() const;

 private:
  struct Node {
    enum class Kind { number, signal, add, subtract, multiply, divide, negate, abs } kind;
    double number = 0;
    size_t signal = 0, a = 0, b = 0;  // children: indices of earlier nodes
  };
  std::vector<Node> nodes_;  // children before parents; the last is the root
  std::vector<size_t> signals_;
  std::string text_;
  friend class ExpressionParser;
};

struct Comparison {
  Expression read;      // the side that reads more signals (the left one on a tie)
  Expression bound;     // what it is compared with
  std::string op;       // as seen from `read`: "<", "<=", ">", ">="
  size_t predicate = 0; // index of the predicate text it is in
};

// Every comparison of the predicates with one side over `signals`, in text order.
std::vector<Comparison> comparisons(const std::vector<std::string> &predicates, const std::vector<std::string> &signals);

}  // namespace mfal::campaign
