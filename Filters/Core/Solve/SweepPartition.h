// One rank's share of a distributed run's coloured Gauss-Seidel sweeps, in the numbering of
// the whole mesh (rank 0's; each other rank gets its lists renumbered for its sub-mesh,
// Solve/SweepShare.h; Solve/Sweeps.h takes the partition's RankLink).
//
// Rank r sweeps the movable vertices of its even share of the vertex numbers (ShareOwner, in
// the mesh's numbering: the filter's canonical, Morton order, so a share is a compact region)
// and sums the quality objective's blocks that start among them (Quality/StoppingRule.h,
// ObjectiveVertexRank and ObjectiveCellRank). After
// each colour class it sends the new positions and damping factors of its members that
// another rank reads: a vertex's step and damping read the corners of its cells, and an
// objective block reads the corners of its cells and the neighbours of its vertices. So every
// value a rank computes reads exactly the inputs of the serial sweep, every class the same
// members, every sum the same terms in the same order: the serial result bit for bit on any
// number of ranks.
#ifndef ElasticQuad_SweepPartition_h
#define ElasticQuad_SweepPartition_h

#include "Base/RankLink.h"
#include "Mesh/QuadMesh.h"
#include "Solve/OscillationDamping.h"

#include <vector>

namespace ElasticQuad
{
struct SweepPartition
{
  int Rank = 0;
  int NumberOfRanks = 1;
  /// Per colour class: the members this rank sweeps, ascending.
  std::vector<std::vector<Index>> OwnedClasses;
  /// Per colour class, per rank r: this rank's members whose positions rank r reads (Send),
  /// and rank r's members this rank reads (Receive); ascending, so both sides agree.
  std::vector<std::vector<std::vector<Index>>> Send;
  std::vector<std::vector<std::vector<Index>>> Receive;
  /// Per rank: all the members it sweeps, class by class (what rank 0 gathers at the end).
  std::vector<std::vector<Index>> Owned;
};

/// The partition of `colorClasses` (ColorMovableVertices' classes, each ascending; `color`
/// per vertex, -1 off the classes) for `rank` of `ranks`.
SweepPartition PartitionSweeps(const QuadMesh& mesh, const std::vector<int>& color,
  const std::vector<std::vector<Index>>& colorClasses, int rank, int ranks);

/// After colour class k: sends the positions and damping factors of this rank's members that
/// others read, and takes theirs.
void ExchangeClass(const SweepPartition& partition, std::size_t k, RankLink& ranks,
  std::vector<Vector2>& positions, OscillationDamping& damping);

/// After the sweeps: rank 0 receives every rank's members' positions (the others' positions
/// stay as they were, fresh only where they read).
void GatherOnFirstRank(
  const SweepPartition& partition, RankLink& ranks, std::vector<Vector2>& positions);
} // namespace ElasticQuad

#endif
