// Snapshot: a self-describing, versioned binary record of the particle fields at one time.
// Format (little-endian), version 1:
//   8 bytes  magic "FSPHSNAP"
//   u32      format version (1)
//   u32      header length H in bytes
//   H bytes  header text, one "key value" per line:
//              time <double>, step <u64>, np <u64>, attribute lines "attr <key> <value...>",
//              and per field in data order "field <name> <type> <ncomp>"
//              with type one of f32 f64 u8 u16 u32
//   then each field's data, np*ncomp values, particle-major (x0 y0 z0 x1 ...)
//   8 bytes  end marker "FSPHEND\n" (a file without it is rejected as truncated)
// Header details: numbers are written to round-trip exactly; an attribute value is the rest
// of its line (no newline); names and keys have no white space; unknown keys are ignored.
// The file size must equal exactly 16 + H + field data + 8.
#pragma once
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace fsph {

enum class FieldType { f32, f64, u8, u16, u32 };
std::size_t field_type_size(FieldType t);
const char* field_type_name(FieldType t);
// "f32" -> FieldType::f32 ...; false for an unknown name.
bool parse_field_type(const std::string& name, FieldType* t);

struct SnapshotField {
  std::string name;
  FieldType type = FieldType::f64;
  int ncomp = 1;
  std::vector<std::uint8_t> data;  // np * ncomp * size(type) bytes

  template <class T> static SnapshotField make(const std::string& name, FieldType t, int ncomp, const std::vector<T>& v) {
    SnapshotField f{name, t, ncomp, {}};
    f.data.resize(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(f.data.data(), v.data(), f.data.size());
    return f;
  }
  // Component c of particle i converted to double, whatever the stored type.
  double get(std::size_t i, int c = 0) const;
};

struct Snapshot {
  double time = 0;
  std::uint64_t step = 0;
  std::uint64_t np = 0;
  std::map<std::string, std::string> attributes;  // e.g. case, engine, precision, dim
  std::vector<SnapshotField> fields;
  const SnapshotField* find(const std::string& name) const;
};

// Written to a temporary file in the same folder and renamed: an interrupted run never
// leaves a half-written snapshot. Throws std::runtime_error naming the path on failure.
void write_snapshot(const std::string& path, const Snapshot& s);
// Throws std::runtime_error naming the path for a missing, truncated or foreign file.
Snapshot read_snapshot(const std::string& path);
// Snapshot files of an output folder ("part_0000.fsph", ...) in time order (by number),
// as paths outdir/part_NNNN.fsph; temporary files are skipped; empty if outdir does not exist.
std::vector<std::string> list_snapshots(const std::string& outdir);
// outdir/part_NNNN.fsph (at least 4 digits).
std::string snapshot_path(const std::string& outdir, std::uint64_t number);
// Number of a snapshot file name ("part_0012.fsph" or ".../part_0012.fsph" -> 12); false otherwise.
bool parse_snapshot_name(const std::string& path, std::uint64_t* number);

}  // namespace fsph
