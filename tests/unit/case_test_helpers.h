// Helpers shared by the case-reader tests.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "case/case_reader.h"
#include "core/error.h"
#include "test_files.h"

namespace fsph::test {

// 1-based line of the nth line (after the leading comment line) containing marker; -1 if none.
inline int line_of(const std::string& text, const std::string& marker, int nth = 1) {
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (n > 1 && l.find(marker) != std::string::npos && --nth == 0) return n;
  return -1;
}

inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

// Runs the reader and returns the CaseError it must throw.
inline CaseError expect_error(const std::string& xml, const std::string& name) {
  try {
    read_case_string(xml, name);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no CaseError for " << name;
  return CaseError(name, -1, "", "", "none");
}

}  // namespace fsph::test
