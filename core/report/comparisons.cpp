#include "report/comparisons.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace mfal::campaign {
namespace {

bool is_comparison(const std::string &t) { return t == "<" || t == "<=" || t == ">" || t == ">="; }

bool is_number(const std::string &t) { return !t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '.'); }

bool is_name(const std::string &t) { return !t.empty() && (std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_'); }

// Words of the logic around the comparisons (and temporal operators, whose
// bounds the tokenizer keeps with them): where an operand ends.
bool is_logic(const std::string &t) {
  static const std::set<std::string> words = {"and", "or", "not", "implies", "always", "eventually", "until", "G", "F", "U"};
  const std::string word = t.substr(0, t.find('['));
  return words.count(word) > 0;
}

// A quoted name's text, unescaped ("\"leg 0\"" is leg 0).
std::string unquoted(const std::string &t) {
  std::string out;
  for (size_t i = 1; i + 1 < t.size(); ++i) out += t[i] == '\\' ? t[++i] : t[i];
  return out;
}

// Names (quoted ones kept with their quotes), numbers (with exponents),
// two-character comparisons, and a temporal operator's bounds kept with it
// ("always[0,1000]").
std::vector<std::string> tokenize(const std::string &s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '"') {
      size_t j = i + 1;
      while (j < s.size() && s[j] != '"') j += s[j] == '\\' && j + 1 < s.size() ? 2 : 1;
      j = std::min(j + 1, s.size());
      out.push_back(s.substr(i, j - i));
      i = j;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      if (j < s.size() && s[j] == '[' && is_logic(s.substr(i, j - i))) {
        const size_t close = s.find(']', j);
        j = close == std::string::npos ? s.size() : close + 1;
      }
      out.push_back(s.substr(i, j - i));
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
          while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
          j = k;
        }
      }
      out.push_back(s.substr(i, j - i));
      i = j;
    } else if ((c == '<' || c == '>' || c == '=' || c == '!') && i + 1 < s.size() && s[i + 1] == '=') {
      out.push_back(s.substr(i, 2));
      i += 2;
    } else {
      out.push_back(std::string(1, c));
      ++i;
    }
  }
  return out;
}

std::string flipped(const std::string &op) {
  if (op == "<") return ">";
  if (op == "<=") return ">=";
  if (op == ">") return "<";
  return "<=";
}

}  // namespace

// Recursive descent: sum := product (('+' | '-') product)*;
// product := unary (('*' | '/') unary)*; unary := '-' unary | primary;
// primary := number | signal | abs '(' sum ')' | '(' sum ')'.
class ExpressionParser {
 public:
  ExpressionParser(const std::vector<std::string> &tokens, const std::vector<std::string> &signals)
      : t_(tokens), signals_(signals) {}

  std::optional<Expression> run() {
    if (t_.empty() || !sum() || at_ != t_.size()) return std::nullopt;
    std::sort(e_.signals_.begin(), e_.signals_.end());
    e_.signals_.erase(std::unique(e_.signals_.begin(), e_.signals_.end()), e_.signals_.end());
    for (size_t i = 0; i < t_.size(); ++i) {
      const std::string &tok = t_[i], prev = i ? t_[i - 1] : "(";
      const bool unary_before = prev == "-" && (i < 2 || t_[i - 2] == "(" || t_[i - 2] == "+" || t_[i - 2] == "-" ||
                                                t_[i - 2] == "*" || t_[i - 2] == "/");
      const bool tight = i == 0 || prev == "(" || tok == ")" || (tok == "(" && prev == "abs") || unary_before;
      e_.text_ += (tight ? "" : " ") + tok;
    }
    return e_;
  }

