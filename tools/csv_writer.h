// CSV export of a snapshot.
#pragma once
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace fsph::tools {

// One CSV column: component comp of snapshot field `field`; field -1 is the derived
// "fluid" column (1 where kind == 2, else 0); field kOrientDerivedField the columns derived
// from orient (comp 0-6: a1 a2 a3 eigenvalues largest first, px py pz principal direction,
// alignment = a1; see orient_derived.h).
constexpr int kOrientDerivedField = -2;
struct CsvColumn {
  std::string name;
  int field = -1;
  int comp = 0;
};
// Known fields first (x,y,z, vx,vy,vz, rho, p, mk, fluid, idp, kind), then the others in
// file order; multi-component fields as name_0, name_1, ...; orient(6) as a11 ... a23
// followed by a1,a2,a3,px,py,pz,alignment.
std::vector<CsvColumn> csv_columns(const Snapshot& s);
void write_csv(const std::string& path, const Snapshot& s);

// Column name quoted for CSV where it holds a comma or a quote.
std::string csv_quote(const std::string& s);

}  // namespace fsph::tools
