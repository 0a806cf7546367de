// Snapshot I/O: format round trip, rejection of damaged files, atomic writes, listing,
// and the fibersph-vtk converter run as a program.
#include <gtest/gtest.h>

#include "test_files.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/snapshot.h"

namespace fs = std::filesystem;
using namespace fsph;

namespace {

using test::TempDir;
using test::slurp;

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::vector<std::string> dir_entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The fields the solver writes plus later additions, of every type, for np particles.
Snapshot sample(std::uint64_t np, double time = 0.1) {
  Snapshot s;
  s.time = time;
  s.step = (1ull << 63) + 5;
  s.np = np;
  s.attributes["case"] = "dam break 2d";
  s.attributes["precision"] = "single";
  std::vector<std::uint32_t> idp;
  std::vector<double> pos, orient;
  std::vector<float> vel, press, visc;
  std::vector<double> rho;
  std::vector<std::uint16_t> mk;
  std::vector<std::uint8_t> kind;
  for (std::uint64_t i = 0; i < np; ++i) {
    idp.push_back(i == 1 ? 0xffffffffu : std::uint32_t(i * 7));
    for (int c = 0; c < 3; ++c) pos.push_back(1.0 / 3.0 + double(i) + 0.25 * c);
    for (int c = 0; c < 3; ++c) vel.push_back(0.1f * float(c + 1) - float(i));
    rho.push_back(1000.0 + 1e-13 * double(i));
    press.push_back(i == 2 ? -0.0f : 12345.678f * float(i));
    mk.push_back(std::uint16_t(i == 1 ? 65535 : i + 1));
    kind.push_back(std::uint8_t(i % 3));
    for (int c = 0; c < 6; ++c) orient.push_back(c < 3 ? 1.0 / 3.0 : 0.01 * double(c + i));
    visc.push_back(1e-6f * float(i + 1));
  }
  s.fields.push_back(SnapshotField::make("idp", FieldType::u32, 1, idp));
  s.fields.push_back(SnapshotField::make("pos", FieldType::f64, 3, pos));
  s.fields.push_back(SnapshotField::make("vel", FieldType::f32, 3, vel));
  s.fields.push_back(SnapshotField::make("rho", FieldType::f64, 1, rho));
  s.fields.push_back(SnapshotField::make("press", FieldType::f32, 1, press));
  s.fields.push_back(SnapshotField::make("mk", FieldType::u16, 1, mk));
  s.fields.push_back(SnapshotField::make("kind", FieldType::u8, 1, kind));
  s.fields.push_back(SnapshotField::make("orient", FieldType::f64, 6, orient));
  s.fields.push_back(SnapshotField::make("visc", FieldType::f32, 1, visc));
  return s;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.np, b.np);
  EXPECT_EQ(a.attributes, b.attributes);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    EXPECT_EQ(a.fields[k].name, b.fields[k].name);
    EXPECT_EQ(a.fields[k].type, b.fields[k].type);
    EXPECT_EQ(a.fields[k].ncomp, b.fields[k].ncomp);
    EXPECT_EQ(a.fields[k].data, b.fields[k].data) << a.fields[k].name;  // bit for bit
  }
}

