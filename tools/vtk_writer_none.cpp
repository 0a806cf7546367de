#include <stdexcept>

#include "vtk_writer.h"

namespace fsph::tools {

static const char* const kNoVtk =
    "this fibersph-vtk was built without VTK (FIBERSPH_WITH_VTK=OFF or VTK not found); use --csv";

bool vtk_available() { return false; }
std::string vtk_version() { return ""; }
void write_vtp(const std::string&, const Snapshot&) { throw std::runtime_error(kNoVtk); }
void check_vtp(const std::string&, std::string*) { throw std::runtime_error(kNoVtk); }

}  // namespace fsph::tools
