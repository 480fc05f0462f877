#include "vic/io/json_input.h"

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

}  // namespace vic::io
