// The springs acting on one vertex for the current positions (the paper's sections 3.1 and
// 3.2): its sides, with rest lengths from the size field, and the diagonals of its quads, with
// the ideal lengths of Proposition 3.1; on a quad-dominant mesh also the shape springs of its
// triangles (Springs.h, TriangleSpringInput). The per-vertex solve (VertexSolver.h), the guard
// (Elastic/Guard.h) and the baselines' star (Baselines/VertexStar.h) all read this one record.
#ifndef ElasticQuad_VertexSprings_h
#define ElasticQuad_VertexSprings_h

#include "Elastic/Springs.h"
#include "Mesh/QuadMesh.h"

#include <vector>

namespace ElasticQuad
{
struct SpringParameters
{
  double SideStiffnessC = 1.0; ///< c of eq. (8)
  double SideStiffnessD = 0.0; ///< d of eq. (8)
  double DiagonalWeight = 0.5; ///< m_d of eq. (14)
  /// m_s and p of the diagonal stiffness E = (m_d + m_s) D^p + 1 (DiagonalSpringInput; the
  /// paper's (14) at m_s = 0, p = 1). p = 2 by default (issue 26).
  double ShapeWeight = 0.0;
  double ShapeExponent = 2.0;
  /// Scale ideal diagonals by mean(desired side lengths)/mean(actual side lengths) of the quad.
  bool DiagonalRescaling = true;
  DiagonalJacobian Jacobian = DiagonalJacobian::ActiveCorner;
};

/// The springs at vertex v for the current positions: its sides (rest length from the size
/// field) and its diagonals (ideal length of Proposition 3.1, optionally rescaled).
struct VertexSprings
{
  Vector2 Position = Vector2::Zero();
  double Size = 1.0;
  std::vector<Vector2> SideEnds;
  std::vector<double> SideRestLengths;
  std::vector<DiagonalSpringInput> Diagonals;
  /// One per triangle at the vertex (GatherVertexSprings; the baselines' star has none).
  std::vector<TriangleSpringInput> Triangles;
  /// The baselines' view of the same star (GatherVertexStar fills it, GatherVertexSprings
  /// does not): per quad of Diagonals, the desired side length, the mean of its four
  /// vertices' sizes.
  std::vector<double> QuadSizes;
};
void GatherVertexSprings(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs);

/// The chart a vertex of a surface mesh is solved in: its tangent plane, spanned by the
/// orthonormal U, V at Origin (the vertex), normal to the input surface there. A point maps
/// to the direction of its projection onto the plane, at its distance in space from the
/// vertex: an unfolding like the exponential map's (with the chord for the geodesic), so the
/// vertex's sides and diagonals keep their lengths in space and the springs at the vertex see
/// the sizes they would see on the surface; an orthogonal projection would shorten every
/// spring by the cosine of its slope and make the vertex pull its neighbours in on a curved
/// surface. A point right above the vertex (on its normal) maps to the vertex.
struct TangentChart
{
  const std::vector<Vector3>* Points = nullptr;
  Vector3 Origin = Vector3::Zero();
  Vector3 U = Vector3::UnitX();
  Vector3 V = Vector3::UnitY();
  Vector2 operator()(Index i) const;
};

/// The springs at vertex v as GatherVertexSprings finds them, in v's chart: v's position is
/// chart(v), (0, 0) when the chart's origin is v's point.
void GatherVertexSprings(const QuadMesh& mesh, const TangentChart& chart,
  const std::vector<double>& size, const SpringParameters& parameters, Index v,
  VertexSprings& springs);

/// The diagonal spring P-Pi of quad {P, J, Pi, K} (counter-clockwise) with its rest length:
/// the ideal length of Proposition 3.1, times desiredSides / actualSides (the sums of the
/// quad's desired and actual side lengths) when DiagonalRescaling is on; when no slide along
/// the diagonal gives a valid quad, the diagonal of a square of the desired size.
DiagonalSpringInput MakeDiagonalSpring(const Vector2& p, const Vector2& j, const Vector2& pi,
  const Vector2& k, double desiredSides, double actualSides, const SpringParameters& parameters);

/// The shape spring of triangle {P, B, C} (counter-clockwise) for the current positions:
/// rest length sqrt(3)/2 |BC|, times desiredSides / actualSides (the sums of the triangle's
/// desired and actual side lengths) when DiagonalRescaling is on; stiffness
/// (m_d + m_s) D_tri^p + 1, the diagonals' law.
TriangleSpringInput MakeTriangleSpring(const Vector2& p, const Vector2& b, const Vector2& c,
  double desiredSides, double actualSides, const SpringParameters& parameters);
} // namespace ElasticQuad

#endif
