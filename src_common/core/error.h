// Host-side errors. Case errors carry file, line, element, attribute and allowed values.
#pragma once
#include <stdexcept>
#include <string>

namespace fsph {
struct CaseError : std::runtime_error {
  std::string file, element, attribute, allowed;
  int line = 0;
  CaseError(const std::string& file_, int line_, const std::string& element_, const std::string& attribute_,
            const std::string& problem, const std::string& allowed_ = "")
      : std::runtime_error(compose(file_, line_, element_, attribute_, problem, allowed_)),
        file(file_), element(element_), attribute(attribute_), allowed(allowed_), line(line_) {}
  static std::string compose(const std::string& f, int l, const std::string& e, const std::string& a,
                             const std::string& p, const std::string& allowed) {
    std::string s = f + ":" + std::to_string(l) + ": <" + e + ">";
    if (!a.empty()) s += " attribute '" + a + "'";
    s += ": " + p;
    if (!allowed.empty()) s += " (allowed: " + allowed + ")";
    return s;
  }
};
// A run that cannot go on (divergence, too many excluded particles, bad option).
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace fsph
