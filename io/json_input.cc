#include "vic/io/json_input.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "vic/io/input_error.h"

namespace vic::io {

namespace {

// The token that ends at `*i` of `text` (where the parser stopped: the last
// character it read), as a message quotes it; `*i` moves to its start.
std::string Token(const std::string& text, std::size_t* i) {
  constexpr std::size_t kLongest = 40;
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  const unsigned char c = static_cast<unsigned char>(text[*i]);
  if (c == '"' && *i > 0) {  // the closing quote of a string read whole
    std::size_t open = *i - 1;
    while (open > 0 && !(text[open] == '"' && text[open - 1] != '\\')) --open;
    if (text[open] == '"') {
      const std::string s = text.substr(open, *i - open + 1);
      *i = open;
      return "string " + (s.size() > kLongest ? s.substr(0, kLongest) + "...\"" : s);
    }
  }
  // A misspelt literal ("tru}") stops the parser after the word: the word is
  // what is unexpected, unless it is a literal or a number itself.
  if (!word(text[*i]) && *i > 0 && word(text[*i - 1])) {
    std::size_t begin = *i - 1;
    while (begin > 0 && word(text[begin - 1])) --begin;
    const std::string w = text.substr(begin, *i - begin);
    if (w != "true" && w != "false" && w != "null" &&
        !std::isdigit(static_cast<unsigned char>(w[0]))) {
      *i = begin;
      return "'" + w.substr(0, kLongest) + "'";
    }
  }
  if (word(text[*i])) {  // a word: an unquoted name
    std::size_t begin = *i, end = *i;
    while (begin > 0 && word(text[begin - 1])) --begin;
    while (end + 1 < text.size() && word(text[end + 1])) ++end;
    *i = begin;
    return "'" + text.substr(begin, std::min(end - begin + 1, kLongest)) + "'";
  }
  if (c >= 0x20 && c < 0x7f) return std::string("'") + text[*i] + "'";
  if (c == '\n') return "line break";
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", c);
  return std::string("byte ") + hex;
}

// Why `text` is not JSON, in this reader's terms, given the 1-based offset
// `byte` of the character where the parser stopped (0: unknown).
InputError MalformedJson(const std::string& file, const std::string& text, std::size_t byte) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    return InputError(file, "", "empty, expected a JSON object");
  }
  if (byte == 0) return InputError(file, "", "malformed JSON");
  std::size_t i = std::min(byte - 1, text.size());  // text.size(): past the end
  const std::string token = i < text.size() ? Token(text, &i) : "";
  const std::size_t line_start = i == 0 ? 0 : text.rfind('\n', i - 1) + 1;  // npos + 1 = 0
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(i), '\n');
  const std::string where =
      "line " + std::to_string(line) + ", column " + std::to_string(i - line_start + 1) +
      (i == text.size() ? " (the end)" : " (byte " + std::to_string(i + 1) + ")");
  if (i == text.size()) {
    return InputError(file, where,
                      "malformed JSON: the text ends inside a value (an object, array or "
                      "string is not closed)");
  }
  return InputError(file, where,
                    "malformed JSON: unexpected " + token +
                        ", expected JSON (names and strings in double quotes, members and "
                        "elements separated by commas, numbers, true, false or null)");
}

std::string Found(const nlohmann::json& v) {
  return std::string(", found ") + (v.is_number() ? "a number" : v.type_name());
}

}  // namespace

JsonInput::JsonInput(const std::string& text, std::string file) : file_(std::move(file)) {
  try {
    root_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw MalformedJson(file_, text, e.byte);
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError(file_, "", "malformed JSON: a number beyond the range of a double");
  } catch (const nlohmann::json::exception&) {
    throw MalformedJson(file_, text, 0);
  }
}

const nlohmann::json& JsonInput::Get(const nlohmann::json& node, const char* key,
                                     const std::string& path) const {
  if (!node.is_object()) {
    const std::string at = path.empty() ? "" : path.substr(0, path.size() - 1);
    throw InputError(file_, at,
                     std::string("expected an object with a field ") + key + Found(node));
  }
  if (!node.contains(key)) throw InputError(file_, path + key, "missing field");
  return node.at(key);
}

double JsonInput::Number(const nlohmann::json& node, const char* key,
                         const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (!v.is_number()) throw InputError(file_, path + key, "expected a number" + Found(v));
  return v.get<double>();
}

double JsonInput::NumberOrNull(const nlohmann::json& node, const char* key,
                               const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) throw InputError(file_, path + key, "expected a number or null" + Found(v));
  return v.get<double>();
}

long JsonInput::Integer(const nlohmann::json& node, const char* key,
                        const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (!v.is_number_integer())
    throw InputError(file_, path + key, "expected a whole number" + Found(v));
  return v.get<long>();
}

bool JsonInput::Bool(const nlohmann::json& node, const char* key, const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (!v.is_boolean()) throw InputError(file_, path + key, "expected true or false" + Found(v));
  return v.get<bool>();
}

std::string JsonInput::String(const nlohmann::json& node, const char* key,
                              const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (!v.is_string()) throw InputError(file_, path + key, "expected a string" + Found(v));
  return v.get<std::string>();
}

const nlohmann::json& JsonInput::Array(const nlohmann::json& node, const char* key,
                                       const std::string& path) const {
  const nlohmann::json& v = Get(node, key, path);
  if (!v.is_array()) throw InputError(file_, path + key, "expected an array" + Found(v));
  return v;
}

}  // namespace vic::io
