#include "solver/profile.h"

#include <cxxabi.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace fsph {

ProfileTable::ProfileTable() {
  const char* v = std::getenv("FIBERSPH_PROFILE");
  on_ = v && *v && std::strcmp(v, "0") != 0;
}

void ProfileTable::add(const std::string& name, double seconds) {
  for (auto& x : e_)
    if (x.name == name) {
      x.seconds += seconds;
      ++x.calls;
      return;
    }
  e_.push_back({name, seconds, 1});
}

std::vector<ProfileEntry> ProfileTable::entries() const {
  auto v = e_;
  std::sort(v.begin(), v.end(), [](const ProfileEntry& a, const ProfileEntry& b) { return a.seconds > b.seconds; });
  return v;
}

namespace {
// "ns::Name<args>" -> "Name".
std::string short_name(std::string s) {
  const auto lt = s.find('<');
  if (lt != std::string::npos) s.erase(lt);
  const auto colon = s.rfind("::");
  if (colon != std::string::npos) s.erase(0, colon + 2);
  return s;
}
}  // namespace

std::string body_name(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  const std::string s = status == 0 && d ? d.get() : t.name();
  const std::string name = short_name(s);
  // A fused update and check (step_bodies.h) is named for its update, so profiles keep their parts.
  if (name == "UpdateAndCheck") {
    const auto lt = s.find('<');
    int depth = 0;
    for (std::size_t k = lt + 1; k < s.size(); ++k) {
      if (s[k] == '<') ++depth;
      else if (s[k] == '>') --depth;
      else if (s[k] == ',' && depth == 0) return short_name(s.substr(lt + 1, k - lt - 1)) + " + CheckBody";
    }
  }
  return name;
}

}  // namespace fsph
