#include "io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace fsph {
namespace {

std::string sys_error(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

std::string parent_dir(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Makes the rename itself durable; best effort (some file systems refuse fsync on folders).
void sync_dir(const std::string& path) {
  int fd = ::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void rename_or_throw(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string msg = sys_error("cannot rename temporary file onto", path);
    std::remove(tmp.c_str());
    throw std::runtime_error(msg);
  }
  sync_dir(path);
}

}  // namespace

std::string atomic_temp_path(const std::string& path) {
  return path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
}

void write_file_atomic(const std::string& path, const std::function<void(std::FILE*)>& write) {
  const std::string tmp = atomic_temp_path(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(sys_error("cannot create temporary file for", path));
  try {
    write(f);
  } catch (...) {
    std::fclose(f);
    std::remove(tmp.c_str());
    throw;
  }
  // ferror catches a failed fwrite anywhere in write(); fsync so that a crash after the
  // rename cannot leave an empty file under the final name.
  bool ok = !std::ferror(f) && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  std::string msg = ok ? "" : sys_error("cannot write", path);
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    msg = sys_error("cannot write", path);
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(msg);
  }
  rename_or_throw(tmp, path);
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  write_file_atomic(path, [&](std::FILE* f) {
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
      throw std::runtime_error(sys_error("cannot write", path));
  });
}

void commit_file_atomic(const std::string& tmp, const std::string& path) {
  int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0) {
    std::string msg = sys_error("cannot open temporary file for", path);
    std::remove(tmp.c_str());
    throw std::runtime_error(msg);
  }
  if (::fsync(fd) != 0) {
    std::string msg = sys_error("cannot sync", path);
    ::close(fd);
    std::remove(tmp.c_str());
    throw std::runtime_error(msg);
  }
  ::close(fd);
  rename_or_throw(tmp, path);
}

}  // namespace fsph
