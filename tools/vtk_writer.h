// VTK PolyData export. Implemented in vtk_writer.cpp (the only file that includes VTK
// headers) or, in a build without VTK, by vtk_writer_none.cpp.
#pragma once
#include <string>

#include "io/snapshot.h"

namespace fsph::tools {

bool vtk_available();
std::string vtk_version();  // "" without VTK
// One vertex cell per particle, every field as a point array (orient(6) also as a 3x3
// tensor "orient", plus orient_eigenvalues, orient_principal and orient_alignment: see
// orient_derived.h), a derived "fluid" array, TimeValue field data; XML binary appended, written
// under a temporary name and renamed. Throws std::runtime_error naming path.
void write_vtp(const std::string& path, const Snapshot& s);
// Reads a .vtp back and prints its point count and arrays (for tests and quick checks).
void check_vtp(const std::string& path, std::string* report);

}  // namespace fsph::tools
