// The input surface a surface mesh is smoothed on, and the closest point on it.
//
// Every moved vertex is put back on the input's own faces. A triangle is its own face; a quad,
// which need not be planar, is represented by the four triangles from its sides to its
// centroid: unlike a split along one diagonal, the four-triangle fan does not depend on
// which diagonal is chosen (or which corner is first), it holds all four corners and sides
// exactly, and it is the piecewise-linear surface closest to the quad's bilinear patch with
// one extra point.
//
// The surface's normal is continuous (SmoothNormal): each triangle corner has the area-weighted
// mean of the normals of the triangles at its point that make at most the feature angle with
// the triangle's own, and a point inside a triangle the normalised barycentric blend of its
// three corners' normals. A tangent plane taken from the facets' own normals would jump at
// every facet edge, and a vertex beside one would swing between the two planes for ever; the
// blend stays within each smooth side of a feature edge (the split at the feature angle).
//
// ClosestPoint answers from a uniform grid over the triangles' bounding boxes (cells about
// a triangle's size, only the occupied ones stored): the triangle
// the point lay on before (the vertex's cached triangle, the hint) gives a first distance,
// and the grid cells within that distance hold every triangle that can be closer. A vertex
// moves a fraction of a cell per step, so that distance is small and the box few cells;
// checking the hint's neighbours first as well (a walk) cost more than it saved. Ties go to the lowest
// triangle number, so the answer is the same triangle and the same bits as the scan over all
// triangles (ClosestPointByScan), whatever the hint.
#ifndef ElasticQuad_ReferenceSurface_h
#define ElasticQuad_ReferenceSurface_h

#include "Mesh/QuadMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// A point on the surface and the triangle it lies on.
struct SurfacePoint
{
  Vector3 Point = Vector3::Zero();
  Index Triangle = -1;
  double SquaredDistance = 0.0; ///< from the query
};

/// Orthonormal axes of a plane: U x V is the unit normal it was made from.
struct PlaneAxes
{
  Vector3 U = Vector3::UnitX();
  Vector3 V = Vector3::UnitY();
};
/// Axes normal to `normal` (any length but 0): U along the coordinate axis least aligned
/// with it, projected into the plane (as PlanarFrame does), so the same normal always gives
/// the same axes.
PlaneAxes AxesNormalTo(const Vector3& normal);

/// The closest point to `query` on the triangle {a, b, c}.
Vector3 ClosestPointOnTriangle(const Vector3& query, const Vector3& a, const Vector3& b, const Vector3& c);

class ReferenceSurface
{
public:
  /// The surface of the mesh's cells at `points` (the input's; copied); the normals split at
  /// edges whose triangles meet at more than `featureAngle` degrees.
  ReferenceSurface(
    const std::vector<Vector3>& points, const QuadMesh& mesh, double featureAngle = 180.0);

  /// The closest point on the surface, starting from the triangle `hint` (any triangle, or
  /// -1 for none): the same answer as ClosestPointByScan.
  SurfacePoint ClosestPoint(const Vector3& query, Index hint) const;
  SurfacePoint ClosestPointByScan(const Vector3& query) const;

  Index NumberOfTriangles() const { return static_cast<Index>(this->Triangles.size()); }
  std::array<Vector3, 3> TriangleCorners(Index t) const;
  /// The unit normal of triangle t (its corners counter-clockwise about it).
  const Vector3& Normal(Index t) const { return this->Normals[t]; }
  /// The surface's unit normal at `point` on triangle t (see above).
  Vector3 SmoothNormal(Index t, const Vector3& point) const;
  /// A triangle at mesh vertex v: the first of the first cell at v (-1 for an unused vertex).
  Index TriangleAtVertex(Index v) const { return this->VertexTriangle[v]; }

private:
  double SquaredDistanceTo(const Vector3& query, Index t, Vector3& closest) const;
  /// Replaces `best` with triangle t's point when that is closer, or as close with a lower t.
  void Consider(const Vector3& query, Index t, SurfacePoint& best) const;
  std::array<std::int64_t, 3> CellOf(const Vector3& point) const;
  std::uint64_t KeyOf(const std::array<std::int64_t, 3>& cell) const;

  std::vector<Vector3> Points; ///< the mesh's points, then one centroid per quad
  std::vector<Triangle> Triangles;
  std::vector<Vector3> Normals;
  std::vector<Vector3> CornerNormals; ///< 3 per triangle, unit
  std::vector<Index> VertexTriangle;
  /// The triangles at each point of Points, CSR: the walk's neighbourhood.
  std::vector<Index> PointTriangleOffsets;
  std::vector<Index> PointTriangles;
  /// The grid, its occupied cells only: cell (i, j, k) has the key i + Cells[0] (j +
  /// Cells[1] k); the n-th occupied cell (GridKeys ascending) holds the triangles whose
  /// bounding boxes meet it, GridTriangles[GridOffsets[n] .. GridOffsets[n + 1]).
  Vector3 Lower = Vector3::Zero();
  double CellSize = 1.0;
  std::array<std::int64_t, 3> Cells = { 1, 1, 1 };
  std::vector<std::uint64_t> GridKeys;
  std::vector<Index> GridOffsets;
  std::vector<Index> GridTriangles;
};
} // namespace ElasticQuad

#endif
