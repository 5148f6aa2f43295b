// The optimal diagonal length of Proposition 3.1 (the paper's section 3.2.2, Appendix B).
//
// For a counter-clockwise quad {P, J, Pi, K}, slide P along its diagonal,
// P_O(m) = P + m (Pi - P), keeping J, Pi, K fixed. The corner distortions at P_O, J and K are
// rational functions of m (B.1-B.3; the one at Pi does not change). The m* that minimises
// the largest of the three is either a pairwise intersection of the curves (roots of the
// cubics B.5, B.7, B.9) or a stationary point of one curve (B.10-B.15). All candidates
// whose quad has every corner area > 0 are evaluated and the best one is kept; the ideal
// diagonal length is |P_O(m*) Pi| = |1 - m*| |Pi - P|.
//
// Notes on the paper, checked by the tests:
// - B.5 always has the spurious root m = 1 (P_O on Pi), which the feasibility test removes;
// - the first branches B.10, B.12, B.14 (roots of the sums of squares) never apply to a real
//   quad by Cauchy-Schwarz; they are kept as printed;
// - B.15 divides by z, which vanishes when the diagonal is parallel to J-K; there the area
//   at P_O does not depend on m and the stationary point is m = (a + b) / (2 |PPi|^2).
#ifndef ElasticQuad_IdealDiagonal_h
#define ElasticQuad_IdealDiagonal_h

#include "Base/Geometry.h"

#include <vector>

namespace ElasticQuad
{
/// The quantities Appendix B names, for P, J, Pi, K.
struct AppendixBTerms
{
  Vector2 PPi, PJ, PK, JPi, KPi, JK;
  double a, b, c, d, r, s, t, u, w, z;
  double PPiSquared;  ///< |PPi|^2
  double PJPKSquared; ///< |PJ|^2 + |PK|^2
};
AppendixBTerms ComputeAppendixBTerms(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k);

/// Coefficients {e, f, g, h} of e m^3 + f m^2 + g m + h for B.5 (J = K), B.7 (J = P), B.9 (K = P).
std::array<double, 4> CubicJK(const AppendixBTerms& terms);
std::array<double, 4> CubicJP(const AppendixBTerms& terms);
std::array<double, 4> CubicKP(const AppendixBTerms& terms);

/// Stationary points of the curves at J (B.10/B.11), K (B.12/B.13) and P (B.14/B.15).
std::vector<double> StationaryPointsJ(const AppendixBTerms& terms);
std::vector<double> StationaryPointsK(const AppendixBTerms& terms);
std::vector<double> StationaryPointsP(const AppendixBTerms& terms);

/// max(D_P, D_J, D_K) of the quad {P + m PPi, J, Pi, K}; InvertedCornerDistortion if some
/// corner (Pi's included) has area <= 0.
double DiagonalSlideDistortion(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k, double m);

struct IdealDiagonal
{
  /// False when no candidate gives a valid quad (for instance the corner at Pi is inverted).
  bool Feasible = false;
  double M = 0.0;
  double Length = 0.0;      ///< |P_O(m*) Pi|
  double Distortion = 0.0;  ///< D_Oddy of the quad at m*, the minimum of B.16
};

/// Proposition 3.1: the best feasible candidate among B.5, B.7, B.9 and B.10-B.15.
IdealDiagonal ComputeIdealDiagonal(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k);
} // namespace ElasticQuad

#endif
