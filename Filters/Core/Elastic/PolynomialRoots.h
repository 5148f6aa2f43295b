// Real roots of quadratics and cubics, for the candidate positions of Appendix B.
#ifndef ElasticQuad_PolynomialRoots_h
#define ElasticQuad_PolynomialRoots_h

#include <vector>

namespace ElasticQuad
{
/// Real roots of c2 x^2 + c1 x + c0 (any degenerate leading coefficients handled).
/// Evaluated in the cancellation-free form x1 = q / c2, x2 = c0 / q.
std::vector<double> RealQuadraticRoots(double c2, double c1, double c0);

/// The same without allocating: writes up to 2 roots and returns how many.
int RealQuadraticRoots(double c2, double c1, double c0, double (&roots)[2]);

/// Real roots of c3 x^3 + c2 x^2 + c1 x + c0. The coefficients are normalised first (the
/// Appendix B cubics scale like length^6, and near parallelograms their leading coefficient
/// nearly vanishes), then every root is bracketed between the critical points and Cauchy's
/// bound and found by safeguarded Newton, so no scaling of the coefficients loses a root.
/// Only an exactly zero c3 falls back to the quadratic.
std::vector<double> RealCubicRoots(double c3, double c2, double c1, double c0);

/// The same without allocating (the hot path of the ideal diagonal): writes up to 3 roots and
/// returns how many.
int RealCubicRoots(double c3, double c2, double c1, double c0, double (&roots)[3]);
} // namespace ElasticQuad

#endif
