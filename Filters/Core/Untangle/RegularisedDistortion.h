// The regularised algebraic distortion that the untangling stage minimises (Untangling.h),
// after J. M. Escobar, E. Rodriguez, R. Montenegro, G. Montero, J. M. Gonzalez-Yuste,
// "Simultaneous untangling and smoothing of tetrahedral meshes", CMAME 192 (2003) 2775-2787,
// in the form for quads of E. Ruiz-Girones, X. Roca, J. Sarrate, R. Montenegro, J. M. Escobar
// ("Simultaneous untangling and smoothing of quadrilateral and hexahedral meshes"), and with
// the same regularisation as V. Garanzha et al., "Foldover-free maps in 50 lines of code"
// (2021). Written from memory of those papers; the per-star choice of delta below is ours.
//
// A quad's corner i, with edge a to the next vertex and b to the previous one, is the image
// of the right isosceles reference corner under A = [a b]. With sigma = det A = a x b (the
// corner's doubled signed area),
//     eta(A) = |A|_F^2 / (2 h(sigma)),   h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2.
// For delta = 0 and sigma > 0, h = sigma and eta = (|a|^2 + |b|^2) / (2 a x b), the Q of the
// Oddy distortion (OddyDistortion.h): 1 for a square corner, infinite at a flat one. For
// delta > 0, h is positive and increasing for every sigma, so eta is finite and smooth also
// for inverted corners and falls as an inverted corner opens: a descent direction out of
// the fold exists where the barrier form has none. h solves h^2 - sigma h - delta^2 = 0.
#ifndef ElasticQuad_RegularisedDistortion_h
#define ElasticQuad_RegularisedDistortion_h

#include "Baselines/VertexStar.h"

namespace ElasticQuad
{
/// h(sigma) of the header, in a form without cancellation for sigma << 0; 0 for delta = 0
/// and sigma <= 0.
double RegularisedArea(double sigma, double delta);

/// eta for corner edges a, b and its gradients with respect to a and b; Value is +infinity
/// (gradients zero) where h = 0 (delta = 0 and a x b <= 0).
struct RegularisedCorner
{
  double Value = 0.0;
  double Area = 0.0; ///< sigma = a x b
  Vector2 WithRespectToA = Vector2::Zero();
  Vector2 WithRespectToB = Vector2::Zero();
};
RegularisedCorner RegularisedCornerDistortion(const Vector2& a, const Vector2& b, double delta);

/// The sum of eta over the corners that move with the vertex (in quad {p, J, Pi, K}: the
/// corners at p, J and K; the one at Pi does not depend on p), over the star's quads, and
/// its gradient with respect to p.
ObjectiveValue RegularisedStarDistortion(const VertexSprings& star, const Vector2& p, double delta);

/// What delta is made of for a star with the vertex at p: the smallest sigma among the
/// moving corners and the star's area scale s^2, the mean of (|a|^2 + |b|^2) / 2 over them.
struct StarAreas
{
  double SmallestArea = 0.0;
  double AreaScale = 0.0;
};
StarAreas MovingCornerAreas(const VertexSprings& star, const Vector2& p);

/// Escobar et al.'s delta, with the local area scale: eps = epsilonFactor x AreaScale,
///     delta = sqrt(eps (eps - SmallestArea)) if SmallestArea < eps, else 0,
/// so delta ~ sqrt(eps |sigma_min|) in a fold, shrinks as the star untangles, and is 0 (the
/// barrier form, which no move can leave) once every moving corner is comfortably valid.
double StarRegularisation(const StarAreas& areas, double epsilonFactor);
} // namespace ElasticQuad

#endif