// The message read_snapshot gives for path, or "" if it did not throw.
std::string read_error(const std::string& path) {
  try {
    read_snapshot(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Snapshot, RoundTripEveryFieldType) {
  TempDir dir("fsph_snap");
  const Snapshot s = sample(4);
  write_snapshot(dir / "part_0000.fsph", s);
  const Snapshot r = read_snapshot(dir / "part_0000.fsph");
  expect_same(s, r);
  // get() converts whatever the stored type.
  EXPECT_EQ(r.find("idp")->get(1), 4294967295.0);
  EXPECT_EQ(r.find("mk")->get(1), 65535.0);
  EXPECT_EQ(r.find("kind")->get(2), 2.0);
  EXPECT_EQ(r.find("vel")->get(0, 1), double(0.2f));
  EXPECT_EQ(r.find("pos")->get(3, 2), 1.0 / 3.0 + 3.0 + 0.5);
  EXPECT_TRUE(std::signbit(r.find("press")->get(2)));
  EXPECT_THROW(r.find("pos")->get(4, 0), std::out_of_range);
  EXPECT_THROW(r.find("pos")->get(0, 3), std::out_of_range);
  EXPECT_EQ(r.find("nothing"), nullptr);
}

TEST(Snapshot, RoundTripExactTimes) {
  TempDir dir("fsph_snap");
  for (double t : {0.0, 0.1, 1.0 / 3.0, 1e-300, 12345.678901234567, std::numeric_limits<double>::denorm_min()}) {
    Snapshot s = sample(1, t);
    write_snapshot(dir / "part_0001.fsph", s);
    EXPECT_EQ(read_snapshot(dir / "part_0001.fsph").time, t);
  }
}

TEST(Snapshot, EmptySnapshot) {
  TempDir dir("fsph_snap");
  const Snapshot s = sample(0);
  write_snapshot(dir / "part_0000.fsph", s);
  expect_same(s, read_snapshot(dir / "part_0000.fsph"));
  Snapshot bare;  // no fields, no attributes
  write_snapshot(dir / "part_0001.fsph", bare);
  expect_same(bare, read_snapshot(dir / "part_0001.fsph"));
}

TEST(Snapshot, TruncatedAtEveryOffsetIsRejected) {
  TempDir dir("fsph_snap");
  write_snapshot(dir / "whole.fsph", sample(3));
  const std::string bytes = slurp(dir / "whole.fsph");
  ASSERT_GT(bytes.size(), 100u);
  const std::string cut = dir / "part_0000.fsph";
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    spit(cut, bytes.substr(0, n));
    const std::string msg = read_error(cut);
    EXPECT_NE(msg.find(cut), std::string::npos) << "cut at " << n << ": '" << msg << "'";
  }
}

TEST(Snapshot, BadMagicVersionAndSizesAreRejected) {
  TempDir dir("fsph_snap");
  write_snapshot(dir / "good.fsph", sample(2));
  const std::string good = slurp(dir / "good.fsph");
  const std::string p = dir / "bad.fsph";
  auto expect_rejected = [&](const std::string& bytes, const std::string& word) {
    spit(p, bytes);
    const std::string msg = read_error(p);
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
    EXPECT_NE(msg.find(word), std::string::npos) << msg;
  };
  std::string b = good;
  b[0] = 'X';
  expect_rejected(b, "magic");
  expect_rejected("hello world, this is not a snapshot at all", "magic");
  b = good;
  b[8] = 2;  // version 2
  expect_rejected(b, "version");
  expect_rejected(good + "x", "trailing");
  b = good;
  b[b.size() - 2] = 'X';  // end marker damaged
  expect_rejected(b, "end marker");
  // A header announcing more particles than the file holds must not allocate or crash.
  auto with_np = [&](const std::string& np) {
    std::string s = good;
    const auto at = s.find("np 2\n");
    s.replace(at, 5, "np " + np + "\n");
    std::uint32_t h;
    std::memcpy(&h, &good[12], 4);
    h += std::uint32_t(s.size() - good.size());
    std::memcpy(&s[12], &h, 4);
    return s;
  };
  expect_rejected(with_np("3"), "truncated");
  expect_rejected(with_np("1152921504606846976"), "truncated");
  expect_rejected(with_np("18446744073709551615"), "truncated");
  expect_rejected(with_np("-1"), "np");
  EXPECT_NE(read_error(dir / "missing.fsph").find(dir / "missing.fsph"), std::string::npos);
}

TEST(Snapshot, WriteRejectsInconsistentData) {
  TempDir dir("fsph_snap");
  Snapshot s = sample(2);
  s.fields[1].data.pop_back();
  EXPECT_THROW(write_snapshot(dir / "part_0000.fsph", s), std::runtime_error);
  s = sample(2);
  s.fields.push_back(s.fields[0]);  // duplicate name
  EXPECT_THROW(write_snapshot(dir / "part_0000.fsph", s), std::runtime_error);
  s = sample(2);
  s.attributes["bad key"] = "x";
  EXPECT_THROW(write_snapshot(dir / "part_0000.fsph", s), std::runtime_error);
  s = sample(2);
  s.attributes["note"] = "two\nlines";
  EXPECT_THROW(write_snapshot(dir / "part_0000.fsph", s), std::runtime_error);
  EXPECT_TRUE(dir_entries(dir.path).empty());
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemp) {
  TempDir dir("fsph_snap");
  const std::string p = dir / "out.txt";
  write_file_atomic(p, std::string(10000, 'a'));
  write_file_atomic(p, "short");
  EXPECT_EQ(slurp(p), "short");
  write_file_atomic(p, "");
  EXPECT_EQ(slurp(p), "");
  EXPECT_EQ(dir_entries(dir.path), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(atomic_temp_path(p), p + ".tmp." + std::to_string(::getpid()));
}

TEST(AtomicFile, FailedWriteKeepsOldFileAndRemovesTemp) {
  TempDir dir("fsph_snap");
  const std::string p = dir / "out.txt";
  write_file_atomic(p, "old");
  EXPECT_THROW(write_file_atomic(p, [](std::FILE* f) {
                 std::fputs("partial", f);
                 throw std::runtime_error("writer failed");
               }),
               std::runtime_error);
  EXPECT_EQ(slurp(p), "old");
  EXPECT_EQ(dir_entries(dir.path), std::vector<std::string>{"out.txt"});
  const std::string nowhere = dir / "no/such/folder/x.txt";
  try {
    write_file_atomic(nowhere, "x");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }
}

TEST(Snapshot, ListSnapshotsInNumberOrder) {
  TempDir dir("fsph_snap");
  for (const char* n : {"part_0010.fsph", "part_0002.fsph", "part_10000.fsph", "part_0001.fsph",
                        "part_0003.fsph.tmp.123", "part_12.fsph", "part_00x1.fsph", "notes.txt", "part_0004.vtp"})
    spit(dir / n, "x");
  fs::create_directories(dir.path / "part_0005.fsph");  // a folder, not a snapshot
  const auto list = list_snapshots(dir.path.string());
  std::vector<std::string> names;
  for (const auto& f : list) names.push_back(fs::path(f).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"part_0001.fsph", "part_0002.fsph", "part_0010.fsph", "part_10000.fsph"}));
  EXPECT_EQ(list[0], dir / "part_0001.fsph");
  EXPECT_TRUE(list_snapshots(dir / "missing").empty());
  EXPECT_EQ(fs::path(snapshot_path("out", 7)).filename(), "part_0007.fsph");
  EXPECT_EQ(fs::path(snapshot_path("out", 123456)).filename(), "part_123456.fsph");
  std::uint64_t n = 0;
  EXPECT_TRUE(parse_snapshot_name("a/b/part_0042.fsph", &n));
  EXPECT_EQ(n, 42u);
  EXPECT_FALSE(parse_snapshot_name("part_0042.fsph.tmp.9", &n));
}

