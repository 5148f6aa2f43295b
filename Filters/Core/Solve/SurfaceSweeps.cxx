#include "Solve/SurfaceSweeps.h"

#include "Mesh/VertexColoring.h"
#include "Quality/StoppingRule.h"
#include "Quality/SurfaceCells.h"

#include <algorithm>
#include <atomic>
#include <optional>
#include <stdexcept>

namespace ElasticQuad
{
namespace
{
// How many times a step that fails the guard in space is halved before the vertex stays.
constexpr int SurfaceStepHalvings = 4;

// The cell's corners as `positions` has them, vertex v at `at`.
template <std::size_t N>
std::array<Vector3, N> CornersWith(const std::array<Index, N>& cell,
  const SurfacePositions& positions, Index v, const Vector3& at)
{
  std::array<Vector3, N> corners;
  for (std::size_t i = 0; i < N; ++i)
  {
    corners[i] = cell[i] == v ? at : positions.Points[cell[i]];
  }
  return corners;
}

double Distortion(const std::array<Vector3, 4>& corners)
{
  return SurfaceQuadDistortion(corners);
}
double Distortion(const std::array<Vector3, 3>& corners)
{
  return SurfaceTriangleDistortion(corners);
}

// Whether corner i of a cell with these corners is valid against `normal`.
template <std::size_t N>
bool ValidCorner(const std::array<Vector3, N>& corners, std::size_t i, const Vector3& normal)
{
  return IsValidSurfaceCorner(corners[i], corners[(i + 1) % N], corners[(i + N - 1) % N], normal);
}

// The reference normal of corner i of `cell`, v's taken as `vNormal`.
template <std::size_t N>
Vector3 NormalAt(const SurfaceMesh& surface, const SurfacePositions& positions,
  const std::array<Index, N>& cell, std::size_t i, Index v, const Vector3& vNormal)
{
  const Index c = cell[i];
  if (surface.Movable[c])
  {
    return c == v ? vNormal : positions.Normals[c];
  }
  const std::vector<Vector3>& input = surface.InputPoints;
  return CornerNormal(input[c], input[cell[(i + 1) % N]], input[cell[(i + N - 1) % N]]);
}

// AcceptsSurfaceMove for one cell.
template <std::size_t N>
bool AcceptsCell(const SurfaceMesh& surface, const SurfacePositions& positions,
  const std::array<Index, N>& cell, Index v, const Vector3& to, const Vector3& toNormal,
  double allowed)
{
  const std::array<Vector3, N> before = CornersWith(cell, positions, v, positions.Points[v]);
  const std::array<Vector3, N> after = CornersWith(cell, positions, v, to);
  for (std::size_t i = 0; i < N; ++i)
  {
    const bool wasValid =
      ValidCorner(before, i, NormalAt(surface, positions, cell, i, v, positions.Normals[v]));
    if (wasValid && !ValidCorner(after, i, NormalAt(surface, positions, cell, i, v, toNormal)))
    {
      return false;
    }
  }
  return Distortion(after) <= allowed;
}

// One vertex's step: solve in its chart, lift, project, guard. Returns |step taken| / size.
double SurfaceStep(const SurfaceMesh& surface, const std::vector<double>& size,
  const SmoothingSettings& settings, Index v, VertexSprings& springs, SurfacePositions& positions)
{
  const Vector3 from = positions.Points[v];
  const Index triangle = positions.Triangles[v];
  const PlaneAxes axes = AxesNormalTo(positions.Normals[v]);
  const TangentChart chart{ &positions.Points, from, axes.U, axes.V };
  GatherVertexSprings(surface.Mesh, chart, size, settings.Springs, v, springs);
  Vector2 step = SolveVertex(springs, settings.Springs, settings.Newton).Displacement;
  if (step == Vector2::Zero())
  {
    return 0.0;
  }
  const double allowed =
    std::max(WorstSurfaceCellAt(surface, positions, v), settings.Newton.DistortionBound);
  for (int halving = 0; halving <= SurfaceStepHalvings; ++halving, step *= 0.5)
  {
    const Vector3 lifted = from + step.x() * axes.U + step.y() * axes.V;
    const SurfacePoint on = surface.Surface.ClosestPoint(lifted, triangle);
    const Vector3 normal = surface.Surface.SmoothNormal(on.Triangle, on.Point);
    if (AcceptsSurfaceMove(surface, positions, v, on.Point, normal, allowed))
    {
      positions.Points[v] = on.Point;
      positions.Triangles[v] = on.Triangle;
      positions.Normals[v] = normal;
      return (on.Point - from).norm() / size[v];
    }
  }
  return 0.0;
}

void RaiseTo(std::atomic<double>& largest, double value)
{
  double seen = largest.load();
  while (value > seen && !largest.compare_exchange_weak(seen, value))
  {
  }
}
} // namespace

SurfacePositions StartOnSurface(const SurfaceMesh& surface)
{
  SurfacePositions positions;
  positions.Points = surface.InputPoints;
  positions.Triangles.resize(surface.InputPoints.size());
  positions.Normals.assign(surface.InputPoints.size(), Vector3::Zero());
  for (std::size_t v = 0; v < positions.Triangles.size(); ++v)
  {
    const Index triangle = surface.Surface.TriangleAtVertex(static_cast<Index>(v));
    positions.Triangles[v] = triangle;
    if (triangle >= 0)
    {
      positions.Normals[v] = surface.Surface.SmoothNormal(triangle, positions.Points[v]);
    }
  }
  return positions;
}

Vector3 ReferenceNormal(
  const SurfaceMesh& surface, const SurfacePositions& positions, std::size_t cell, int corner)
{
  const std::size_t quads = surface.Mesh.Quads.size();
  if (cell < quads)
  {
    return NormalAt(surface, positions, surface.Mesh.Quads[cell], corner, -1, Vector3::Zero());
  }
  return NormalAt(
    surface, positions, surface.Mesh.Triangles[cell - quads], corner, -1, Vector3::Zero());
}

bool IsInvertedSurfaceCell(
  const SurfaceMesh& surface, const SurfacePositions& positions, std::size_t cell)
{
  const auto inverted = [&](const auto& vertices) {
    const auto corners = CornersWith(vertices, positions, -1, Vector3::Zero());
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
      if (!ValidCorner(
            corners, i, NormalAt(surface, positions, vertices, i, -1, Vector3::Zero())))
      {
        return true;
      }
    }
    return false;
  };
  const std::size_t quads = surface.Mesh.Quads.size();
  return cell < quads ? inverted(surface.Mesh.Quads[cell])
                      : inverted(surface.Mesh.Triangles[cell - quads]);
}

