#include "TestMeshes.h"

#include "Quality/OddyDistortion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>
#include <utility>

namespace ElasticQuadTest
{
PlanarMesh UniformGrid(int nx, int ny, double h, const Vector2& origin)
{
  PlanarMesh mesh;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      mesh.Positions.push_back(origin + h * Vector2(i, j));
      mesh.Size.push_back(h);
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      mesh.Quads.push_back({ GridIndex(nx, i, j), GridIndex(nx, i + 1, j),
        GridIndex(nx, i + 1, j + 1), GridIndex(nx, i, j + 1) });
    }
  }
  return mesh;
}

void PerturbGridInterior(
  PlanarMesh& mesh, int nx, int ny, double h, double amplitude, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> offset(-amplitude * h, amplitude * h);
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      if (!OnGridRing(nx, ny, i, j))
      {
        const double dx = offset(random);
        const double dy = offset(random);
        mesh.Positions[GridIndex(nx, i, j)] += Vector2(dx, dy);
      }
    }
  }
}

PlanarMesh GradedUnstructuredMesh(int n, double perturbation, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double ln2 = std::log(2.0);
  const double spacing = ln2 / n;                  // lattice spacing in (u, v)
  const double rowSpacing = spacing * std::sqrt(3.0) / 2.0;
  const int rows = std::max(2, static_cast<int>(std::lround(0.8 / rowSpacing)));
  PlanarMesh mesh;
  // A triangular lattice in (u, v), odd rows shifted by half a spacing, mapped by the
  // conformal map (u, v) -> e^u (cos v, sin v): angles are kept, sizes grow like e^u.
  std::vector<std::pair<double, double>> lattice;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double u = (i + 0.5 * (j % 2)) * spacing;
      double v = j * rowSpacing;
      const bool interior = j > 0 && j < rows && i > 0 && i < n;
      if (interior)
      {
        u += perturbation * spacing * unit(random);
        v += perturbation * spacing * unit(random);
      }
      mesh.Positions.push_back(std::exp(u) * Vector2(std::cos(v), std::sin(v)));
    }
  }
  auto vertex = [n](int i, int j) { return GridIndex(n, i, j); };
  std::map<std::pair<Index, Index>, Index> midpoints;
  auto midpoint = [&](Index a, Index b) {
    const std::pair<Index, Index> key(std::min(a, b), std::max(a, b));
    const auto found = midpoints.find(key);
    if (found != midpoints.end())
    {
      return found->second;
    }
    const Index index = static_cast<Index>(mesh.Positions.size());
    mesh.Positions.push_back(0.5 * (mesh.Positions[a] + mesh.Positions[b]));
    midpoints.emplace(key, index);
    return index;
  };
  auto splitTriangle = [&](Index a, Index b, Index c) {
    const Index centroid = static_cast<Index>(mesh.Positions.size());
    mesh.Positions.push_back((mesh.Positions[a] + mesh.Positions[b] + mesh.Positions[c]) / 3.0);
    const Index ab = midpoint(a, b);
    const Index bc = midpoint(b, c);
    const Index ca = midpoint(c, a);
    mesh.Quads.push_back({ a, ab, centroid, ca });
    mesh.Quads.push_back({ b, bc, centroid, ab });
    mesh.Quads.push_back({ c, ca, centroid, bc });
  };
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (j % 2 == 0) // row j unshifted, row j + 1 shifted right
      {
        splitTriangle(vertex(i, j), vertex(i + 1, j), vertex(i, j + 1));
        splitTriangle(vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1));
      }
      else // row j shifted right, row j + 1 unshifted
      {
        splitTriangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
        splitTriangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      }
    }
  }
  // Quads of a triangle of side e have sides e/2 and e/(2 sqrt 3): about 0.4 e on average.
  for (const Vector2& point : mesh.Positions)
  {
    mesh.Size.push_back(0.4 * spacing * point.norm());
  }
  return mesh;
}

int ExpectOnlyMovableVerticesMoved(const std::vector<Vector2>& before,
  const std::vector<Vector2>& after, const std::vector<std::uint8_t>& movable)
{
  int moved = 0;
  for (std::size_t v = 0; v < before.size(); ++v)
  {
    const bool same = before[v].x() == after[v].x() && before[v].y() == after[v].y();
    if (!movable[v])
    {
      EXPECT_TRUE(same) << "fixed vertex " << v << " moved";
    }
    else
    {
      moved += same ? 0 : 1;
    }
  }
  return moved;
}

ElasticQuad::QuadMesh BuildMeshOrFail(const PlanarMesh& mesh)
{
  ElasticQuad::QuadMeshOrError built =
    ElasticQuad::BuildQuadMesh(static_cast<Index>(mesh.Positions.size()), mesh.Quads);
  EXPECT_EQ(built.Error, "");
  return std::move(built.Mesh);
}

std::array<Vector2, 4> CornersOf(const std::vector<Vector2>& positions, const Quad& quad)
{
  return { positions[quad[0]], positions[quad[1]], positions[quad[2]], positions[quad[3]] };
}

double VerdictCornerOddy(const Vector2& a, const Vector2& b)
{
  const double aa = a[0] * a[0] + a[1] * a[1];
  const double bb = b[0] * b[0] + b[1] * b[1];
  const double ab = a[0] * b[0] + a[1] * b[1];
  const double cross = CrossReference(a, b);
  return ((aa - bb) * (aa - bb) + 4.0 * ab * ab) / (2.0 * cross * cross);
}

