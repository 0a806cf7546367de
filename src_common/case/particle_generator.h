// Particle generation from casedef/geometry (what GenCase does for DualSPHysics).
//
// Lattice points are pointref + dp*(i,j,k) inside [pointmin, pointmax] (pointref defaults to
// pointmin); in 2-D y = pointmin.y. The mainlist runs like a drawing program on a dense grid of
// lattice points, later drawing overwriting earlier. Semantics, checked against GenCase outputs:
//  - a solid box holds the lattice points inside it (bounds inclusive);
//  - a box face is the lattice plane nearest to it (|d| < dp/2, half-open), spanning the
//    nearest planes of the neighbouring faces; in 2-D front/back faces do not exist;
//  - draw mode full = solid + faces (cylinder/sphere: inside + shell of one dp centred on the
//    surface), solid = inside only, face = faces/shell only; boxfill lists of faces ignore it;
//  - transforms accumulate as M = M * T (the last one given acts first on the shape);
//  - lattice 2 adds the body-centred points (offset dp/2 on each axis; x and z in 2-D).
// Output order: fixed boundaries, moving boundaries, fluid; each by mk, then by position
// (x fastest, then y, then z).
#pragma once
#include "case/case_def.h"
#include "case/generated_particles.h"

namespace fsph {

// dp_override > 0 replaces c.dp (the --dp option).
GeneratedParticles generate_particles(const CaseDef& c, double dp_override = 0);

}  // namespace fsph
