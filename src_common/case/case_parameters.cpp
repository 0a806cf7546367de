// <execution>: <parameter key= value=/> into Parameters, <simulationdomain>, periodicity.
// Key semantics follow DualSPHysics JSph::LoadConfigParameters.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "case/case_def.h"
#include "case/case_xml.h"

namespace fsph::casexml {
namespace {

const char* kDomainAllowed = "a number, default, default + X, default - X, default + X%, default - X%";

// DualSPHysics keys that are accepted but do nothing in this project.
const char* kNoEffect[] = {"SavePosDouble", "PosDouble", "RigidAlgorithm", "FtPause", "FtIgnoreRadius",
                           "DtAllParticles", "DtFixedFile", "WrnPartsOut", "MinFluidStop", "RelaxationDt",
                           "SlipMode", "NoPenetration", "MdbcFastSingle", "MdbcThreshold", "TimeOutExtra",
                           "NstepsBreak"};
// Keys that later features read from Parameters::raw: accepted silently.
const char* kLater[] = {"Precision"};

bool parse_domain(const std::string& text, DomainBound& out) {
  std::string t = trim(text);
  std::string low = t;
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  double v = 0;
  if (parse_number(t, v)) {
    out = {DomainBound::Mode::absolute, v};
    return true;
  }
  if (low.compare(0, 7, "default") != 0) return false;
  std::string rest = trim(t.substr(7));
  if (rest.empty()) {
    out = {DomainBound::Mode::default_offset, 0};
    return true;
  }
  if (rest[0] != '+' && rest[0] != '-') return false;
  const double sign = rest[0] == '-' ? -1 : 1;
  rest = trim(rest.substr(1));
  const bool percent = !rest.empty() && rest.back() == '%';
  if (percent) rest = trim(rest.substr(0, rest.size() - 1));
  if (rest.empty() || rest[0] == '+' || rest[0] == '-' || !parse_number(rest, v)) return false;
  out = {percent ? DomainBound::Mode::default_percent : DomainBound::Mode::default_offset, sign * v};
  return true;
}

bool is_default(const DomainBound& b) { return b.mode == DomainBound::Mode::default_offset && b.value == 0; }

class ParamReader {
 public:
  ParamReader(const XmlContext& x, CaseDef& c) : x_(x), c_(c), p_(c.params) {}
  void parameters(const pugi::xml_node& n);
  void domain(const pugi::xml_node& n);
  void finish(const pugi::xml_node& execution);

