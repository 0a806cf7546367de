// The parsed case: everything a _Def.xml says, validated, in SI units.
// Produced by read_case(); particles are produced from it by generate_particles().
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace fsph {

// A value that may be given or left to the solver ("auto").
struct AutoValue {
  double value = 0;
  bool automatic = true;
};

struct Constants {
  int lattice_bound = 1, lattice_fluid = 1;  // 1 cubic, 2 body-centred
  Vec3d gravity{0, 0, -9.81};
  double rhop0 = 1000;
  int rhopgradient = 1;  // 1 uniform, 2 hydrostatic per column, 3 hydrostatic from max height
  AutoValue hswl, speedsystem, speedsound;
  double gamma = 7;
  double coefsound = 10;
  double coefh = 1.0;
  double hdp = 0;  // > 0: h = hdp * dp (overrides coefh)
  double cflnumber = 0.2;
  AutoValue h, b, massbound, massfluid;
  std::map<std::string, int> lines;  // element name -> its line, for refusals made after reading
};

// One movement of a motion chain (casedef/motion/objreal).
struct MotionSegment {
  enum class Kind { wait, mvrect, mvrectace } kind = Kind::wait;
  int id = 0, next = -1;  // next: id of the following segment, -1 none
  double duration = 0;    // < 0: forever
  Vec3d vel{0, 0, 0};     // mvrect velocity, or mvrectace initial velocity
  Vec3d ace{0, 0, 0};     // mvrectace acceleration
  bool velprev = false;   // mvrectace: start from the previous segment's final velocity
};
struct MotionObject {
  int ref_mk = 0;       // boundary mk it moves
  int begin_mov = 0;    // id of the first segment
  double start = 0;     // motion starts at this time
  double finish = -1;   // and stops at this time (< 0: never)
  std::vector<MotionSegment> segments;
};

struct InitialVelocity {
  int mkfluid = 0;
  Vec3d vel{0, 0, 0};
};

// simulationdomain posmin/posmax per axis: "default", "default + X", "default + X%", or a number.
// value: metres (absolute, default_offset, signed: "default - 0.1" is -0.1) or percent of the
// particle extent on that axis (default_percent: "default + 50%" is 50).
struct DomainBound {
  enum class Mode { absolute, default_offset, default_percent } mode = Mode::default_offset;
  double value = 0;
};

struct Parameters {
  int step_algorithm = 1;  // 1 Verlet, 2 Symplectic
  int verlet_steps = 40;
  int symplectic_sorts = 1;  // cell sorts per Symplectic step: 1 (kept cells within a skin: the same pairs), 2 (as DualSPHysics)
  int kernel = 2;            // 1 cubic spline, 2 Wendland
  int visco_treatment = 1;   // 1 artificial, 2 laminar+SPS, 3 laminar
  double visco = 0.1;        // alpha (artificial) or kinematic viscosity (laminar)
  double visco_bound_factor = 1;
  double visco_bound_slip_length = 0;  // ViscoBoundSlipLength (m, > 0): sets visco_bound_factor from dp (physics/wall_slip.h)
  double visco_bound_plastic_slip_length = 0;  // ViscoBoundPlasticSlipLength (m, > 0): the plastic part of a Bingham wall stress
  int density_dt = 0;        // 0 none, 1 Molteni, 2 Fourtakas, 3 Fourtakas full
  double density_dt_value = 0.1;
  double coef_dt_min = 0.05;
  double dt_ini = 0, dt_min = 0, dt_fixed = 0;  // 0: automatic / off
  double time_max = 1, time_out = 0.01;
  double parts_out_max = 1;  // fraction of fluid particles that may be excluded
  // StopKineticRatio / StopKineticAfter: end the run once the fluid's kinetic energy has fallen
  // below this fraction of its peak, at t >= the given time (0: never).
  double stop_kinetic_ratio = 0, stop_kinetic_after = 0;
  double rhop_out_min = 700, rhop_out_max = 1300;
  DomainBound posmin[3], posmax[3];
  int domain_line = 0;  // <simulationdomain> (or the last DomainFixed*/IncZ parameter); 0 if neither
  bool periodic[3] = {false, false, false};
  double periodic_inc[3][3] = {};  // [axis][shifted component]; usually 0
  int shifting = 0;
  double shift_coef = -2, shift_tfs = 0;
  std::string engine = "auto";  // cpu | gpu | auto
  double visc_dt_coef = 0.125;  // C_visc of the viscous time step
  std::string nn_viscous_form = "laminar";  // laminar | stress (parameter NNViscousForm)
  int velocity_gradient_correction = 0;     // parameter VelocityGradientCorrection 0|1
  std::string nn_viscosity_mean = "harmonic";  // harmonic | arithmetic | geometric (parameter NNViscosityMean)
  int nn_viscous_first_moment = 0;          // parameter NNViscousFirstMoment 0|1 (physics/first_moment.h)
  // Backward-Euler viscous term solved by preconditioned CG (parameters ViscoImplicit*, README).
  int visco_implicit = 0;                   // ViscoImplicit 0|1
  double visco_implicit_tol = 1e-6;         // ViscoImplicitTolerance: |r| / |v*| to reach
  int visco_implicit_max_iter = 1000;       // ViscoImplicitMaxIter: a solve that needs more stops the run
  int visco_implicit_picard = 0;            // ViscoImplicitPicard: viscosity updates from the iterate (0: lagged)
  std::string visco_implicit_precond = "jacobi";  // ViscoImplicitPrecond: jacobi | chebyshev
  int visco_implicit_precond_degree = 2;    // ViscoImplicitPrecondDegree: operator applications of chebyshev
  // Every <parameter> as written (key -> value, line), for extensions and for run.json.
  std::map<std::string, std::pair<std::string, int>> raw;
};

// One drawing command as read, executed by generate_particles() in order.
struct DrawCommand {
  enum class Op {
    setmkfluid, setmkbound, setmkvoid, setdrawmode, drawbox, drawcylinder, drawsphere, fillbox,
    move, rotate, scale, matrixreset
  } op;
  int line = 0;
  int mk = 0;
  std::string mode;                  // setdrawmode: full | solid | face; fillbox modefill
  std::vector<std::string> boxfill;  // drawbox faces: solid, all, bottom, top, left, right, front, back
  std::vector<Vec3d> points;         // drawbox: point (+ endpoint), cylinder: 2 points, sphere: 1
  Vec3d size{0, 0, 0};               // drawbox/fillbox size; scale factors
  double radius = 0;
  Vec3d seed{0, 0, 0};               // fillbox x y z
  double angle = 0;                  // rotate: degrees about the axis in 'vec' (right-hand rule)
  Vec3d vec{0, 0, 0};                // move offset, rotate axis
};

struct NnPhase {            // execution/special/nnphases/phase (DualSPHysics-NNewtonian)
  int mkfluid = 0; int line = 0;
  double rhop = 1000;       // density, kg/m^3
  double visco = 0;         // kinematic viscosity or consistency index, m^2/s
  double tau_yield = 0;     // specific yield stress, Pa m^3/kg (yield stress / density)
  double hbp_m = 0;         // Papanastasiou exponent, s
  double hbp_n = 1;         // flow index (1: Bingham)
  double visco_max = 0;     // cap on the apparent kinematic viscosity, m^2/s (0: none)
};
struct FibreSpec {          // execution/special/fibres (the project's extension)
  int mkfluid = 0; int line = 0;
  double volumefraction = 0;   // c
  double aspectratio = 1;      // r_e
  double interaction = 0;      // C_I
  std::string closure = "ibof";  // ibof | hybrid | quadratic | linear
  bool isotropic = true;
  double initial[6] = {1.0/3, 1.0/3, 1.0/3, 0, 0, 0};  // a11 a22 a33 a12 a13 a23
  std::string viscosity = "ghanbari-karihaloo";     // or none
};

struct CaseDef {
  std::string file;  // path as given
  std::string name;  // case name (file name without _Def.xml)
  Constants constants;
  int mk_boundcount = 240, mk_fluidcount = 10;
  double dp = 0;
  int dp_line = 0;  // the definition element
  Vec3d pointref{0, 0, 0}, pointmin{0, 0, 0}, pointmax{0, 0, 0};  // pointref absent: = pointmin (GenCase)
  bool two_d = false;  // pointmin.y == pointmax.y: particles lie in the x-z plane
  std::vector<DrawCommand> commands;
  std::vector<MotionObject> motions;
  std::vector<InitialVelocity> initials;
  std::vector<NnPhase> nnphases;  // execution/special/nnphases, one per fluid mk at most
  std::vector<FibreSpec> fibres;  // execution/special/fibres, one per fluid mk at most
  Parameters params;
  std::vector<std::string> warnings;  // unknown keys etc., printed at start
};

}  // namespace fsph
