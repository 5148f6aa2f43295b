#include "GradedQuadMesh.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ElasticQuadMeshes
{
using ElasticQuad::Index;
using ElasticQuad::Quad;
using ElasticQuad::Vector2;

namespace
{
// Each output vertex is about 5.4 lattice points' worth: a lattice point, ~2.7 edge
// midpoints, ~1.4 triangle centroids and ~0.3 quad centres (merge probability 0.3).
constexpr double VerticesPerLatticePoint = 5.4;
constexpr double LogRadiusRange = 1.3862943611198906; // ln 4: radii 1 to 4
constexpr double AngleRange = 1.2;                    // radians

// The lattice: columns i = 0..Columns, rows j = 0..Rows, odd rows shifted half a spacing.
struct Lattice
{
  int Columns = 0;
  int Rows = 0;
  Index Point(int i, int j) const { return static_cast<Index>(i) + static_cast<Index>(Columns + 1) * j; }
  // Edges are stored at their lower-numbered end: slot 0 goes to (i + 1, j), slots 1 and 2 to
  // the two lattice neighbours in row j + 1 (columns i - 1, i for even j; i, i + 1 for odd j).
  Index EdgeSlot(Index a, Index b) const
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    if (b == a + 1)
    {
      return 3 * a;
    }
    const int width = this->Columns + 1;
    const int row = static_cast<int>(a / width);
    const int ia = static_cast<int>(a % width);
    const int ib = static_cast<int>(b % width);
    const int lowest = (row % 2 == 0) ? ia - 1 : ia;
    return 3 * a + 1 + (ib - lowest);
  }
};
} // namespace

GradedQuadMesh MakeGradedQuadMesh(const GradedQuadMeshOptions& options)
{
  std::mt19937_64 random(options.Seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> chance(0.0, 1.0);

  // Columns^2 * (AngleRange / (LogRadiusRange sqrt(3)/2)) lattice points make the target.
  const double rowsPerColumn = AngleRange / (LogRadiusRange * std::sqrt(3.0) / 2.0);
  const double latticePoints = static_cast<double>(options.TargetVertices) / VerticesPerLatticePoint;
  Lattice lattice;
  lattice.Columns = std::max(2, static_cast<int>(std::lround(std::sqrt(latticePoints / rowsPerColumn))));
  lattice.Rows = std::max(2, static_cast<int>(std::lround(rowsPerColumn * lattice.Columns)));
  const double spacing = LogRadiusRange / lattice.Columns;
  const double rowSpacing = AngleRange / lattice.Rows;

  GradedQuadMesh mesh;
  for (int j = 0; j <= lattice.Rows; ++j)
  {
    for (int i = 0; i <= lattice.Columns; ++i)
    {
      // The shifted rows' first and last points are pulled onto the inner and outer arcs.
      const bool rowEnd = i == 0 || i == lattice.Columns;
      double u = rowEnd ? i * spacing : (i + 0.5 * (j % 2)) * spacing;
      double v = j * rowSpacing;
      if (j > 0 && j < lattice.Rows && i > 0 && i < lattice.Columns)
      {
        u += options.Perturbation * spacing * unit(random);
        v += options.Perturbation * rowSpacing * unit(random);
      }
      mesh.Positions.push_back(std::exp(u) * Vector2(std::cos(v), std::sin(v)));
    }
  }

  // One midpoint per lattice edge, made on first use; the count tells boundary edges (1 use).
  const Index numberOfLatticePoints = static_cast<Index>(mesh.Positions.size());
  std::vector<Index> midpointOfSlot(3 * numberOfLatticePoints, -1);
  std::vector<std::uint8_t> usesOfSlot(3 * numberOfLatticePoints, 0);
  auto midpoint = [&](Index a, Index b) {
    const Index slot = lattice.EdgeSlot(a, b);
    ++usesOfSlot[slot];
    if (midpointOfSlot[slot] < 0)
    {
      midpointOfSlot[slot] = static_cast<Index>(mesh.Positions.size());
      mesh.Positions.push_back(0.5 * (mesh.Positions[a] + mesh.Positions[b]));
    }
    return midpointOfSlot[slot];
  };
  std::vector<Index> centres; // interior by construction
  // A counter-clockwise polygon (3 or 4 corners) cut into quads corner-midpoint-centre-midpoint.
  auto splitPolygon = [&](const Index* corners, int count) {
    Vector2 centre = Vector2::Zero();
    for (int c = 0; c < count; ++c)
    {
      centre += mesh.Positions[corners[c]] / count;
    }
    const Index centreIndex = static_cast<Index>(mesh.Positions.size());
    mesh.Positions.push_back(centre);
    centres.push_back(centreIndex);
    Index midpoints[4];
    for (int c = 0; c < count; ++c)
    {
      midpoints[c] = midpoint(corners[c], corners[(c + 1) % count]); // edge c -> c+1
    }
    for (int c = 0; c < count; ++c)
    {
      mesh.Quads.push_back({ corners[c], midpoints[c], centreIndex, midpoints[(c + count - 1) % count] });
    }
  };
  for (int j = 0; j < lattice.Rows; ++j)
  {
    for (int i = 0; i < lattice.Columns; ++i)
    {
      // The two triangles of lattice cell (i, j), counter-clockwise, and the quad they make.
      const Index a = lattice.Point(i, j);
      const Index b = lattice.Point(i + 1, j);
      const Index c = lattice.Point(i + 1, j + 1);
      const Index d = lattice.Point(i, j + 1);
      if (chance(random) < options.MergeProbability)
      {
        const Index quad[4] = { a, b, c, d };
        splitPolygon(quad, 4);
      }
      else if (j % 2 == 0) // row j + 1 shifted right: diagonal b-d
      {
        const Index first[3] = { a, b, d };
        const Index second[3] = { b, c, d };
        splitPolygon(first, 3);
        splitPolygon(second, 3);
      }
      else // row j shifted right: diagonal a-c
      {
        const Index first[3] = { a, c, d };
        const Index second[3] = { a, b, c };
        splitPolygon(first, 3);
        splitPolygon(second, 3);
      }
    }
  }
  // (An even-row cell's corner d = (i, j + 1) sits left of its a-b span, so the merged
  // quad a-b-c-d is a convex parallelogram in (u, v) in both row parities.)

  // Size: the sub-quads of a lattice triangle of side e have sides of about 0.4 e, and e
  // grows like the radius under the conformal map.
  for (const Vector2& point : mesh.Positions)
  {
    mesh.Size.push_back(0.4 * spacing * point.norm());
  }

  // Jitter the interior midpoints and the centres by up to 10 % of their size so that the
  // split is not perfectly regular either (boundary midpoints stay on the boundary chord).
  auto jitter = [&](Index v) {
    mesh.Positions[v] += 0.1 * mesh.Size[v] * Vector2(unit(random), unit(random));
  };
  for (Index slot = 0; slot < static_cast<Index>(midpointOfSlot.size()); ++slot)
  {
    if (midpointOfSlot[slot] >= 0 && usesOfSlot[slot] == 2)
    {
      jitter(midpointOfSlot[slot]);
    }
  }
  for (const Index v : centres)
  {
    jitter(v);
  }
  return mesh;
}
} // namespace ElasticQuadMeshes
