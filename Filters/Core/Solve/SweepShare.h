// A rank's own sub-mesh for the shared sweeps (issue 29): rather than the whole prepared mesh,
// rank 0 gives every other rank only what its part of SweepPartition.h reads and writes.
//
// Rank r's sub-mesh holds the cells around the vertices it sweeps (their steps and damping),
// the cells around the vertices of its objective vertex blocks (their edges and growth pairs)
// and the cells of its objective cell blocks (Quality/StoppingRule.h), with every corner of
// those cells: the halo whose positions its neighbours send after each colour class. Its
// vertices are numbered in the whole mesh's (canonical) order and its cells keep theirs, so a
// vertex's cells, neighbours and corners come in the same order as in the whole mesh: each
// step, each block's sum, is the whole mesh's, term for term, and the run the serial one bit
// for bit. Rank 0 keeps the whole mesh (it merged and numbered it, and runs the shape phase).
#ifndef ElasticQuad_SweepShare_h
#define ElasticQuad_SweepShare_h

#include "Base/ParallelFor.h"
#include "Mesh/QuadMesh.h"
#include "Quality/StoppingRule.h"
#include "Solve/SmoothingSettings.h"
#include "Solve/SweepPartition.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace ElasticQuad
{
/// What SmoothMesh needs on a sub-mesh beyond the mesh itself: the rank's partition in the
/// sub-mesh's numbering (Owned holds only this rank's list) and the whole mesh's figures.
struct SweepShare
{
  SweepPartition Partition;
  /// The movable vertices of the whole mesh (its sweeps' length, for the progress reports).
  Index VerticesPerSweep = 0;
  /// The sweeps of the untangling stage rank 0 ran on the whole mesh first (SmoothingResult).
  int UntanglingSweeps = 0;
  ObjectiveShare Objective;
};

/// One rank's sub-mesh and share, as rank 0 sends it.
struct SubMeshJob
{
  Index NumberOfPoints = 0;
  std::vector<Quad> Quads;         ///< in the sub-mesh's numbering, in the whole mesh's order
  std::vector<Triangle> Triangles;
  /// The whole mesh's number of each sub-mesh vertex, ascending.
  std::vector<Index> WholeMeshVertex;
  std::vector<Vector2> Positions;
  std::vector<double> Size;
  std::vector<std::uint8_t> Movable;
  SweepShare Share;
};

/// Rank 0 of `ranks` (>= 2), for a run SmoothMesh can share (CanShareSweeps): hands each
/// other rank's job to `deliver` in turn (1, 2, ...; the job may be moved from and is freed
/// after each call). The positions are those the sweeps start from: when the run untangles
/// and the mesh is tangled, untangled here first (the untangling is that of SmoothMesh, run
/// whole, so rank 0's own SmoothMesh gets the same bits).
void PrepareSubMeshJobs(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const std::vector<std::uint8_t>& movable,
  const SmoothingSettings& settings, const ParallelFor& parallelFor, int ranks,
  const std::function<void(int rank, SubMeshJob& job)>& deliver);
} // namespace ElasticQuad

#endif