Index CountInvertedSurfaceCells(const SurfaceMesh& surface, const SurfacePositions& positions)
{
  Index inverted = 0;
  const std::size_t cells = surface.Mesh.Quads.size() + surface.Mesh.Triangles.size();
  for (std::size_t c = 0; c < cells; ++c)
  {
    inverted += IsInvertedSurfaceCell(surface, positions, c) ? 1 : 0;
  }
  return inverted;
}

bool AcceptsSurfaceMove(const SurfaceMesh& surface, const SurfacePositions& positions, Index v,
  const Vector3& to, const Vector3& toNormal, double allowed)
{
  const QuadMesh& mesh = surface.Mesh;
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    if (!AcceptsCell(
          surface, positions, mesh.Quads[mesh.VertexQuads[n]], v, to, toNormal, allowed))
    {
      return false;
    }
  }
  for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
  {
    if (!AcceptsCell(
          surface, positions, mesh.Triangles[mesh.VertexTriangles[n]], v, to, toNormal, allowed))
    {
      return false;
    }
  }
  return true;
}

double WorstSurfaceCellAt(const SurfaceMesh& surface, const SurfacePositions& positions, Index v)
{
  const QuadMesh& mesh = surface.Mesh;
  double worst = 0.0;
  for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
  {
    worst = std::max(worst,
      Distortion(CornerPoints(positions.Points, mesh.Quads[mesh.VertexQuads[n]])));
  }
  for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
  {
    worst = std::max(worst,
      Distortion(CornerPoints(positions.Points, mesh.Triangles[mesh.VertexTriangles[n]])));
  }
  return worst;
}

