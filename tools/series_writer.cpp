#include "series_writer.h"

#include <cstdio>

#include "csv_writer.h"
#include "io/atomic_file.h"

namespace fsph::tools {
namespace {

std::string fmt_time(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", t);
  return buf;
}

}  // namespace

void write_csv_index(const std::string& path, const std::vector<SeriesEntry>& entries) {
  std::string text = "file,time\n";
  for (const auto& e : entries) text += csv_quote(e.file) + "," + fmt_time(e.time) + "\n";
  write_file_atomic(path, text);
}

void write_pvd(const std::string& path, const std::vector<SeriesEntry>& entries) {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& e : entries) {
    std::string file;
    for (char c : e.file) {
      if (c == '&') file += "&amp;";
      else if (c == '"') file += "&quot;";
      else if (c == '<') file += "&lt;";
      else file += c;
    }
    text += "    <DataSet timestep=\"" + fmt_time(e.time) + "\" group=\"\" part=\"0\" file=\"" + file + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, text);
}

}  // namespace fsph::tools
