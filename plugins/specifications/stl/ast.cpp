#include "ast.hpp"

#include "lexer.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mfal::plugins::stl {

ExprPtr make_constant(double value) {
  auto e = std::make_shared<Expr>();
  e->op = Expr::Op::Constant;
  e->value = value;
  return e;
}

ExprPtr make_signal(size_t column, std::string name) {
  auto e = std::make_shared<Expr>();
  e->op = Expr::Op::Signal;
  e->signal = column;
  e->name = std::move(name);
  return e;
}

ExprPtr make_expr(Expr::Op op, ExprPtr lhs, ExprPtr rhs) {
  auto e = std::make_shared<Expr>();
  e->op = op;
  e->lhs = std::move(lhs);
  e->rhs = std::move(rhs);
  return e;
}

FormulaPtr make_compare(Formula::Rel rel, ExprPtr lhs, ExprPtr rhs) {
  auto f = std::make_shared<Formula>();
  f->op = Formula::Op::Compare;
  f->rel = rel;
  f->lhs = std::move(lhs);
  f->rhs = std::move(rhs);
  return f;
}

FormulaPtr make_formula(Formula::Op op, std::vector<FormulaPtr> args, Interval interval) {
  auto f = std::make_shared<Formula>();
  f->op = op;
  f->args = std::move(args);
  f->interval = interval;
  return f;
}

namespace {

// Binding strength, loosest first; a child printed where a stronger level
// is required gets parentheses.
enum ExprLevel { kSum = 1, kProduct, kSign, kAtom };
enum FormulaLevel { kImplies = 1, kOr, kAnd, kUntil, kUnary, kCompare };

// The shortest text that reads back as v, without an exponent for whole
// numbers a reader would write out (120, not 1.2e+02).
std::string number_text(double v) {
  char buf[32];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string name_text(const std::string &name) {
  bool plain = !name.empty() && !is_keyword(name) && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (char c : name) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (plain) return name;
  std::string q = "\"";
  for (char c : name) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

int level(const Expr &e) {
  switch (e.op) {
    case Expr::Op::Add:
    case Expr::Op::Sub: return kSum;
    case Expr::Op::Mul:
    case Expr::Op::Div: return kProduct;
    case Expr::Op::Neg: return kSign;
    case Expr::Op::Constant: return e.value < 0 || std::signbit(e.value) ? kSign : kAtom;
    default: return kAtom;
  }
}

std::string text_at(const Expr &e, int required) {
  std::string t = to_text(e);
  return level(e) < required ? "(" + t + ")" : t;
}

int level(const Formula &f) {
  switch (f.op) {
    case Formula::Op::Implies: return kImplies;
    case Formula::Op::Or: return kOr;
    case Formula::Op::And: return kAnd;
    case Formula::Op::Until: return kUntil;
    case Formula::Op::Compare: return kCompare;
    default: return kUnary;
  }
}

std::string text_at(const Formula &f, int required) {
  std::string t = to_text(f);
  return level(f) < required ? "(" + t + ")" : t;
}

std::string interval_text(const Interval &i) {
  if (i.whole()) return "";
  return "[" + std::to_string(i.lo) + "," + (i.hi == kUnbounded ? std::string("inf") : std::to_string(i.hi)) + "]";
}

}  // namespace

std::string to_text(const Expr &e) {
  switch (e.op) {
    case Expr::Op::Constant: return number_text(e.value);
    case Expr::Op::Signal: return name_text(e.name);
    case Expr::Op::Add: return text_at(*e.lhs, kSum) + " + " + text_at(*e.rhs, kProduct);
    case Expr::Op::Sub: return text_at(*e.lhs, kSum) + " - " + text_at(*e.rhs, kProduct);
    case Expr::Op::Mul: return text_at(*e.lhs, kProduct) + " * " + text_at(*e.rhs, kSign);
    case Expr::Op::Div: return text_at(*e.lhs, kProduct) + " / " + text_at(*e.rhs, kSign);
    case Expr::Op::Neg: return "-" + text_at(*e.lhs, kSign);
    case Expr::Op::Abs: return "abs(" + to_text(*e.lhs) + ")";
  }
  return "?";
}

std::string to_text(const Formula &f) {
  static const char *const kRel[] = {"<", "<=", ">", ">=", "=="};
  auto joined = [&](const char *word, int child_level) {
    std::string t;
    for (size_t i = 0; i < f.args.size(); ++i) t += (i ? word : "") + text_at(*f.args[i], child_level);
    return t;
  };
  switch (f.op) {
    case Formula::Op::Compare:
      return to_text(*f.lhs) + " " + kRel[static_cast<int>(f.rel)] + " " + to_text(*f.rhs);
    case Formula::Op::Not: return "not " + text_at(*f.args[0], kUnary);
    case Formula::Op::And: return joined(" and ", kAnd + 1);
    case Formula::Op::Or: return joined(" or ", kOr + 1);
    case Formula::Op::Implies:
      return text_at(*f.args[0], kImplies + 1) + " implies " + text_at(*f.args[1], kImplies);
    case Formula::Op::Always: return "always" + interval_text(f.interval) + " " + text_at(*f.args[0], kUnary);
    case Formula::Op::Eventually:
      return "eventually" + interval_text(f.interval) + " " + text_at(*f.args[0], kUnary);
    case Formula::Op::Until:
      return text_at(*f.args[0], kUntil + 1) + " until" + interval_text(f.interval) + " " +
             text_at(*f.args[1], kUntil);
  }
  return "?";
}

}  // namespace mfal::plugins::stl
