#include "case/case_xml.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace fsph::casexml {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_bar(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto p = s.find('|', start);
    out.push_back(trim(s.substr(start, p == std::string::npos ? std::string::npos : p - start)));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

bool parse_number(const std::string& text, double& out) {
  const std::string s = trim(text);
  const std::size_t n = s.size();
  std::size_t i = 0;
  auto digit = [&](std::size_t k) { return k < n && s[k] >= '0' && s[k] <= '9'; };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (digit(i)) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (digit(i)) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digit(i)) return false;
    while (digit(i)) ++i;
  }
  if (i != n) return false;
  // from_chars is locale-independent; it does not take a leading '+'.
  const char* b = s.data() + (s[0] == '+' ? 1 : 0);
  double v = 0;
  const auto r = std::from_chars(b, s.data() + n, v);
  if (r.ptr != s.data() + n || !std::isfinite(v)) return false;
  out = v;
  return true;
}

XmlContext::XmlContext(std::string file, const std::string& buffer) : file_(std::move(file)) {
  for (std::size_t i = 0; i < buffer.size(); ++i)
    if (buffer[i] == '\n') newlines_.push_back(i);
}

int XmlContext::line_at_offset(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto it = std::lower_bound(newlines_.begin(), newlines_.end(), std::size_t(offset));
  return int(it - newlines_.begin()) + 1;
}

int XmlContext::line(const pugi::xml_node& n) const { return line_at_offset(n.offset_debug()); }

void XmlContext::fail(const pugi::xml_node& n, const std::string& attribute, const std::string& problem,
                      const std::string& allowed) const {
  throw CaseError(file_, line(n), n.name(), attribute, problem, allowed);
}

std::string XmlContext::str(const pugi::xml_node& n, const char* attr, const std::string& allowed) const {
  const auto a = n.attribute(attr);
  if (a.empty()) fail(n, attr, "missing required attribute", allowed);
  return trim(a.value());
}

std::string XmlContext::str_or(const pugi::xml_node& n, const char* attr, const std::string& def) const {
  const auto a = n.attribute(attr);
  return a.empty() ? def : trim(a.value());
}

double XmlContext::to_num(const pugi::xml_node& n, const char* attr, const std::string& text,
                          const std::string& what) const {
  double v = 0;
  if (!parse_number(text, v))
    fail(n, attr, (what.empty() ? "" : what + ": ") + "'" + text + "' is not a number", kNumberAllowed);
  return v;
}

int XmlContext::to_int(const pugi::xml_node& n, const char* attr, const std::string& text,
                       const std::string& what) const {
  const double v = to_num(n, attr, text, what);
  if (v != std::floor(v) || std::fabs(v) > 2e9)
    fail(n, attr, (what.empty() ? "" : what + ": ") + "'" + text + "' is not an integer", "an integer");
  return int(v);
}

double XmlContext::num(const pugi::xml_node& n, const char* attr) const {
  return to_num(n, attr, str(n, attr, kNumberAllowed));
}

double XmlContext::num_or(const pugi::xml_node& n, const char* attr, double def) const {
  return has(n, attr) ? num(n, attr) : def;
}

int XmlContext::integer(const pugi::xml_node& n, const char* attr) const {
  return to_int(n, attr, str(n, attr, "an integer"));
}

int XmlContext::integer_or(const pugi::xml_node& n, const char* attr, int def) const {
  return has(n, attr) ? integer(n, attr) : def;
}

bool XmlContext::boolean_or(const pugi::xml_node& n, const char* attr, bool def) const {
  if (!has(n, attr)) return def;
  std::string v = str(n, attr);
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail(n, attr, "'" + v + "' is not a boolean", "true, false, 1, 0");
}

Vec3d XmlContext::vec(const pugi::xml_node& n) const {
  return {num_or(n, "x", 0), num_or(n, "y", 0), num_or(n, "z", 0)};
}

std::vector<pugi::xml_node> XmlContext::children(const pugi::xml_node& n) const {
  std::vector<pugi::xml_node> out;
  for (auto c : n.children())
    if (c.type() == pugi::node_element && c.name()[0] != '_') out.push_back(c);
  return out;
}

pugi::xml_node XmlContext::child(const pugi::xml_node& n, const char* name) const {
  pugi::xml_node found;
  for (auto c : n.children(name)) {
    if (found) fail(c, "", std::string("<") + name + "> given more than once", "one <" + std::string(name) + ">");
    found = c;
  }
  return found;
}

pugi::xml_node XmlContext::required_child(const pugi::xml_node& n, const char* name, const std::string& what) const {
  auto c = child(n, name);
  if (!c) fail(n, "", std::string("missing required element <") + name + ">", what);
  return c;
}

}  // namespace fsph::casexml
