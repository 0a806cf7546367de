// fibersph-vtk: converts the snapshots of an output folder to VTK PolyData and/or CSV.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_writer.h"
#include "io/snapshot.h"
#include "series_writer.h"
#include "vtk_writer.h"

namespace fs = std::filesystem;
using namespace fsph;

namespace {

const char* const kUsage =
    "usage: fibersph-vtk OUTDIR [--csv] [--vtk] [--first N] [--last N]\n"
    "       fibersph-vtk --check FILE.vtp | --version | --help\n"
    "Converts OUTDIR/part_NNNN.fsph to OUTDIR/vtk/part_NNNN.vtp + series.pvd (default, --vtk)\n"
    "and/or OUTDIR/csv/part_NNNN.csv + index.csv (--csv). --first/--last select snapshot\n"
    "numbers (inclusive).\n";

int fail(const std::string& msg) {
  std::fprintf(stderr, "fibersph-vtk: error: %s\n", msg.c_str());
  return 1;
}

bool parse_u64(const char* s, std::uint64_t* out) {
  if (!s || !*s) return false;
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(s, &end, 10);
  if (errno || *end || *s == '-' || *s == '+') return false;
  *out = v;
  return true;
}

struct Options {
  std::string outdir;
  bool csv = false, vtk = false;
  std::uint64_t first = 0, last = std::numeric_limits<std::uint64_t>::max();
};

int convert(const Options& o) {
  std::error_code ec;
  if (!fs::is_directory(o.outdir, ec)) return fail("'" + o.outdir + "' is not a folder");
  std::vector<std::string> files;
  for (const auto& f : list_snapshots(o.outdir)) {
    std::uint64_t n = 0;
    if (parse_snapshot_name(f, &n) && n >= o.first && n <= o.last) files.push_back(f);
  }
  if (files.empty()) return fail("no snapshots (part_NNNN.fsph) found in '" + o.outdir + "'" +
                                 (o.first > 0 || o.last != std::numeric_limits<std::uint64_t>::max()
                                      ? " in the range selected by --first/--last" : ""));
  const fs::path vtk_dir = fs::path(o.outdir) / "vtk", csv_dir = fs::path(o.outdir) / "csv";
  for (const auto& [on, dir] : {std::pair{o.vtk, vtk_dir}, std::pair{o.csv, csv_dir}}) {
    if (!on) continue;
    fs::create_directories(dir, ec);
    if (ec) return fail("cannot create '" + dir.string() + "': " + ec.message());
  }

  std::vector<tools::SeriesEntry> vtk_series, csv_series;
  int errors = 0;
  for (const auto& file : files) {
    try {
      const Snapshot s = read_snapshot(file);
      const std::string stem = fs::path(file).stem().string();
      if (o.vtk) {
        tools::write_vtp((vtk_dir / (stem + ".vtp")).string(), s);
        vtk_series.push_back({stem + ".vtp", s.time});
      }
      if (o.csv) {
        tools::write_csv((csv_dir / (stem + ".csv")).string(), s);
        csv_series.push_back({stem + ".csv", s.time});
      }
    } catch (const std::exception& e) {
      fail(e.what());
      ++errors;
    }
  }
  try {
    if (o.vtk && !vtk_series.empty()) tools::write_pvd((vtk_dir / "series.pvd").string(), vtk_series);
    if (o.csv && !csv_series.empty()) tools::write_csv_index((csv_dir / "index.csv").string(), csv_series);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  const std::size_t done = files.size() - std::size_t(errors);
  std::string where = o.vtk ? vtk_dir.string() : "";
  if (o.csv) where += (where.empty() ? "" : " and ") + csv_dir.string();
  std::printf("fibersph-vtk: converted %zu of %zu snapshots into %s\n", done, files.size(), where.c_str());
  if (errors) return fail(std::to_string(errors) + " snapshot(s) could not be converted");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--version") {
      std::printf("fibersph-vtk 1 (snapshot format 1)\nvtk: %s\n",
                  tools::vtk_available() ? ("yes " + tools::vtk_version()).c_str() : "no");
      return 0;
    } else if (a == "--check") {
      if (i + 1 >= argc) return fail("--check needs a file");
      try {
        std::string report;
        tools::check_vtp(argv[i + 1], &report);
        std::fputs(report.c_str(), stdout);
        return 0;
      } catch (const std::exception& e) {
        return fail(e.what());
      }
    } else if (a == "--csv") {
      o.csv = true;
    } else if (a == "--vtk") {
      o.vtk = true;
    } else if (a == "--first" || a == "--last") {
      std::uint64_t n;
      if (i + 1 >= argc || !parse_u64(argv[i + 1], &n)) return fail(a + " needs a snapshot number\n" + kUsage);
      (a == "--first" ? o.first : o.last) = n;
      ++i;
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "'\n" + kUsage);
    } else if (o.outdir.empty()) {
      o.outdir = a;
    } else {
      return fail("more than one output folder given ('" + o.outdir + "', '" + a + "')");
    }
  }
  if (o.outdir.empty()) return fail(std::string("no output folder given\n") + kUsage);
  if (o.first > o.last) return fail("--first is after --last");
  if (!o.csv) o.vtk = true;  // default mode; --csv alone means CSV only
  if (o.vtk && !tools::vtk_available())
    return fail("VTK output was asked for, but this fibersph-vtk was built without VTK "
                "(FIBERSPH_WITH_VTK=OFF or VTK not found); use --csv");
  try {
    return convert(o);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
