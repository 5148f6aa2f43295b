#include "Untangle/Untangling.h"

#include "Base/NewtonStep.h"
#include "Baselines/VertexStar.h"
#include "Mesh/VertexColoring.h"
#include "Quality/OddyDistortion.h"
#include "Untangle/RegularisedDistortion.h"

#include <algorithm>
#include <cmath>

namespace ElasticQuad
{
namespace
{
// Halvings of a step before the vertex gives up for this visit.
constexpr int MaximumStepHalvings = 30;
// No step is longer than this many star length scales.
constexpr double MaximumStepInScales = 0.5;
// Steepest-descent steps (indefinite Hessian) start this many star length scales long.
constexpr double DescentStepInScales = 0.1;
// Central-difference step of the Hessian, in star length scales.
constexpr double HessianStepInScales = 1e-5;
constexpr double SufficientDecrease = 1e-4;
// A visit ends when a step is below this many length scales, or the gradient times the
// length scale (eta is dimensionless) below the second.
constexpr double StepTolerance = 1e-8;
constexpr double GradientTolerance = 1e-10;

Matrix2 DifferencedHessian(const VertexSprings& star, const Vector2& p, double delta, double h, bool& finite)
{
  Matrix2 hessian;
  finite = true;
  for (int k = 0; k < 2; ++k)
  {
    const Vector2 e = Vector2::Unit(k) * h;
    const ObjectiveValue plus = RegularisedStarDistortion(star, p + e, delta);
    const ObjectiveValue minus = RegularisedStarDistortion(star, p - e, delta);
    finite = finite && std::isfinite(plus.Value) && std::isfinite(minus.Value);
    hessian.col(k) = (plus.Gradient - minus.Gradient) / (2.0 * h);
  }
  return 0.5 * (hessian + hessian.transpose());
}
} // namespace

// One colored Gauss-Seidel sweep of UntangleVertex over `classes`.
static void UntangleSweep(const QuadMesh& mesh, const std::vector<std::vector<Index>>& classes,
  const std::vector<double>& unitSize, const UntangleSettings& settings,
  const ParallelFor& parallelFor, std::vector<Vector2>& positions)
{
  for (const std::vector<Index>& members : classes)
  {
    // No two members share a quad: each reads only resting neighbours and writes only its
    // own position, so the result does not depend on how the range is split.
    parallelFor(static_cast<Index>(members.size()), [&](Index begin, Index end) {
      VertexSprings star;
      for (Index n = begin; n < end; ++n)
      {
        const Index v = members[n];
        GatherVertexStar(mesh, positions, unitSize, v, star);
        positions[v] += UntangleVertex(star, settings).Displacement;
      }
    });
  }
}

// The vertices of `mask` grouped by a colouring in which no two of one quad share a colour.
static std::vector<std::vector<Index>> ColorClasses(
  const QuadMesh& mesh, const std::vector<std::uint8_t>& mask)
{
  return GroupByColor(ColorMovableVertices(mesh, mask));
}

Index CountInvertedQuads(const QuadMesh& mesh, const std::vector<Vector2>& positions)
{
  Index count = 0;
  for (const Quad& quad : mesh.Quads)
  {
    count += IsInvertedQuad(QuadCorners(positions, quad)) ? 1 : 0;
  }
  return count;
}

int InvertedQuadsAround(const VertexSprings& star, const Vector2& p)
{
  int count = 0;
  for (const DiagonalSpringInput& q : star.Diagonals)
  {
    count += IsInvertedQuad({ p, q.J, q.Pi, q.K }) ? 1 : 0;
  }
  return count;
}

VertexSolution UntangleVertex(const VertexSprings& star, const UntangleSettings& settings)
{
  VertexSolution solution;
  const StarAreas areas = MovingCornerAreas(star, star.Position);
  const double scale = std::sqrt(areas.AreaScale);
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return solution;
  }
  const double delta = StarRegularisation(areas, settings.EpsilonFactor);
  Vector2 p = star.Position;
  ObjectiveValue current = RegularisedStarDistortion(star, p, delta);
  if (!std::isfinite(current.Value))
  {
    return solution;
  }
  int inverted = InvertedQuadsAround(star, p);
  const double maximumStep = MaximumStepInScales * scale;
  for (int iteration = 0; iteration < settings.MaximumIterations; ++iteration)
  {
    const Vector2 gradient = current.Gradient;
    if (!(gradient.norm() * scale > GradientTolerance))
    {
      break;
    }
    bool finite = false;
    const Matrix2 hessian = DifferencedHessian(star, p, delta, HessianStepInScales * scale, finite);
    const Vector2 step = SafeguardedNewtonStep(
      hessian, finite, gradient, DescentStepInScales * scale, maximumStep);
    bool accepted = false;
    double fraction = 1.0;
    for (int halving = 0; halving <= MaximumStepHalvings; ++halving, fraction *= 0.5)
    {
      const Vector2 trial = p + fraction * step;
      if (!trial.allFinite())
      {
        continue; // overflow on coordinates near the largest double
      }
      const int invertedAtTrial = InvertedQuadsAround(star, trial);
      if (settings.KeepCountAround && invertedAtTrial > inverted)
      {
        continue;
      }
      const ObjectiveValue next = RegularisedStarDistortion(star, trial, delta);
      if (next.Value <= current.Value + SufficientDecrease * fraction * gradient.dot(step))
      {
        p = trial;
        current = next;
        inverted = invertedAtTrial;
        accepted = true;
        break;
      }
    }
    ++solution.Iterations;
    if (!accepted || fraction * step.norm() <= StepTolerance * scale)
    {
      break;
    }
  }
  solution.Displacement = p - star.Position;
  solution.Residual = current.Gradient.norm() * scale;
  return solution;
}

