// Internal helpers of the case reader: strict value parsing and errors that name
// file, line, element and attribute. Not part of the public API.
#pragma once
#include <pugixml.hpp>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/vec3.h"

namespace fsph::casexml {

std::string trim(const std::string& s);
// Splits "a | b | c" on '|' and trims the parts (empty parts kept, so callers can reject them).
std::vector<std::string> split_bar(const std::string& s);
// Plain decimal or exponent notation only ("1", "-0.5", ".5", "1e-3"); rejects "1.0abc", "inf", "0x1".
bool parse_number(const std::string& s, double& out);

constexpr const char* kNumberAllowed = "a decimal number, e.g. 0.01 or 1e-3";

class XmlContext {
 public:
  XmlContext(std::string file, const std::string& buffer);
  const std::string& file() const { return file_; }
  int line_at_offset(std::ptrdiff_t offset) const;
  int line(const pugi::xml_node& n) const;

  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& attribute, const std::string& problem,
                         const std::string& allowed = "") const;

  bool has(const pugi::xml_node& n, const char* attr) const { return !n.attribute(attr).empty(); }
  std::string str(const pugi::xml_node& n, const char* attr, const std::string& allowed = "") const;  // required
  std::string str_or(const pugi::xml_node& n, const char* attr, const std::string& def) const;
  double num(const pugi::xml_node& n, const char* attr) const;  // required
  double num_or(const pugi::xml_node& n, const char* attr, double def) const;
  int integer(const pugi::xml_node& n, const char* attr) const;  // required
  int integer_or(const pugi::xml_node& n, const char* attr, int def) const;
  bool boolean_or(const pugi::xml_node& n, const char* attr, bool def) const;
  // x, y, z attributes; a missing component is 0 (as GenCase does).
  Vec3d vec(const pugi::xml_node& n) const;
  // Same checks applied to a value already read (e.g. a <parameter value=>).
  double to_num(const pugi::xml_node& n, const char* attr, const std::string& text,
                const std::string& what = "") const;
  int to_int(const pugi::xml_node& n, const char* attr, const std::string& text, const std::string& what = "") const;

  // Element children, skipping commented-out elements (name starting with '_').
  std::vector<pugi::xml_node> children(const pugi::xml_node& n) const;
  // The only child named `name` (ignoring '_' ones); null if absent; error if repeated.
  pugi::xml_node child(const pugi::xml_node& n, const char* name) const;
  pugi::xml_node required_child(const pugi::xml_node& n, const char* name, const std::string& what) const;

 private:
  std::string file_;
  std::vector<std::size_t> newlines_;  // byte offsets of '\n'
};

}  // namespace fsph::casexml

namespace fsph {
struct CaseDef;
namespace casexml {
// <execution>: parameters, simulationdomain, periodicity (case_parameters.cpp).
void read_execution(const XmlContext& x, const pugi::xml_node& execution, CaseDef& c);
// <execution><special>: nnphases and fibres (case_special.cpp). Needs c.commands (the drawn fluid mks).
void read_special(const XmlContext& x, const pugi::xml_node& special, CaseDef& c);
}  // namespace casexml
}  // namespace fsph
