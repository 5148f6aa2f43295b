// The four corner triangles of a quad {P, J, Pi, K} as functions of the position p of P:
// the triangle at corner i is spanned by the edges a (to the next vertex) and b (to the
// previous one), as in the Oddy distortion (eq. 12). Giuliani's functional and its variants
// and the product objective are written in terms of
//     c = a x b                  (twice the triangle's area, the corner's local area)
//     Q = (|a|^2 + |b|^2) / (2c) (1 for a right isosceles corner, > 1 otherwise)
// with their gradients with respect to p.
#ifndef ElasticQuad_CornerTriangles_h
#define ElasticQuad_CornerTriangles_h

#include "Elastic/Springs.h"

#include <array>

namespace ElasticQuad
{
struct CornerTriangle
{
  double Area = 0.0; ///< c = a x b
  Vector2 AreaGradient = Vector2::Zero();
  double Shape = 0.0; ///< Q; +infinity when c <= 0
  Vector2 ShapeGradient = Vector2::Zero();
};

/// Corners 0..3 of {p, J, Pi, K} (corner 0 at p, 1 at J, 2 at Pi, 3 at K). Corner 2 does not
/// depend on p: its gradients are zero.
std::array<CornerTriangle, 4> QuadCornerTriangles(const DiagonalSpringInput& quad, const Vector2& p);

/// The shoelace area of {p, J, Pi, K} (half of SignedDoubleArea) and its gradient.
struct QuadArea
{
  double Value = 0.0;
  Vector2 Gradient = Vector2::Zero();
};
QuadArea QuadAreaWithVertexAt(const DiagonalSpringInput& quad, const Vector2& p);
} // namespace ElasticQuad

#endif
