// Reading JSON documents with errors that point at the text:
// "file:line:column: message".
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mfal::config {

// Deepest nesting of arrays and objects a document may have.
inline constexpr size_t kMaxJsonDepth = 64;

// Parses `text`; `name` is what messages call it (usually the file path).
// Throws mfal::InputError "name:line:column: message", also for nesting
// deeper than kMaxJsonDepth and numbers beyond a double's range.
nlohmann::json parse_json(const std::string &text, const std::string &name);

// Reads and parses a file. Throws mfal::InputError "file: cannot read …" or
// "file:line:column: message".
nlohmann::json load_json_file(const std::filesystem::path &file);

// Line and column (both 1-based) of byte offset `offset` (0-based) in `text`.
struct TextPosition {
  size_t line;
  size_t column;
};
TextPosition text_position(const std::string &text, size_t offset);

}  // namespace mfal::config
