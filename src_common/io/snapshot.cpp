#include "io/snapshot.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "snapshot I/O assumes a little-endian host");

namespace fsph {
namespace {

constexpr char kMagic[8] = {'F', 'S', 'P', 'H', 'S', 'N', 'A', 'P'};
constexpr char kEnd[8] = {'F', 'S', 'P', 'H', 'E', 'N', 'D', '\n'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kPrefix = 16;  // magic + version + header length
constexpr int kMaxComp = 1 << 16;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error("snapshot '" + path + "': " + problem);
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (unsigned char c : s)
    if (c <= ' ' || c == 0x7f) return false;
  return true;
}

// Header text quoted in a message, with damaged bytes shown as '?'.
std::string printable(const std::string& s) {
  std::string out = s.substr(0, 80);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < ' ' || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return out;
}

std::string format_double(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

template <class T> bool parse_number(const std::string& s, T* out) {
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void put_u32(std::string& b, std::uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); }

std::uint32_t get_u32(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

std::string read_all(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.append(buf, n);
  bool err = std::ferror(f);
  std::fclose(f);
  if (err) fail(path, "read error");
  return bytes;
}

// Splits "key rest": key up to the first space, rest after it (may be empty).
void split_key(const std::string& line, std::string* key, std::string* rest) {
  auto sp = line.find(' ');
  *key = line.substr(0, sp);
  *rest = sp == std::string::npos ? "" : line.substr(sp + 1);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

}  // namespace

std::size_t field_type_size(FieldType t) {
  switch (t) {
    case FieldType::f32: return 4;
    case FieldType::f64: return 8;
    case FieldType::u8: return 1;
    case FieldType::u16: return 2;
    case FieldType::u32: return 4;
  }
  return 0;
}

const char* field_type_name(FieldType t) {
  switch (t) {
    case FieldType::f32: return "f32";
    case FieldType::f64: return "f64";
    case FieldType::u8: return "u8";
    case FieldType::u16: return "u16";
    case FieldType::u32: return "u32";
  }
  return "?";
}

bool parse_field_type(const std::string& name, FieldType* t) {
  for (FieldType c : {FieldType::f32, FieldType::f64, FieldType::u8, FieldType::u16, FieldType::u32})
    if (name == field_type_name(c)) {
      *t = c;
      return true;
    }
  return false;
}

double SnapshotField::get(std::size_t i, int c) const {
  const std::size_t sz = field_type_size(type);
  const std::size_t at = (i * static_cast<std::size_t>(ncomp) + static_cast<std::size_t>(c)) * sz;
  if (c < 0 || c >= ncomp || at + sz > data.size())
    throw std::out_of_range("field '" + name + "': no value for particle " + std::to_string(i) +
                            " component " + std::to_string(c));
  const std::uint8_t* p = data.data() + at;
  switch (type) {
    case FieldType::f32: { float v; std::memcpy(&v, p, 4); return v; }
    case FieldType::f64: { double v; std::memcpy(&v, p, 8); return v; }
    case FieldType::u8: return *p;
    case FieldType::u16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case FieldType::u32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
  }
  return 0;
}

const SnapshotField* Snapshot::find(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

void write_snapshot(const std::string& path, const Snapshot& s) {
  // Validate everything first so that a bad snapshot never reaches the disk.
  std::string header = "time " + format_double(s.time) + "\nstep " + std::to_string(s.step) +
                       "\nnp " + std::to_string(s.np) + "\n";
  for (const auto& [key, value] : s.attributes) {
    if (!valid_name(key)) fail(path, "attribute key '" + key + "' is empty or has white space");
    if (value.find('\n') != std::string::npos || value.find('\r') != std::string::npos)
      fail(path, "attribute '" + key + "' has a line break");
    header += "attr " + key + " " + value + "\n";
  }
  std::set<std::string> names;
  for (const auto& f : s.fields) {
    if (!valid_name(f.name)) fail(path, "field name '" + f.name + "' is empty or has white space");
    if (!names.insert(f.name).second) fail(path, "field '" + f.name + "' appears twice");
    if (f.ncomp < 1 || f.ncomp > kMaxComp) fail(path, "field '" + f.name + "' has a bad component count");
    const std::size_t want = static_cast<std::size_t>(s.np) * f.ncomp * field_type_size(f.type);
    if (f.data.size() != want)
      fail(path, "field '" + f.name + "' holds " + std::to_string(f.data.size()) + " bytes, np=" +
                     std::to_string(s.np) + " needs " + std::to_string(want));
    header += "field " + f.name + " " + field_type_name(f.type) + " " + std::to_string(f.ncomp) + "\n";
  }
  if (header.size() > std::numeric_limits<std::uint32_t>::max()) fail(path, "header too long");

  write_file_atomic(path, [&](std::FILE* out) {
    std::string head(kMagic, 8);
    put_u32(head, kVersion);
    put_u32(head, static_cast<std::uint32_t>(header.size()));
    head += header;
    bool ok = std::fwrite(head.data(), 1, head.size(), out) == head.size();
    for (const auto& f : s.fields)
      if (ok && !f.data.empty()) ok = std::fwrite(f.data.data(), 1, f.data.size(), out) == f.data.size();
    if (ok) ok = std::fwrite(kEnd, 1, 8, out) == 8;
    if (!ok) fail(path, std::string("write error: ") + std::strerror(errno));
  });
}

Snapshot read_snapshot(const std::string& path) {
  const std::string b = read_all(path);
  const std::size_t size = b.size();
  if (size < kPrefix) {
    if (size == 0) fail(path, "empty file");
    if (b.compare(0, std::min<std::size_t>(size, 8), kMagic, std::min<std::size_t>(size, 8)) == 0)
      fail(path, "truncated (" + std::to_string(size) + " bytes)");
    fail(path, "not a FiberSPH snapshot (bad magic)");
  }
  if (b.compare(0, 8, kMagic, 8) != 0) fail(path, "not a FiberSPH snapshot (bad magic)");
  const std::uint32_t version = get_u32(b, 8);
  if (version != kVersion)
    fail(path, "format version " + std::to_string(version) + " is not supported (this build reads " +
                   std::to_string(kVersion) + ")");
  const std::size_t hlen = get_u32(b, 12);
  if (hlen > size - kPrefix)
    fail(path, "truncated (header of " + std::to_string(hlen) + " bytes, file has " + std::to_string(size) + ")");

  Snapshot s;
  bool have_time = false, have_step = false, have_np = false;
  struct Pending { std::string name; FieldType type; int ncomp; };
  std::vector<Pending> pending;
  std::istringstream hin(b.substr(kPrefix, hlen));
  int lineno = 0;
  for (std::string line; std::getline(hin, line);) {
    ++lineno;
    if (line.empty()) continue;
    std::string key, rest;
    split_key(line, &key, &rest);
    const std::string where = "header line " + std::to_string(lineno) + ": ";
    if (key == "time") {
      if (have_time || !parse_number(rest, &s.time)) fail(path, where + "bad time '" + printable(rest) + "'");
      have_time = true;
    } else if (key == "step") {
      if (have_step || !parse_number(rest, &s.step)) fail(path, where + "bad step '" + printable(rest) + "'");
      have_step = true;
    } else if (key == "np") {
      if (have_np || !parse_number(rest, &s.np)) fail(path, where + "bad np '" + printable(rest) + "'");
      have_np = true;
    } else if (key == "attr") {
      std::string akey, value;
      split_key(rest, &akey, &value);
      if (!valid_name(akey)) fail(path, where + "bad attribute line");
      s.attributes[akey] = value;
    } else if (key == "field") {
      auto w = words(rest);
      Pending p{};
      if (w.size() != 3 || !valid_name(w[0]) || !parse_field_type(w[1], &p.type) ||
          !parse_number(w[2], &p.ncomp) || p.ncomp < 1 || p.ncomp > kMaxComp)
        fail(path, where + "bad field line '" + printable(line) + "'");
      p.name = w[0];
      for (const auto& q : pending)
        if (q.name == p.name) fail(path, where + "field '" + printable(p.name) + "' appears twice");
      pending.push_back(p);
    }  // other keys: ignored, for additions that do not change the data layout
  }
  if (!have_time || !have_step || !have_np) fail(path, "header lacks time, step or np");

  // Sizes against the file before touching any data: no allocation from untrusted counts.
  const std::size_t avail = size - kPrefix - hlen;
  std::size_t need = 0;
  for (const auto& p : pending) {
    const std::size_t per = static_cast<std::size_t>(p.ncomp) * field_type_size(p.type);
    if (s.np > (avail - std::min(avail, need)) / per)
      fail(path, "truncated (field '" + printable(p.name) + "' needs more data than the file holds)");
    need += static_cast<std::size_t>(s.np) * per;
  }
  if (avail < need + 8) fail(path, "truncated (end marker missing)");
  if (avail > need + 8)
    fail(path, "size inconsistent with header (" + std::to_string(avail - need - 8) + " unexpected trailing bytes)");
  if (b.compare(size - 8, 8, kEnd, 8) != 0) fail(path, "truncated or corrupt (end marker missing)");

  std::size_t at = kPrefix + hlen;
  for (const auto& p : pending) {
    SnapshotField f{p.name, p.type, p.ncomp, {}};
    const std::size_t n = static_cast<std::size_t>(s.np) * p.ncomp * field_type_size(p.type);
    f.data.assign(b.begin() + at, b.begin() + at + n);
    at += n;
    s.fields.push_back(std::move(f));
  }
  return s;
}

bool parse_snapshot_name(const std::string& path, std::uint64_t* number) {
  const std::string name = std::filesystem::path(path).filename().string();
  const std::string pre = "part_", suf = ".fsph";
  if (name.size() < pre.size() + 4 + suf.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - suf.size(), suf.size(), suf) != 0)
    return false;
  const std::string digits = name.substr(pre.size(), name.size() - pre.size() - suf.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  return parse_number(digits, number);
}

std::string snapshot_path(const std::string& outdir, std::uint64_t number) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "part_%04llu.fsph", static_cast<unsigned long long>(number));
  return (std::filesystem::path(outdir) / buf).string();
}

std::vector<std::string> list_snapshots(const std::string& outdir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(outdir, ec)) return {};
  fs::directory_iterator it(outdir, ec);
  if (ec) throw std::runtime_error("cannot list '" + outdir + "': " + ec.message());
  std::vector<std::pair<std::uint64_t, std::string>> found;
  for (const auto& e : it) {
    std::uint64_t n;
    std::error_code fec;
    if (parse_snapshot_name(e.path().string(), &n) && e.is_regular_file(fec)) found.emplace_back(n, e.path().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace fsph
