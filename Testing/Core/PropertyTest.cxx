// Property-based search for counter-examples to the smoother's promises, on random meshes
// (RandomMeshes.h) and every configuration of SmoothingConfigurations():
//
//   - a valid input (every quad strictly convex) gives a valid output;
//   - a tangled input never gets more inverted cells (and QualitySummary counts them right);
//   - boundary, pinned and unused vertices are unchanged bit for bit (in the boundary-sliding
//     lines: boundary vertices stay on the input's boundary, and corners sharper than the
//     feature angle are unchanged bit for bit);
//   - every coordinate stays finite;
//   - one and two threads give the same result bit for bit;
//   - the same for quad-dominant meshes (some quads of a valid mesh split into triangles):
//     no quad or triangle inverted, and the baselines leave the triangles' vertices put.
//
// ctest runs a fast subset. The long run and a replay:
//   ELASTICQUAD_PROPERTY_MESHES=10000 ElasticQuadCoreTests --gtest_filter='Property.*'
//   ELASTICQUAD_PROPERTY_SEED=1234    ElasticQuadCoreTests --gtest_filter='Property.*'
//   ELASTICQUAD_PROPERTY_ONLY=slide   (only the lines whose name contains "slide")
// (scripts/checks/property-test.sh N does the first, split over the cores). Every failure prints
// its seed, the mesh family and the configuration.
#include "RandomMeshes.h"

#include "Quality/QualityMeasures.h"
#include "Quality/StoppingRule.h"
#include "Solve/BoundarySliding.h"
#include "Solve/ShapeEmphasis.h"
#include "Solve/Sweeps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
// Every smoothing method and sweep mode the project offers: ONE line each. A new method or
// sweep mode is covered by every property below by adding its line here.
struct SmoothingConfiguration
{
  const char* Name;
  std::function<void(SmoothingSettings&)> Apply;
  /// >= 0: boundary vertices slide (MarkSlidingVertices with this feature angle).
  double SlideFeatureAngle = -1.0;
};

void ApplyShapeEmphasis(double emphasis, SmoothingSettings& settings)
{
  const ShapeEmphasisKnobs knobs = ShapeEmphasisSettings(emphasis);
  settings.Springs.ShapeWeight = knobs.ShapeWeight;
  settings.Springs.ShapeExponent = knobs.ShapeExponent;
  settings.ShapePhase = knobs.Phase;
}

const std::vector<SmoothingConfiguration>& SmoothingConfigurations()
{
  static const std::vector<SmoothingConfiguration> configurations = {
    { "jacobi", [](SmoothingSettings& s) { s.Mode = SweepMode::Jacobi; } },
    { "jacobi-full-step", [](SmoothingSettings& s) { s.Mode = SweepMode::Jacobi; s.RelaxationFactor = 1.0; } },
    { "gauss-seidel", [](SmoothingSettings& s) { s.Mode = SweepMode::GaussSeidel; } },
    { "colored-gauss-seidel", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; } },
    { "colored-gauss-seidel/paper-secant", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; s.Springs.Jacobian = DiagonalJacobian::PaperSecant; } },
    { "colored-gauss-seidel/no-guard", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; s.Newton.DistortionBound = std::numeric_limits<double>::infinity(); } },
    { "colored-gauss-seidel/quality-stop", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; s.QualityPatience = 20; } },
    { "laplacian/jacobi", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Laplacian; s.Mode = SweepMode::Jacobi; } },
    { "laplacian/gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Laplacian; s.Mode = SweepMode::GaussSeidel; } },
    { "laplacian/colored-gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Laplacian; s.Mode = SweepMode::ColoredGaussSeidel; } },
    { "giuliani/jacobi", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Giuliani; s.Mode = SweepMode::Jacobi; } },
    { "giuliani/colored-gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Giuliani; s.Mode = SweepMode::ColoredGaussSeidel; } },
    { "giuliani-sarrate-huerta/gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::GiulianiSarrateHuerta; s.Mode = SweepMode::GaussSeidel; } },
    { "giuliani-sarrate-huerta/colored-gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::GiulianiSarrateHuerta; s.Mode = SweepMode::ColoredGaussSeidel; } },
    { "product/jacobi", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Product; s.Mode = SweepMode::Jacobi; } },
    { "product/colored-gauss-seidel", [](SmoothingSettings& s) { s.Method = SmoothingMethod::Product; s.Mode = SweepMode::ColoredGaussSeidel; } },
    { "colored-gauss-seidel/no-untangling", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; s.Untangle = false; } },
    { "colored-gauss-seidel/slide-boundary",
      [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; }, 30.0 },
    { "jacobi/slide-boundary", [](SmoothingSettings& s) { s.Mode = SweepMode::Jacobi; }, 30.0 },
    // Shape Emphasis (issue 26) at its two ends and at its default, the filter's default
    // (p 2 and the shape phase; issue 18's best shape setting): the knobs it sets.
    { "colored-gauss-seidel/shape-emphasis-0", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; ApplyShapeEmphasis(0.0, s); } },
    { "colored-gauss-seidel/shape-emphasis-0.5-default", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; ApplyShapeEmphasis(0.5, s); } },
    { "colored-gauss-seidel/shape-emphasis-1", [](SmoothingSettings& s) { s.Mode = SweepMode::ColoredGaussSeidel; ApplyShapeEmphasis(1.0, s); } },
  };
  return configurations;
}

