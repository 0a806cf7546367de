// Navier slip at DBC walls from a slip length (ViscoBoundSlipLength, PHYSICS.md section 2).
// ViscoBoundFactor f scales the walls' viscous stress, which the DBC wall computes over about a
// particle spacing: in steady Poiseuille flow f = 0.1 gives a slip length b = kappa dp (1/f - 1),
// 10.3-11.3 dp (bench/results/wall_slip_study.md), so a fixed f is a stickier wall at finer dp. A
// fixed b needs f = kappa dp / (kappa dp + b). kappa = 1.15 is the mean measured for the cubic
// kernel at h = 1.41 dp (1.17-1.19) and Wendland at h = 1.3 dp (1.10-1.12).
#pragma once

namespace fsph {

constexpr double kWallSlipKappa = 1.15;

inline double wall_factor_for_slip_length(double dp, double slip_length) {
  return kWallSlipKappa * dp / (kWallSlipKappa * dp + slip_length);
}

}  // namespace fsph
