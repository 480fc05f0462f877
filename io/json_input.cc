#include "vic/io/json_input.h"

#include <cmath>

#include "vic/io/input_error.h"

namespace vic::io {

JsonInput::JsonInput(const std::string& text, std::string file) : file_(std::move(file)) {
  try {
    root_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file_, "", std::string("malformed JSON: ") + e.what());
  }
}

const nlohmann::json& JsonInput::Get(const nlohmann::json& node, const char* key,
                                     const std::string& path) const {
  if (!node.is_object() || !node.contains(key))
    throw InputError(file_, path + key, "missing field");
  return node.at(key);
}

namespace {

std::string Found(const nlohmann::json& v) {
  return std::string(", found ") + (v.is_number() ? "a number" : v.type_name());
}

}  // namespace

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

}  // namespace vic::io
