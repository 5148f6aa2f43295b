#include "Solve/SweepShare.h"

#include "Mesh/VertexColoring.h"
#include "Solve/GlobalPredictor.h"
#include "Solve/Sweeps.h"
#include "Untangle/Untangling.h"

#include <algorithm>

namespace ElasticQuad
{
namespace
{
// Replaces every whole-mesh vertex number in `list` by its sub-mesh number.
void Renumber(std::vector<Index>& list, const std::vector<Index>& localVertex)
{
  for (Index& v : list)
  {
    v = localVertex[v];
  }
}

// The partition of the whole mesh in the sub-mesh's numbering; of the Owned lists only the
// rank's own (what it sends rank 0 at the end) is kept.
void RenumberPartition(SweepPartition& partition, const std::vector<Index>& localVertex)
{
  for (std::vector<Index>& members : partition.OwnedClasses)
  {
    Renumber(members, localVertex);
  }
  for (auto* lists : { &partition.Send, &partition.Receive })
  {
    for (std::vector<std::vector<Index>>& byRank : *lists)
    {
      for (std::vector<Index>& list : byRank)
      {
        Renumber(list, localVertex);
      }
    }
  }
  for (int r = 0; r < partition.NumberOfRanks; ++r)
  {
    if (r == partition.Rank)
    {
      Renumber(partition.Owned[r], localVertex);
    }
    else
    {
      std::vector<Index>().swap(partition.Owned[r]);
    }
  }
}

template <std::size_t N>
std::array<Index, N> RenumberCell(std::array<Index, N> cell, const std::vector<Index>& localVertex)
{
  for (Index& corner : cell)
  {
    corner = localVertex[corner];
  }
  return cell;
}
} // namespace

void PrepareSubMeshJobs(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<double>& size, const std::vector<std::uint8_t>& movable,
  const SmoothingSettings& settings, const ParallelFor& parallelFor, int ranks,
  const std::function<void(int rank, SubMeshJob& job)>& deliver)
{
  const MovableByPhase phases = SplitMovable(mesh, movable, settings.Method);
  // The sweeps start where SmoothMesh's untangling stage and global predictor leave the mesh;
  // the first does nothing on a mesh without inverted quads, the second is off by default.
  std::vector<Vector2> prepared;
  int untanglingSweeps = 0;
  if (settings.Untangle && CountInvertedQuads(mesh, positions) > 0)
  {
    prepared = positions;
    untanglingSweeps =
      UntangleMesh(mesh, phases.QuadsOnly, settings.Untangling, parallelFor, prepared, {}).Sweeps;
  }
  if (RunsGlobalPredictor(settings))
  {
    if (prepared.empty())
    {
      prepared = positions;
    }
    PredictPositions(
      mesh, size, phases.Sweeps, settings.Newton.DistortionBound, settings.Predictor, prepared);
  }
  const std::vector<Vector2>& start = prepared.empty() ? positions : prepared;
  const std::vector<int> color = ColorMovableVertices(mesh, phases.Sweeps);
  const std::vector<std::vector<Index>> classes = GroupByColor(color);
  Index verticesPerSweep = 0;
  for (const std::vector<Index>& members : classes)
  {
    verticesPerSweep += static_cast<Index>(members.size());
  }
  const std::size_t numberOfQuads = mesh.Quads.size();
  const std::size_t numberOfCells = numberOfQuads + mesh.Triangles.size();
  std::vector<std::uint8_t> cellNeeded(numberOfCells);
  std::vector<Index> localVertex(mesh.NumberOfPoints);
  std::vector<Index> localCell(numberOfCells);
  auto markCellsAround = [&](Index v) {
    for (Index n = mesh.VertexQuadOffsets[v]; n < mesh.VertexQuadOffsets[v + 1]; ++n)
    {
      cellNeeded[mesh.VertexQuads[n]] = 1;
    }
    for (Index n = mesh.VertexTriangleOffsets[v]; n < mesh.VertexTriangleOffsets[v + 1]; ++n)
    {
      cellNeeded[numberOfQuads + mesh.VertexTriangles[n]] = 1;
    }
  };
  for (int rank = 1; rank < ranks; ++rank)
  {
    SubMeshJob job;
    job.Share.Partition = PartitionSweeps(mesh, color, classes, rank, ranks);
    job.Share.VerticesPerSweep = verticesPerSweep;
    job.Share.UntanglingSweeps = untanglingSweeps;
    // The cells this rank reads: around its members, around its vertex blocks' vertices,
    // and its cell blocks.
    std::fill(cellNeeded.begin(), cellNeeded.end(), std::uint8_t(0));
    for (const Index u : job.Share.Partition.Owned[rank])
    {
      markCellsAround(u);
    }
    for (Index v = 0; v < mesh.NumberOfPoints; v += ObjectiveBlockSize)
    {
      if (ObjectiveVertexRank(mesh, v, ranks) == rank)
      {
        const Index end = std::min<Index>(v + ObjectiveBlockSize, mesh.NumberOfPoints);
        for (Index w = v; w < end; ++w)
        {
          markCellsAround(w);
        }
      }
    }
    for (std::size_t c = 0; c < numberOfCells; c += ObjectiveBlockSize)
    {
      if (ObjectiveCellRank(mesh, c, ranks) == rank)
      {
        std::fill_n(cellNeeded.begin() + static_cast<std::ptrdiff_t>(c),
          std::min<std::size_t>(ObjectiveBlockSize, numberOfCells - c), std::uint8_t(1));
      }
    }
    // Their corners, numbered in the whole mesh's order.
    std::fill(localVertex.begin(), localVertex.end(), -1);
    Index cells = 0;
    for (std::size_t c = 0; c < numberOfCells; ++c)
    {
      localCell[c] = cellNeeded[c] ? cells++ : -1;
      if (!cellNeeded[c])
      {
        continue;
      }
      auto mark = [&](const auto& cell) {
        for (const Index w : cell)
        {
          localVertex[w] = 0;
        }
      };
      if (c < numberOfQuads)
      {
        mark(mesh.Quads[c]);
      }
      else
      {
        mark(mesh.Triangles[c - numberOfQuads]);
      }
    }
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (localVertex[v] == 0)
      {
        localVertex[v] = job.NumberOfPoints++;
      }
    }
    job.WholeMeshVertex.reserve(job.NumberOfPoints);
    job.Positions.reserve(job.NumberOfPoints);
    job.Size.reserve(job.NumberOfPoints);
    job.Movable.reserve(job.NumberOfPoints);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (localVertex[v] >= 0)
      {
        job.WholeMeshVertex.push_back(v);
        job.Positions.push_back(start[v]);
        job.Size.push_back(size[v]);
        job.Movable.push_back(movable[v]);
      }
    }
    for (std::size_t c = 0; c < numberOfCells; ++c)
    {
      if (!cellNeeded[c])
      {
        continue;
      }
      if (c < numberOfQuads)
      {
        job.Quads.push_back(RenumberCell(mesh.Quads[c], localVertex));
      }
      else
      {
        job.Triangles.push_back(RenumberCell(mesh.Triangles[c - numberOfQuads], localVertex));
      }
    }
    RenumberPartition(job.Share.Partition, localVertex);
    job.Share.Objective = ShareObjective(mesh, rank, ranks, localVertex, localCell);
    deliver(rank, job);
  }
}
} // namespace ElasticQuad
