// SphParams in the engine's precision from the run setup (shared by both engines).
#pragma once
#include "physics/orientation.h"
#include "physics/sph_params.h"
#include "solver/sim_setup.h"

namespace fsph {

template <class Real> SphParams<Real> sph_params_from_setup(const SimSetup& s) {
  SphParams<Real> p{};
  p.h = Real(s.h);
  p.support2 = Real(4 * s.h * s.h);
  p.eta2 = Real(0.01 * s.h * s.h);
  p.c0 = Real(s.c0);
  p.eos = TaitEos<Real>{Real(s.rho0), Real(s.b), Real(s.gamma)};
  p.massfluid = Real(s.massfluid);
  p.massbound = Real(s.massbound);
  p.visco = Real(s.params.visco);
  p.visco_bound = Real(s.params.visco * s.params.visco_bound_factor);
  p.ddt_coef = s.params.density_dt ? Real(2 * s.params.density_dt_value * s.h * s.c0) : Real(0);
  p.ddt_g = Vec3<Real>{Real(s.rho0 * s.gravity.x / s.b), Real(s.rho0 * s.gravity.y / s.b), Real(s.rho0 * s.gravity.z / s.b)};
  p.ddt_root = Pow1pm1<Real>::make(Real(1) / p.eos.gamma);
  p.gravity = vcast<Real>(s.gravity);
  for (int m = 0; m < kMaxPhaseMk; ++m) p.nn.phase_of_mk[m] = -1;
  for (std::size_t i = 0; i < s.phases.size() && i < std::size_t(kMaxPhases); ++i) {
    const PhaseLawSetup& l = s.phases[i];
    p.nn.law[i] = HbpLaw<Real>{Real(l.k), Real(l.n), Real(l.tau_y), Real(l.m), Real(l.mu_max)};
    p.nn.phase_of_mk[l.mkfluid] = static_cast<signed char>(i);
  }
  p.nn.visco_bound_factor = Real(s.params.visco_bound_factor);
  p.nn.plastic_wall = s.wall_plastic_factor >= 0;
  p.nn.plastic_wall_factor = Real(s.wall_plastic_factor);
  p.nn.vgrad_correction = s.params.velocity_gradient_correction;
  p.nn.pair_mean = s.params.nn_viscosity_mean == "harmonic"    ? kPairMeanHarmonic
                    : s.params.nn_viscosity_mean == "geometric" ? kPairMeanGeometric
                                                                : kPairMeanArithmetic;
  p.nn.two_d = s.dim == 2;
  p.nn.first_moment = s.first_moment_correction() ? 1 : 0;
  for (int m = 0; m < kMaxPhaseMk; ++m) p.orient.fibre_of_mk[m] = -1;
  for (std::size_t i = 0; i < s.fibres.size() && i < std::size_t(kMaxPhases); ++i) {
    const FibreSetup& f = s.fibres[i];
    const FolgarTuckerParams<double> ft = FolgarTuckerParams<double>::make(f.aspectratio, f.interaction);
    p.orient.lambda[i] = Real(ft.lambda);
    p.orient.ci[i] = Real(ft.ci);
    p.orient.closure[i] = static_cast<signed char>(f.closure);
    p.orient.fibre_of_mk[f.mkfluid] = static_cast<signed char>(i);
  }
  p.orient.vgrad_correction = s.params.velocity_gradient_correction;
  p.orient.two_d = s.dim == 2;
  return p;
}

// Largest kinematic viscosity for the viscous time-step limit (0 for artificial viscosity).
inline double max_kinematic_viscosity(const SimSetup& s) {
  if (s.params.visco_treatment == kViscoArtificial) return 0.0;
  return s.params.visco * (s.params.visco_bound_factor > 1 ? s.params.visco_bound_factor : 1.0);
}

}  // namespace fsph
