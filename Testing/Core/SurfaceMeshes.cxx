#include "SurfaceMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace ElasticQuadTest
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Wave
{
  double A, Fx, Fy, Phase;
};
std::array<Wave, 3> Waves(std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<Wave, 3> waves;
  for (Wave& w : waves)
  {
    w = { 0.5 + 0.5 * unit(random), 0.5 + 1.5 * unit(random), 0.5 + 1.5 * unit(random),
      2.0 * Pi * unit(random) };
  }
  return waves;
}
} // namespace

double WarpedHeight(double x, double y, double amplitude, std::uint64_t seed)
{
  double z = 0.0;
  for (const Wave& w : Waves(seed))
  {
    z += w.A * std::sin(Pi * w.Fx * x + w.Phase) * std::cos(Pi * w.Fy * y - 0.5 * w.Phase);
  }
  return amplitude * z / 3.0;
}

SurfaceTestMesh WarpedSheet(int n, double amplitude, double jitter, std::uint64_t seed)
{
  SurfaceTestMesh mesh;
  std::mt19937_64 random(seed * 7919 + 13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h = 1.0 / n;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double x = i * h;
      double y = j * h;
      if (i > 0 && j > 0 && i < n && j < n)
      {
        x += jitter * h * unit(random);
        y += jitter * h * unit(random);
      }
      mesh.Points.emplace_back(x, y, WarpedHeight(x, y, amplitude, seed));
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Index a = i + (n + 1) * j;
      mesh.Quads.push_back({ a, a + 1, a + n + 2, a + n + 1 });
    }
  }
  return mesh;
}

SurfaceTestMesh OpenCylinder(int nAround, int nAlong, double radius, double length)
{
  SurfaceTestMesh mesh;
  for (int j = 0; j <= nAlong; ++j)
  {
    for (int i = 0; i < nAround; ++i)
    {
      const double angle = 2.0 * Pi * i / nAround;
      mesh.Points.emplace_back(
        radius * std::cos(angle), radius * std::sin(angle), length * j / nAlong);
    }
  }
  for (int j = 0; j < nAlong; ++j)
  {
    for (int i = 0; i < nAround; ++i)
    {
      const Index a = i + nAround * j;
      const Index b = (i + 1) % nAround + nAround * j;
      mesh.Quads.push_back({ a, b, b + nAround, a + nAround });
    }
  }
  return mesh;
}

SurfaceTestMesh CubeSurface(int n, bool sphere, double jitter, std::uint64_t seed)
{
  SurfaceTestMesh mesh;
  std::map<std::array<int, 3>, Index> index;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto point = [&](const std::array<int, 3>& lattice, int axis) {
    const auto found = index.find(lattice);
    if (found != index.end())
    {
      return found->second;
    }
    Vector3 p(2.0 * lattice[0] / n - 1.0, 2.0 * lattice[1] / n - 1.0, 2.0 * lattice[2] / n - 1.0);
    bool interior = true;
    for (int d = 0; d < 3; ++d)
    {
      interior = interior && (d == axis || (lattice[d] > 0 && lattice[d] < n));
    }
    if (interior && jitter > 0.0)
    {
      for (int d = 0; d < 3; ++d)
      {
        if (d != axis)
        {
          p[d] += jitter * (2.0 / n) * unit(random);
        }
      }
    }
    if (sphere)
    {
      p.normalize();
    }
    const Index v = static_cast<Index>(mesh.Points.size());
    mesh.Points.push_back(p);
    index.emplace(lattice, v);
    return v;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side <= 1; ++side)
    {
      const int u = (axis + 1) % 3;
      const int w = (axis + 2) % 3;
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          std::array<Index, 4> quad;
          const int corners[4][2] = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> lattice;
            lattice[axis] = side * n;
            lattice[u] = corners[c][0];
            lattice[w] = corners[c][1];
            quad[c] = point(lattice, axis);
          }
          // (u, w, axis) is right-handed: counter-clockwise about +axis; the side at 0 faces -axis.
          if (side == 0)
          {
            std::swap(quad[1], quad[3]);
          }
          mesh.Quads.push_back(quad);
        }
      }
    }
  }
  return mesh;
}

SurfaceTestMesh MoebiusStrip(int nAround, int nAcross)
{
  SurfaceTestMesh mesh;
  for (int i = 0; i < nAround; ++i)
  {
    const double t = 2.0 * Pi * i / nAround;
    for (int j = 0; j <= nAcross; ++j)
    {
      const double s = -0.3 + 0.6 * j / nAcross;
      mesh.Points.emplace_back((1.0 + s * std::cos(t / 2)) * std::cos(t),
        (1.0 + s * std::cos(t / 2)) * std::sin(t), s * std::sin(t / 2));
    }
  }
  const auto at = [&](int i, int j) -> Index {
    if (i == nAround)
    {
      return static_cast<Index>(nAcross - j); // the half twist joins the ends reversed
    }
    return static_cast<Index>(i * (nAcross + 1) + j);
  };
  for (int i = 0; i < nAround; ++i)
  {
    for (int j = 0; j < nAcross; ++j)
    {
      mesh.Quads.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  return mesh;
}

ElasticQuad::QuadMesh BuildSurfaceOrFail(const SurfaceTestMesh& mesh)
{
  ElasticQuad::QuadMeshOrError built =
    ElasticQuad::BuildQuadMesh(static_cast<Index>(mesh.Points.size()), mesh.Quads);
  EXPECT_EQ(built.Error, "");
  return std::move(built.Mesh);
}
} // namespace ElasticQuadTest