 private:
  void warn(const pugi::xml_node& n, const std::string& msg) {
    c_.warnings.push_back(x_.file() + ":" + std::to_string(x_.line(n)) + ": " + msg);
  }
  void parameter(const pugi::xml_node& n);
  const XmlContext& x_;
  CaseDef& c_;
  Parameters& p_;
  bool domain_seen_ = false, domain_set_ = false, resize_old_ = false;
  int domain_line_ = 0;
};

void ParamReader::parameters(const pugi::xml_node& ps) {
  for (auto n : x_.children(ps)) {
    const std::string name = n.name();
    if (name == "parameter") parameter(n);
    else if (name == "simulationdomain") domain(n);
    else warn(n, "<" + name + "> in <parameters> is unknown and ignored");
  }
}

void ParamReader::parameter(const pugi::xml_node& n) {
  const std::string key = x_.str(n, "key", "a parameter name, e.g. TimeMax");
  if (key.empty() || key[0] == '#') return;  // '#' comments a parameter out (DualSPHysics convention)
  const std::string value = x_.str(n, "value", "the value of " + key);
  const int line = x_.line(n);
  if (p_.raw.count(key)) warn(n, "parameter " + key + " is given twice; the last value is used");
  p_.raw[key] = {value, line};

  auto num = [&] { return x_.to_num(n, "value", value, key); };
  auto integer = [&] { return x_.to_int(n, "value", value, key); };
  auto bad = [&](const std::string& allowed) {
    x_.fail(n, "value", key + " = " + value + " is out of range", allowed);
  };
  auto pick = [&](int lo, int hi, const std::string& allowed) {
    const int v = integer();
    if (v < lo || v > hi) bad(allowed);
    return v;
  };
  auto at_least = [&](double lo, bool strict) {
    const double v = num();
    if (strict ? !(v > lo) : !(v >= lo)) bad(std::string("a number ") + (strict ? "> " : ">= ") + (lo == 0 ? "0" : "1"));
    return v;
  };

  if (key == "StepAlgorithm") p_.step_algorithm = pick(1, 2, "1 (Verlet), 2 (Symplectic)");
  else if (key == "VerletSteps") p_.verlet_steps = pick(1, 1 << 30, "an integer >= 1");
  else if (key == "SymplecticSorts")
    p_.symplectic_sorts = pick(1, 2, "1 (one cell sort a step, before the corrector; the predictor keeps its cells within a skin), 2 (also before the predictor, as DualSPHysics)");
  else if (key == "Kernel") p_.kernel = pick(1, 2, "1 (cubic spline), 2 (Wendland)");
  else if (key == "ViscoTreatment") p_.visco_treatment = pick(1, 3, "1 (artificial), 2 (laminar+SPS), 3 (laminar)");
  else if (key == "Visco") p_.visco = at_least(0, false);
  else if (key == "ViscoBoundFactor") p_.visco_bound_factor = at_least(0, false);
  else if (key == "ViscoBoundSlipLength") p_.visco_bound_slip_length = at_least(0, false);
  else if (key == "ViscoBoundPlasticSlipLength") p_.visco_bound_plastic_slip_length = at_least(0, false);
  else if (key == "DensityDT")
    p_.density_dt = pick(0, 3, "0 (none), 1 (Molteni), 2 (Fourtakas), 3 (Fourtakas full)");
  else if (key == "DensityDTvalue") p_.density_dt_value = at_least(0, false);
  else if (key == "DeltaSPH") {  // deprecated form of DensityDT=1 + DensityDTvalue
    const double v = at_least(0, false);
    if (v > 0) p_.density_dt = 1, p_.density_dt_value = v;
    warn(n, "parameter DeltaSPH is deprecated; it is read as DensityDT=1 with DensityDTvalue=" + value);
  } else if (key == "CoefDtMin") p_.coef_dt_min = at_least(0, true);
  else if (key == "DtIni") p_.dt_ini = at_least(0, false);
  else if (key == "DtMin") p_.dt_min = at_least(0, false);
  else if (key == "DtFixed") p_.dt_fixed = at_least(0, false);
  else if (key == "TimeMax") p_.time_max = at_least(0, true);
  else if (key == "TimeOut") p_.time_out = at_least(0, true);
  else if (key == "PartsOutMax") {
    p_.parts_out_max = num();
    if (!(p_.parts_out_max >= 0 && p_.parts_out_max <= 1)) bad("a fraction 0 .. 1");
  } else if (key == "StopKineticRatio") {
    p_.stop_kinetic_ratio = num();
    if (!(p_.stop_kinetic_ratio >= 0 && p_.stop_kinetic_ratio < 1))
      bad("a fraction 0 <= r < 1 of the peak kinetic energy (0: off), e.g. 1e-6");
  } else if (key == "StopKineticAfter") p_.stop_kinetic_after = at_least(0, false);
  else if (key == "RhopOutMin") p_.rhop_out_min = num();
  else if (key == "RhopOutMax") p_.rhop_out_max = num();
  else if (key == "Shifting")
    p_.shifting = pick(0, 3, "0 (none), 1 (ignore boundaries), 2 (ignore fixed), 3 (full)");
  else if (key == "ShiftCoef") {
    // dr = A h |v| dt gradC: A < 0 moves particles away from crowding; A > 0 moves them into it
    // (2-D column, A = +2: 206 of 375 fluid particles excluded in 2000 steps, -2: none).
    p_.shift_coef = num();
    if (!(p_.shift_coef <= 0))
      bad("a number <= 0 (DualSPHysics' default -2; 0: no shift): > 0 moves particles into crowding and clumps them");
  } else if (key == "ShiftTFS") p_.shift_tfs = at_least(0, false);
  else if (key == "Engine") {
    std::string v = value;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (v != "cpu" && v != "gpu" && v != "auto") x_.fail(n, "value", "Engine = " + value + " is not known", "cpu, gpu, auto");
    p_.engine = v;
  } else if (key == "NNViscousForm") {
    std::string v = value;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (v != "laminar" && v != "stress")
      x_.fail(n, "value", "NNViscousForm = " + value + " is not known", "laminar, stress");
    p_.nn_viscous_form = v;
  } else if (key == "NNViscosityMean") {
    std::string v = value;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (v != "arithmetic" && v != "harmonic" && v != "geometric")
      x_.fail(n, "value", "NNViscosityMean = " + value + " is not known", "arithmetic, harmonic, geometric");
    p_.nn_viscosity_mean = v;
  } else if (key == "NNViscousFirstMoment") {
    p_.nn_viscous_first_moment = pick(0, 1, "0 (off), 1 (first-moment correction of the laminar form)");
  } else if (key == "VelocityGradientCorrection") {
    p_.velocity_gradient_correction = pick(0, 1, "0 (off), 1 (on)");
  } else if (key == "ViscoImplicit") {
    p_.visco_implicit = pick(0, 1, "0 (explicit viscous term), 1 (implicit, backward Euler)");
  } else if (key == "ViscoImplicitTolerance") {
    p_.visco_implicit_tol = num();
    if (!(p_.visco_implicit_tol > 0 && p_.visco_implicit_tol < 1)) bad("a relative residual 0 < tol < 1, e.g. 1e-6");
  } else if (key == "ViscoImplicitMaxIter") {
    p_.visco_implicit_max_iter = pick(1, 1000000, "an integer 1 .. 1000000");
  } else if (key == "ViscoImplicitPicard") {
    p_.visco_implicit_picard = pick(0, 100, "0 (viscosity lagged from the start of the update) .. 100");
  } else if (key == "ViscoImplicitPrecond") {
    std::string v = value;
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    if (v != "jacobi" && v != "chebyshev")
      x_.fail(n, "value", "ViscoImplicitPrecond = " + value + " is not known", "jacobi, chebyshev");
    p_.visco_implicit_precond = v;
  } else if (key == "ViscoImplicitPrecondDegree") {
    p_.visco_implicit_precond_degree = pick(1, 32, "an integer 1 .. 32");
  } else if (key == "RheologyTreatment") {  // DualSPHysics-NNewtonian; nothing to store
    pick(1, 2, "1 (single-phase), 2 (single and multi-phase)");
  } else if (key == "VelocityGradientType") {  // DualSPHysics-NNewtonian; nothing to store
    pick(1, 2, "1 (finite differences, FDA), 2 (SPH)");
  } else if (key == "Boundary") {
    pick(1, 1, "1 (DBC; mDBC is not supported)");
  } else if (key.size() == 13 && key.compare(1, 11, "PeriodicInc") == 0) {
    // XPeriodicIncY & co: presence makes the axis periodic; the value shifts the other component.
    const int axis = key[0] - 'X', comp = key[12] - 'X';
    if (axis < 0 || axis > 2 || comp < 0 || comp > 2 || axis == comp) {
      warn(n, "parameter " + key + " is unknown and ignored");
      return;
    }
    p_.periodic[axis] = true;
    p_.periodic_inc[axis][comp] = num();
  } else if (key == "XYPeriodic" || key == "XZPeriodic" || key == "YZPeriodic") {
    for (int a = 0; a < 3; ++a) {
      p_.periodic[a] = (key[0] - 'X' == a) || (key[1] - 'X' == a);
      for (int b = 0; b < 3; ++b) p_.periodic_inc[a][b] = 0;
    }
  } else if (key == "IncZ") {  // deprecated: fraction added above the particles in z
    const double v = at_least(0, false);
    if (v > 0) p_.posmax[2] = {DomainBound::Mode::default_percent, 100 * v}, resize_old_ = true, p_.domain_line = x_.line(n);
    warn(n, "parameter IncZ is deprecated; it is read as simulationdomain posmax z=\"default + " +
                std::to_string(100 * v) + "%\"");
  } else if (key == "DomainFixed") {
    const auto parts = [&] {
      std::vector<std::string> s;
      std::size_t i = 0;
      for (;;) {
        const auto k = value.find(':', i);
        s.push_back(value.substr(i, k == std::string::npos ? k : k - i));
        if (k == std::string::npos) return s;
        i = k + 1;
      }
    }();
    if (parts.size() != 6) x_.fail(n, "value", "DomainFixed needs 6 values", "xmin:ymin:zmin:xmax:ymax:zmax");
    for (int k = 0; k < 6; ++k)
      (k < 3 ? p_.posmin[k] : p_.posmax[k - 3]) = {DomainBound::Mode::absolute, x_.to_num(n, "value", parts[k], key)};
    resize_old_ = true, p_.domain_line = x_.line(n);
  } else if (key.size() == 15 && key.compare(0, 11, "DomainFixed") == 0 && key[11] >= 'X' && key[11] <= 'Z' &&
             (key.compare(12, 3, "min") == 0 || key.compare(12, 3, "max") == 0)) {
    (key[13] == 'i' ? p_.posmin : p_.posmax)[key[11] - 'X'] = {DomainBound::Mode::absolute, num()};
    resize_old_ = true, p_.domain_line = x_.line(n);
  } else if (std::find_if(std::begin(kLater), std::end(kLater), [&](const char* k) { return key == k; }) !=
                 std::end(kLater)) {
    // read later from raw
  } else if (std::find_if(std::begin(kNoEffect), std::end(kNoEffect), [&](const char* k) { return key == k; }) !=
             std::end(kNoEffect)) {
    if (key == "DtFixedFile") {
      std::string v = value;
      std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return char(std::toupper(ch)); });
      if (v != "NONE") x_.fail(n, "value", "DtFixedFile: reading dt from a file is not supported", "NONE");
    }
    warn(n, "parameter " + key + " is a DualSPHysics option that has no effect here");
  } else {
    warn(n, "unknown parameter " + key + " is ignored");
  }
}

