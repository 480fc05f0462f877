#pragma once
// The one error type for bad user input: it names the file, the field and
// what was expected, so that a user can act on it. The command line catches
// it, prints what() on stderr and exits with code 2.

#include <stdexcept>
#include <string>

namespace vic::io {

class InputError : public std::runtime_error {
 public:
  /// `file` may be empty (command-line input), `field` too (whole file).
  InputError(std::string file, std::string field, std::string message)
      : std::runtime_error(Compose(file, field, message)),
        file_(std::move(file)),
        field_(std::move(field)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  /// What is wrong, without the file and the field.
  const std::string& message() const { return message_; }

 private:
  static std::string Compose(const std::string& file, const std::string& field,
                             const std::string& message) {
    std::string out;
    if (!file.empty()) out += file + ": ";
    if (!field.empty()) out += field + ": ";
    return out + message;
  }
  std::string file_;
  std::string field_;
  std::string message_;
};

/// An output file that exists and was not to be overwritten. The library
/// says so in its own terms; the command line adds how to overwrite it.
class FileExistsError : public InputError {
 public:
  FileExistsError(std::string file, std::string field, std::string message = "file exists")
      : InputError(std::move(file), std::move(field), std::move(message)) {}
};

}  // namespace vic::io
