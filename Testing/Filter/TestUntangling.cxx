// The untangling stage through the filter (issue 16): a sample mesh with a few interior
// points thrown across their neighbours, as a user would meet one, comes out untangled with
// a quality close to what the valid original smooths to; with Untangling off it does not.
//
// ELASTICQUAD_UNTANGLING_REPORT=1 runs TangledSampleMeshes.Report too: every sample mesh of
// Data/, tangled as below, smoothed with the defaults (and with Untangling off), one line
// each (the table of ROBUSTNESS.md section 2); ELASTICQUAD_UNTANGLING_REPORT=on skips the
// slow runs with Untangling off.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

namespace
{
// A copy of `mesh` with `count` interior points, spread over the point ids, each moved by
// 1.5-2.5 times its mean side length in a direction that turns by the golden angle from
// one point to the next: across its neighbours, inverting some of its cells.
vtkSmartPointer<vtkPolyData> ThrowInteriorPoints(vtkPolyData* mesh, int count)
{
  auto tangled = vtkSmartPointer<vtkPolyData>::New();
  tangled->DeepCopy(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> sideSum(n, 0.0);
  std::vector<int> sides(n, 0);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    for (vtkIdType i = 0; i < size; ++i)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[i], a);
      mesh->GetPoint(ids[(i + 1) % size], b);
      const double length = std::hypot(a[0] - b[0], a[1] - b[1]);
      for (const vtkIdType end : { ids[i], ids[(i + 1) % size] })
      {
        sideSum[end] += length;
        ++sides[end];
      }
    }
  }
  const std::vector<vtkIdType> boundary = BoundaryPoints(mesh);
  const std::set<vtkIdType> onBoundary(boundary.begin(), boundary.end());
  std::vector<vtkIdType> interior;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (sides[v] > 0 && onBoundary.count(v) == 0)
    {
      interior.push_back(v);
    }
  }
  for (int k = 0; k < count; ++k)
  {
    const vtkIdType v = interior[(interior.size() * (2 * k + 1)) / (2 * count)];
    const double angle = 2.399963229728653 * k;
    const double distance = (1.5 + (k % 3) * 0.5) * sideSum[v] / sides[v];
    double p[3];
    tangled->GetPoint(v, p);
    tangled->GetPoints()->SetPoint(
      v, p[0] + distance * std::cos(angle), p[1] + distance * std::sin(angle), p[2]);
  }
  return tangled;
}

struct Measured
{
  double InvertedBefore;
  double InvertedAfter;
  double P99Oddy;
  double Seconds;
};

Measured SmoothAndMeasure(vtkPolyData* input, bool untangling)
{
  const auto start = std::chrono::steady_clock::now();
  const Outcome outcome = Smooth(input, [&](vtkElasticQuadSmoother* s) { s->SetUntangling(untangling); });
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(outcome.Errors.empty()) << outcome.Errors.front();
  EXPECT_EQ(Summary(outcome.Output, 1, "InvertedCells"), CountInvertedQuads(outcome.Output));
  return { Summary(outcome.Output, 0, "InvertedCells"), Summary(outcome.Output, 1, "InvertedCells"),
    Summary(outcome.Output, 1, "P99OddyDistortion"), seconds };
}
} // namespace

TEST(Untangling, OnByDefault)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  EXPECT_TRUE(smoother->GetUntangling());
  smoother->UntanglingOff();
  EXPECT_FALSE(smoother->GetUntangling());
}

