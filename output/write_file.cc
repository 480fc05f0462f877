#include "vic/output/write_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vic/io/input_error.h"

namespace vic::output {

namespace fs = std::filesystem;

void CheckWritable(const std::string& path, bool overwrite) {
  std::error_code ec;
  if (!overwrite && fs::exists(fs::symlink_status(path, ec))) {
    throw io::FileExistsError(path, "output");
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw io::InputError(path, "output", "folder " + parent.string() + " does not exist");
  }
}

void WriteFile(const std::string& path, const std::function<void(std::ostream&)>& write,
               bool overwrite) {
  CheckWritable(path, overwrite);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw io::InputError(path, "output", std::string("cannot write: ") + std::strerror(errno));
  }
  try {
    write(out);
  } catch (...) {
    out.close();
    std::remove(path.c_str());
    throw;
  }
  // A full disk shows when the buffer is written out: while writing, or at
  // the flush.
  if (out) {
    errno = 0;
    out.flush();
  }
  const int e = out ? 0 : errno;
  out.close();
  if (e != 0 || !out) {
    std::remove(path.c_str());
    throw io::InputError(
        path, "output",
        std::string("cannot write: ") + (e != 0 ? std::strerror(e) : "the write failed"));
  }
}

void WriteFile(const std::string& path, const std::string& contents, bool overwrite) {
  WriteFile(
      path, [&](std::ostream& out) { out << contents; }, overwrite);
}

}  // namespace vic::output
