#pragma once
// Output files appear whole or not at all: the contents go to a temporary
// file in the same directory, which is then renamed over the target. An
// existing file is replaced only when the caller says so.

#include <functional>
#include <ostream>
#include <string>

namespace vic::io {

/// Writes `contents` to `path`. Throws InputError (field "output") if `path`
/// exists and !overwrite, or if the directory cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& contents, bool overwrite);

/// The same with a streaming writer, for large outputs (a CSV time series).
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                         bool overwrite);

/// Throws InputError if `path` exists and !overwrite: call before a long
/// computation so that the user learns of the clash first.
void CheckWritable(const std::string& path, bool overwrite);

/// A fresh temporary path beside `path` (same directory, so rename is atomic).
std::string TemporaryPathBeside(const std::string& path);

}  // namespace vic::io