TEST(Untangling, ThrownPointsOfASampleMeshComeOutUntangledAndAsGoodAsTheOriginal)
{
  const auto original = ReadSampleMesh("plate_with_hole.vtp");
  ASSERT_EQ(CountInvertedQuads(original), 0);
  const auto tangled = ThrowInteriorPoints(original, 6);
  ASSERT_GE(CountInvertedQuads(tangled), 6);

  const Measured reference = SmoothAndMeasure(original, true);
  const Measured run = SmoothAndMeasure(tangled, true);
  EXPECT_EQ(run.InvertedBefore, CountInvertedQuads(tangled));
  EXPECT_EQ(run.InvertedAfter, 0);
  // Close to what the valid original gives: within 10 % of its p99 Oddy distortion.
  EXPECT_LT(run.P99Oddy, 1.1 * reference.P99Oddy) << "original " << reference.P99Oddy;
  // Boundary points stay put.
  const Outcome outcome = Smooth(tangled);
  EXPECT_TRUE(SamePointsBitwise(tangled, outcome.Output, BoundaryPoints(tangled)));
  std::cout << "untangling: plate_with_hole.vtp, " << run.InvertedBefore
            << " inverted cells in, " << run.InvertedAfter << " out, p99 Oddy " << run.P99Oddy
            << " (the original smoothed: " << reference.P99Oddy << "), " << run.Seconds
            << " s (the original " << reference.Seconds << " s)\n";
}

TEST(Untangling, ValidInputGivesTheSamePointsWithUntanglingOnAndOff)
{
  const auto original = ReadSampleMesh("l_shape.vtp");
  const Outcome on = Smooth(original, [](vtkElasticQuadSmoother* s) { s->SetMaximumNumberOfSweeps(30); });
  const Outcome off = Smooth(original, [](vtkElasticQuadSmoother* s) {
    s->SetMaximumNumberOfSweeps(30);
    s->UntanglingOff();
  });
  EXPECT_TRUE(SamePointsBitwise(on.Output, off.Output, AllPoints(original)));
}

TEST(Untangling, ThreadCountDoesNotChangeTheUntangledMesh)
{
  const auto tangled = ThrowInteriorPoints(ReadSampleMesh("l_shape.vtp"), 5);
  ASSERT_GT(CountInvertedQuads(tangled), 0);
  const auto setup = [](int threads) {
    return [threads](vtkElasticQuadSmoother* s) {
      s->SetNumberOfThreads(threads);
      s->SetMaximumNumberOfSweeps(20);
    };
  };
  const Outcome one = Smooth(tangled, setup(1));
  const Outcome three = Smooth(tangled, setup(3));
  EXPECT_EQ(Summary(one.Output, 1, "InvertedCells"), 0);
  EXPECT_TRUE(SamePointsBitwise(one.Output, three.Output, AllPoints(tangled)));
}

TEST(TangledSampleMeshes, Report)
{
  const char* wanted = std::getenv("ELASTICQUAD_UNTANGLING_REPORT");
  if (wanted == nullptr || *wanted == '\0' || *wanted == '0')
  {
    GTEST_SKIP() << "set ELASTICQUAD_UNTANGLING_REPORT=1 to measure every sample mesh";
  }
  std::cout << "| mesh | points thrown | inverted in | original: p99 Oddy, s | untangling on: "
               "inverted out, p99 Oddy, s | untangling off: inverted out, p99 Oddy, s |\n";
  for (const char* name :
    { "plate_with_hole.vtp", "l_shape.vtp", "rectangle_circle.vtp", "holdout_channel.vtp", "two_holes.vtp" })
  {
    for (const int count : { 6, 20, 50 })
    {
      const auto original = ReadSampleMesh(name);
      const auto tangled = ThrowInteriorPoints(original, count);
      const Measured reference = SmoothAndMeasure(original, true);
      const Measured on = SmoothAndMeasure(tangled, true);
      const bool withOff = std::string(wanted) != "on";
      const Measured off = withOff ? SmoothAndMeasure(tangled, false) : Measured{ 0, -1, -1, 0 };
      std::cout << "| " << name << " | " << count << " | " << on.InvertedBefore << " | "
                << reference.P99Oddy << ", " << reference.Seconds << " | " << on.InvertedAfter
                << ", " << on.P99Oddy << ", " << on.Seconds << " | " << off.InvertedAfter << ", "
                << off.P99Oddy << ", " << off.Seconds << " |" << std::endl;
    }
  }
}