long EnvironmentNumber(const char* name, long fallback)
{
  const char* text = std::getenv(name);
  return (text != nullptr && *text != '\0') ? std::strtol(text, nullptr, 10) : fallback;
}

// ELASTICQUAD_PROPERTY_ONLY=TEXT runs only the configuration named TEXT if there is one,
// else those whose name contains TEXT (a new line alone, say); unset: all.
bool Selected(std::size_t c)
{
  const char* only = std::getenv("ELASTICQUAD_PROPERTY_ONLY");
  if (only == nullptr)
  {
    return true;
  }
  const std::vector<SmoothingConfiguration>& all = SmoothingConfigurations();
  const bool exact = std::any_of(all.begin(), all.end(),
    [&](const SmoothingConfiguration& configuration) { return configuration.Name == std::string(only); });
  const std::string name = all[c].Name;
  return exact ? name == only : name.find(only) != std::string::npos;
}

// The seeds to run: ELASTICQUAD_PROPERTY_SEED alone (replay), else `count` seeds from
// ELASTICQUAD_PROPERTY_FIRST_SEED (default 1).
std::vector<std::uint64_t> Seeds(long defaultCount)
{
  const long replay = EnvironmentNumber("ELASTICQUAD_PROPERTY_SEED", -1);
  if (replay >= 0)
  {
    return { static_cast<std::uint64_t>(replay) };
  }
  const long first = EnvironmentNumber("ELASTICQUAD_PROPERTY_FIRST_SEED", 1);
  const long count = EnvironmentNumber("ELASTICQUAD_PROPERTY_MESHES", defaultCount);
  std::vector<std::uint64_t> seeds;
  for (long s = 0; s < count; ++s)
  {
    seeds.push_back(static_cast<std::uint64_t>(first + s));
  }
  return seeds;
}

// A sweep cap between 1 and 20 that varies with the seed: early sweeps move the most,
// late ones are where slow drift would show.
int SweepCap(std::uint64_t seed)
{
  return 1 + static_cast<int>((seed * 2654435761ull) % 20);
}

// The vertices no smoother may write, from the quad list alone: on an edge of one quad,
// pinned, or used by no quad.
std::vector<std::uint8_t> FixedVertices(const RandomMesh& random)
{
  const PlanarMesh& mesh = random.Mesh;
  std::map<std::pair<Index, Index>, int> uses;
  std::vector<std::uint8_t> fixed(mesh.Positions.size(), 1);
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      fixed[quad[i]] = 0;
      ++uses[{ std::min(quad[i], quad[(i + 1) % 4]), std::max(quad[i], quad[(i + 1) % 4]) }];
    }
  }
  for (const auto& [edge, count] : uses)
  {
    if (count == 1)
    {
      fixed[edge.first] = fixed[edge.second] = 1;
    }
  }
  for (std::size_t v = 0; v < fixed.size(); ++v)
  {
    fixed[v] = fixed[v] || random.Pinned[v];
  }
  return fixed;
}

struct RunOutcome
{
  std::vector<Vector2> Positions;
  SmoothingResult Result;
};