 private:
  using Kind = Expression::Node::Kind;
  bool next_is(const char *tok) const { return at_ < t_.size() && t_[at_] == tok; }
  size_t push(Expression::Node n) {
    e_.nodes_.push_back(n);
    return e_.nodes_.size() - 1;
  }
  std::optional<size_t> sum() {
    auto a = product();
    while (a && (next_is("+") || next_is("-"))) {
      const Kind k = t_[at_++] == "+" ? Kind::add : Kind::subtract;
      const auto b = product();
      if (!b) return std::nullopt;
      a = push({k, 0, 0, *a, *b});
    }
    return a;
  }
  std::optional<size_t> product() {
    auto a = unary();
    while (a && (next_is("*") || next_is("/"))) {
      const Kind k = t_[at_++] == "*" ? Kind::multiply : Kind::divide;
      const auto b = unary();
      if (!b) return std::nullopt;
      a = push({k, 0, 0, *a, *b});
    }
    return a;
  }
  std::optional<size_t> unary() {
    if (!next_is("-")) return primary();
    ++at_;
    const auto a = unary();
    if (!a) return std::nullopt;
    return push({Kind::negate, 0, 0, *a, 0});
  }
  std::optional<size_t> primary() {
    if (at_ >= t_.size()) return std::nullopt;
    const std::string &tok = t_[at_];
    if (is_number(tok)) {
      ++at_;
      char *end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end != tok.c_str() + tok.size()) return std::nullopt;
      return push({Kind::number, v, 0, 0, 0});
    }
    if (tok == "(" || tok == "abs") {
      const bool abs = tok == "abs";
      if (abs && (++at_, !next_is("("))) return std::nullopt;
      ++at_;
      const auto a = sum();
      if (!a || !next_is(")")) return std::nullopt;
      ++at_;
      return abs ? push({Kind::abs, 0, 0, *a, 0}) : a;
    }
    const bool quoted = tok.size() >= 2 && tok.front() == '"' && tok.back() == '"';
    const auto s = std::find(signals_.begin(), signals_.end(), quoted ? unquoted(tok) : tok);
    if (!(quoted || is_name(tok)) || s == signals_.end()) return std::nullopt;
    ++at_;
    const size_t index = static_cast<size_t>(s - signals_.begin());
    e_.signals_.push_back(index);
    return push({Kind::signal, 0, index, 0, 0});
  }

  const std::vector<std::string> &t_;
  const std::vector<std::string> &signals_;
  size_t at_ = 0;
  Expression e_;
};

std::optional<Expression> Expression::parse(const std::vector<std::string> &tokens, const std::vector<std::string> &signals) {
  return ExpressionParser(tokens, signals).run();
}

double Expression::value(const std::vector<double> &row) const {
  std::vector<double> v(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node &n = nodes_[i];
    switch (n.kind) {
      case Node::Kind::number: v[i] = n.number; break;
      case Node::Kind::signal: v[i] = n.signal < row.size() ? row[n.signal] : std::nan(""); break;
      case Node::Kind::add: v[i] = v[n.a] + v[n.b]; break;
      case Node::Kind::subtract: v[i] = v[n.a] - v[n.b]; break;
      case Node::Kind::multiply: v[i] = v[n.a] * v[n.b]; break;
      case Node::Kind::divide: v[i] = v[n.a] / v[n.b]; break;
      case Node::Kind::negate: v[i] = -v[n.a]; break;
      case Node::Kind::abs: v[i] = std::abs(v[n.a]); break;
    }
  }
  return v.back();
}

std::optional<Expression::LoneSignal> Expression::lone_signal() const {
  if (nodes_.empty() || nodes_.front().kind != Node::Kind::signal) return std::nullopt;
  if (nodes_.size() == 1) return LoneSignal{nodes_.front().signal, false};
  if (nodes_.size() == 2 && nodes_.back().kind == Node::Kind::abs) return LoneSignal{nodes_.front().signal, true};
  return std::nullopt;
}

std::vector<Comparison> comparisons(const std::vector<std::string> &predicates, const std::vector<std::string> &signals) {
  std::vector<Comparison> out;
  for (size_t p = 0; p < predicates.size(); ++p) {
    const auto t = tokenize(predicates[p]);
    for (size_t i = 0; i < t.size(); ++i) {
      if (!is_comparison(t[i])) continue;
      // Each operand runs out to the logic around it or to an unmatched parenthesis.
      size_t from = i;
      for (int depth = 0; from > 0; --from) {
        const std::string &tok = t[from - 1];
        if (tok == ")") ++depth;
        else if (tok == "(" && depth-- == 0) break;
        else if (depth == 0 && (is_logic(tok) || is_comparison(tok))) break;
      }
      size_t to = i + 1;
      for (int depth = 0; to < t.size(); ++to) {
        const std::string &tok = t[to];
        if (tok == "(") ++depth;
        else if (tok == ")" && depth-- == 0) break;
        else if (depth == 0 && (is_logic(tok) || is_comparison(tok))) break;
      }
      auto left = Expression::parse({t.begin() + static_cast<long>(from), t.begin() + static_cast<long>(i)}, signals);
      auto right = Expression::parse({t.begin() + static_cast<long>(i) + 1, t.begin() + static_cast<long>(to)}, signals);
      if (!left || !right || (left->constant() && right->constant())) continue;
      // The side that reads more signals is the one drawn ("abs(Pos - Ref)" against "0.005 + 0.03 * abs(Ref)").
      if (right->signals().size() > left->signals().size()) out.push_back({*right, *left, flipped(t[i]), p});
      else out.push_back({*left, *right, t[i], p});
    }
  }
  return out;
}

}  // namespace mfal::campaign
