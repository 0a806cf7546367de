// Settings and run totals of the implicit viscous solve (host side), for the stepper and run.json.
#pragma once
#include <cstdint>
#include <string>

namespace fsph {

struct ImplicitSettings {
  double tol = 1e-6;  // relative residual |v* - M v| / |v*| (walls included): bounds the relative velocity error
  int max_iter = 1000;
  int picard = 0;     // viscosity updates from the iterate after the first solve (0: lagged)
  bool chebyshev = false;
  int degree = 2;     // Chebyshev: operator applications per CG iteration (1 = Jacobi)
};

struct ImplicitStats {
  std::uint64_t steps = 0, solves = 0, iterations = 0, applications = 0, picard_updates = 0;
  std::uint64_t max_iter_solve = 0, max_iter_step = 0;
  double max_residual = 0;  // largest true relative residual at the end of a solve
  double last_residual = 0;
  std::string failure;      // non-empty: a solve did not converge (the run must stop)
};

}  // namespace fsph
