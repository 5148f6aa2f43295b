// The untangling stage (not in Blecua & Falco's paper): run before the smoothing sweeps when
// the input has inverted cells, it moves the vertices around them to lower the regularised
// distortion of RegularisedDistortion.h until no inverted cell is left that a move can fix.
//
// Why a stage of its own: the elastic step is made for valid meshes; at an inverted corner
// it sees only the large finite distortion InvertedCornerDistortion, which says nothing
// about which way the fold opens, and it leaves about half of the property test's tangles in
// place (ROBUSTNESS.md, section 2). The regularised distortion is finite and smooth through
// the fold and falls as it opens.
//
// The sweep driver is colored Gauss-Seidel over the movable vertices of the inverted cells
// and of the quads around those cells' vertices, the set taken afresh every sweep: vertices
// of one colour share no quad, so each reads only resting neighbours and writes only its own
// position, and the result is the same for any thread count. A move is accepted only if it
// leaves no more inverted quads around the vertex than before it (the quads around a vertex
// are the only ones its move changes), so the mesh's count of inverted cells never rises. On
// a mesh without inverted cells the stage does nothing at all.
#ifndef ElasticQuad_Untangling_h
#define ElasticQuad_Untangling_h

#include "Base/ParallelFor.h"
#include "Base/Progress.h"
#include "Elastic/VertexSolver.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
struct UntangleSettings
{
  /// Sweeps at most.
  int MaximumSweeps = 200;
  /// Stop once this many sweeps in a row have not lowered the count of inverted cells below
  /// the lowest seen (what is left is then out of the stage's reach).
  int Patience = 20;
  /// eps of StarRegularisation, relative to the star's area scale.
  double EpsilonFactor = 1e-3;
  /// Per-vertex Newton iterations at most, per visit.
  int MaximumIterations = 10;
  /// Sweeps over every vertex the stage has visited, once the tangle is undone (or out of
  /// reach), in which the same visits go on lowering the distortion, now in its barrier form
  /// (delta = 0 where the star is valid): the thrown points get a good shape before the
  /// smoothing starts from them ("simultaneous untangling and smoothing").
  int ShapeSweeps = 10;
  /// Sweeps of the escape phase, run only when inverted cells are left after the sweeps
  /// above: the same visits without the rule that the count of inverted quads around the
  /// vertex may not rise, so a fold that no single count-keeping move can open (two
  /// neighbours that must pass each other) can still open; the positions with the lowest
  /// count seen are kept, so the mesh's count still never rises.
  int EscapeSweeps = 50;
  /// Whether a visit refuses a step that raises the count of inverted quads around the
  /// vertex (off only inside the escape phase).
  bool KeepCountAround = true;
};

struct UntangleResult
{
  int Sweeps = 0; ///< untangling sweeps, without the ShapeSweeps
  int ShapeSweeps = 0;
  int EscapeSweeps = 0;
  Index InvertedBefore = 0;
  Index InvertedAfter = 0;
};

/// The number of quads with a corner of zero or negative area (QualitySummary's
/// InvertedCells).
Index CountInvertedQuads(const QuadMesh& mesh, const std::vector<Vector2>& positions);

/// How many quads around the vertex (the star's quads {p, J, Pi, K}) are inverted with the
/// vertex at p.
int InvertedQuadsAround(const VertexSprings& star, const Vector2& p);

/// One visit of one vertex: Newton steps on the star's regularised distortion (Hessian
/// differenced from the analytic gradient, steepest descent where it is not positive
/// definite), each at most half the star's length scale, backtracked until the distortion
/// falls enough (Armijo) and InvertedQuadsAround does not rise. delta is fixed for the visit,
/// from the star at the vertex's position. Displacement is the total move.
VertexSolution UntangleVertex(const VertexSprings& star, const UntangleSettings& settings);

/// The stage: sweeps until no inverted cell is left, MaximumSweeps, or Patience sweeps
/// without progress, then (only if inverted cells are left) EscapeSweeps, then ShapeSweeps
/// over every vertex visited. Only `movable` vertices move. Returns at once, without touching
/// `positions`, when no cell is inverted. `progress` hears of RunStage::Untangling after every
/// sweep; when it returns false the stage ends there, with the lowest count of inverted cells
/// seen (the count never rises).
UntangleResult UntangleMesh(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable,
  const UntangleSettings& settings, const ParallelFor& parallelFor,
  std::vector<Vector2>& positions, const StageProgress& progress = {});
} // namespace ElasticQuad

#endif