UntangleResult UntangleMesh(const QuadMesh& mesh, const std::vector<std::uint8_t>& movable,
  const UntangleSettings& settings, const ParallelFor& parallelFor,
  std::vector<Vector2>& positions, const StageProgress& progress)
{
  UntangleResult result;
  result.InvertedBefore = CountInvertedQuads(mesh, positions);
  result.InvertedAfter = result.InvertedBefore;
  if (result.InvertedBefore == 0)
  {
    return result;
  }
  // The star gathers sizes too; the stage reads none of them (eta is scale-free).
  const std::vector<double> unitSize(mesh.NumberOfPoints, 1.0);
  // After each sweep of any phase: false once the caller asked to stop.
  const double plannedSweeps = std::max(1,
    settings.MaximumSweeps + settings.EscapeSweeps + settings.ShapeSweeps);
  bool stopped = false;
  auto goOn = [&]() {
    const int done = result.Sweeps + result.EscapeSweeps + result.ShapeSweeps;
    stopped = stopped ||
      (progress && !progress(RunStage::Untangling, std::min(1.0, done / plannedSweeps)));
    return !stopped;
  };
  Index lowest = result.InvertedBefore;
  int sweepsWithoutProgress = 0;
  std::vector<std::uint8_t> active(mesh.NumberOfPoints, 0);
  std::vector<std::uint8_t> visited(mesh.NumberOfPoints, 0);
  // Marks the movable vertices of the quads that touch an inverted quad's vertices; false
  // when there are none (every inverted quad is made of fixed vertices only).
  auto markActive = [&]() {
    std::fill(active.begin(), active.end(), 0);
    bool anyActive = false;
    for (const Quad& quad : mesh.Quads)
    {
      if (!IsInvertedQuad(QuadCorners(positions, quad)))
      {
        continue;
      }
      for (const Index u : quad)
      {
        for (Index n = mesh.VertexQuadOffsets[u]; n < mesh.VertexQuadOffsets[u + 1]; ++n)
        {
          for (const Index w : mesh.Quads[mesh.VertexQuads[n]])
          {
            if (movable[w])
            {
              active[w] = 1;
              visited[w] = 1;
              anyActive = true;
            }
          }
        }
      }
    }
    return anyActive;
  };
  for (int sweep = 1; sweep <= settings.MaximumSweeps && result.InvertedAfter > 0; ++sweep)
  {
    if (!markActive())
    {
      break;
    }
    UntangleSweep(mesh, ColorClasses(mesh, active), unitSize, settings, parallelFor, positions);
    result.Sweeps = sweep;
    result.InvertedAfter = CountInvertedQuads(mesh, positions);
    if (result.InvertedAfter < lowest)
    {
      lowest = result.InvertedAfter;
      sweepsWithoutProgress = 0;
    }
    else if (++sweepsWithoutProgress >= settings.Patience)
    {
      break;
    }
    if (!goOn())
    {
      return result;
    }
  }
  if (result.InvertedAfter > 0 && settings.EscapeSweeps > 0)
  {
    // The lowest count seen is kept (the positions the phase starts from if none is lower),
    // so the mesh's count never rises.
    UntangleSettings escape = settings;
    escape.KeepCountAround = false;
    std::vector<Vector2> best = positions;
    for (int sweep = 1; sweep <= settings.EscapeSweeps && result.InvertedAfter > 0; ++sweep)
    {
      if (!markActive())
      {
        break;
      }
      UntangleSweep(mesh, ColorClasses(mesh, active), unitSize, escape, parallelFor, positions);
      result.EscapeSweeps = sweep;
      const Index count = CountInvertedQuads(mesh, positions);
      if (count < result.InvertedAfter)
      {
        result.InvertedAfter = count;
        best = positions;
      }
      if (!goOn())
      {
        break;
      }
    }
    positions = std::move(best);
    if (stopped)
    {
      return result;
    }
  }
  if (result.Sweeps > 0 && settings.ShapeSweeps > 0)
  {
    const std::vector<std::vector<Index>> classes = ColorClasses(mesh, visited);
    for (int sweep = 1; sweep <= settings.ShapeSweeps; ++sweep)
    {
      UntangleSweep(mesh, classes, unitSize, settings, parallelFor, positions);
      result.ShapeSweeps = sweep;
      if (!goOn())
      {
        break;
      }
    }
    result.InvertedAfter = CountInvertedQuads(mesh, positions);
  }
  return result;
}
} // namespace ElasticQuad
