#include "Quality/QualityMeasures.h"

#include "Quality/OddyDistortion.h"
#include "Quality/SurfaceCells.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ElasticQuad
{
namespace
{
constexpr double DegreesPerRadian = 57.295779513082320876798154814105;

double Slope(double first, double second)
{
  return (second - first) / (0.5 * (first + second));
}

template <typename Point>
double SideSizeErrorOf(const Point& a, const Point& b, double sizeA, double sizeB)
{
  const double desired = 0.5 * (sizeA + sizeB);
  return std::abs((a - b).norm() - desired) / desired;
}

template <typename Point>
double GrowthSlopeErrorOf(const Point& before, const Point& center, const Point& after,
  double sizeBefore, double sizeCenter, double sizeAfter)
{
  const double actual = Slope((center - before).norm(), (after - center).norm());
  const double desired = Slope(0.5 * (sizeBefore + sizeCenter), 0.5 * (sizeCenter + sizeAfter));
  return (std::atan(actual) - std::atan(desired)) * DegreesPerRadian;
}

// The Oddy distortion of a cell: in the plane, or in the cell's own plane on a surface
// (SurfaceCells.h).
double CellDistortion(const std::vector<Vector2>& positions, const Quad& quad)
{
  return QuadDistortion(QuadCorners(positions, quad));
}
double CellDistortion(const std::vector<Vector2>& positions, const Triangle& triangle)
{
  return TriangleDistortion(TriangleCorners(positions, triangle));
}
double CellDistortion(const std::vector<Vector3>& points, const Quad& quad)
{
  return SurfaceQuadDistortion(CornerPoints(points, quad));
}
double CellDistortion(const std::vector<Vector3>& points, const Triangle& triangle)
{
  return SurfaceTriangleDistortion(CornerPoints(points, triangle));
}
} // namespace

double SideSizeError(const Vector2& a, const Vector2& b, double sizeA, double sizeB)
{
  return SideSizeErrorOf(a, b, sizeA, sizeB);
}

double SideSizeError(const Vector3& a, const Vector3& b, double sizeA, double sizeB)
{
  return SideSizeErrorOf(a, b, sizeA, sizeB);
}

double GrowthSlopeError(const Vector2& before, const Vector2& center, const Vector2& after,
  double sizeBefore, double sizeCenter, double sizeAfter)
{
  return GrowthSlopeErrorOf(before, center, after, sizeBefore, sizeCenter, sizeAfter);
}

double GrowthSlopeError(const Vector3& before, const Vector3& center, const Vector3& after,
  double sizeBefore, double sizeCenter, double sizeAfter)
{
  return GrowthSlopeErrorOf(before, center, after, sizeBefore, sizeCenter, sizeAfter);
}

double Percentile(std::vector<double> values, double p)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double weight = rank - static_cast<double>(below);
  return values[below] + weight * (values[above] - values[below]);
}

std::vector<std::pair<Index, Index>> OppositeNeighbourPairs(const QuadMesh& mesh, Index v)
{
  if (mesh.OnBoundary[v] || mesh.NumberOfNeighboursOf(v) != 4 || mesh.NumberOfQuadsAt(v) != 4)
  {
    return {};
  }
  // Two neighbours are adjacent around v when some quad at v has both; the neighbour that
  // shares no quad with a given one is its opposite.
  auto shareQuad = [&](Index x, Index y) {
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      const Quad& quad = mesh.Quads[mesh.VertexQuads[n]];
      const int corner = mesh.VertexQuadCorners[n];
      const Index next = quad[(corner + 1) % 4];
      const Index previous = quad[(corner + 3) % 4];
      if ((next == x && previous == y) || (next == y && previous == x))
      {
        return true;
      }
    }
    return false;
  };
  const Index* around = mesh.Neighbours.data() + mesh.NeighbourOffsets[v];
  std::vector<std::pair<Index, Index>> pairs;
  for (int i = 0; i < 4; ++i)
  {
    for (int k = i + 1; k < 4; ++k)
    {
      if (!shareQuad(around[i], around[k]))
      {
        pairs.emplace_back(around[i], around[k]);
      }
    }
  }
  if (pairs.size() != 2)
  {
    return {}; // not a regular fan of four quads
  }
  return pairs;
}

