#include "lexer.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace mfal::plugins::stl {

FormulaError::FormulaError(size_t line_, size_t column_, const std::string &message)
    : std::invalid_argument("formula:" + std::to_string(line_) + ":" + std::to_string(column_) + ": " + message),
      line(line_),
      column(column_) {}

bool is_keyword(std::string_view word) {
  static constexpr std::array<std::string_view, 11> kWords = {
      "not", "and", "or", "implies", "always", "eventually", "until", "G", "F", "U", "abs"};
  for (auto w : kWords)
    if (w == word) return true;
  return false;
}

namespace {

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF), 0 if there is none.
size_t utf8_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned b = byte(i);
  auto cont = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return byte(k) >= lo && byte(k) <= hi; };
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (b == 0xE0) return cont(i + 1, 0xA0) && cont(i + 2) ? 3 : 0;
  if (b == 0xED) return cont(i + 1, 0x80, 0x9F) && cont(i + 2) ? 3 : 0;
  if (b >= 0xE1 && b <= 0xEF) return cont(i + 1) && cont(i + 2) ? 3 : 0;
  if (b == 0xF0) return cont(i + 1, 0x90) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (b >= 0xF1 && b <= 0xF3) return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (b == 0xF4) return cont(i + 1, 0x80, 0x8F) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  return 0;
}

// Refuses a formula that is not UTF-8, naming the first bad byte (messages
// quote the formula, and they must stay valid text).
void require_utf8(std::string_view text) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < text.size();) {
    const size_t n = utf8_length(text, i);
    if (n == 0) {
      static const char *hex = "0123456789ABCDEF";
      const unsigned b = static_cast<unsigned char>(text[i]);
      throw FormulaError(line, column, std::string("byte 0x") + hex[b >> 4] + hex[b & 15] +
                                           " is not UTF-8 text (formulas are UTF-8)");
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

}  // namespace

std::vector<Token> tokenize(std::string_view text) {
  require_utf8(text);
  std::vector<Token> out;
  size_t i = 0, line = 1, line_start = 0;
  // Columns count characters (UTF-8 code points), not bytes. Tokens come in
  // order, so the count continues from the last one: linear in the length.
  size_t counted_to = 0, counted = 1;
  auto col = [&](size_t pos) {
    if (counted_to < line_start) {
      counted_to = line_start;
      counted = 1;
    }
    for (; counted_to < pos; ++counted_to) counted += (static_cast<unsigned char>(text[counted_to]) & 0xC0) != 0x80;
    return counted;
  };
  while (true) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
      ++i;
    }
    Token tok;
    tok.line = line;
    tok.column = col(i);
    if (i == text.size()) {
      out.push_back(tok);
      return out;
    }
    const char c = text[i];
    if (ident_start(c)) {
      size_t j = i;
      while (j < text.size() && ident_char(text[j])) ++j;
      tok.kind = Token::Kind::Identifier;
      tok.text = std::string(text.substr(i, j - i));
      i = j;
    } else if (digit(c) || (c == '.' && i + 1 < text.size() && digit(text[i + 1]))) {
      size_t j = i;
      while (j < text.size() && digit(text[j])) ++j;
      if (j < text.size() && text[j] == '.') {
        ++j;
        while (j < text.size() && digit(text[j])) ++j;
      }
      // An exponent only when digits follow, so "2s" stays a number and a unit.
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && digit(text[k])) {
          while (k < text.size() && digit(text[k])) ++k;
          j = k;
        }
      }
      tok.kind = Token::Kind::Number;
      tok.text = std::string(text.substr(i, j - i));
      errno = 0;
      tok.number = std::strtod(tok.text.c_str(), nullptr);
      if (errno == ERANGE && std::isinf(tok.number))
        throw FormulaError(line, tok.column, "number '" + tok.text + "' is too large");
      i = j;
    } else if (c == '"') {
      size_t j = i + 1;
      std::string name;
      while (j < text.size() && text[j] != '"') {
        if (text[j] == '\\' && j + 1 < text.size() && (text[j + 1] == '"' || text[j + 1] == '\\')) ++j;
        if (text[j] == '\n') break;
        name += text[j++];
      }
      if (j >= text.size() || text[j] != '"') throw FormulaError(line, tok.column, "unterminated quoted signal name");
      tok.kind = Token::Kind::Quoted;
      tok.text = name;
      i = j + 1;
    } else {
      static constexpr std::array<std::string_view, 6> kPairs = {"<=", ">=", "==", "&&", "||", "->"};
      tok.kind = Token::Kind::Symbol;
      for (auto p : kPairs)
        if (text.substr(i, 2) == p) tok.text = std::string(p);
      if (tok.text.empty()) {
        if (std::string_view("()[],+-*/<>!=").find(c) == std::string_view::npos) {
          size_t j = i + 1;  // the whole UTF-8 sequence
          while (j < text.size() && (static_cast<unsigned char>(text[j]) & 0xC0) == 0x80) ++j;
          throw FormulaError(line, tok.column, "unexpected character '" + std::string(text.substr(i, j - i)) + "'");
        }
        tok.text = std::string(1, c);
      }
      i += tok.text.size();
    }
    out.push_back(std::move(tok));
  }
}

}  // namespace mfal::plugins::stl
