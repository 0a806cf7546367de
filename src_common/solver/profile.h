// Wall time per loop body and engine phase, summed over a run: set FIBERSPH_PROFILE=1 and
// run.json gets a "profile" table. Off by default: the GPU engine synchronises around every
// launch to time it, which costs a little. Host-side only.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <typeinfo>
#include <vector>

namespace fsph {

struct ProfileEntry {
  std::string name;
  double seconds = 0;
  std::uint64_t calls = 0;
};

class ProfileTable {
 public:
  ProfileTable();
  bool on() const { return on_; }
  void add(const std::string& name, double seconds);
  // Largest first.
  std::vector<ProfileEntry> entries() const;

 private:
  bool on_ = false;
  std::vector<ProfileEntry> e_;
};

// "fsph::InteractionBody<float, ...>" -> "InteractionBody".
std::string body_name(const std::type_info& t);

inline double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace fsph