SmoothingResult SmoothSurface(const SurfaceMesh& surface, const std::vector<double>& size,
  const SmoothingSettings& settings, const ParallelFor& parallelFor,
  const SweepObserver& observer, SurfacePositions& positions, const StageProgress& progress)
{
  if (settings.Method != SmoothingMethod::Elastic)
  {
    throw std::invalid_argument("SmoothSurface: only the elastic method smooths surfaces");
  }
  SmoothingResult result;
  const QuadMesh& mesh = surface.Mesh;
  std::vector<std::vector<Index>> classes;
  if (settings.Mode == SweepMode::GaussSeidel)
  {
    classes.emplace_back();
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (surface.Movable[v])
      {
        classes.back().push_back(v);
      }
    }
  }
  else
  {
    classes = GroupByColor(ColorMovableVertices(mesh, surface.Movable));
  }
  Index verticesPerSweep = 0;
  for (const std::vector<Index>& members : classes)
  {
    verticesPerSweep += static_cast<Index>(members.size());
  }
  if (verticesPerSweep == 0)
  {
    result.Converged = true;
    return result;
  }
  const bool sequential = settings.Mode == SweepMode::GaussSeidel;
  const int maximumSweeps = std::max(1, settings.MaximumSweeps);
  std::optional<SurfaceIterateKeeper> keeper;
  if (settings.QualityPatience > 0)
  {
    keeper.emplace(mesh, size, settings.QualityPatience, settings.QualityPlateau,
      positions.Points, parallelFor);
  }
  for (int sweep = 1; sweep <= settings.MaximumSweeps; ++sweep)
  {
    std::atomic<double> largest{ 0.0 };
    Index done = 0;
    for (const std::vector<Index>& members : classes)
    {
      const Index count = static_cast<Index>(members.size());
      const auto body = [&](Index begin, Index end) {
        VertexSprings springs;
        double largestHere = 0.0;
        for (Index n = begin; n < end; ++n)
        {
          largestHere = std::max(
            largestHere, SurfaceStep(surface, size, settings, members[n], springs, positions));
        }
        RaiseTo(largest, largestHere);
      };
      if (sequential)
      {
        body(0, count); // one by one, in order: each sees its predecessors' moves
      }
      else
      {
        parallelFor(count, body);
      }
      done += count;
      if (progress &&
        !progress(RunStage::Sweeps,
          std::min(1.0, (sweep - 1 + static_cast<double>(done) / verticesPerSweep) / maximumSweeps)))
      {
        result.Aborted = true;
        break;
      }
    }
    result.Sweeps = sweep;
    result.BestSweep = sweep;
    result.LargestRelativeMove = largest.load();
    if (result.Aborted)
    {
      break;
    }
    result.Converged = result.LargestRelativeMove < settings.Tolerance;
    const bool qualityStalled = keeper && keeper->Record(sweep, positions.Points);
    const bool stop = observer &&
      !observer(sweep, result.LargestRelativeMove, keeper ? keeper->PlateauProgress() : 0.0);
    if (RunEndsAfterSweep(stop, qualityStalled, result))
    {
      break;
    }
  }
  if (keeper && keeper->BestSweep() != result.Sweeps)
  {
    // The best sweep's points, each on the surface: their triangles found again.
    result.BestSweep = keeper->BestSweep();
    positions.Points = keeper->BestPositions();
    parallelFor(mesh.NumberOfPoints, [&](Index begin, Index end) {
      for (Index v = begin; v < end; ++v)
      {
        if (surface.Movable[v])
        {
          positions.Triangles[v] =
            surface.Surface.ClosestPoint(positions.Points[v], positions.Triangles[v]).Triangle;
          positions.Normals[v] =
            surface.Surface.SmoothNormal(positions.Triangles[v], positions.Points[v]);
        }
      }
    });
  }
  return result;
}
} // namespace ElasticQuad
