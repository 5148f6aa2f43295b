// A stopping rule on the measured quality (not in the paper).
//
// The paper sweeps until the largest move falls below a threshold. On graded meshes the
// quality the user asks for does not improve all the way there: the mean side size error is
// lowest after 5-25 sweeps and then rises again over the hundreds of sweeps the springs need
// to settle, as the equilibrium compresses the finest cells further (plate_with_hole: 8.2 %
// after 6 sweeps, 9.8 % at equilibrium, input 11.5 %). This rule measures the mesh after
// every sweep, keeps the best iterate seen, and stops when it has not improved for a number
// of sweeps.
//
// When to stop: on large meshes the objective keeps falling by tiny amounts for thousands of
// sweeps (the slow smooth error takes sweeps in proportion to the mesh's diameter), so a rule
// that waits for no improvement at all never fires there. The rule is relative instead: stop
// once the best objective has fallen, over the last `window` sweeps, by less than a fraction
// `plateau` of its whole fall so far (from the first untangled best to the best now). The
// share of the attainable gain still to come is then small whatever the mesh size.
//
// The objective adds three relative errors of the same kind, so no weight is needed:
//   mean over edges of |l - L| / L                      (side size error, Table 1)
// + mean over opposite-edge pairs of |growth error|     (in radians: the error in the relative
//                                                         size change from one edge to the next)
// + mean over cells of sqrt(D_Oddy / 2)                  (shape error: a rectangle of aspect
//                                                         1 + e and a rhombus of angle 90 deg - e
//                                                         both score about e; a triangle of a
//                                                         quad-dominant mesh counts with its
//                                                         TriangleDistortion)
// The shape term keeps the rule from stopping on a mesh whose sizes are right but whose shapes
// still need the smoother (an inverted cell scores sqrt(10^6 / 2)).
#ifndef ElasticQuad_StoppingRule_h
#define ElasticQuad_StoppingRule_h

#include "Base/ParallelFor.h"
#include "Base/RankLink.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The vertices and cells of one partial sum of the objective. Fixed, so that the blocks, and
/// with them the rounding of the sums, depend neither on how a ParallelFor splits the range
/// nor on how many ranks share the blocks.
inline constexpr Index ObjectiveBlockSize = 4096;

/// The rank that sums the objective's block holding vertex v, or cell c (quads first, then
/// triangles), in a distributed run: the owner (ShareOwner over the vertices) of the block's
/// first vertex, or of the smallest corner of its first cell, so that a rank's blocks lie
/// mostly among the vertices it sweeps anyway (Solve/SweepPartition.h).
int ObjectiveVertexRank(const QuadMesh& mesh, Index v, int ranks);
int ObjectiveCellRank(const QuadMesh& mesh, std::size_t c, int ranks);

/// A rank's part of the objective when it holds a sub-mesh of its own rather than the whole
/// mesh (Solve/SweepShare.h): the blocks it sums (ObjectiveVertexRank, ObjectiveCellRank), by
/// their numbers in the whole mesh, each with its vertices or cells in the sub-mesh's
/// numbering, which keeps the whole mesh's order; and the whole mesh's counts. A block's terms
/// are then the whole mesh's, summed in the same order: the same slots, the same bits.
struct ObjectiveShare
{
  Index VertexBlocks = 0; ///< of the whole mesh
  Index CellBlocks = 0;
  Index Edges = 0;
  Index GrowthPairs = 0;
  Index Cells = 0;
  /// The vertex blocks summed here, ascending, and each one's vertices (those some cell
  /// uses: an unused vertex adds nothing), block b's at
  /// BlockVertices[VertexBlockOffsets[b] .. VertexBlockOffsets[b + 1]).
  std::vector<Index> VertexBlockIds;
  std::vector<Index> VertexBlockOffsets{ 0 };
  std::vector<Index> BlockVertices;
  /// The same for the cell blocks, cells numbered quads first, then triangles.
  std::vector<Index> CellBlockIds;
  std::vector<Index> CellBlockOffsets{ 0 };
  std::vector<Index> BlockCells;
};

/// `rank`'s ObjectiveShare of `mesh` (the whole mesh), for the sub-mesh whose vertex and cell
/// numbers `localVertex` and `localCell` give (-1 off it; the sub-mesh must hold every cell
/// around the vertices of its vertex blocks and every cell of its cell blocks).
ObjectiveShare ShareObjective(const QuadMesh& mesh, int rank, int ranks,
  const std::vector<Index>& localVertex, const std::vector<Index>& localCell);

