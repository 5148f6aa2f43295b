// The Oddy distortion of a quadrilateral (the paper's section 3.2.1, eqs. 10-13).
//
// At corner i with edge a to the next vertex and edge b to the previous vertex (counter-
// clockwise order), the local parallelogram has area A = a x b and
//     Q_i = (|a|^2 + |b|^2) / (2 A),    D_i = 2 (Q_i^2 - 1)                       (12)
// and the quad's distortion is the largest corner value                          (13).
// A square scores 0; an r:1 rectangle scores (r^2 - 1)^2 / (2 r^2).
//
// Unlike Verdict, orientation matters here: a corner with A <= 0 is inverted (concave or
// clockwise) and is given the large finite value InvertedCornerDistortion, as the paper asks
// ("an arbitrarily large distortion"). Finite, so Newton and statistics stay finite; every
// value is clamped to it, so a nearly flat corner never scores worse than an inverted one.
#ifndef ElasticQuad_OddyDistortion_h
#define ElasticQuad_OddyDistortion_h

#include "Base/Geometry.h"

namespace ElasticQuad
{
/// Distortion given to a corner whose local area is zero or negative (and the clamp).
constexpr double InvertedCornerDistortion = 1.0e6;

/// D_i of eq. (12) for edges a (to the next vertex) and b (to the previous vertex).
double CornerDistortion(const Vector2& a, const Vector2& b);

/// D_i together with Cross(a, b), the corner's doubled signed area that IsValidCorner tests,
/// from one evaluation: the distortion guard needs both for every corner of every trial.
struct CornerAreaAndDistortion
{
  double Area;
  double Distortion;
};
CornerAreaAndDistortion CornerDistortionAndArea(const Vector2& a, const Vector2& b);

/// D_i and its gradient with respect to a and b; the gradient is zero where D_i is clamped.
struct CornerDistortionGradient
{
  double Value = 0.0;
  Vector2 WithRespectToA = Vector2::Zero();
  Vector2 WithRespectToB = Vector2::Zero();
};
CornerDistortionGradient CornerDistortionWithGradient(const Vector2& a, const Vector2& b);

/// True when the local parallelogram at the corner has positive area.
inline bool IsValidCorner(const Vector2& a, const Vector2& b)
{
  return Cross(a, b) > 0.0;
}

/// The four corner distortions of eq. (12), corner i at corners[i].
std::array<double, 4> QuadCornerDistortions(const std::array<Vector2, 4>& corners);

/// D_Oddy of eq. (13): the largest corner distortion.
double QuadDistortion(const std::array<Vector2, 4>& corners);

/// True when some corner of the quad has zero or negative local area.
bool IsInvertedQuad(const std::array<Vector2, 4>& corners);

/// The Oddy distortion of a triangle (not in the paper; for the triangles of a quad-dominant
/// mesh): eq. (12) for the Jacobian of the map from the equilateral triangle, whose columns
/// are a and (2b - a)/sqrt(3) for the edges a, b from a corner to the next and the previous
/// vertex. An equilateral triangle scores 0, like a square; the value is the same at all
/// three corners in exact arithmetic (the reference is symmetric), and the largest of the
/// three is taken, so the vertex order does not change a bit; a triangle with a corner of
/// area <= 0 scores InvertedCornerDistortion.
double TriangleDistortion(const std::array<Vector2, 3>& corners);

/// Same, with the smallest of the three corners' doubled signed areas, from one evaluation.
CornerAreaAndDistortion TriangleDistortionAndArea(const std::array<Vector2, 3>& corners);

/// True when some corner of the triangle has zero or negative area (IsValidCorner), as for a
/// quad: in exact arithmetic, when the triangle has.
bool IsInvertedTriangle(const std::array<Vector2, 3>& corners);
} // namespace ElasticQuad

#endif
