// Pipeline/: a whole run from the pieces a caller read to each piece's results
// (SmoothPieces): the pieces' share of the serial run, the re-oriented cells per piece, the
// warnings, the sizes, the hook that shares the sweeps; the points as stored
// (StorePositions); the summary row.
#include "Mesh/LocalSize.h"
#include "Pipeline/PieceSmoothing.h"
#include "Pipeline/StoredPoints.h"
#include "Pipeline/SummaryRow.h"
#include "Solve/Sweeps.h"

#include "TestMeshes.h"
#include "ThreadRanks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <set>
#include <thread>

using namespace ElasticQuad;
using namespace ElasticQuadTest;

namespace
{
constexpr int SecondsFigure = 9; // SmoothingSeconds: a time, never equal between runs

// The filter's defaults as the core sees them.
PieceSmoothingOptions DefaultOptions()
{
  PieceSmoothingOptions options;
  options.Settings.Mode = SweepMode::ColoredGaussSeidel;
  options.Settings.QualityPatience = 10;
  options.Settings.MaximumSweeps = 200;
  return options;
}

// A perturbed nx x ny grid of unit squares, every interior point off its place.
PlanarMesh PerturbedGrid(int nx, int ny)
{
  PlanarMesh grid = UniformGrid(nx, ny, 1.0);
  PerturbGridInterior(grid, nx, ny, 1.0, 0.3, 11);
  return grid;
}

Vector3 InSpace(const Vector2& p)
{
  return { p.x(), p.y(), 0.0 };
}

// The quads `quads` of `mesh` as a piece of their own: its points numbered in reverse order
// of first use (so unlike the mesh's), with their sizes. `meshPointOf` receives each piece
// point's mesh point.
MeshPiece PieceOf(const PlanarMesh& mesh, const std::vector<Index>& quads,
  std::vector<Index>& meshPointOf)
{
  std::vector<Index> used;
  for (Index q : quads)
  {
    for (Index v : mesh.Quads[q])
    {
      if (std::find(used.begin(), used.end(), v) == used.end())
      {
        used.push_back(v);
      }
    }
  }
  meshPointOf.assign(used.rbegin(), used.rend());
  MeshPiece piece;
  for (Index v : meshPointOf)
  {
    piece.Points.push_back(InSpace(mesh.Positions[v]));
    piece.Size.push_back(mesh.Size[v]);
    piece.Identity.push_back(v); // the global id: how the pieces' shared points are found
  }
  for (Index q : quads)
  {
    Quad quad;
    for (int k = 0; k < 4; ++k)
    {
      quad[k] = static_cast<Index>(
        std::find(meshPointOf.begin(), meshPointOf.end(), mesh.Quads[q][k]) - meshPointOf.begin());
    }
    piece.Quads.push_back(quad);
  }
  return piece;
}

MeshPiece WholePiece(const PlanarMesh& mesh)
{
  MeshPiece piece;
  for (const Vector2& p : mesh.Positions)
  {
    piece.Points.push_back(InSpace(p));
  }
  piece.Size = mesh.Size;
  piece.Quads = mesh.Quads;
  return piece;
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::vector<double> WithoutSeconds(std::vector<double> summary)
{
  for (std::size_t row = 0; row < summary.size() / NumberOfSummaryFigures; ++row)
  {
    summary[row * NumberOfSummaryFigures + SecondsFigure] = 0.0;
  }
  return summary;
}

std::size_t CountMoved(const PieceResult& result)
{
  return static_cast<std::size_t>(std::count(result.Moved.begin(), result.Moved.end(), 1));
}
} // namespace

// A mesh cut into two pieces, each numbered its own way, gets the serial run's result: every
// piece point its mesh point's, every piece cell its mesh cell's values.
TEST(PieceSmoothing, EachPieceGetsItsShareOfTheSerialRun)
{
  const int nx = 6, ny = 5;
  const PlanarMesh grid = PerturbedGrid(nx, ny);
  const SmoothedPieces serial = SmoothPieces(OnePiece(WholePiece(grid)), DefaultOptions());
  ASSERT_EQ(serial.Error, "");
  ASSERT_EQ(serial.Pieces.size(), 1u);
  ASSERT_EQ(serial.Report.Summary.size(), 2u * NumberOfSummaryFigures);
  EXPECT_TRUE(serial.Warnings.empty()) << serial.Warnings.front();
  EXPECT_EQ(CountMoved(serial.Pieces[0]), static_cast<std::size_t>((nx - 1) * (ny - 1)));

  std::vector<Index> left, right;
  for (Index q = 0; q < static_cast<Index>(grid.Quads.size()); ++q)
  {
    (q % nx < 3 ? left : right).push_back(q);
  }
  std::vector<std::vector<Index>> meshPointOf(2);
  std::vector<MeshPiece> pieces;
  pieces.push_back(PieceOf(grid, left, meshPointOf[0]));
  pieces.push_back(PieceOf(grid, right, meshPointOf[1]));
  const SmoothedPieces cut = SmoothPieces(std::move(pieces), DefaultOptions());
  ASSERT_EQ(cut.Error, "");
  ASSERT_EQ(cut.Pieces.size(), 2u);
  EXPECT_EQ(WithoutSeconds(cut.Report.Summary), WithoutSeconds(serial.Report.Summary));
  EXPECT_EQ(cut.Report.SizeDescription, "point array 'size'");
  EXPECT_EQ(cut.Report.SweepRanks, 1);

  const PieceResult& whole = serial.Pieces[0];
  std::size_t seamPoints = 0;
  for (int p = 0; p < 2; ++p)
  {
    const PieceResult& piece = cut.Pieces[p];
    const std::vector<Index>& quads = p == 0 ? left : right;
    ASSERT_EQ(piece.Moved.size(), meshPointOf[p].size());
    ASSERT_EQ(piece.CellValues.size(), 3 * quads.size());
    EXPECT_TRUE(piece.DesiredSize.empty()) << "the pieces gave their sizes";
    for (std::size_t i = 0; i < meshPointOf[p].size(); ++i)
    {
      const Index m = meshPointOf[p][i];
      ASSERT_EQ(piece.Moved[i], whole.Moved[m]) << "piece " << p << " point " << i;
      for (int axis = 0; axis < 3 && piece.Moved[i]; ++axis)
      {
        EXPECT_TRUE(SameBits(piece.Points[3 * i + axis], whole.Points[3 * m + axis]))
          << "piece " << p << " point " << i << " axis " << axis;
      }
      const int column = m % (nx + 1);
      seamPoints += p == 0 && column == 3 && piece.Moved[i] ? 1 : 0;
    }
    for (std::size_t c = 0; c < quads.size(); ++c)
    {
      for (int measure = 0; measure < 3; ++measure)
      {
        EXPECT_TRUE(
          SameBits(piece.CellValues[3 * c + measure], whole.CellValues[3 * quads[c] + measure]))
          << "piece " << p << " cell " << c << " measure " << measure;
      }
      EXPECT_EQ(piece.Flipped[c], 0);
    }
  }
  // The seam between the pieces is interior: its points moved, as in the serial run.
  EXPECT_EQ(seamPoints, static_cast<std::size_t>(ny - 1));
}

// Clockwise cells are re-oriented with one warning per kind, and each piece learns which of
// its own cells were.
TEST(PieceSmoothing, ReorientedCellsAreWarnedAboutAndFlaggedPerPiece)
{
  PlanarMesh grid = PerturbedGrid(3, 3);
  MeshPiece piece = WholePiece(grid);
  std::swap(piece.Quads[4][1], piece.Quads[4][3]); // clockwise
  const Quad split = piece.Quads[8];
  piece.Quads.pop_back();
  piece.Triangles.push_back({ split[0], split[1], split[2] });
  piece.Triangles.push_back({ split[0], split[3], split[2] }); // clockwise
  const SmoothedPieces run = SmoothPieces(OnePiece(std::move(piece)), DefaultOptions());
  ASSERT_EQ(run.Error, "");
  const std::vector<std::string> expected = {
    "1 of 8 quads were clockwise and have been re-oriented counter-clockwise",
    "1 of 2 triangles were clockwise and have been re-oriented counter-clockwise"
  };
  EXPECT_EQ(run.Warnings, expected);
  // The piece's quads, then its triangles.
  const std::vector<std::uint8_t> flipped = { 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  EXPECT_EQ(run.Pieces[0].Flipped, flipped);
}

TEST(PieceSmoothing, WarnsWhenTheSweepCapEndsTheRun)
{
  PieceSmoothingOptions options = DefaultOptions();
  options.Settings.MaximumSweeps = 2;
  options.Settings.QualityPatience = 0;
  const SmoothedPieces run = SmoothPieces(OnePiece(WholePiece(PerturbedGrid(5, 5))), options);
  ASSERT_EQ(run.Error, "");
  ASSERT_EQ(run.Warnings.size(), 1u);
  EXPECT_EQ(run.Warnings[0].rfind("not converged after 2 sweeps: the largest move is ", 0), 0u)
    << run.Warnings[0];
  EXPECT_NE(run.Warnings[0].find(" of the local size (tolerance 0.0001)"), std::string::npos)
    << run.Warnings[0];
  const double* output = &run.Report.Summary[NumberOfSummaryFigures];
  EXPECT_EQ(output[7], 2.0) << "Sweeps";
  EXPECT_EQ(output[8], 0.0) << "Converged";

  // Nothing could move (a single quad has no interior point): nothing to warn about.
  const SmoothedPieces still = SmoothPieces(OnePiece(WholePiece(UniformGrid(1, 1, 1.0))), options);
  ASSERT_EQ(still.Error, "");
  EXPECT_TRUE(still.Warnings.empty()) << still.Warnings.front();
}

// The progress observer sees a share that never falls and stays below 1, after every sweep
// and inside the stages; returning false aborts the run at once, with a warning.
TEST(PieceSmoothing, ProgressIsReportedAndAnAbortStopsTheRun)
{
  std::vector<double> seen;
  PieceSmoothingCallbacks callbacks;
  callbacks.Progress = [&](double progress) {
    seen.push_back(progress);
    return true;
  };
  const SmoothedPieces full =
    SmoothPieces(OnePiece(WholePiece(PerturbedGrid(5, 5))), DefaultOptions(), callbacks);
  ASSERT_EQ(full.Error, "");
  ASSERT_GT(seen.size(), 1u);
  EXPECT_GT(static_cast<double>(seen.size()), full.Report.Summary[NumberOfSummaryFigures + 7])
    << "a report after every sweep and more inside the stages";
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_LE(seen.back(), 0.99);

  // Stopped at the first report (after the merge): no result, no output to write.
  callbacks.Progress = [](double) { return false; };
  const SmoothedPieces aborted =
    SmoothPieces(OnePiece(WholePiece(PerturbedGrid(5, 5))), DefaultOptions(), callbacks);
  ASSERT_EQ(aborted.Error, "");
  EXPECT_TRUE(aborted.Aborted);
  EXPECT_TRUE(aborted.Report.Summary.empty());

  // Stopped at the first report of the sweeps: "aborted after 0 sweeps".
  int reports = 0;
  callbacks.Progress = [&](double) { return ++reports < 3; }; // merging, preparing, then stop
  const SmoothedPieces inSweeps =
    SmoothPieces(OnePiece(WholePiece(PerturbedGrid(5, 5))), DefaultOptions(), callbacks);
  ASSERT_EQ(inSweeps.Error, "");
  EXPECT_TRUE(inSweeps.Aborted);
  EXPECT_EQ(inSweeps.Warnings, std::vector<std::string>{ "smoothing aborted after 0 sweeps" });
  EXPECT_TRUE(inSweeps.Report.Summary.empty());
}

// The hook is called once, before the sweeps, with what they are given; the ranks it returns
// share the sweeps, and the result is the serial one.
TEST(PieceSmoothing, TheHookSharesTheSweepsWithOtherRanks)
{
  const PlanarMesh grid = PerturbedGrid(8, 6);
  const SmoothedPieces serial = SmoothPieces(OnePiece(WholePiece(grid)), DefaultOptions());
  ASSERT_EQ(serial.Error, "");

  struct Job
  {
    QuadMesh Mesh;
    std::vector<Vector2> Positions;
    std::vector<double> Size;
    std::vector<std::uint8_t> Movable;
    SmoothingSettings Settings;
  };
  Hub hub(2);
  ThreadLink rank0(hub, 0, 2);
  std::promise<Job> sent;
  std::thread rank1([&hub, job = sent.get_future()]() mutable {
    Job received = job.get();
    if (received.Positions.empty())
    {
      return; // the hook was not called: nothing to share
    }
    ThreadLink link(hub, 1, 2);
    SmoothMesh(received.Mesh, received.Size, received.Movable, received.Settings, SerialFor,
      nullptr, received.Positions, &link);
  });
  int calls = 0;
  std::size_t movable = 0;
  PieceSmoothingCallbacks callbacks;
  callbacks.BeforeSweeps = [&](const QuadMesh& mesh, const std::vector<Vector2>& positions,
                             const std::vector<double>& size,
                             const std::vector<std::uint8_t>& mask,
                             const SmoothingSettings& settings) -> RankLink* {
    ++calls;
    movable = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
    sent.set_value(Job{ mesh, positions, size, mask, settings });
    return &rank0;
  };
  const SmoothedPieces shared = SmoothPieces(OnePiece(WholePiece(grid)), DefaultOptions(), callbacks);
  if (calls == 0)
  {
    sent.set_value(Job{});
  }
  rank1.join();
  ASSERT_EQ(shared.Error, "");
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(movable, static_cast<std::size_t>(7 * 5)) << "the interior points";
  EXPECT_EQ(shared.Report.SweepRanks, 2);
  EXPECT_GT(hub.Messages, 0) << "the ranks did not exchange";
  EXPECT_EQ(shared.Pieces[0].Points, serial.Pieces[0].Points);
  EXPECT_EQ(WithoutSeconds(shared.Report.Summary), WithoutSeconds(serial.Report.Summary));
}

// Pieces without sizes get the constant or the mesh's own size, which each piece's result
// carries (NaN, or the constant, at a point no cell uses); given sizes are not repeated.
TEST(PieceSmoothing, ComputedSizesComeBackPerPiece)
{
  const PlanarMesh grid = PerturbedGrid(4, 4);
  MeshPiece bare = WholePiece(grid);
  bare.Size.clear();
  bare.Points.push_back({ 50.0, 50.0, 0.0 }); // no cell uses it
  const Index unused = static_cast<Index>(bare.Points.size() - 1);

  PieceSmoothingOptions options = DefaultOptions();
  options.Size = SizeSource::Constant;
  options.ConstantSize = 0.75;
  const SmoothedPieces constant = SmoothPieces(OnePiece(bare), options);
  ASSERT_EQ(constant.Error, "");
  EXPECT_EQ(constant.Report.SizeDescription, "constant 0.750000");
  EXPECT_EQ(constant.Pieces[0].DesiredSize, std::vector<double>(bare.Points.size(), 0.75));

  options.Size = SizeSource::Automatic;
  options.SizeSmoothingRings = 1;
  const SmoothedPieces own = SmoothPieces(OnePiece(bare), options);
  ASSERT_EQ(own.Error, "");
  EXPECT_EQ(own.Report.SizeDescription,
    "the mesh's own local size (mean side length at each point, averaged over 1 rings)");
  const std::vector<double> expected =
    MeshLocalSize(BuildMeshOrFail(grid), grid.Positions, options.SizeSmoothingRings);
  const std::vector<double>& desired = own.Pieces[0].DesiredSize;
  ASSERT_EQ(desired.size(), bare.Points.size());
  for (std::size_t v = 0; v < expected.size(); ++v)
  {
    EXPECT_NEAR(desired[v], expected[v], 1e-12) << "point " << v;
  }
  EXPECT_TRUE(std::isnan(desired[unused]));

  options.SizeArrayName = "h";
  const SmoothedPieces given = SmoothPieces(OnePiece(WholePiece(grid)), options);
  EXPECT_EQ(given.Report.SizeDescription, "point array 'h'");
  EXPECT_TRUE(given.Pieces[0].DesiredSize.empty());
}

TEST(PieceSmoothing, ErrorsAndMeshesWithoutQuads)
{
  const PlanarMesh grid = PerturbedGrid(3, 3);
  std::vector<Index> meshPointOf;
  std::vector<MeshPiece> mismatched;
  mismatched.push_back(PieceOf(grid, { 0, 1 }, meshPointOf));
  mismatched.push_back(PieceOf(grid, { 2, 3 }, meshPointOf));
  mismatched[1].Size.clear(); // sizes from one piece only
  const SmoothedPieces merged = SmoothPieces(std::move(mismatched), DefaultOptions());
  EXPECT_EQ(merged.Error.rfind("in the mesh merged from all ranks: ", 0), 0u) << merged.Error;
  EXPECT_TRUE(merged.Pieces.empty());

  MeshPiece bent = WholePiece(grid);
  bent.Points[5].z() = 0.5; // an interior point out of the plane: smoothed as a surface
  MeshPiece collapsed = bent;
  EXPECT_EQ(SmoothPieces(OnePiece(std::move(bent)), DefaultOptions()).Error, "");
  collapsed.Points[1] = collapsed.Points[0]; // and with a cell of no area, refused
  const SmoothedPieces alone = SmoothPieces(OnePiece(std::move(collapsed)), DefaultOptions());
  EXPECT_TRUE(ContainsText(alone.Error, "is degenerate"));
  EXPECT_EQ(alone.Error.find("merged"), std::string::npos) << alone.Error;

  MeshPiece points;
  points.Points = { { 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 } };
  const SmoothedPieces nothing = SmoothPieces(OnePiece(std::move(points)), DefaultOptions());
  ASSERT_EQ(nothing.Error, "");
  ASSERT_EQ(nothing.Pieces.size(), 1u);
  EXPECT_EQ(nothing.Pieces[0].Moved, std::vector<std::uint8_t>(2, 0));
  EXPECT_TRUE(nothing.Report.Summary.empty()) << "nothing was smoothed";
}

namespace
{
// One quad whose corner at point 1 is almost straight: its doubled area there is 2 s, for
// point 1 at (1001, 1001 - s) between (1000, 1000) and (1002, 1002).
struct NearlyStraightCorner
{
  QuadMesh Mesh;
  std::vector<Vector3> Input;
  std::vector<Vector2> Smoothed;
  std::vector<std::uint8_t> Movable = { 0, 1, 0, 0 };

  explicit NearlyStraightCorner(double smoothedS)
  {
    this->Input = { { 1000, 1000, 0 }, { 1001, 1000.5, 0 }, { 1002, 1002, 0 }, { 1001, 1003, 0 } };
    QuadMeshOrError built = BuildQuadMesh(4, { { 0, 1, 2, 3 } });
    EXPECT_EQ(built.Error, "");
    this->Mesh = std::move(built.Mesh);
    for (const Vector3& p : this->Input)
    {
      this->Smoothed.push_back({ p.x(), p.y() });
    }
    this->Smoothed[1] = { 1001.0, 1001.0 - smoothedS };
  }
};
} // namespace

// Rounded to float, the smoothed corner becomes straight (area 0: inverted) though it is
// valid in double and in the input: its point goes back to the input's, and the measured
// positions are the input's there.
TEST(StoredPoints, AFloatRoundingThatInvertsACellIsReverted)
{
  const NearlyStraightCorner corner(1e-9);
  const PlanarFrame plane; // the (x, y) frame
  const StoredPositions asFloat = StorePositions(
    corner.Mesh, plane, corner.Input, corner.Smoothed, corner.Movable, PointPrecision::Float);
  EXPECT_EQ(asFloat.Written, std::vector<std::uint8_t>(4, 0));
  EXPECT_EQ(asFloat.Positions[1], Vector2(1001.0, 1000.5));

  const StoredPositions asDouble = StorePositions(
    corner.Mesh, plane, corner.Input, corner.Smoothed, corner.Movable, PointPrecision::Double);
  EXPECT_EQ(asDouble.Written, corner.Movable);
  EXPECT_EQ(asDouble.Positions[1], corner.Smoothed[1]);
}

// Where rounding spoils nothing, the written points are measured as float holds them: every
// coordinate rounded, the fixed points as the input had them.
TEST(StoredPoints, FloatPointsAreMeasuredRounded)
{
  const NearlyStraightCorner corner(0.123456789);
  const PlanarFrame plane;
  const StoredPositions stored = StorePositions(
    corner.Mesh, plane, corner.Input, corner.Smoothed, corner.Movable, PointPrecision::Float);
  EXPECT_EQ(stored.Written, corner.Movable);
  const Vector2& smoothed = corner.Smoothed[1];
  const Vector2 rounded(static_cast<float>(smoothed.x()), static_cast<float>(smoothed.y()));
  ASSERT_NE(rounded, smoothed) << "the test needs a point float cannot hold";
  EXPECT_EQ(stored.Positions[1], rounded);
  EXPECT_EQ(stored.Positions[0], corner.Smoothed[0]);
}

TEST(SummaryRow, OneNamePerFigureInRowOrder)
{
  const std::set<std::string> names(
    SummaryFigureNames, SummaryFigureNames + NumberOfSummaryFigures);
  EXPECT_EQ(names.size(), static_cast<std::size_t>(NumberOfSummaryFigures)) << "names repeat";
  const auto at = [](const char* name) {
    return std::find_if(SummaryFigureNames, SummaryFigureNames + NumberOfSummaryFigures,
             [&](const char* n) { return std::string(n) == name; }) -
      SummaryFigureNames;
  };
  QualitySummary quality;
  quality.MeanOddyDistortion = 0.25;
  quality.P99OddyDistortion = 3.5;
  quality.InvertedCells = 4;
  quality.MeanAbsGrowthErrorStructured = 1.5;
  SmoothingResult run;
  run.Sweeps = 17;
  run.StoppedOnQuality = true;
  const std::vector<double> output = SummaryRow(quality, &run, 2.5);
  ASSERT_EQ(output.size(), static_cast<std::size_t>(NumberOfSummaryFigures));
  EXPECT_EQ(output[at("MeanOddyDistortion")], 0.25);
  EXPECT_EQ(output[at("P99OddyDistortion")], 3.5);
  EXPECT_EQ(output[at("InvertedCells")], 4.0);
  EXPECT_EQ(output[at("Sweeps")], 17.0);
  EXPECT_EQ(output[at("Converged")], 1.0) << "the quality rule is a stopping rule";
  EXPECT_EQ(output[at("SmoothingSeconds")], 2.5);
  EXPECT_EQ(output[at("MeanAbsGrowthErrorStructured")], 1.5);
  const std::vector<double> input = SummaryRow(quality, nullptr, 2.5);
  EXPECT_EQ(input[at("Sweeps")], 0.0);
  EXPECT_EQ(input[at("Converged")], 0.0);
  EXPECT_EQ(input[at("SmoothingSeconds")], 0.0);
}
