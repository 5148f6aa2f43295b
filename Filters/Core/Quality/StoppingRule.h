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
// The objective adds three relative errors of the same kind, so no weight is needed:
//   mean over edges of |l - L| / L                      (side size error, Table 1)
// + mean over opposite-edge pairs of |growth error|     (in radians: the error in the relative
//                                                         size change from one edge to the next)
// + mean over cells of sqrt(D_Oddy / 2)                  (shape error: a rectangle of aspect
//                                                         1 + e and a rhombus of angle 90 deg - e
//                                                         both score about e)
// The shape term keeps the rule from stopping on a mesh whose sizes are right but whose shapes
// still need the smoother (an inverted cell scores sqrt(10^6 / 2)).
#ifndef ElasticQuad_StoppingRule_h
#define ElasticQuad_StoppingRule_h

#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The objective above, for the whole mesh (smaller is better).
class QualityObjective
{
public:
  QualityObjective(const QuadMesh& mesh, const std::vector<double>& size);
  double operator()(const std::vector<Vector2>& positions) const;
  /// The objective, and whether some cell is inverted (a corner with area <= 0).
  double Evaluate(const std::vector<Vector2>& positions, bool& anyInverted) const;

private:
  const QuadMesh& Mesh;
  const std::vector<double>& Size;
  /// Per vertex, which of its four neighbours (1-3, in Neighbours order) is opposite the
  /// first one; 0 where the vertex is not a four-edge interior vertex. One byte instead of
  /// the two (before, center, after) triples it stands for: this lives all run.
  std::vector<std::uint8_t> OppositeOfFirst;
  std::size_t NumberOfGrowthPairs = 0;
};

/// Keeps the best iterate by QualityObjective and says when to stop.
class BestIterateKeeper
{
public:
  /// `start` is the input (sweep 0); it is a candidate like any sweep.
  BestIterateKeeper(const QuadMesh& mesh, const std::vector<double>& size, int patience,
    const std::vector<Vector2>& start);
  /// Records the positions after `sweep`; true when `patience` sweeps have passed without an
  /// improvement of the objective (a fall of more than 0.01 %, so that an iterate is kept
  /// only when it is better by more than the rounding-sized gains of a settled run). Never
  /// true while the best iterate has an inverted cell: untangling can take more sweeps than
  /// the patience, and a tangled mesh is no answer.
  bool Record(int sweep, const std::vector<Vector2>& positions);
  int BestSweep() const { return this->Best; }
  double BestObjective() const { return this->BestValue; }
  const std::vector<Vector2>& BestPositions() const { return this->Positions; }

private:
  QualityObjective Objective;
  int Patience;
  int Best = 0;
  double BestValue = 0.0;
  bool BestInverted = false;
  std::vector<Vector2> Positions;
};
} // namespace ElasticQuad

#endif
