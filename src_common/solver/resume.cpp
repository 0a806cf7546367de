#include "solver/resume.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/error.h"
#include "io/snapshot.h"
#include "particles/particle_view.h"

namespace fsph {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw RunError("cannot resume from " + path + ": " + why);
}

double number_attr(const Snapshot& sn, const std::string& path, const std::string& key, bool required) {
  const auto it = sn.attributes.find(key);
  if (it == sn.attributes.end()) {
    if (required) refuse(path, "its header has no '" + key + "' attribute (not a snapshot of fibersph)");
    return -1;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || !std::isfinite(v)) refuse(path, "attribute '" + key + "' is '" + it->second + "', not a number");
  return v;
}

// A count attribute (particles): absent gives -1.
long long count_attr(const Snapshot& sn, const std::string& path, const std::string& key) {
  const double v = number_attr(sn, path, key, false);
  if (sn.attributes.count(key) && !(v >= 0 && v <= 4e9 && v == std::floor(v)))
    refuse(path, "attribute '" + key + "' is " + sn.attributes.at(key) + ", not a particle count");
  return sn.attributes.count(key) ? (long long)v : -1;
}

const SnapshotField& field(const Snapshot& sn, const std::string& path, const std::string& name, int ncomp) {
  const SnapshotField* f = sn.find(name);
  if (!f) refuse(path, "it has no '" + name + "' field");
  if (f->ncomp != ncomp) refuse(path, "field '" + name + "' has " + std::to_string(f->ncomp) + " components, not " + std::to_string(ncomp));
  return *f;
}

}  // namespace

ResumePoint apply_resume(const std::string& path, SimSetup& s) {
  const Snapshot sn = read_snapshot(path);  // throws, naming the path, for a missing or truncated file
  ResumePoint r;
  r.snapshot = path;
  if (!parse_snapshot_name(path, &r.next_number)) refuse(path, "its name is not part_NNNN.fsph");
  ++r.next_number;
  const auto c = sn.attributes.find("case");
  if (c == sn.attributes.end() || c->second != s.case_name)
    refuse(path, "it is of case '" + (c == sn.attributes.end() ? std::string("?") : c->second) + "', not '" + s.case_name + "'");
  if (int(number_attr(sn, path, "dim", true)) != s.dim) refuse(path, "its dimension differs from the case's");
  // dp_m round-trips; older snapshots have dp with 6 decimals only: compared to that precision.
  const double dp_m = number_attr(sn, path, "dp_m", false), dp = dp_m > 0 ? dp_m : number_attr(sn, path, "dp", true);
  if (std::fabs(dp - s.dp) > (dp_m > 0 ? 1e-12 * s.dp : 5e-7 + 1e-9 * s.dp))
    refuse(path, "it was run at dp " + std::to_string(dp) + ", this run has dp " + std::to_string(s.dp) + " (give the same --dp)");
  r.time = sn.time;
  r.step = sn.step;
  if (!(r.time < s.time_max)) refuse(path, "its time " + std::to_string(r.time) + " s is not before TimeMax " + std::to_string(s.time_max) + " s (raise it with --tmax)");
  r.ke_peak = std::fmax(0.0, number_attr(sn, path, "ke_peak_j", false));
  r.ke_peak_t = std::fmax(0.0, number_attr(sn, path, "ke_peak_t", false));
  const std::size_t fluid_generated = s.count(kKindFluid);
  const long long nf0 = count_attr(sn, path, "fluid_initial");
  if (nf0 >= 0 && std::size_t(nf0) != fluid_generated)
    refuse(path, "its run started with " + std::to_string(nf0) + " fluid particles, the case generates " + std::to_string(fluid_generated));
  r.fluid_initial = fluid_generated;
  const long long ed = count_attr(sn, path, "excluded_domain"), er = count_attr(sn, path, "excluded_rho"),
                  en = count_attr(sn, path, "excluded_nonfinite");
  r.excluded_domain = std::uint64_t(ed > 0 ? ed : 0), r.excluded_rho = std::uint64_t(er > 0 ? er : 0);
  r.excluded_nonfinite = std::uint64_t(en > 0 ? en : 0);
  const double dt_next = number_attr(sn, path, "dt_next", false);
  s.resumed = {true, r.step, dt_next > 0 ? dt_next : 0.0};

  const SnapshotField &idp = field(sn, path, "idp", 1), &pos = field(sn, path, "pos", 3), &vel = field(sn, path, "vel", 3),
                      &rho = field(sn, path, "rho", 1), &mk = field(sn, path, "mk", 1), &kind = field(sn, path, "kind", 1);
  const SnapshotField* orient = s.has_fibres() ? &field(sn, path, "orient", 6) : nullptr;
  std::uint32_t max_id = 0;
  for (std::uint32_t id : s.idp) max_id = id > max_id ? id : max_id;
  std::vector<long long> at(std::size_t(max_id) + 1, -1);  // generated index of each particle id
  for (std::size_t k = 0; k < s.idp.size(); ++k) at[s.idp[k]] = (long long)k;
  SimSetup o = s;  // the generated state, read while s is rebuilt in the snapshot's order
  s.pos.clear(), s.vel.clear(), s.rho.clear(), s.mk.clear(), s.kind.clear(), s.idp.clear(), s.orient.clear();
  const SnapshotField* has_orient = sn.find("has_orient");
  s.orient_particles = 0;
  for (std::size_t i = 0; i < sn.np; ++i) {
    const double idv = idp.get(i);
    const long long k = idv >= 0 && idv <= double(max_id) ? at[std::size_t(idv)] : -1;
    if (k == -2) refuse(path, "particle id " + std::to_string((long long)idv) + " appears twice");
    if (k < 0) refuse(path, "particle id " + std::to_string((long long)idv) + " is not in the case as generated");
    if (kind.get(i) != o.kind[k] || mk.get(i) != o.mk[k])
      refuse(path, "particle id " + std::to_string((long long)idv) + " has another kind or mk than in the case (another geometry?)");
    at[std::size_t(idv)] = -2;  // each id once
    if (orient && has_orient && has_orient->get(i) != 0) ++s.orient_particles;
    s.idp.push_back(o.idp[k]);
    s.mk.push_back(o.mk[k]);
    s.kind.push_back(o.kind[k]);
    s.pos.push_back({pos.get(i, 0), pos.get(i, 1), pos.get(i, 2)});
    s.vel.push_back({vel.get(i, 0), vel.get(i, 1), vel.get(i, 2)});
    s.rho.push_back(rho.get(i));
    if (orient)
      s.orient.push_back({orient->get(i, 0), orient->get(i, 1), orient->get(i, 2), orient->get(i, 3), orient->get(i, 4), orient->get(i, 5)});
  }
  // Only fluid leaves a run (excluded), and the snapshot counts what left.
  const std::size_t bound = o.pos.size() - fluid_generated, fluid = s.count(kKindFluid);
  if (s.pos.size() - fluid != bound)
    refuse(path, "it holds " + std::to_string(s.pos.size() - fluid) + " boundary particles, the case " + std::to_string(bound));
  const std::uint64_t left = r.excluded_domain + r.excluded_rho + r.excluded_nonfinite;
  if (nf0 >= 0 && fluid_generated - fluid != left)  // older snapshots do not count what left
    refuse(path, "it lacks " + std::to_string(fluid_generated - fluid) + " fluid particles of the case but counts " +
                     std::to_string(left) + " excluded");
  if (orient && !has_orient) refuse(path, "it has no 'has_orient' field");
  if (s.idp.empty()) refuse(path, "it holds no particles");
  return r;
}

}  // namespace fsph