RunOutcome Run(const QuadMesh& mesh, const RandomMesh& random, const SmoothingSettings& settings,
  double slideFeatureAngle, int threads)
{
  RunOutcome outcome{ random.Mesh.Positions, {} };
  std::vector<std::uint8_t> movable = MovableVertices(mesh, random.Pinned);
  if (slideFeatureAngle >= 0.0)
  {
    MarkSlidingVertices(mesh, random.Mesh.Positions, random.Pinned, slideFeatureAngle, movable);
  }
  outcome.Result = SmoothMesh(
    mesh, random.Mesh.Size, movable, settings, ThreadedFor(threads), nullptr, outcome.Positions);
  return outcome;
}

// For the boundary-sliding lines, from the quad list alone: the input's boundary sides, and
// for each vertex whether it may slide at all (unpinned, on exactly two boundary sides, where
// the boundary turns by at most `featureAngle` degrees, with a small margin for rounding).
struct BoundaryReference
{
  std::vector<std::pair<Index, Index>> Sides;
  std::vector<std::uint8_t> MaySlide;
};
BoundaryReference ReferenceBoundary(const RandomMesh& random, double featureAngle)
{
  const PlanarMesh& mesh = random.Mesh;
  std::map<std::pair<Index, Index>, int> uses;
  for (const Quad& quad : mesh.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      ++uses[{ std::min(quad[i], quad[(i + 1) % 4]), std::max(quad[i], quad[(i + 1) % 4]) }];
    }
  }
  BoundaryReference reference;
  std::vector<std::vector<Index>> ends(mesh.Positions.size());
  for (const auto& [side, count] : uses)
  {
    if (count == 1)
    {
      reference.Sides.push_back(side);
      ends[side.first].push_back(side.second);
      ends[side.second].push_back(side.first);
    }
  }
  reference.MaySlide.assign(mesh.Positions.size(), 0);
  for (std::size_t v = 0; v < ends.size(); ++v)
  {
    if (ends[v].size() == 2 && !random.Pinned[v])
    {
      const Vector2 in = mesh.Positions[v] - mesh.Positions[ends[v][0]];
      const Vector2 out = mesh.Positions[ends[v][1]] - mesh.Positions[v];
      const double turn =
        std::acos(std::clamp(in.dot(out) / (in.norm() * out.norm()), -1.0, 1.0)) * 180.0 / M_PI;
      reference.MaySlide[v] = turn <= featureAngle + 1e-6 ? 1 : 0;
    }
  }
  return reference;
}

