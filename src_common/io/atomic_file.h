// Write a whole file atomically: temporary file in the same folder, flush, rename.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace fsph {
void write_file_atomic(const std::string& path, const std::string& bytes);
// Same, streaming through write(FILE*) so that large outputs need not sit in memory.
// An exception thrown by write removes the temporary file and propagates.
void write_file_atomic(const std::string& path, const std::function<void(std::FILE*)>& write);
// Temporary name used beside path: "path.tmp.<pid>".
std::string atomic_temp_path(const std::string& path);
// For files written by another library (e.g. VTK) under atomic_temp_path(path): fsync, rename.
// On failure removes tmp and throws std::runtime_error naming path.
void commit_file_atomic(const std::string& tmp, const std::string& path);
}  // namespace fsph
