// The communication of shared sweeps (Solve/SweepPartition.h) on a benchmark mesh, for 2 to
// 64 ranks, counted from the partition itself (no MPI needed): per rank and sweep, the
// vertices it sweeps, the positions it sends after the colour classes, the messages and the
// ranks it talks to; and, once per run, the sub-mesh each rank but 0 receives
// (Solve/SweepShare.h): its vertices, its halo and the bytes of its job. BENCHMARKS.md
// "Distributed" builds its scale model on these counts.
// Usage: ElasticQuadPartitionModel VERTICES [RANKS...]   (default ranks 2 4 8 16 32 64)
#include "GradedQuadMesh.h"

#include "Mesh/MergePieces.h"
#include "Solve/SweepPartition.h"
#include "Solve/SweepShare.h"
#include "Solve/Sweeps.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace ElasticQuad;

namespace
{
// The bytes SendSubMeshJob (Filters/Smoothing/PieceExchange.cxx) sends for `job`: a header
// of 4 longs, 9 counts and each list with its length, the cells, 3 doubles and a byte per
// vertex.
long JobBytes(const SubMeshJob& job)
{
  long indices = 9;
  auto lists = [&](const std::vector<std::vector<Index>>& all) {
    indices += 1;
    for (const std::vector<Index>& list : all)
    {
      indices += 1 + static_cast<long>(list.size());
    }
  };
  const SweepPartition& partition = job.Share.Partition;
  lists(partition.OwnedClasses);
  for (const auto* byClass : { &partition.Send, &partition.Receive })
  {
    indices += 1;
    for (const std::vector<std::vector<Index>>& byRank : *byClass)
    {
      lists(byRank);
    }
  }
  const ObjectiveShare& objective = job.Share.Objective;
  lists({ partition.Owned[partition.Rank], objective.VertexBlockIds,
    objective.VertexBlockOffsets, objective.BlockVertices, objective.CellBlockIds,
    objective.CellBlockOffsets, objective.BlockCells });
  return 32 + 4 * (indices - 1) + 16 * static_cast<long>(job.Quads.size()) + // no count for
    12 * static_cast<long>(job.Triangles.size()) + 25 * static_cast<long>(job.NumberOfPoints); // the 7
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s VERTICES [RANKS...]\n", argv[0]);
    return 2;
  }
  ElasticQuadMeshes::GradedQuadMeshOptions options;
  options.TargetVertices = static_cast<Index>(std::atof(argv[1]));
  const ElasticQuadMeshes::GradedQuadMesh graded = MakeGradedQuadMesh(options);
  // Numbered as the filter numbers it (MergePieces' Morton order): the shares are its ranges.
  MeshPiece piece;
  for (const Vector2& p : graded.Positions)
  {
    piece.Points.emplace_back(p.x(), p.y(), 0.0);
  }
  piece.Quads = graded.Quads;
  const MergedMesh merged = MergePieces({ piece });
  QuadMeshOrError built = BuildQuadMesh(static_cast<Index>(merged.Points.size()), merged.Quads);
  if (!built.Error.empty())
  {
    std::fprintf(stderr, "%s\n", built.Error.c_str());
    return 1;
  }
  const QuadMesh& mesh = built.Mesh;
  const std::vector<std::uint8_t> movable = MovableVertices(mesh, {});
  const std::vector<int> color = ColorMovableVertices(mesh, movable);
  const std::vector<std::vector<Index>> classes = GroupByColor(color);
  std::vector<int> rankCounts;
  for (int a = 2; a < argc; ++a)
  {
    rankCounts.push_back(std::atoi(argv[a]));
  }
  if (rankCounts.empty())
  {
    rankCounts = { 2, 4, 8, 16, 32, 64 };
  }
  std::printf("vertices %d, movable %ld, colours %zu\n", mesh.NumberOfPoints,
    static_cast<long>(std::count(movable.begin(), movable.end(), 1)), classes.size());
  std::printf("| ranks | swept per rank (max / mean) | sent per sweep per rank (max / mean) | "
              "sent / swept (max) | messages per sweep per rank (max) | neighbour ranks (max) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (const int ranks : rankCounts)
  {
    long sweptMax = 0, sweptSum = 0, sentMax = 0, sentSum = 0, messagesMax = 0, neighboursMax = 0;
    double ratioMax = 0.0;
    for (int r = 0; r < ranks; ++r)
    {
      const SweepPartition partition = PartitionSweeps(mesh, color, classes, r, ranks);
      long swept = 0, sent = 0, messages = 0;
      std::vector<std::uint8_t> talksTo(ranks, 0);
      for (std::size_t k = 0; k < classes.size(); ++k)
      {
        swept += static_cast<long>(partition.OwnedClasses[k].size());
        for (int s = 0; s < ranks; ++s)
        {
          const std::size_t out = partition.Send[k][s].size();
          sent += static_cast<long>(out);
          messages += out > 0 ? 1 : 0;
          talksTo[s] |= out > 0 || !partition.Receive[k][s].empty();
        }
      }
      sweptMax = std::max(sweptMax, swept);
      sweptSum += swept;
      sentMax = std::max(sentMax, sent);
      sentSum += sent;
      messagesMax = std::max(messagesMax, messages);
      neighboursMax =
        std::max(neighboursMax, static_cast<long>(std::count(talksTo.begin(), talksTo.end(), 1)));
      ratioMax = std::max(ratioMax, swept > 0 ? static_cast<double>(sent) / swept : 0.0);
    }
    std::printf("| %d | %ld / %ld | %ld / %ld | %.3f | %ld | %ld |\n", ranks, sweptMax,
      sweptSum / ranks, sentMax, sentSum / ranks, ratioMax, messagesMax, neighboursMax);
  }
  // The sub-meshes, as the filter's rank 0 makes them for the default run.
  std::vector<Vector2> positions(mesh.NumberOfPoints);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    positions[v] = Vector2(merged.Points[v].x(), merged.Points[v].y());
  }
  const std::vector<double> size(mesh.NumberOfPoints, 1.0);
  SmoothingSettings settings;
  settings.Mode = SweepMode::ColoredGaussSeidel;
  std::printf("\nSub-meshes (ranks 1 ..; rank 0 keeps the whole mesh), once per run:\n");
  std::printf("| ranks | sub-mesh vertices (max / mean) | max vs whole | halo vertices (max) | "
              "job bytes (max) |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  for (const int ranks : rankCounts)
  {
    long verticesMax = 0, verticesSum = 0, haloMax = 0, bytesMax = 0;
    PrepareSubMeshJobs(mesh, positions, size, movable, settings, SerialFor, ranks,
      [&](int rank, SubMeshJob& job) {
        verticesMax = std::max<long>(verticesMax, job.NumberOfPoints);
        verticesSum += job.NumberOfPoints;
        // The halo: the vertices outside the rank's share of the numbers (ShareOwner).
        const std::int64_t first = (static_cast<std::int64_t>(rank) * mesh.NumberOfPoints +
                                     ranks - 1) / ranks;
        const std::int64_t end =
          (static_cast<std::int64_t>(rank + 1) * mesh.NumberOfPoints + ranks - 1) / ranks;
        const long inShare = static_cast<long>(std::count_if(job.WholeMeshVertex.begin(),
          job.WholeMeshVertex.end(), [&](Index w) { return w >= first && w < end; }));
        haloMax = std::max<long>(haloMax, job.NumberOfPoints - inShare);
        bytesMax = std::max(bytesMax, JobBytes(job));
      });
    std::printf("| %d | %ld / %ld | %.3f | %ld | %ld |\n", ranks, verticesMax,
      verticesSum / (ranks - 1), static_cast<double>(verticesMax) / mesh.NumberOfPoints, haloMax,
      bytesMax);
  }
  return 0;
}
