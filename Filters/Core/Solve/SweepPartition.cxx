#include "Solve/SweepPartition.h"

#include "Base/RankLink.h"
#include "Quality/StoppingRule.h"

#include <algorithm>

namespace ElasticQuad
{
namespace
{
// The ranks that read the corners of one cell: the owners of its movable corners (their
// steps and damping), the rank of its objective block (its distortion) and the ranks of its
// corners' objective blocks (their sides and growth pairs reach across it).
template <std::size_t N>
void AddReadersOfCell(const QuadMesh& mesh, const std::array<Index, N>& corners, std::size_t c,
  const std::vector<int>& color, int ranks, std::vector<int>& readers)
{
  readers.push_back(ObjectiveCellRank(mesh, c, ranks));
  for (const Index w : corners)
  {
    readers.push_back(ObjectiveVertexRank(mesh, w, ranks));
    if (color[w] >= 0)
    {
      readers.push_back(ShareOwner(w, ranks, mesh.NumberOfPoints));
    }
  }
}
} // namespace

SweepPartition PartitionSweeps(const QuadMesh& mesh, const std::vector<int>& color,
  const std::vector<std::vector<Index>>& colorClasses, int rank, int ranks)
{
  SweepPartition partition;
  partition.Rank = rank;
  partition.NumberOfRanks = ranks;
  const std::size_t classes = colorClasses.size();
  partition.OwnedClasses.resize(classes);
  partition.Send.assign(classes, std::vector<std::vector<Index>>(ranks));
  partition.Receive.assign(classes, std::vector<std::vector<Index>>(ranks));
  partition.Owned.resize(ranks);
  const Index numberOfQuads = static_cast<Index>(mesh.Quads.size());
  std::vector<int> readers;
  for (std::size_t k = 0; k < classes; ++k)
  {
    for (const Index u : colorClasses[k])
    {
      const int owner = ShareOwner(u, ranks, mesh.NumberOfPoints);
      partition.Owned[owner].push_back(u);
      if (owner == rank)
      {
        partition.OwnedClasses[k].push_back(u);
      }
      readers.clear();
      for (Index n = mesh.VertexQuadOffsets[u]; n < mesh.VertexQuadOffsets[u + 1]; ++n)
      {
        const Index q = mesh.VertexQuads[n];
        AddReadersOfCell(mesh, mesh.Quads[q], static_cast<std::size_t>(q), color, ranks, readers);
      }
      for (Index n = mesh.VertexTriangleOffsets[u]; n < mesh.VertexTriangleOffsets[u + 1]; ++n)
      {
        const Index t = mesh.VertexTriangles[n];
        AddReadersOfCell(mesh, mesh.Triangles[t], static_cast<std::size_t>(numberOfQuads + t),
          color, ranks, readers);
      }
      std::sort(readers.begin(), readers.end());
      readers.erase(std::unique(readers.begin(), readers.end()), readers.end());
      for (const int reader : readers)
      {
        if (reader == owner)
        {
          continue;
        }
        if (owner == rank)
        {
          partition.Send[k][reader].push_back(u);
        }
        else if (reader == rank)
        {
          partition.Receive[k][owner].push_back(u);
        }
      }
    }
  }
  return partition;
}

void ExchangeClass(const SweepPartition& partition, std::size_t k, RankLink& ranks,
  std::vector<Vector2>& positions, OscillationDamping& damping)
{
  const int count = partition.NumberOfRanks;
  std::vector<std::vector<double>> send(count), receive(count);
  for (int r = 0; r < count; ++r)
  {
    for (const Index u : partition.Send[k][r])
    {
      send[r].insert(send[r].end(), { positions[u].x(), positions[u].y(), damping.Factor(u) });
    }
    receive[r].resize(3 * partition.Receive[k][r].size());
  }
  ranks.Exchange(send, receive);
  for (int r = 0; r < count; ++r)
  {
    const double* value = receive[r].data();
    for (const Index u : partition.Receive[k][r])
    {
      positions[u] = Vector2(value[0], value[1]);
      damping.SetFactor(u, value[2]);
      value += 3;
    }
  }
}

void GatherOnFirstRank(
  const SweepPartition& partition, RankLink& ranks, std::vector<Vector2>& positions)
{
  const int count = partition.NumberOfRanks;
  std::vector<std::vector<double>> send(count), receive(count);
  if (partition.Rank != 0)
  {
    for (const Index u : partition.Owned[partition.Rank])
    {
      send[0].insert(send[0].end(), { positions[u].x(), positions[u].y() });
    }
  }
  else
  {
    for (int r = 1; r < count; ++r)
    {
      receive[r].resize(2 * partition.Owned[r].size());
    }
  }
  ranks.Exchange(send, receive);
  for (int r = 1; r < count && partition.Rank == 0; ++r)
  {
    const double* value = receive[r].data();
    for (const Index u : partition.Owned[r])
    {
      positions[u] = Vector2(value[0], value[1]);
      value += 2;
    }
  }
}
} // namespace ElasticQuad
