// Giuliani's node relocation (S. Giuliani, "An algorithm for continuous rezoning of the
// hydrodynamic grid in arbitrary Lagrangian-Eulerian computer codes", Nuclear Engineering and
// Design 72(2) (1982) 205-212; Blecua & Falco's ref. [6], used by Sarrate & Huerta 2000, their
// ref. [3]): each interior node is moved to reduce the distortion and the squeeze of the
// elements around it.
//
// RECONSTRUCTION. Neither the 1982 paper nor Sarrate & Huerta's account of it was reachable
// from here, and no open implementation was found. What is implemented is the form in which
// the method is commonly described (and which we remember, unverified, from the ALE rezoning
// literature that uses it): each quad around the node is split into the four triangles at
// its corners (CornerTriangles.h: edges a, b at the corner, c = a x b), and two functions of
// the node position p are minimised separately,
//     distortion  f_d(p) = sum_t Q_t,    Q_t = (|a|^2 + |b|^2) / (2 c_t)   (a barrier: +inf once
//                                        a corner has c <= 0; Q = 1 for a right isosceles corner)
//     squeeze     f_s(p) = sum_t c_t^2 / size^4   (quadratic in p; size only makes it
//                                        dimensionless and does not move its minimiser)
// and the node goes to the mean of the two minimisers, x = (x_d + x_s) / 2, through the same
// guard as every method. Our choices: f_d is minimised to convergence (Newton with a line
// search, VertexStar.h) rather than by one Newton step, the squeeze minimiser is exact, and
// the normalisation of Q (Giuliani's (l1^2 + l2^2)/A is 4Q) does not matter because the
// minimisers, not the values, are combined. A uniform grid of squares is a fixed point. The
// size field is not read: Giuliani equalises areas, which is why it flattens size gradations
// (Blecua & Falco, Figure 4a).
#ifndef ElasticQuad_GiulianiSmoothing_h
#define ElasticQuad_GiulianiSmoothing_h

#include "Baselines/VertexStar.h"

namespace ElasticQuad
{
/// f_d: sum of Q_t over the corner triangles of the star's quads; +infinity where the star
/// is not valid.
ObjectiveValue GiulianiDistortion(const VertexSprings& star, const Vector2& p);

/// f_s: sum of c_t^2 / size^4 over the corner triangles of the star's quads.
ObjectiveValue GiulianiSqueeze(const VertexSprings& star, const Vector2& p);

/// The minimiser of f_d, from the vertex's position (validity is kept by the barrier; the
/// distortion guard is applied to the combined move, not here).
Vector2 GiulianiDistortionMinimiser(const VertexSprings& star, const NewtonSettings& settings);

/// The guarded move to (distortion minimiser + squeezeMinimiser) / 2; Sarrate-Huerta reuses
/// it with its own squeeze.
VertexSolution AveragedMinimisersStep(
  const VertexSprings& star, const Vector2& squeezeMinimiser, const NewtonSettings& settings);

/// Giuliani's step: AveragedMinimisersStep with the minimiser of GiulianiSqueeze.
VertexSolution GiulianiStep(const VertexSprings& star, const NewtonSettings& settings);
} // namespace ElasticQuad

#endif
