// The two kinds of spring acting on a vertex P (the paper's sections 2 and 3).
//
// A spring from P_i to P with direction w = v_i + t = (P + t) - P_i, length l = |w| and rest
// length L pulls P with
//     f = w / l * (l - L) / L * E = g(w) E                                         (7)
// where g(w) = w (l - L) / (L l) has the Jacobian of Lemma 2.1,
//     Dg = (l - L) / (L l) I + w w^T / l^3.
// - A side (section 3.1) has L = (size_Pi + size_P) / 2 and E = 1 + exp(c(|1 - L/l| - d)) (8),
//   with the Jacobian (9).
// - A diagonal of quad {P, J, Pi, K} (section 3.2) has the ideal length of Proposition 3.1 and
//   E = (m_d + m_s) D^p + 1 with D = D_Oddy({P + t, J, Pi, K}): the paper's (14) at p = 1,
//   m_s = 0; p = 2 by default (not in the paper, issue 26). It is only piecewise smooth (a max
//   over corners), so its Jacobian (15) is a generalized one: the gradient of the active
//   corner, or the paper's secant-like matrix of section 4, each times dE/dD.
#ifndef ElasticQuad_Springs_h
#define ElasticQuad_Springs_h

#include "Base/Geometry.h"

namespace ElasticQuad
{
/// Which generalized Jacobian the diagonal springs use.
enum class DiagonalJacobian
{
  /// g (m_d grad D_active)^T: an element of the B-subdifferential of (14).
  ActiveCorner,
  /// g m_d deltaD t^T with deltaD = (D(Q(m*)) - D(Q(t))) / |P_O(m*) P_S(t)| (section 4).
  PaperSecant
};

struct SpringForce
{
  Vector2 Force = Vector2::Zero();
  Matrix2 Jacobian = Matrix2::Zero(); ///< d Force / d t
};

/// g(w) of eq. (7) and its Jacobian of Lemma 2.1.
SpringForce StrainDirection(const Vector2& w, double restLength);

/// The exponent of eq. (8), c (|1 - L/l| - d).
double SideStiffnessExponent(double length, double restLength, double c, double d);

/// Eq. (8): side stiffness E = 1 + exp(c (|1 - L/l| - d)).
double SideStiffness(double length, double restLength, double c, double d);

/// The corners at P, J and K of quad {P, J, Pi, K} with P at p, the ones that move with P, as
/// the (next, previous) edge pairs of eq. (12). Every evaluation of a moved quad takes them
/// from here, so the spring forces, the validity test, the guard and
/// QuadDistortionWithVertexAt agree to the bit. (Inline: it runs for every quad of every
/// line-search trial.)
struct MovingCorners
{
  Vector2 Next[3];
  Vector2 Previous[3];
};
inline MovingCorners MovingCornersOf(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  return { { j - p, pi - j, p - k }, { k - p, p - j, pi - k } };
}

/// Eq. (7) with (8) for a side, Jacobian (9), both times e^-k for k = `scale`. A force
/// scaled by a positive factor has the same zeros and the same Newton steps, and e^-k E
/// stays finite where E itself overflows (an exponent of (8) above ~709: c = 1e4 at a strain
/// of 0.07); SolveVertex chooses k. k = 0 is (7)-(9) exactly.
SpringForce SideSpring(const Vector2& w, double restLength, double c, double d, double scale = 0.0);

/// The stiffness law of the diagonal and triangle shape springs, E = w D^p + 1 with w =
/// m_d + m_s, and its slope dE/dD = w p D^(p-1); at p = 1 it is the paper's (14), m_d D + 1.
struct DistortionStiffness
{
  double Value = 1.0;
  double Slope = 0.0;
};
DistortionStiffness DiagonalStiffness(double weight, double exponent, double distortion);

/// A diagonal spring of quad {P, J, Pi, K} with P moved by t (eqs. 7, 14, 15).
struct DiagonalSpringInput
{
  Vector2 P, J, Pi, K;     ///< positions before the move, counter-clockwise
  double RestLength = 0.0; ///< the ideal length, rescaled if asked
  double DiagonalWeight = 0.5;
  /// The stiffness law (not in the paper at p != 1): E = (m_d + m_s) D^p + 1, m_d =
  /// DiagonalWeight, m_s = ShapeWeight (an expert knob that adds to m_d; 0 by default), p =
  /// ShapeExponent (2 by default; 1 with m_s = 0 is the paper's (14) to the bit).
  double ShapeWeight = 0.0;
  double ShapeExponent = 2.0;
  DiagonalJacobian Jacobian = DiagonalJacobian::ActiveCorner;
  /// For PaperSecant: the optimal slid position P_O(m*) and its distortion.
  Vector2 OptimalPosition = Vector2::Zero();
  double OptimalDistortion = 0.0;
};
SpringForce DiagonalSpring(const DiagonalSpringInput& input, const Vector2& t);

/// The shape spring of a triangle {P, B, C} of a quad-dominant mesh (counter-clockwise; not
/// in the paper): from the midpoint M of BC to P, with rest length the height of the
/// equilateral triangle on BC (sqrt(3)/2 |BC|, rescaled like a diagonal), so that with the
/// side springs, whose rest lengths give the size, the triangle is pulled towards the
/// equilateral triangle of the desired size. Its stiffness E = (m_d + m_s) D_tri^p + 1 (the
/// diagonals' law, DiagonalSpringInput) takes the
/// triangle's distortion (OddyDistortion.h) before the solve and keeps it during it, so the
/// force E g(P + t - M) has the exact Jacobian E Dg and is the gradient of E (l - L)^2 / (2L).
struct TriangleSpringInput
{
  Vector2 B, C;            ///< the triangle's other vertices, counter-clockwise after P
  double RestLength = 0.0; ///< the equilateral height, rescaled if asked
  double Stiffness = 1.0;  ///< E, fixed for the solve
};
SpringForce TriangleSpring(const TriangleSpringInput& input, const Vector2& moved);

/// D_Oddy of {P + t, J, Pi, K} and its gradient with respect to t at the active corner
/// (the corner at Pi does not depend on t; an inverted active corner has zero gradient).
struct MovingQuadDistortion
{
  double Value = 0.0;
  Vector2 Gradient = Vector2::Zero();
};
MovingQuadDistortion DistortionOfMovedQuad(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k);
} // namespace ElasticQuad

#endif
