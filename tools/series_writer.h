// Series files listing the converted snapshots with their times (CSV index, ParaView .pvd).
#pragma once
#include <string>
#include <vector>

namespace fsph::tools {

// One converted snapshot: file name relative to the series file, and its time.
struct SeriesEntry {
  std::string file;
  double time = 0;
};
void write_csv_index(const std::string& path, const std::vector<SeriesEntry>& entries);  // file,time
void write_pvd(const std::string& path, const std::vector<SeriesEntry>& entries);        // ParaView collection

}  // namespace fsph::tools