// Distance from p to the nearest input boundary side, written out.
double DistanceToBoundary(
  const Vector2& p, const PlanarMesh& mesh, const BoundaryReference& reference)
{
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : reference.Sides)
  {
    const Vector2 ab = mesh.Positions[b] - mesh.Positions[a];
    const double t = std::clamp((p - mesh.Positions[a]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    nearest = std::min(nearest, (mesh.Positions[a] + t * ab - p).norm());
  }
  return nearest;
}

// What a run did to the mesh, beside the promises it kept: a smoother that returns its
// input keeps every promise, so the valid-mesh property also asks for these.
struct RunEffect
{
  /// Some vertex may move (not fixed, and with boundary sliding not a corner).
  bool AnyMovable = false;
  /// The largest move of a vertex, relative to its size.
  double LargestMove = 0.0;
  /// The quality objective of the stopping rule (StoppingRule.h), before and after.
  double ObjectiveBefore = 0.0;
  double ObjectiveAfter = 0.0;
  /// The line keeps the best iterate by that objective (QualityPatience > 0), the input
  /// included: it may hand the input back, but never a mesh the objective finds worse.
  bool KeepsBestIterate = false;
};

// What a run that keeps every promise must still have done. Every run with a movable vertex
// moves one, except that a line keeping the best iterate may find the input best (on 7 of
// the first 100 valid seeds it does) and must then not be worse by its objective. Not asked:
// that each run lowers the objective, which the elastic method does not minimise (on some
// graded meshes every line raises it: the springs trade it for their own equilibrium); the
// tests ask that of most runs of each line (ObjectiveFellInMostRuns).
std::string EffectProblems(const RunEffect& effect, bool inputValid)
{
  std::ostringstream problems;
  if (effect.AnyMovable && !(effect.LargestMove > 0.0) && !(inputValid && effect.KeepsBestIterate))
  {
    problems << "no vertex moved (the smoother returned its input); ";
  }
  if (effect.KeepsBestIterate && inputValid && effect.ObjectiveAfter > effect.ObjectiveBefore)
  {
    problems << "the kept best iterate is worse than the input by its own objective ("
             << effect.ObjectiveBefore << " -> " << effect.ObjectiveAfter << "); ";
  }
  return problems.str();
}

// Every property of one run; returns what broke ("" when nothing did).
std::string CheckRun(const QuadMesh& mesh, const RandomMesh& random,
  const SmoothingConfiguration& configuration, int sweepCap, Index& invertedBefore,
  Index& invertedAfter, Index& reachableAfter, RunEffect& effect)
{
  SmoothingSettings settings;
  configuration.Apply(settings);
  // ELASTICQUAD_PROPERTY_NO_UNTANGLING=1 measures every line without the untangling stage.
  if (EnvironmentNumber("ELASTICQUAD_PROPERTY_NO_UNTANGLING", 0) != 0)
  {
    settings.Untangle = false;
  }
  settings.MaximumSweeps = sweepCap;
  std::ostringstream problems;
  const double slide = configuration.SlideFeatureAngle;
  const RunOutcome one = Run(mesh, random, settings, slide, 1);
  const RunOutcome two = Run(mesh, random, settings, slide, 2);
  const std::vector<Vector2>& input = random.Mesh.Positions;
  std::vector<std::uint8_t> fixed = FixedVertices(random);
  BoundaryReference boundary;
  if (slide >= 0.0)
  {
    boundary = ReferenceBoundary(random, slide);
    for (std::size_t v = 0; v < input.size(); ++v)
    {
      fixed[v] = fixed[v] && !boundary.MaySlide[v];
      // Rounding in a + t (b - a): a few ulps of the coordinates' magnitude.
      const double tolerance = 1e-12 * (input[v].norm() + random.Mesh.Size[v]);
      if (boundary.MaySlide[v] &&
        DistanceToBoundary(one.Positions[v], random.Mesh, boundary) > tolerance)
      {
        problems << "sliding vertex " << v << " left the boundary; ";
      }
    }
  }
  effect = RunEffect();
  effect.KeepsBestIterate = settings.QualityPatience > 0;
  for (std::size_t v = 0; v < input.size(); ++v)
  {
    const Vector2& p = one.Positions[v];
    effect.AnyMovable = effect.AnyMovable || !fixed[v];
    if (p.allFinite())
    {
      effect.LargestMove =
        std::max(effect.LargestMove, (p - input[v]).norm() / random.Mesh.Size[v]);
    }
    if (!p.allFinite())
    {
      problems << "vertex " << v << " is not finite: " << p.transpose() << "; ";
    }
    if (fixed[v] && !(p.x() == input[v].x() && p.y() == input[v].y()))
    {
      problems << "fixed vertex " << v << " moved; ";
    }
    if (!(p.x() == two.Positions[v].x() && p.y() == two.Positions[v].y()))
    {
      problems << "vertex " << v << " differs between 1 and 2 threads; ";
    }
  }
  if (one.Result.Sweeps != two.Result.Sweeps)
  {
    problems << "sweeps differ between 1 and 2 threads; ";
  }
  invertedBefore = CountInvertedCells(input, random.Mesh.Quads);
  invertedAfter = CountInvertedCells(one.Positions, random.Mesh.Quads);
  // The inverted cells left that have a vertex some move could still fix.
  reachableAfter = 0;
  for (const Quad& quad : random.Mesh.Quads)
  {
    const bool allFixed = fixed[quad[0]] && fixed[quad[1]] && fixed[quad[2]] && fixed[quad[3]];
    reachableAfter += !allFixed && InvalidCornerCount(CornersOf(one.Positions, quad)) > 0 ? 1 : 0;
  }
  if (invertedAfter > invertedBefore)
  {
    problems << "inverted cells rose from " << invertedBefore << " to " << invertedAfter << "; ";
  }
  const QualityObjective objective(mesh, random.Mesh.Size);
  effect.ObjectiveBefore = objective(input);
  effect.ObjectiveAfter = objective(one.Positions);
  const Index summarized = SummarizeQuality(mesh, one.Positions, random.Mesh.Size).InvertedCells;
  if (summarized != invertedAfter)
  {
    problems << "QualitySummary counts " << summarized << " inverted cells, the reference "
             << invertedAfter << "; ";
  }
  return problems.str();
}

void ReportFailure(std::uint64_t seed, const RandomMesh& random, const char* configuration,
  const std::string& problems)
{
  ADD_FAILURE() << "seed " << seed << " [" << random.Description << "] " << configuration
                << ": " << problems << "\n  replay: ELASTICQUAD_PROPERTY_SEED=" << seed
                << " ElasticQuadCoreTests --gtest_filter='Property.*'";
}

struct Totals
{
  long Meshes = 0;
  long Runs = 0;
  long Failures = 0;
  std::vector<Index> InvertedBefore = std::vector<Index>(SmoothingConfigurations().size(), 0);
  std::vector<Index> InvertedAfter = std::vector<Index>(SmoothingConfigurations().size(), 0);
  /// The inverted cells left with a vertex that is not fixed.
  std::vector<Index> ReachableAfter = std::vector<Index>(SmoothingConfigurations().size(), 0);
  /// The same over the fixable tangles only: meshes whose thrown vertices are all movable,
  /// so that the valid original is a solution with the same fixed vertices.
  long FixableMeshes = 0;
  std::vector<Index> FixableBefore = std::vector<Index>(SmoothingConfigurations().size(), 0);
  std::vector<Index> FixableAfter = std::vector<Index>(SmoothingConfigurations().size(), 0);
  std::vector<long> FixableLeftTangled = std::vector<long>(SmoothingConfigurations().size(), 0);
  /// Per line: its runs, and those whose quality objective fell.
  std::vector<long> LineRuns = std::vector<long>(SmoothingConfigurations().size(), 0);
  std::vector<long> ObjectiveFell = std::vector<long>(SmoothingConfigurations().size(), 0);
};

// Every selected line lowered the stopping rule's objective in at least half of its runs (a
// pass-through lowers it in none; on valid seeds 1-100 the worst line, paper-secant, did in
// 79). Not judged on fewer than 20 runs (a replay of one seed).
void ExpectObjectiveFellInMostRuns(const Totals& totals)
{
  for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
  {
    if (Selected(c) && totals.LineRuns[c] >= 20)
    {
      EXPECT_GE(2 * totals.ObjectiveFell[c], totals.LineRuns[c])
        << SmoothingConfigurations()[c].Name << ": the quality objective fell in only "
        << totals.ObjectiveFell[c] << " of " << totals.LineRuns[c] << " runs";
    }
  }
}

// True when every vertex the tangling moved (those where `tangled` and `original` differ) is
// free to move back: then the original is a valid mesh with the same fixed vertices.
bool TangleIsFixable(const RandomMesh& tangled, const RandomMesh& original)
{
  const std::vector<std::uint8_t> fixed = FixedVertices(tangled);
  for (std::size_t v = 0; v < tangled.Mesh.Positions.size(); ++v)
  {
    if (fixed[v] && tangled.Mesh.Positions[v] != original.Mesh.Positions[v])
    {
      return false;
    }
  }
  return true;
}

// Runs every configuration on the mesh of every seed; stops after 20 failures.
// `original`, for a tangled generator, makes the mesh before the tangling.
Totals Search(const std::function<RandomMesh(std::uint64_t)>& generate, long defaultCount,
  bool wantInverted, const std::function<RandomMesh(std::uint64_t)>& original = nullptr)
{
  Totals totals;
  for (const std::uint64_t seed : Seeds(defaultCount))
  {
    const RandomMesh random = generate(seed);
    const Index inverted = CountInvertedCells(random.Mesh.Positions, random.Mesh.Quads);
    if (wantInverted ? inverted == 0 : inverted != 0)
    {
      if (!wantInverted)
      {
        ADD_FAILURE() << "seed " << seed << ": the generator made " << inverted
                      << " inverted cells [" << random.Description << "]";
      }
      continue; // a tangled mesh whose moves happened to invert nothing
    }
    ElasticQuad::QuadMeshOrError built = BuildQuadMesh(
      static_cast<Index>(random.Mesh.Positions.size()), random.Mesh.Quads);
    if (!built.Error.empty())
    {
      ADD_FAILURE() << "seed " << seed << ": " << built.Error;
      continue;
    }
    ++totals.Meshes;
    const bool fixable = original && TangleIsFixable(random, original(seed));
    totals.FixableMeshes += fixable ? 1 : 0;
    for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
    {
      if (!Selected(c))
      {
        continue;
      }
      Index before = 0;
      Index after = 0;
      Index reachable = 0;
      RunEffect effect;
      std::string problems = CheckRun(built.Mesh, random, SmoothingConfigurations()[c],
        SweepCap(seed), before, after, reachable, effect);
      problems += EffectProblems(effect, !wantInverted);
      totals.ObjectiveFell[c] += effect.ObjectiveAfter < effect.ObjectiveBefore ? 1 : 0;
      ++totals.LineRuns[c];
      totals.ReachableAfter[c] += reachable;
      ++totals.Runs;
      totals.InvertedBefore[c] += before;
      totals.InvertedAfter[c] += after;
      if (fixable)
      {
        totals.FixableBefore[c] += before;
        totals.FixableAfter[c] += after;
        totals.FixableLeftTangled[c] += after > 0 ? 1 : 0;
        // Named where the stage should have untangled it (the no-untangling line leaves
        // thousands).
        if (after > 0 && std::string(SmoothingConfigurations()[c].Name).find("no-untangling") ==
            std::string::npos)
        {
          std::cout << "property: seed " << seed << " [" << random.Description << "] "
                    << SmoothingConfigurations()[c].Name << ": a fixable tangle left with "
                    << after << " inverted cells\n";
        }
      }
      if (!problems.empty())
      {
        ReportFailure(seed, random, SmoothingConfigurations()[c].Name, problems);
        if (++totals.Failures >= 20)
        {
          return totals;
        }
      }
    }
  }
  return totals;
}

void PrintTotals(const char* what, const Totals& totals, double seconds)
{
  std::size_t selected = 0;
  for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
  {
    selected += Selected(c) ? 1 : 0;
  }
  std::cout << "property: " << what << ": " << totals.Meshes << " meshes x " << selected
            << " configurations = " << totals.Runs
            << " runs, " << totals.Failures << " failures, " << seconds << " s\n";
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

TEST(Property, ValidMeshesStayValidAndFixedVerticesStayPut)
{
  const auto start = std::chrono::steady_clock::now();
  const Totals totals = Search(RandomValidMesh, 100, false);
  PrintTotals("valid meshes", totals, SecondsSince(start));
  EXPECT_GT(totals.Meshes, 0);
  ExpectObjectiveFellInMostRuns(totals);
}

TEST(Property, TangledMeshesNeverGetMoreInvertedCells)
{
  const auto start = std::chrono::steady_clock::now();
  const Totals totals = Search(RandomTangledMesh, 50, true, RandomValidMesh);
  PrintTotals("tangled meshes", totals, SecondsSince(start));
  std::cout << "property: " << totals.FixableMeshes << " of the " << totals.Meshes
            << " tangled meshes are fixable (every thrown vertex movable)\n";
  for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
  {
    if (!Selected(c))
    {
      continue;
    }
    std::cout << "property: " << SmoothingConfigurations()[c].Name << ": inverted cells "
              << totals.InvertedBefore[c] << " -> " << totals.InvertedAfter[c] << " ("
              << totals.InvertedAfter[c] - totals.ReachableAfter[c]
              << " of them with every vertex fixed); fixable meshes " << totals.FixableBefore[c] << " -> "
              << totals.FixableAfter[c] << " (" << totals.FixableLeftTangled[c]
              << " meshes left tangled)\n";
  }
  EXPECT_GT(totals.Meshes, 0);
  // Every line untangles some (seeds 1-50: all of the 177 inverted cells but the
  // no-untangling line, which leaves 93), not only "does not tangle more".
  for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
  {
    if (Selected(c) && totals.InvertedBefore[c] > 0)
    {
      EXPECT_LT(totals.InvertedAfter[c], totals.InvertedBefore[c])
        << SmoothingConfigurations()[c].Name;
    }
  }
  // Item 2 of the robustness promise: the default smoother untangles, not only "does not
  // tangle more". Index 3 is the default, colored Gauss-Seidel.
  ASSERT_STREQ(SmoothingConfigurations()[3].Name, "colored-gauss-seidel");
  if (!Selected(3))
  {
    return;
  }
  EXPECT_LT(totals.InvertedAfter[3], totals.InvertedBefore[3]);
  // With the untangling stage (on by default) every fixable tangle comes out untangled.
  if (EnvironmentNumber("ELASTICQUAD_PROPERTY_NO_UNTANGLING", 0) == 0)
  {
    EXPECT_EQ(totals.FixableAfter[3], 0) << "of " << totals.FixableBefore[3]
                                         << " inverted cells in fixable tangles";
  }
}

// The generators themselves: the families they claim, valid meshes valid, tangled ones not.
namespace
{
// Some quads of a valid random mesh split into two triangles along the diagonal from their
// first corner (both triangles valid: the quads are strictly convex): about one in four,
// which ones depending on the seed.
struct QuadDominantCells
{
  std::vector<Quad> Quads;
  std::vector<Triangle> Triangles;
};
QuadDominantCells SplitSomeQuads(const PlanarMesh& mesh, std::uint64_t seed)
{
  QuadDominantCells cells;
  for (std::size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    const Quad& quad = mesh.Quads[q];
    if ((q + seed) % 4 != 0)
    {
      cells.Quads.push_back(quad);
      continue;
    }
    cells.Triangles.push_back({ quad[0], quad[1], quad[2] });
    cells.Triangles.push_back({ quad[0], quad[2], quad[3] });
  }
  return cells;
}

// Quads and triangles with a corner of area <= 0 (each corner from its own edges), from the
// reference formulas.
Index CountInvertedMixed(const std::vector<Vector2>& positions, const QuadDominantCells& cells)
{
  Index inverted = CountInvertedCells(positions, cells.Quads);
  for (const Triangle& t : cells.Triangles)
  {
    bool bad = false;
    for (int i = 0; i < 3; ++i)
    {
      const Vector2& here = positions[t[i]];
      bad = bad ||
        CrossReference(positions[t[(i + 1) % 3]] - here, positions[t[(i + 2) % 3]] - here) <= 0.0;
    }
    inverted += bad ? 1 : 0;
  }
  return inverted;
}
} // namespace

TEST(Property, QuadDominantMeshesStayValid)
{
  const auto start = std::chrono::steady_clock::now();
  long runs = 0;
  long failures = 0;
  long triangleVerticesMoved = 0;
  long splitsNotValid = 0;
  Totals totals; // only LineRuns and ObjectiveFell
  for (const std::uint64_t seed : Seeds(100))
  {
    const RandomMesh random = RandomValidMesh(seed);
    const QuadDominantCells cells = SplitSomeQuads(random.Mesh, seed);
    ElasticQuad::QuadMeshOrError built = BuildQuadMesh(
      static_cast<Index>(random.Mesh.Positions.size()), cells.Quads, cells.Triangles);
    ASSERT_EQ(built.Error, "") << "seed " << seed;
    // The split keeps the boundary: FixedVertices of the all-quad mesh still holds.
    const std::vector<std::uint8_t> fixed = FixedVertices(random);
    const std::vector<std::uint8_t> onTriangle = TriangleVertices(built.Mesh);
    const std::vector<Vector2>& input = random.Mesh.Positions;
    if (CountInvertedMixed(input, cells) > 0)
    {
      ++splitsNotValid; // a near-flat quad whose split rounds to a flat triangle
      continue;
    }
    for (std::size_t c = 0; c < SmoothingConfigurations().size(); ++c)
    {
      const SmoothingConfiguration& configuration = SmoothingConfigurations()[c];
      if (!Selected(c))
      {
        continue;
      }
      SmoothingSettings settings;
      configuration.Apply(settings);
      settings.MaximumSweeps = SweepCap(seed);
      const double slide = configuration.SlideFeatureAngle;
      const RunOutcome one = ::Run(built.Mesh, random, settings, slide, 1);
      const RunOutcome two = ::Run(built.Mesh, random, settings, slide, 2);
      ++runs;
      std::ostringstream problems;
      const bool elastic = settings.Method == SmoothingMethod::Elastic;
      RunEffect effect;
      effect.KeepsBestIterate = settings.QualityPatience > 0;
      const QualityObjective objective(built.Mesh, random.Mesh.Size);
      effect.ObjectiveBefore = objective(input);
      effect.ObjectiveAfter = objective(one.Positions);
      for (std::size_t v = 0; v < input.size(); ++v)
      {
        const Vector2& p = one.Positions[v];
        // Sliding lines may move the boundary vertices of quads along the boundary, never
        // those of triangles.
        const bool mayMove = (!fixed[v] && (elastic || !onTriangle[v])) ||
          (slide >= 0.0 && built.Mesh.OnBoundary[v] && !onTriangle[v] && !random.Pinned[v]);
        effect.AnyMovable = effect.AnyMovable || mayMove;
        if (p.allFinite())
        {
          effect.LargestMove =
            std::max(effect.LargestMove, (p - input[v]).norm() / random.Mesh.Size[v]);
        }
        if (!p.allFinite())
        {
          problems << "vertex " << v << " is not finite; ";
        }
        if (!mayMove && !(p.x() == input[v].x() && p.y() == input[v].y()))
        {
          problems << "vertex " << v << (onTriangle[v] ? " (of a triangle)" : "")
                   << " moved though it may not; ";
        }
        if (!(p.x() == two.Positions[v].x() && p.y() == two.Positions[v].y()))
        {
          problems << "vertex " << v << " differs between 1 and 2 threads; ";
        }
        triangleVerticesMoved += elastic && onTriangle[v] && p != input[v] ? 1 : 0;
      }
      const Index inverted = CountInvertedMixed(one.Positions, cells);
      if (inverted > 0)
      {
        problems << inverted << " cells inverted from a valid input; ";
      }
      if (SummarizeQuality(built.Mesh, one.Positions, random.Mesh.Size).InvertedCells != inverted)
      {
        problems << "QualitySummary miscounts the inverted cells; ";
      }
      problems << EffectProblems(effect, true);
      ++totals.LineRuns[c];
      totals.ObjectiveFell[c] += effect.ObjectiveAfter < effect.ObjectiveBefore ? 1 : 0;
      if (!problems.str().empty())
      {
        ADD_FAILURE() << "quad-dominant seed " << seed << " [" << random.Description << "] "
                      << configuration.Name << ": " << problems.str();
        if (++failures >= 20)
        {
          return;
        }
      }
    }
  }
  std::cout << "property: quad-dominant meshes: " << runs << " runs, " << failures
            << " failures, " << splitsNotValid << " splits with a flat triangle skipped, "
            << SecondsSince(start) << " s\n";
  EXPECT_GT(triangleVerticesMoved, 0) << "the elastic lines never moved a triangle's vertex";
  ExpectObjectiveFellInMostRuns(totals);
}

TEST(Property, GeneratorsMakeWhatTheySay)
{
  int valence3 = 0;
  int valence5 = 0;
  int nearFlat = 0;
  int tangled = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed)
  {
    const RandomMesh valid = RandomValidMesh(seed);
    ASSERT_EQ(CountInvertedCells(valid.Mesh.Positions, valid.Mesh.Quads), 0) << valid.Description;
    const QuadMesh mesh = BuildMeshOrFail(valid.Mesh);
    for (Index v = 0; v < mesh.NumberOfPoints; ++v)
    {
      if (!mesh.OnBoundary[v])
      {
        valence3 += mesh.NumberOfQuadsAt(v) == 3 ? 1 : 0;
        valence5 += mesh.NumberOfQuadsAt(v) == 5 ? 1 : 0;
      }
    }
    for (const Quad& quad : valid.Mesh.Quads)
    {
      const std::array<Vector2, 4> q = CornersOf(valid.Mesh.Positions, quad);
      for (int i = 0; i < 4; ++i)
      {
        const Vector2 a = q[(i + 1) % 4] - q[i];
        const Vector2 b = q[(i + 3) % 4] - q[i];
        nearFlat += CrossReference(a, b) < 1e-6 * a.norm() * b.norm() ? 1 : 0;
      }
    }
    tangled += CountInvertedCells(RandomTangledMesh(seed).Mesh.Positions, valid.Mesh.Quads) > 0;
  }
  EXPECT_GT(valence3, 0);
  EXPECT_GT(valence5, 0);
  EXPECT_GT(nearFlat, 10) << "corners with sin(angle) < 1e-6";
  EXPECT_GT(tangled, 100);
}
