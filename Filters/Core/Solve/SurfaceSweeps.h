// The sweeps on a curved surface (not in the paper, which smooths plane meshes).
//
// Each movable vertex solves the paper's equilibrium in a chart of its own: the tangent plane
// at the vertex, normal to the input surface there (its continuous normal at the vertex's
// point, ReferenceSurface::SmoothNormal, never the moving mesh's), with its star unfolded
// into it (Elastic/VertexSprings.h, TangentChart). The 2D solve and its guard run unchanged
// in that chart; the new point is lifted into the tangent plane in space and put back on the
// input surface by the closest-point query. That point then passes the guard in space
// (AcceptsSurfaceMove): every valid corner stays valid against the surface's normal, and no
// cell rises above max(the worst cell at the vertex before, the distortion bound) in its own
// plane (Quality/SurfaceCells.h); a point that fails is tried again at half the step, four
// times, then the vertex stays.
//
// The reference normal of a corner (what valid means there): at a movable vertex, the input
// surface's normal at its point; at a vertex that does not move (boundary, pinned,
// feature), the input's own corner normal of that cell. So a flip is judged against the
// surface, and the input is valid at every vertex that keeps its place.
//
// Coloured Gauss-Seidel sweeps (the default) move the vertices of one colour at once, in
// parallel: none shares a cell with another, each reads only resting neighbours and writes
// only its own point and triangle, so the result is the same bits for any number of threads.
// Gauss-Seidel sweeps move them one by one in vertex order.
#ifndef ElasticQuad_SurfaceSweeps_h
#define ElasticQuad_SurfaceSweeps_h

#include "Mesh/ReferenceSurface.h"
#include "Solve/Sweeps.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// What stays fixed during a surface run.
struct SurfaceMesh
{
  const QuadMesh& Mesh;
  const ReferenceSurface& Surface;
  const std::vector<Vector3>& InputPoints;
  /// 1 where the sweeps may move the vertex; the others keep their input points.
  const std::vector<std::uint8_t>& Movable;
};

/// Where every vertex lies: its point, the reference triangle under it, and the surface's
/// normal there (ReferenceSurface::SmoothNormal, kept with the point: the guard asks for it
/// at every corner of every trial).
struct SurfacePositions
{
  std::vector<Vector3> Points;
  std::vector<Index> Triangles;
  std::vector<Vector3> Normals;
};

/// The input: every vertex at its input point, on a triangle of its first cell.
SurfacePositions StartOnSurface(const SurfaceMesh& surface);

/// The reference normal (see above) of corner `corner` of cell `cell` (quads first, then
/// triangles); only its direction matters.
Vector3 ReferenceNormal(
  const SurfaceMesh& surface, const SurfacePositions& positions, std::size_t cell, int corner);

/// True when some corner of the cell points against its reference normal (a fold, or the
/// whole cell turned over).
bool IsInvertedSurfaceCell(
  const SurfaceMesh& surface, const SurfacePositions& positions, std::size_t cell);
Index CountInvertedSurfaceCells(const SurfaceMesh& surface, const SurfacePositions& positions);

/// The guard in space: moving vertex v to `to` (where the surface's normal is `toNormal`)
/// keeps every valid corner of v's cells valid and every cell's distortion at most `allowed`.
bool AcceptsSurfaceMove(const SurfaceMesh& surface, const SurfacePositions& positions, Index v,
  const Vector3& to, const Vector3& toNormal, double allowed);

/// The largest distortion of v's cells (in their own planes) as they are.
double WorstSurfaceCellAt(const SurfaceMesh& surface, const SurfacePositions& positions, Index v);

/// The elastic sweeps on the surface, until every vertex's move is below Tolerance times its
/// size or MaximumSweeps. Honours Method (Elastic only, else std::invalid_argument), Mode
/// (Jacobi is run as ColoredGaussSeidel: the caller says so), Tolerance, MaximumSweeps,
/// QualityPatience and QualityPlateau (the quality rule of Quality/StoppingRule.h on the
/// points in space: the best sweep's points are returned), Springs, Newton; the observer and
/// `progress` as SmoothMesh has them (an abort keeps the moves made so far, each guarded).
SmoothingResult SmoothSurface(const SurfaceMesh& surface, const std::vector<double>& size,
  const SmoothingSettings& settings, const ParallelFor& parallelFor,
  const SweepObserver& observer, SurfacePositions& positions, const StageProgress& progress = {});
} // namespace ElasticQuad

#endif