int InvalidCornerCount(const std::array<Vector2, 4>& q)
{
  int count = 0;
  for (int i = 0; i < 4; ++i)
  {
    const Vector2 toNext = q[(i + 1) % 4] - q[i];
    const Vector2 toPrevious = q[(i + 3) % 4] - q[i];
    count += CrossReference(toNext, toPrevious) > 0.0 ? 0 : 1;
  }
  return count;
}

Index CountInvertedCells(const std::vector<Vector2>& positions, const std::vector<Quad>& quads)
{
  Index count = 0;
  for (const Quad& quad : quads)
  {
    count += InvalidCornerCount(CornersOf(positions, quad)) > 0 ? 1 : 0;
  }
  return count;
}

const PlanarMesh& RoughGradedMesh()
{
  static const PlanarMesh mesh = GradedUnstructuredMesh(4, 0.35, 2);
  return mesh;
}

double WorstReferenceOddy(const std::vector<Vector2>& positions, const std::vector<Quad>& quads)
{
  double worst = 0.0;
  for (const Quad& q : quads)
  {
    worst = std::max(worst, ReferenceQuadOddy(CornersOf(positions, q)));
  }
  return worst;
}

double ReferenceQuadOddy(const std::array<Vector2, 4>& q)
{
  double largest = -1.0;
  for (int i = 0; i < 4; ++i)
  {
    largest = std::max(largest, VerdictCornerOddy(q[(i + 1) % 4] - q[i], q[(i + 3) % 4] - q[i]));
  }
  return largest;
}

std::array<Vector2, 4> RandomConvexQuad(std::mt19937_64& random, double minimumSine)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pi = std::acos(-1.0);
  for (;;)
  {
    std::array<Vector2, 4> quad;
    const double rotation = 2.0 * pi * unit(random);
    for (int i = 0; i < 4; ++i)
    {
      const double angle = rotation + 0.5 * pi * i + 1.2 * (unit(random) - 0.5);
      const double radius = 0.4 + 1.2 * unit(random);
      quad[i] = radius * Vector2(std::cos(angle), std::sin(angle));
    }
    // Anisotropic stretch along a random direction, uniform scale, translation.
    const double stretch = 1.0 + 2.0 * unit(random);
    const double direction = pi * unit(random);
    const Vector2 axis(std::cos(direction), std::sin(direction));
    const double scale = std::pow(10.0, 2.0 * unit(random) - 1.0);
    const Vector2 shift(10.0 * unit(random) - 5.0, 10.0 * unit(random) - 5.0);
    for (Vector2& point : quad)
    {
      point += (stretch - 1.0) * point.dot(axis) * axis;
      point = scale * point + shift * scale;
    }
    bool good = true;
    for (int i = 0; i < 4 && good; ++i)
    {
      const Vector2 toNext = quad[(i + 1) % 4] - quad[i];
      const Vector2 toPrevious = quad[(i + 3) % 4] - quad[i];
      good = CrossReference(toNext, toPrevious) >= minimumSine * toNext.norm() * toPrevious.norm();
    }
    if (good)
    {
      return quad;
    }
  }
}

ElasticQuad::ParallelFor ThreadedFor(int threads)
{
  return [threads](Index n, const std::function<void(Index, Index)>& body) {
    std::vector<std::thread> workers;
    for (int c = 0; c < threads; ++c)
    {
      const Index begin = n * c / threads;
      const Index end = n * (c + 1) / threads;
      if (begin < end)
      {
        workers.emplace_back([&body, begin, end]() { body(begin, end); });
      }
    }
    for (std::thread& worker : workers)
    {
      worker.join();
    }
  };
}

std::uint64_t TestSeed(std::uint64_t fallback)
{
  const char* text = std::getenv("ELASTICQUAD_TEST_SEED");
  if (text != nullptr && *text != '\0')
  {
    return std::strtoull(text, nullptr, 10);
  }
  return fallback;
}

::testing::AssertionResult IdenticalPositions(
  const std::vector<Vector2>& a, const std::vector<Vector2>& b)
{
  if (a.size() != b.size())
  {
    return ::testing::AssertionFailure() << "sizes differ";
  }
  for (std::size_t v = 0; v < a.size(); ++v)
  {
    if (!(a[v].x() == b[v].x() && a[v].y() == b[v].y()))
    {
      double largest = 0.0;
      for (std::size_t w = 0; w < a.size(); ++w)
      {
        largest = std::max(largest, (a[w] - b[w]).norm());
      }
      return ::testing::AssertionFailure()
        << "vertex " << v << " differs: " << a[v].transpose() << " vs " << b[v].transpose()
        << " (largest difference " << largest << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult ContainsText(const std::string& text, const std::string& part)
{
  if (text.find(part) != std::string::npos)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::string CaseLabel(std::uint64_t seed, int sample)
{
  return "seed=" + std::to_string(seed) + " case=" + std::to_string(sample);
}

std::array<double, 4> ReferenceCorners(
  const Vector2& p, const Vector2& j, const Vector2& pi, const Vector2& k)
{
  const std::array<Vector2, 4> q{ p, j, pi, k };
  std::array<double, 4> values;
  for (int i = 0; i < 4; ++i)
  {
    const Vector2 a = q[(i + 1) % 4] - q[i];
    const Vector2 b = q[(i + 3) % 4] - q[i];
    values[i] = CrossReference(a, b) > 0
      ? std::min(VerdictCornerOddy(a, b), ElasticQuad::InvertedCornerDistortion)
      : ElasticQuad::InvertedCornerDistortion;
  }
  return values;
}
std::vector<ElasticQuad::MeshPiece> OnePiece(ElasticQuad::MeshPiece piece)
{
  std::vector<ElasticQuad::MeshPiece> pieces;
  pieces.push_back(std::move(piece));
  return pieces;
}

} // namespace ElasticQuadTest