bool IsStructuredVertex(const QuadMesh& mesh, Index v)
{
  const std::vector<std::pair<Index, Index>> pairs = OppositeNeighbourPairs(mesh, v);
  if (pairs.empty())
  {
    return false;
  }
  for (const auto& [a, c] : pairs)
  {
    if (OppositeNeighbourPairs(mesh, a).empty() || OppositeNeighbourPairs(mesh, c).empty())
    {
      return false;
    }
  }
  return true;
}

CellQuality MeasureCells(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, const std::vector<double>& size)
{
  const std::size_t numberOfCells = mesh.Quads.size() + mesh.Triangles.size();
  CellQuality quality;
  quality.OddyDistortion.resize(numberOfCells);
  quality.SideSizeError.resize(numberOfCells);
  quality.GrowthError.resize(numberOfCells);
  MeasureCellsInto(mesh, positions, size,
    { quality.OddyDistortion.data(), quality.SideSizeError.data(), quality.GrowthError.data() });
  return quality;
}

namespace
{
template <typename Point>
void MeasureCellsOf(const QuadMesh& mesh, const std::vector<Point>& positions,
  const std::vector<double>& size, const CellQualityArrays& quality)
{
  const std::size_t numberOfQuads = mesh.Quads.size();
  std::fill_n(quality.GrowthError, numberOfQuads + mesh.Triangles.size(),
    std::numeric_limits<double>::quiet_NaN());
  // The worst side of a cell of N vertices.
  const auto worstSide = [&](const auto& cell) {
    double worst = 0.0;
    const std::size_t n = cell.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const Index a = cell[i];
      const Index b = cell[(i + 1) % n];
      worst = std::max(worst, SideSizeError(positions[a], positions[b], size[a], size[b]));
    }
    return worst;
  };
  for (std::size_t q = 0; q < numberOfQuads; ++q)
  {
    const Quad& quad = mesh.Quads[q];
    quality.OddyDistortion[q] = CellDistortion(positions, quad);
    quality.SideSizeError[q] = worstSide(quad);
  }
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const Triangle& triangle = mesh.Triangles[t];
    quality.OddyDistortion[numberOfQuads + t] = CellDistortion(positions, triangle);
    quality.SideSizeError[numberOfQuads + t] = worstSide(triangle);
  }
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    double largest = -1.0;
    for (const auto& [a, c] : OppositeNeighbourPairs(mesh, v))
    {
      largest = std::max(largest, std::abs(GrowthSlopeError(positions[a], positions[v],
                                    positions[c], size[a], size[v], size[c])));
    }
    if (largest < 0.0)
    {
      continue;
    }
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      double& cell = quality.GrowthError[mesh.VertexQuads[n]];
      cell = std::isnan(cell) ? largest : std::max(cell, largest);
    }
  }
}

