// The quality figures of the paper's Table 1, per cell and for the whole mesh.
//
// - Oddy distortion: eq. (13) per cell (see OddyDistortion.h); a triangle of a quad-dominant
//   mesh holds TriangleDistortion, the same measure against the equilateral triangle.
// - Side size error of an edge: |length - L| / L, L the mean of the desired sizes at its ends.
//   A cell holds the worst of its sides; the summary averages over unique edges and
//   counts the share of edges with error <= 10 %.
// - Growth error. The paper measures it "by comparing the ratio between the lengths of two
//   consecutive colinear edges, and the ratio that they should have", "as the growth slope
//   error in degrees", only where the mesh is structured, but prints no formula. Used here:
//   at every interior vertex with exactly four edges, for each pair of opposite edges of
//   lengths l1, l2 and desired lengths L1, L2 (the same walk direction for both),
//       growth error = atan((l2 - l1) / ((l1 + l2)/2)) - atan((L2 - L1) / ((L1 + L2)/2)),
//   in degrees: the angle between the actual and the desired size-versus-distance slopes.
//   Zero when the edges grow exactly as asked. A cell holds the largest |error| of the pairs at
//   its corners; cells with no such corner hold NaN (undefined, as in the paper), and so do
//   triangles.
//
// Cells are numbered quads first, then triangles; the summary's Oddy figures and inverted
// count take both.
// - Growth error in structured regions, the paper's figure ("only in structured regions"):
//   the same pairs, restricted to structured vertices (IsStructuredVertex): a vertex with
//   four edges whose four side neighbours are interior with four edges too. The all-vertex
//   figure keeps the pairs beside irregular vertices, where the largest errors sit.
#ifndef ElasticQuad_QualityMeasures_h
#define ElasticQuad_QualityMeasures_h

#include "Mesh/QuadMesh.h"

#include <vector>

namespace ElasticQuad
{
struct CellQuality
{
  std::vector<double> OddyDistortion;
  std::vector<double> SideSizeError;
  std::vector<double> GrowthError; ///< degrees, NaN where undefined
};

struct QualitySummary
{
  double MeanOddyDistortion = 0.0;
  double P99OddyDistortion = 0.0; ///< linear interpolation between order statistics
  double MeanSideSizeError = 0.0; ///< fraction
  double SidesWithin10Percent = 0.0; ///< fraction of edges with error <= 0.1
  double MaxGrowthError = 0.0; ///< degrees, 0 when no pair exists
  double MeanAbsGrowthError = 0.0; ///< degrees
  /// The same two over the pairs at structured vertices only (IsStructuredVertex).
  double MaxGrowthErrorStructured = 0.0;     ///< degrees, 0 when no such pair exists
  double MeanAbsGrowthErrorStructured = 0.0; ///< degrees
  Index InvertedCells = 0;
  Index GrowthPairs = 0;
  Index StructuredGrowthPairs = 0;
};

/// Relative side size error of an edge (in the plane, or on a surface in space).
double SideSizeError(const Vector2& a, const Vector2& b, double sizeA, double sizeB);
double SideSizeError(const Vector3& a, const Vector3& b, double sizeA, double sizeB);

/// Growth slope error (degrees) of the opposite edges before -> center -> after.
double GrowthSlopeError(const Vector2& before, const Vector2& center, const Vector2& after,
  double sizeBefore, double sizeCenter, double sizeAfter);
double GrowthSlopeError(const Vector3& before, const Vector3& center, const Vector3& after,
  double sizeBefore, double sizeCenter, double sizeAfter);

/// The p-th percentile (0-100) by linear interpolation between order statistics (numpy's
/// default); 0 for an empty list.
double Percentile(std::vector<double> values, double p);

CellQuality MeasureCells(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, const std::vector<double>& size);

/// Where MeasureCellsInto writes CellQuality's three measures: caller-owned arrays of
/// mesh.Quads.size() + mesh.Triangles.size() values each (quads, then triangles), so the
/// filter fills its output arrays in place instead of copying from vectors (which, beside the
/// whole mesh, set the filter's peak memory).
struct CellQualityArrays
{
  double* OddyDistortion;
  double* SideSizeError;
  double* GrowthError;
};
void MeasureCellsInto(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const CellQualityArrays& quality);

QualitySummary SummarizeQuality(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, const std::vector<double>& size);

/// The same measures for a mesh on a curved surface, with the points in space: lengths in
/// space, each cell's Oddy distortion in its own plane (Quality/SurfaceCells.h). Inversion on
/// a surface is measured against the surface's normals, which the mesh alone does not know:
/// the caller counts the inverted cells.
void MeasureSurfaceCellsInto(const QuadMesh& mesh, const std::vector<Vector3>& points,
  const std::vector<double>& size, const CellQualityArrays& quality);
QualitySummary SummarizeSurfaceQuality(const QuadMesh& mesh, const std::vector<Vector3>& points,
  const std::vector<double>& size, Index invertedCells);

/// For an interior vertex with exactly four edges, its neighbours in two opposite pairs
/// {a0, c0}, {a1, c1}; empty otherwise.
std::vector<std::pair<Index, Index>> OppositeNeighbourPairs(const QuadMesh& mesh, Index v);

/// Whether v lies in a structured region in the paper's sense: v has opposite neighbour pairs
/// (interior, four edges in a regular fan of four quads) and so has each of its four side
/// neighbours.
bool IsStructuredVertex(const QuadMesh& mesh, Index v);
} // namespace ElasticQuad

#endif