void ParamReader::domain(const pugi::xml_node& sd) {
  if (domain_seen_) x_.fail(sd, "", "<simulationdomain> given twice", "one <simulationdomain>");
  domain_seen_ = true;
  domain_line_ = x_.line(sd);
  p_.domain_line = domain_line_;
  for (auto n : x_.children(sd)) {
    const std::string name = n.name();
    if (name != "posmin" && name != "posmax") {
      warn(n, "<" + name + "> in <simulationdomain> is unknown and ignored");
      continue;
    }
    DomainBound* b = name == "posmin" ? p_.posmin : p_.posmax;
    for (int a = 0; a < 3; ++a) {
      const char attr[2] = {char('x' + a), 0};
      if (!x_.has(n, attr)) continue;
      const std::string t = x_.str(n, attr);
      DomainBound v;
      if (!parse_domain(t, v)) x_.fail(n, attr, "'" + t + "' is not a domain limit", kDomainAllowed);
      b[a] = v;
      domain_set_ = domain_set_ || !is_default(v);
    }
  }
}

void ParamReader::finish(const pugi::xml_node& exec) {
  const auto& raw = p_.raw;
  auto line_of = [&](const char* k) { return raw.count(k) ? raw.at(k).second : x_.line(exec); };
  if (raw.count("DeltaSPH") && raw.count("DensityDT"))
    throw CaseError(x_.file(), line_of("DeltaSPH"), "parameter", "key",
                    "DeltaSPH and DensityDT cannot be combined", "DensityDT (with DensityDTvalue) only");
  if (!(p_.rhop_out_min < p_.rhop_out_max))
    throw CaseError(x_.file(), std::max(line_of("RhopOutMin"), line_of("RhopOutMax")), "parameter", "value",
                    "RhopOutMin (" + std::to_string(p_.rhop_out_min) + ") must be below RhopOutMax (" +
                        std::to_string(p_.rhop_out_max) + ")",
                    "RhopOutMin < RhopOutMax");
  if (p_.visco_bound_slip_length > 0 && raw.count("ViscoBoundFactor"))
    throw CaseError(x_.file(), line_of("ViscoBoundSlipLength"), "parameter", "key",
                    "ViscoBoundSlipLength sets the wall factor from dp, so ViscoBoundFactor (line " +
                        std::to_string(line_of("ViscoBoundFactor")) + ") cannot be given too",
                    "one of ViscoBoundFactor and ViscoBoundSlipLength");
  if (resize_old_ && domain_set_)
    throw CaseError(x_.file(), domain_line_, "simulationdomain", "",
                    "<simulationdomain> cannot be combined with IncZ or DomainFixed*", "one of the two");
  if (c_.two_d && p_.periodic[1])
    throw CaseError(x_.file(), x_.line(exec), "parameter", "key", "a 2-D case cannot be periodic in y",
                    "XPeriodicInc*, ZPeriodicInc*, XZPeriodic");
}

}  // namespace

void read_execution(const XmlContext& x, const pugi::xml_node& exec, CaseDef& c) {
  ParamReader r(x, c);
  for (auto n : x.children(exec)) {
    const std::string name = n.name();
    if (name == "parameters") r.parameters(n);
    else if (name == "simulationdomain") r.domain(n);  // DualSPHysics v4 places it here
    else if (name == "special") read_special(x, n, c);  // nnphases, fibres
    else c.warnings.push_back(x.file() + ":" + std::to_string(x.line(n)) + ": <" + name +
                              "> in <execution> is ignored");
  }
  r.finish(exec);
}

}  // namespace fsph::casexml