// SummarizeQuality with the cells' distortions given (quads, then triangles).
template <typename Point>
QualitySummary SummarizeQualityOf(const QuadMesh& mesh, const std::vector<Point>& positions,
  const std::vector<double>& size, std::vector<double> distortions, Index invertedCells)
{
  QualitySummary summary;
  summary.InvertedCells = invertedCells;
  if (!distortions.empty())
  {
    double total = 0.0;
    for (const double d : distortions)
    {
      total += d;
    }
    summary.MeanOddyDistortion = total / static_cast<double>(distortions.size());
    summary.P99OddyDistortion = Percentile(std::move(distortions), 99.0); // last use: no copy
  }
  if (mesh.NumberOfEdges() > 0)
  {
    double total = 0.0;
    Index within = 0;
    ForEachEdge(mesh, [&](Index a, Index b) {
      const double error = SideSizeError(positions[a], positions[b], size[a], size[b]);
      total += error;
      within += error <= 0.1 ? 1 : 0;
    });
    const double edges = static_cast<double>(mesh.NumberOfEdges());
    summary.MeanSideSizeError = total / edges;
    summary.SidesWithin10Percent = static_cast<double>(within) / edges;
  }
  // Which vertices have opposite pairs, found once (a star asks it of all five vertices).
  std::vector<std::uint8_t> regular(static_cast<std::size_t>(mesh.NumberOfPoints), 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    regular[v] = OppositeNeighbourPairs(mesh, v).empty() ? 0 : 1;
  }
  double totalGrowth = 0.0;
  double totalStructuredGrowth = 0.0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!regular[v])
    {
      continue;
    }
    const std::vector<std::pair<Index, Index>> pairs = OppositeNeighbourPairs(mesh, v);
    bool structured = true;
    for (const auto& [a, c] : pairs)
    {
      structured = structured && regular[a] && regular[c];
    }
    for (const auto& [a, c] : pairs)
    {
      const double error = std::abs(
        GrowthSlopeError(positions[a], positions[v], positions[c], size[a], size[v], size[c]));
      summary.MaxGrowthError = std::max(summary.MaxGrowthError, error);
      totalGrowth += error;
      ++summary.GrowthPairs;
      if (structured)
      {
        summary.MaxGrowthErrorStructured = std::max(summary.MaxGrowthErrorStructured, error);
        totalStructuredGrowth += error;
        ++summary.StructuredGrowthPairs;
      }
    }
  }
  if (summary.GrowthPairs > 0)
  {
    summary.MeanAbsGrowthError = totalGrowth / static_cast<double>(summary.GrowthPairs);
  }
  if (summary.StructuredGrowthPairs > 0)
  {
    summary.MeanAbsGrowthErrorStructured =
      totalStructuredGrowth / static_cast<double>(summary.StructuredGrowthPairs);
  }
  return summary;
}
} // namespace

void MeasureCellsInto(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const CellQualityArrays& quality)
{
  MeasureCellsOf(mesh, positions, size, quality);
}

void MeasureSurfaceCellsInto(const QuadMesh& mesh, const std::vector<Vector3>& points,
  const std::vector<double>& size, const CellQualityArrays& quality)
{
  MeasureCellsOf(mesh, points, size, quality);
}

QualitySummary SummarizeQuality(
  const QuadMesh& mesh, const std::vector<Vector2>& positions, const std::vector<double>& size)
{
  std::vector<double> distortions;
  distortions.reserve(mesh.Quads.size() + mesh.Triangles.size());
  Index inverted = 0;
  for (const Quad& quad : mesh.Quads)
  {
    const std::array<Vector2, 4> corners = QuadCorners(positions, quad);
    distortions.push_back(QuadDistortion(corners));
    inverted += IsInvertedQuad(corners) ? 1 : 0;
  }
  for (const Triangle& triangle : mesh.Triangles)
  {
    const std::array<Vector2, 3> corners = TriangleCorners(positions, triangle);
    distortions.push_back(TriangleDistortion(corners));
    inverted += IsInvertedTriangle(corners) ? 1 : 0;
  }
  return SummarizeQualityOf(mesh, positions, size, std::move(distortions), inverted);
}

QualitySummary SummarizeSurfaceQuality(const QuadMesh& mesh, const std::vector<Vector3>& points,
  const std::vector<double>& size, Index invertedCells)
{
  std::vector<double> distortions;
  distortions.reserve(mesh.Quads.size() + mesh.Triangles.size());
  for (const Quad& quad : mesh.Quads)
  {
    distortions.push_back(CellDistortion(points, quad));
  }
  for (const Triangle& triangle : mesh.Triangles)
  {
    distortions.push_back(CellDistortion(points, triangle));
  }
  return SummarizeQualityOf(mesh, points, size, std::move(distortions), invertedCells);
}
} // namespace ElasticQuad
