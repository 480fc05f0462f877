#pragma once
// Reading a JSON file the program wrote (a certificate, a comparison): the
// one place that parses the text and looks up required fields, so that every
// reader reports a malformed file or a missing field the same way, naming the
// file and the field.

#include <nlohmann/json.hpp>
#include <string>

namespace vic::io {

class JsonInput {
 public:
  /// Parses `text`, read from `file` (used in messages only). Throws
  /// InputError(file, "line L, column C (byte B)", "malformed JSON: ...")
  /// saying what it found and what was expected if it is not JSON.
  JsonInput(const std::string& text, std::string file);

  /// The parsed document.
  const nlohmann::json& root() const { return root_; }
  /// The file name given to the constructor.
  const std::string& file() const { return file_; }

  /// node[key] for an object `node` at `path` ("" for the root, "checks."
  /// for a member, with its trailing dot). Throws InputError(file, path +
  /// key, "missing field") if node lacks `key`, and InputError(file, path,
  /// "expected an object ...") if node is not an object.
  const nlohmann::json& Get(const nlohmann::json& node, const char* key,
                            const std::string& path) const;
  /// Get() of a number, a number or null (read as NaN: the writers write a
  /// value that is not finite as null), a whole number, a boolean, a
  /// string. Throws InputError(file, path + key, "expected ...") naming
  /// what was found if the field has another type.
  double Number(const nlohmann::json& node, const char* key, const std::string& path) const;
  double NumberOrNull(const nlohmann::json& node, const char* key, const std::string& path) const;
  long Integer(const nlohmann::json& node, const char* key, const std::string& path) const;
  bool Bool(const nlohmann::json& node, const char* key, const std::string& path) const;
  std::string String(const nlohmann::json& node, const char* key, const std::string& path) const;
  /// Get() of an array.
  const nlohmann::json& Array(const nlohmann::json& node, const char* key,
                              const std::string& path) const;

 private:
  nlohmann::json root_;
  std::string file_;
};

}  // namespace vic::io
