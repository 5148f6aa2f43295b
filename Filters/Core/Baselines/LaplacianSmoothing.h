// Plain Laplacian smoothing, the everyday reference: each interior vertex moves to the
// arithmetic mean of its side neighbours (e.g. Field, "Laplacian smoothing and Delaunay
// triangulations", Commun. Appl. Numer. Methods 4 (1988) 709-712; Herrmann, "Laplace-
// isoparametric grid generation scheme", J. Eng. Mech. Div. 102 (1976) 749-756).
//
// The mean is the minimiser of (1/2) sum_i |p - N_i|^2 / size^2 over the side neighbours
// N_i; the move to it goes through the same guard as every method (GuardedMoveTowards), so
// where the guard refuses the full move the vertex goes part of the way. The size field is
// not used (only to measure moves relative to the local size).
#ifndef ElasticQuad_LaplacianSmoothing_h
#define ElasticQuad_LaplacianSmoothing_h

#include "Baselines/VertexStar.h"

namespace ElasticQuad
{
/// The mean of the star's side neighbours (SideEnds).
Vector2 LaplacianTarget(const VertexSprings& star);

/// (1/2) sum_i |p - N_i|^2 / size^2 and its gradient; its minimiser is LaplacianTarget.
ObjectiveValue LaplacianObjective(const VertexSprings& star, const Vector2& p);

/// The guarded move to LaplacianTarget.
VertexSolution LaplacianStep(const VertexSprings& star, const NewtonSettings& settings);
} // namespace ElasticQuad

#endif
