#include "csv_writer.h"

#include <cstdio>
#include <stdexcept>

#include "io/atomic_file.h"
#include "orient_derived.h"

namespace fsph::tools {
namespace {

const char* const kOrientNames[6] = {"a11", "a22", "a33", "a12", "a13", "a23"};
// Columns derived from orient (field kOrientDerivedField), in the order of comp.
const char* const kDerivedNames[7] = {"a1", "a2", "a3", "px", "py", "pz", "alignment"};

std::string component_name(const SnapshotField& f, int c) {
  static const char* const xyz[3] = {"x", "y", "z"};
  if (f.name == "pos" && f.ncomp <= 3) return xyz[c];
  if (f.name == "vel" && f.ncomp <= 3) return std::string("v") + xyz[c];
  if (f.name == "press" && f.ncomp == 1) return "p";
  if (f.name == "orient" && f.ncomp == 6) return kOrientNames[c];
  if (f.ncomp == 1) return f.name;
  return f.name + "_" + std::to_string(c);
}

void put(std::FILE* out, const std::string& path, const char* text) {
  if (std::fputs(text, out) < 0) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

// Field names may hold any non-space byte: quote those that would break the row.
std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<CsvColumn> csv_columns(const Snapshot& s) {
  std::vector<CsvColumn> cols;
  std::vector<bool> used(s.fields.size(), false);
  auto add_field = [&](std::size_t k) {
    used[k] = true;
    for (int c = 0; c < s.fields[k].ncomp; ++c) cols.push_back({component_name(s.fields[k], c), int(k), c});
    if (s.fields[k].name == "orient" && s.fields[k].ncomp == 6)
      for (int c = 0; c < 7; ++c) cols.push_back({kDerivedNames[c], kOrientDerivedField, c});
  };
  auto index_of = [&](const char* name) -> int {
    for (std::size_t k = 0; k < s.fields.size(); ++k)
      if (s.fields[k].name == name) return int(k);
    return -1;
  };
  for (const char* name : {"pos", "vel", "rho", "press", "mk", "fluid", "idp", "kind"}) {
    int k = index_of(name);
    if (k < 0 && std::string(name) == "fluid" && index_of("kind") >= 0) cols.push_back({"fluid", -1, 0});
    if (k >= 0) add_field(std::size_t(k));
  }
  for (std::size_t k = 0; k < s.fields.size(); ++k)
    if (!used[k]) add_field(k);
  return cols;
}

void write_csv(const std::string& path, const Snapshot& s) {
  const auto cols = csv_columns(s);
  const SnapshotField* kind = s.find("kind");
  const SnapshotField* orient = s.find("orient");
  const SnapshotField* has_orient = s.find("has_orient");
  write_file_atomic(path, [&](std::FILE* out) {
    std::string line;
    for (std::size_t j = 0; j < cols.size(); ++j) line += (j ? "," : "") + csv_quote(cols[j].name);
    line += "\n";
    put(out, path, line.c_str());
    char buf[40];
    for (std::uint64_t i = 0; i < s.np; ++i) {
      line.clear();
      OrientDerived od;
      bool od_done = false;
      for (std::size_t j = 0; j < cols.size(); ++j) {
        if (j) line += ',';
        if (cols[j].field == kOrientDerivedField) {
          if (!od_done) od = orient_derived(*orient, has_orient, i);
          od_done = true;
          const int c = cols[j].comp;
          const double v = c < 3 ? od.w[c] : c < 6 ? od.p[c - 3] : od.alignment;
          std::snprintf(buf, sizeof buf, "%.17g", v);
          line += buf;
          continue;
        }
        if (cols[j].field < 0) {
          line += kind->get(i) == 2 ? '1' : '0';
          continue;
        }
        const SnapshotField& f = s.fields[std::size_t(cols[j].field)];
        const double v = f.get(i, cols[j].comp);
        // Enough digits to read the stored value back exactly.
        if (f.type == FieldType::f32) std::snprintf(buf, sizeof buf, "%.9g", v);
        else if (f.type == FieldType::f64) std::snprintf(buf, sizeof buf, "%.17g", v);
        else std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(v));
        line += buf;
      }
      line += '\n';
      put(out, path, line.c_str());
    }
  });
}

}  // namespace fsph::tools
