// Real roots of quadratics and cubics, for the candidate positions of Appendix B.
#ifndef ElasticQuad_PolynomialRoots_h
#define ElasticQuad_PolynomialRoots_h

#include <vector>

namespace ElasticQuad
{
/// Real roots of c2 x^2 + c1 x + c0 (any degenerate leading coefficients handled).
/// Evaluated in the cancellation-free form x1 = q / c2, x2 = c0 / q.
std::vector<double> RealQuadraticRoots(double c2, double c1, double c0);

/// Real roots of c3 x^3 + c2 x^2 + c1 x + c0. The coefficients are normalised first (the
/// Appendix B cubics scale like length^6), a vanishing leading coefficient falls back to the
/// quadratic, and every root is polished by Newton steps on the original polynomial.
std::vector<double> RealCubicRoots(double c3, double c2, double c1, double c0);
} // namespace ElasticQuad

#endif
