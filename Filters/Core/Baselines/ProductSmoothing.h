// Per-vertex minimisation of distortion x size error, after A. Gargallo-Peiro, X. Roca,
// J. Sarrate, "A surface mesh smoothing and untangling method independent of the CAD
// parameterization", Comput. Mech. 53(4) (2014) 587-609, as Blecua & Falco re-implemented
// it for Table 1 ("reinterpreting [7] with the Oddy distortion").
//
// From Blecua & Falco (section 1, eq. 1; Figure 4c): each element gets
//     eta(e) = eta_sh(e) eta_si(e),   1 <= eta_sh < infinity,   1 <= eta_si < infinity,
// Gargallo et al. use Knupp's algebraic shape distortion averaged over the element's
// vertices; Blecua & Falco replaced it by "the same distortion formulation that our algorithm
// uses" (Oddy), and Figure 4c reads "minimization of the product of the size error by the
// average of the distortion". Each vertex minimises the sum of eta over its quads.
//
// RECONSTRUCTION of what the two papers leave open here (the shape and size terms' exact
// forms in the re-implementation are not given):
//     eta_sh(e) = 1 + (1/4) sum_i D_i           D_i = 2(Q_i^2 - 1), the Oddy corner values (12)
//     eta_si(e) = (sigma + 1/sigma) / 2         sigma = area(e) / L_e^2
// with L_e the mean of the desired sizes at e's four vertices (the size field, as the elastic
// method reads it) and sigma the element's area relative to a square of that side: the
// symmetric size distortion (sigma + 1/sigma)/2 (1 at the desired area, equal for sigma and
// 1/sigma) is the form of Knupp's relative size used in the Gargallo-Roca-Sarrate line of
// work as we remember it, not checked against the paper. Using the mean corner value rather
// than the max (eq. 13) keeps the objective smooth, as Figure 4c's caption suggests.
#ifndef ElasticQuad_ProductSmoothing_h
#define ElasticQuad_ProductSmoothing_h

#include "Baselines/VertexStar.h"

namespace ElasticQuad
{
/// eta_sh, eta_si and their product for quad {p, J, Pi, K} with desired side L, each with
/// its gradient with respect to p. Not valid (values +infinity) if a corner has c <= 0.
struct ElementProduct
{
  ObjectiveValue Shape;
  ObjectiveValue Size;
  ObjectiveValue Product;
};
ElementProduct ProductOfElement(const DiagonalSpringInput& quad, double desiredSide, const Vector2& p);

/// sum over the star's quads of eta_sh x eta_si; +infinity where the star is not valid.
ObjectiveValue ProductObjective(const VertexSprings& star, const Vector2& p);
} // namespace ElasticQuad

#endif