/// The objective above, for the whole mesh (smaller is better).
class QualityObjective
{
public:
  /// With `share`, `mesh` is a rank's sub-mesh and only the share's blocks are summed there
  /// (Evaluate then needs `ranks`).
  QualityObjective(
    const QuadMesh& mesh, const std::vector<double>& size, const ObjectiveShare* share = nullptr);
  double operator()(const std::vector<Vector2>& positions) const;
  /// The objective, and whether some cell is inverted (a corner with area <= 0). The sums
  /// run over fixed blocks of vertices and quads, each block's partial sum in its own slot,
  /// then over the blocks in order: the value is the same bit for bit for any ParallelFor.
  /// With `ranks`, each rank sums its own blocks (reading the positions of their cells'
  /// corners and their vertices' neighbours only) and the slots are summed over the ranks:
  /// the same value on every rank, and the same bits as on one.
  double Evaluate(const std::vector<Vector2>& positions, bool& anyInverted,
    const ParallelFor& parallelFor = SerialFor, RankLink* ranks = nullptr) const;
  /// The same for a mesh on a surface, its points in space: lengths in space, each cell's
  /// distortion and inversion in its own plane (Quality/SurfaceCells.h).
  double Evaluate(const std::vector<Vector3>& points, bool& anyInverted,
    const ParallelFor& parallelFor = SerialFor, RankLink* ranks = nullptr) const;

private:
  template <typename Point>
  double EvaluateAt(const std::vector<Point>& positions, bool& anyInverted,
    const ParallelFor& parallelFor, RankLink* ranks) const;

  const QuadMesh& Mesh;
  const std::vector<double>& Size;
  const ObjectiveShare* Share;
  /// Per vertex, which of its four neighbours (1-3, in Neighbours order) is opposite the
  /// first one; 0 where the vertex is not a four-edge interior vertex. One byte instead of
  /// the two (before, center, after) triples it stands for: this lives all run.
  std::vector<std::uint8_t> OppositeOfFirst;
  std::size_t NumberOfGrowthPairs = 0;
};

/// The relative plateau test: the best objective fell by `windowFall` over the last window
/// and by `totalFall` since the first untangled best. True when the window's share is at most
/// `plateau` (so also when nothing has improved at all).
bool OnPlateau(double windowFall, double totalFall, double plateau);

/// Keeps the best iterate by QualityObjective and says when to stop: of a planar run
/// (BestIterateKeeper, positions in the plane) or of a surface run (SurfaceIterateKeeper,
/// points in space).
template <typename Point>
class BestIterateKeeperOf
{
public:
  /// `start` is the input (sweep 0); it is a candidate like any sweep. `window` >= 1 sweeps,
  /// `plateau` >= 0 (see OnPlateau). The objective is evaluated through `parallelFor`, and
  /// with `ranks` shared by the ranks of a distributed run (QualityObjective::Evaluate), on a
  /// rank's sub-mesh with its `share`.
  BestIterateKeeperOf(const QuadMesh& mesh, const std::vector<double>& size, int window,
    double plateau, const std::vector<Point>& start, ParallelFor parallelFor = SerialFor,
    RankLink* ranks = nullptr, const ObjectiveShare* share = nullptr);
  /// Records the positions after `sweep` (1, 2, ... in order); true when the best objective
  /// is on a plateau (OnPlateau over the last `window` sweeps). Never true while the best
  /// iterate has an inverted cell, nor within `window` sweeps of the first untangled best:
  /// untangling can take more sweeps than the window, a tangled mesh is no answer, and the
  /// fall of the tangled sweeps (an inverted cell scores ~700) says nothing about the rest.
  bool Record(int sweep, const std::vector<Point>& positions);
  int BestSweep() const { return this->Best; }
  double BestObjective() const { return this->BestValue; }
  const std::vector<Point>& BestPositions() const { return this->Positions; }
  /// How far the run has come towards the plateau, in [0, 1), never falling: 0 until a whole
  /// window has passed untangled, then the window's share of the fall on a log scale from
  /// 1 (all of the fall in the window) down to `plateau` (the stop). For a progress bar.
  double PlateauProgress() const { return this->Progress; }

private:
  QualityObjective Objective;
  int Window;
  double Plateau;
  ParallelFor For;
  RankLink* Ranks;
  int Best = 0;
  double BestValue = 0.0;
  bool BestInverted = false;
  /// The sweep whose best was the first untangled one (-1 while none), and that best.
  int UntangledSweep = -1;
  double UntangledValue = 0.0;
  /// The best objective after each sweep so far (index = sweep).
  std::vector<double> BestHistory;
  double Progress = 0.0;
  std::vector<Point> Positions;
};
extern template class BestIterateKeeperOf<Vector2>;
extern template class BestIterateKeeperOf<Vector3>;
using BestIterateKeeper = BestIterateKeeperOf<Vector2>;
using SurfaceIterateKeeper = BestIterateKeeperOf<Vector3>;
} // namespace ElasticQuad

#endif