// ---- fibersph-vtk, run as a program -------------------------------------------------

namespace {

const std::string kTool = FIBERSPH_BIN_DIR "/fibersph-vtk";

// Runs fibersph-vtk with args; returns its exit code, output (stdout + stderr) in *out.
int run_tool(const std::string& args, std::string* out, const TempDir& dir) {
  const std::string log = dir / "tool.log";
  const int st = std::system(("'" + kTool + "' " + args + " > '" + log + "' 2>&1").c_str());
  *out = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  return parts;
}

bool tool_has_vtk(const TempDir& dir) {
  std::string out;
  EXPECT_EQ(run_tool("--version", &out, dir), 0) << out;
  return out.find("vtk: yes") != std::string::npos;
}

}  // namespace

TEST(FibersphVtk, CsvHeaderAndValues) {
  ASSERT_TRUE(fs::exists(kTool)) << "build target fibersph-vtk first: " << kTool;
  TempDir dir("fsph_snap");
  const Snapshot s0 = sample(3, 0.0), s1 = sample(3, 0.25);
  write_snapshot(dir / "part_0000.fsph", s0);
  write_snapshot(dir / "part_0001.fsph", s1);
  std::string out;
  ASSERT_EQ(run_tool("'" + dir.path.string() + "' --csv", &out, dir), 0) << out;
  EXPECT_FALSE(fs::exists(dir.path / "vtk"));  // --csv alone: CSV only

  const auto lines = split(slurp(dir / "csv/part_0001.csv"), '\n');
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "x,y,z,vx,vy,vz,rho,p,mk,fluid,idp,kind,a11,a22,a33,a12,a13,a23,a1,a2,a3,px,py,pz,alignment,visc");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = split(lines[i + 1], ',');
    ASSERT_EQ(v.size(), 26u) << lines[i + 1];
    auto num = [&](int col) { return std::strtod(v[std::size_t(col)].c_str(), nullptr); };
    for (int c = 0; c < 3; ++c) EXPECT_EQ(num(c), s1.find("pos")->get(i, c));  // f64 exact
    for (int c = 0; c < 3; ++c) EXPECT_EQ(float(num(3 + c)), float(s1.find("vel")->get(i, c)));  // f32 exact
    EXPECT_EQ(num(6), s1.find("rho")->get(i));
    EXPECT_EQ(float(num(7)), float(s1.find("press")->get(i)));
    EXPECT_EQ(v[8], std::to_string(unsigned(s1.find("mk")->get(i))));
    EXPECT_EQ(v[9], s1.find("kind")->get(i) == 2 ? "1" : "0");
    EXPECT_EQ(v[10], std::to_string(std::uint32_t(s1.find("idp")->get(i))));
    EXPECT_EQ(v[11], std::to_string(unsigned(s1.find("kind")->get(i))));
    for (int c = 0; c < 6; ++c) EXPECT_EQ(num(12 + c), s1.find("orient")->get(i, c));
    // Derived from orient: eigenvalues largest first (sum = trace = 1), unit principal direction
    // with a v = a1 v, alignment = a1.
    EXPECT_GE(num(18), num(19));
    EXPECT_GE(num(19), num(20));
    EXPECT_NEAR(num(18) + num(19) + num(20), 1.0, 1e-12);
    const double p[3] = {num(21), num(22), num(23)};
    EXPECT_NEAR(p[0] * p[0] + p[1] * p[1] + p[2] * p[2], 1.0, 1e-12);
    const SnapshotField* o = s1.find("orient");
    const double a[3][3] = {{o->get(i, 0), o->get(i, 3), o->get(i, 4)},
                            {o->get(i, 3), o->get(i, 1), o->get(i, 5)},
                            {o->get(i, 4), o->get(i, 5), o->get(i, 2)}};
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(a[r][0] * p[0] + a[r][1] * p[1] + a[r][2] * p[2], num(18) * p[r], 1e-12);
    EXPECT_EQ(num(24), num(18));
    EXPECT_EQ(float(num(25)), float(s1.find("visc")->get(i)));
  }
  EXPECT_EQ(split(lines[3], ',')[10], "14");
  EXPECT_EQ(split(lines[2], ',')[10], "4294967295");
  EXPECT_EQ(slurp(dir / "csv/index.csv"), "file,time\npart_0000.csv,0\npart_0001.csv,0.25\n");

  // --first/--last select by number; an empty snapshot gives a header-only file.
  write_snapshot(dir / "part_0002.fsph", sample(0, 0.5));
  fs::remove_all(dir.path / "csv");
  ASSERT_EQ(run_tool("'" + dir.path.string() + "' --csv --first 1 --last 2", &out, dir), 0) << out;
  EXPECT_FALSE(fs::exists(dir.path / "csv/part_0000.csv"));
  EXPECT_EQ(split(slurp(dir / "csv/part_0002.csv"), '\n').size(), 1u);
  EXPECT_EQ(slurp(dir / "csv/index.csv"), "file,time\npart_0001.csv,0.25\npart_0002.csv,0.5\n");
  for (const auto& name : dir_entries(dir.path / "csv")) EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST(FibersphVtk, ErrorsAreMessagesWithExitCode1) {
  ASSERT_TRUE(fs::exists(kTool)) << kTool;
  TempDir dir("fsph_snap");
  std::string out;
  EXPECT_EQ(run_tool("'" + dir.path.string() + "' --csv", &out, dir), 1);
  EXPECT_NE(out.find("no snapshots"), std::string::npos) << out;
  EXPECT_EQ(run_tool("'" + (dir / "missing") + "' --csv", &out, dir), 1);
  EXPECT_NE(out.find("not a folder"), std::string::npos) << out;
  EXPECT_EQ(run_tool("--bogus", &out, dir), 1);
  EXPECT_NE(out.find("usage"), std::string::npos) << out;
  EXPECT_EQ(run_tool("'" + dir.path.string() + "' --first x", &out, dir), 1);

  write_snapshot(dir / "part_0000.fsph", sample(2));
  const std::string bytes = slurp(dir / "part_0000.fsph");
  spit(dir / "part_0001.fsph", bytes.substr(0, bytes.size() - 3));
  EXPECT_EQ(run_tool("'" + dir.path.string() + "' --csv", &out, dir), 1);
  EXPECT_NE(out.find(dir / "part_0001.fsph"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir.path / "csv/part_0000.csv"));  // the good one is still converted
}

