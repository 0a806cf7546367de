// Snapshot look-ups shared by the fibersph-measure subcommands.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fibersph_measure.h"

namespace fsph::tools {

double snapshot_dp(const Snapshot& s, const std::string& path, double override_dp) {
  if (override_dp > 0) return override_dp;
  const auto it = s.attributes.find("dp");
  if (it == s.attributes.end())
    throw std::runtime_error("'" + path + "' has no dp attribute: give the particle spacing with --dp");
  char* end = nullptr;
  const double dp = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end || !(dp > 0) || !std::isfinite(dp))
    throw std::runtime_error("'" + path + "' has a bad dp attribute '" + it->second + "': give --dp");
  return dp;
}

// Reads only the prefix and header text (format in io/snapshot.h); read_snapshot checks the
// rest when the chosen snapshot is loaded.
double snapshot_time(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  unsigned char pre[16];
  if (!in.read(reinterpret_cast<char*>(pre), 16) || std::string(reinterpret_cast<char*>(pre), 8) != "FSPHSNAP")
    throw std::runtime_error("'" + path + "' is not a FiberSPH snapshot (bad magic or truncated)");
  auto u32 = [&](int at) {
    return std::uint32_t(pre[at]) | std::uint32_t(pre[at + 1]) << 8 | std::uint32_t(pre[at + 2]) << 16 |
           std::uint32_t(pre[at + 3]) << 24;
  };
  if (u32(8) != 1) throw std::runtime_error("'" + path + "': snapshot format version " + std::to_string(u32(8)) + " is not supported");
  std::string header(u32(12), '\0');
  if (!in.read(&header[0], std::streamsize(header.size())))
    throw std::runtime_error("'" + path + "' is truncated (header)");
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) {
    if (line.compare(0, 5, "time ") != 0) continue;
    char* end = nullptr;
    errno = 0;
    const double t = std::strtod(line.c_str() + 5, &end);
    if (errno || *end || end == line.c_str() + 5) break;
    return t;
  }
  throw std::runtime_error("'" + path + "' has no valid time in its header");
}

}  // namespace fsph::tools
