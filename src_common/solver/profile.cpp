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

std::string body_name(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  std::string s = status == 0 && d ? d.get() : t.name();
  const auto lt = s.find('<');
  if (lt != std::string::npos) s.erase(lt);
  const auto colon = s.rfind("::");
  if (colon != std::string::npos) s.erase(0, colon + 2);
  return s;
}

}  // namespace fsph