TEST(FibersphVtk, VtpAndSeries) {
  ASSERT_TRUE(fs::exists(kTool)) << kTool;
  TempDir dir("fsph_snap");
  write_snapshot(dir / "part_0000.fsph", sample(3, 0.0));
  write_snapshot(dir / "part_0001.fsph", sample(3, 0.125));
  std::string out;
  if (!tool_has_vtk(dir)) {
    EXPECT_EQ(run_tool("'" + dir.path.string() + "'", &out, dir), 1);
    EXPECT_NE(out.find("without VTK"), std::string::npos) << out;
    GTEST_SKIP() << "fibersph-vtk was built without VTK";
  }
  ASSERT_EQ(run_tool("'" + dir.path.string() + "'", &out, dir), 0) << out;
  EXPECT_FALSE(fs::exists(dir.path / "csv"));
  for (const char* f : {"vtk/part_0000.vtp", "vtk/part_0001.vtp"}) {
    const std::string head = slurp(dir / f).substr(0, 9);
    EXPECT_TRUE(head.rfind("<?xml", 0) == 0 || head.rfind("<VTKFile", 0) == 0) << f << ": " << head;
  }
  const std::string pvd = slurp(dir / "vtk/series.pvd");
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"part_0000.vtp\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.125\" group=\"\" part=\"0\" file=\"part_0001.vtp\""), std::string::npos) << pvd;
  for (const auto& name : dir_entries(dir.path / "vtk")) EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;

  // Read back through VTK: points, vertex cells, and the arrays with their component counts.
  ASSERT_EQ(run_tool("--check '" + (dir / "vtk/part_0001.vtp") + "'", &out, dir), 0) << out;
  for (const char* want : {"points 3\n", "verts 3\n", "array idp 1 unsigned int\n", "array pos 3 double\n",
                           "array vel 3 float\n", "array rho 1 double\n", "array press 1 float\n",
                           "array mk 1 unsigned short\n", "array kind 1 unsigned char\n",
                           "array orient 9 double\n", "array orient6 6 double\n", "array visc 1 float\n",
                           "array orient_eigenvalues 3 double\n", "array orient_principal 3 double\n",
                           "array orient_alignment 1 double\n",
                           "array fluid 1 unsigned char\n"})
    EXPECT_NE(out.find(want), std::string::npos) << want << " not in:\n" << out;

  // --csv --vtk: both.
  ASSERT_EQ(run_tool("'" + dir.path.string() + "' --csv --vtk", &out, dir), 0) << out;
  EXPECT_TRUE(fs::exists(dir.path / "csv/part_0001.csv"));
  EXPECT_TRUE(fs::exists(dir.path / "vtk/part_0001.vtp"));
}
