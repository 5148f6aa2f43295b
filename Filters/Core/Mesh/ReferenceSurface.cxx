#include "Mesh/ReferenceSurface.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ElasticQuad
{
PlaneAxes AxesNormalTo(const Vector3& normal)
{
  const Vector3 n = normal.normalized();
  int smallest = 0;
  n.cwiseAbs().minCoeff(&smallest);
  Vector3 axis = Vector3::Zero();
  axis[smallest] = 1.0;
  const Vector3 u = (axis - axis.dot(n) * n).normalized();
  return { u, n.cross(u) };
}

// The region tests of Ericson, Real-Time Collision Detection, 5.1.5: which vertex, edge or
// the inside of the triangle is closest, from the signs of dot products.
Vector3 ClosestPointOnTriangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 ab = b - a;
  const Vector3 ac = c - a;
  const Vector3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0))
  {
    // A degenerate triangle (the surface checks refuse those): its closest corner.
    const double da = ap.squaredNorm(), db = bp.squaredNorm(), dc = cp.squaredNorm();
    return da <= db && da <= dc ? a : (db <= dc ? b : c);
  }
  const double v = vb / denominator;
  const double w = vc / denominator;
  return a + v * ab + w * ac;
}

ReferenceSurface::ReferenceSurface(
  const std::vector<Vector3>& points, const QuadMesh& mesh, double featureAngle)
  : Points(points)
{
  this->VertexTriangle.assign(points.size(), -1);
  this->Triangles.reserve(4 * mesh.Quads.size() + mesh.Triangles.size());
  for (const Quad& quad : mesh.Quads)
  {
    const Index centroid = static_cast<Index>(this->Points.size());
    this->Points.push_back(
      0.25 * (points[quad[0]] + points[quad[1]] + points[quad[2]] + points[quad[3]]));
    for (int i = 0; i < 4; ++i)
    {
      if (this->VertexTriangle[quad[i]] < 0)
      {
        this->VertexTriangle[quad[i]] = static_cast<Index>(this->Triangles.size());
      }
      this->Triangles.push_back({ quad[i], quad[(i + 1) % 4], centroid });
    }
  }
  for (const Triangle& triangle : mesh.Triangles)
  {
    for (const Index v : triangle)
    {
      if (this->VertexTriangle[v] < 0)
      {
        this->VertexTriangle[v] = static_cast<Index>(this->Triangles.size());
      }
    }
    this->Triangles.push_back(triangle);
  }
  const Index numberOfTriangles = this->NumberOfTriangles();
  this->Normals.resize(numberOfTriangles);
  const std::size_t numberOfPoints = this->Points.size();
  this->PointTriangleOffsets.assign(numberOfPoints + 1, 0);
  Vector3 lower = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 upper = -lower;
  double extentSum = 0.0;
  for (Index t = 0; t < numberOfTriangles; ++t)
  {
    const std::array<Vector3, 3> c = this->TriangleCorners(t);
    const Vector3 normal = (c[1] - c[0]).cross(c[2] - c[0]);
    const double length = normal.norm();
    this->Normals[t] = length > 0.0 ? Vector3(normal / length) : Vector3::Zero();
    Vector3 low = c[0].cwiseMin(c[1]).cwiseMin(c[2]);
    Vector3 high = c[0].cwiseMax(c[1]).cwiseMax(c[2]);
    lower = lower.cwiseMin(low);
    upper = upper.cwiseMax(high);
    extentSum += (high - low).maxCoeff();
    for (const Index v : this->Triangles[t])
    {
      ++this->PointTriangleOffsets[v + 1];
    }
  }
  for (std::size_t v = 0; v < numberOfPoints; ++v)
  {
    this->PointTriangleOffsets[v + 1] += this->PointTriangleOffsets[v];
  }
  this->PointTriangles.resize(this->PointTriangleOffsets.back());
  {
    std::vector<Index> fill(this->PointTriangleOffsets.begin(), this->PointTriangleOffsets.end() - 1);
    for (Index t = 0; t < numberOfTriangles; ++t)
    {
      for (const Index v : this->Triangles[t])
      {
        this->PointTriangles[fill[v]++] = t;
      }
    }
  }
  // The corners' normals: area-weighted over the triangles at the point on the same smooth
  // side (within the feature angle of this triangle's normal).
  const double cosine = std::cos(featureAngle * 0.017453292519943295769236907684886);
  this->CornerNormals.resize(3 * static_cast<std::size_t>(numberOfTriangles));
  for (Index t = 0; t < numberOfTriangles; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index v = this->Triangles[t][i];
      Vector3 sum = Vector3::Zero();
      for (Index n = this->PointTriangleOffsets[v]; n < this->PointTriangleOffsets[v + 1]; ++n)
      {
        const Index other = this->PointTriangles[n];
        if (this->Normals[other].dot(this->Normals[t]) >= cosine || other == t)
        {
          const std::array<Vector3, 3> c = this->TriangleCorners(other);
          sum += (c[1] - c[0]).cross(c[2] - c[0]);
        }
      }
      const double length = sum.norm();
      this->CornerNormals[3 * t + i] = length > 0.0 ? Vector3(sum / length) : this->Normals[t];
    }
  }
  if (numberOfTriangles == 0)
  {
    return;
  }
  // Cells about the size of a triangle, only the occupied ones stored (a surface fills little
  // of its bounding box: a dense grid of such cells would be mostly empty).
  const Vector3 extent = (upper - lower).cwiseMax(Vector3::Constant(1e-300));
  double cell = std::max(extentSum / numberOfTriangles, 1e-300);
  for (;;)
  {
    // The cell keys must fit 62 bits (and an int per axis).
    std::array<double, 3> cells;
    for (int d = 0; d < 3; ++d)
    {
      cells[d] = std::max(1.0, std::ceil(extent[d] / cell));
    }
    if (cells[0] * cells[1] * cells[2] <= 4e18 && std::max({ cells[0], cells[1], cells[2] }) < 2e9)
    {
      for (int d = 0; d < 3; ++d)
      {
        this->Cells[d] = static_cast<std::int64_t>(cells[d]);
      }
      break;
    }
    cell *= 1.25;
  }
  this->Lower = lower;
  this->CellSize = cell;
  std::vector<std::pair<std::uint64_t, Index>> entries;
  entries.reserve(4 * static_cast<std::size_t>(numberOfTriangles));
  for (Index t = 0; t < numberOfTriangles; ++t)
  {
    const std::array<Vector3, 3> c = this->TriangleCorners(t);
    const std::array<std::int64_t, 3> low = this->CellOf(c[0].cwiseMin(c[1]).cwiseMin(c[2]));
    const std::array<std::int64_t, 3> high = this->CellOf(c[0].cwiseMax(c[1]).cwiseMax(c[2]));
    for (std::int64_t k = low[2]; k <= high[2]; ++k)
    {
      for (std::int64_t j = low[1]; j <= high[1]; ++j)
      {
        for (std::int64_t i = low[0]; i <= high[0]; ++i)
        {
          entries.emplace_back(this->KeyOf({ i, j, k }), t);
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  this->GridTriangles.resize(entries.size());
  for (std::size_t n = 0; n < entries.size(); ++n)
  {
    if (n == 0 || entries[n].first != entries[n - 1].first)
    {
      this->GridKeys.push_back(entries[n].first);
      this->GridOffsets.push_back(static_cast<Index>(n));
    }
    this->GridTriangles[n] = entries[n].second;
  }
  this->GridOffsets.push_back(static_cast<Index>(entries.size()));
}

std::uint64_t ReferenceSurface::KeyOf(const std::array<std::int64_t, 3>& cell) const
{
  return static_cast<std::uint64_t>(
    cell[0] + this->Cells[0] * (cell[1] + this->Cells[1] * cell[2]));
}

std::array<Vector3, 3> ReferenceSurface::TriangleCorners(Index t) const
{
  const Triangle& triangle = this->Triangles[t];
  return { this->Points[triangle[0]], this->Points[triangle[1]], this->Points[triangle[2]] };
}

Vector3 ReferenceSurface::SmoothNormal(Index t, const Vector3& point) const
{
  const std::array<Vector3, 3> c = this->TriangleCorners(t);
  const Vector3 normal = (c[1] - c[0]).cross(c[2] - c[0]);
  const double area = normal.squaredNorm();
  if (!(area > 0.0))
  {
    return this->Normals[t];
  }
  // Barycentric coordinates of the point (on the triangle: each in [0, 1]).
  const double u = std::clamp((c[2] - c[1]).cross(point - c[1]).dot(normal) / area, 0.0, 1.0);
  const double v = std::clamp((c[0] - c[2]).cross(point - c[2]).dot(normal) / area, 0.0, 1.0);
  const double w = std::max(0.0, 1.0 - u - v);
  const std::size_t first = 3 * static_cast<std::size_t>(t);
  const Vector3 blend = u * this->CornerNormals[first] + v * this->CornerNormals[first + 1] +
    w * this->CornerNormals[first + 2];
  const double length = blend.norm();
  return length > 0.0 ? Vector3(blend / length) : this->Normals[t];
}

std::array<std::int64_t, 3> ReferenceSurface::CellOf(const Vector3& point) const
{
  std::array<std::int64_t, 3> cell;
  for (int d = 0; d < 3; ++d)
  {
    const double at = std::floor((point[d] - this->Lower[d]) / this->CellSize);
    cell[d] = static_cast<std::int64_t>(
      std::clamp(at, 0.0, static_cast<double>(this->Cells[d] - 1)));
  }
  return cell;
}

double ReferenceSurface::SquaredDistanceTo(const Vector3& query, Index t, Vector3& closest) const
{
  const std::array<Vector3, 3> c = this->TriangleCorners(t);
  closest = ClosestPointOnTriangle(query, c[0], c[1], c[2]);
  return (closest - query).squaredNorm();
}

void ReferenceSurface::Consider(const Vector3& query, Index t, SurfacePoint& best) const
{
  Vector3 closest;
  const double distance = this->SquaredDistanceTo(query, t, closest);
  if (best.Triangle < 0 || distance < best.SquaredDistance ||
    (distance == best.SquaredDistance && t < best.Triangle))
  {
    best.Point = closest;
    best.Triangle = t;
    best.SquaredDistance = distance;
  }
}

SurfacePoint ReferenceSurface::ClosestPointByScan(const Vector3& query) const
{
  SurfacePoint best;
  for (Index t = 0; t < this->NumberOfTriangles(); ++t)
  {
    this->Consider(query, t, best);
  }
  return best;
}

SurfacePoint ReferenceSurface::ClosestPoint(const Vector3& query, Index hint) const
{
  SurfacePoint best;
  if (this->Triangles.empty())
  {
    return best;
  }
  if (hint < 0 || hint >= this->NumberOfTriangles())
  {
    hint = 0;
  }
  // The hint bounds the distance: a point moved a little from where it lay is close to it.
  this->Consider(query, hint, best);
  // Every triangle within that distance meets a grid cell of the box around the query (its
  // closest point lies in the box and in its bounding box); a little more for rounding.
  const double radius = std::sqrt(best.SquaredDistance) * (1.0 + 1e-12) + 1e-12 * this->CellSize;
  const std::array<std::int64_t, 3> low = this->CellOf(query - Vector3::Constant(radius));
  const std::array<std::int64_t, 3> high = this->CellOf(query + Vector3::Constant(radius));
  const auto visit = [&](std::size_t occupied) {
    for (Index n = this->GridOffsets[occupied]; n < this->GridOffsets[occupied + 1]; ++n)
    {
      this->Consider(query, this->GridTriangles[n], best);
    }
  };
  const double boxCells = static_cast<double>(high[0] - low[0] + 1) *
    static_cast<double>(high[1] - low[1] + 1) * static_cast<double>(high[2] - low[2] + 1);
  if (boxCells > static_cast<double>(this->GridKeys.size()))
  {
    // A box larger than the occupied cells (a query far from the surface): walk those.
    for (std::size_t occupied = 0; occupied < this->GridKeys.size(); ++occupied)
    {
      std::uint64_t key = this->GridKeys[occupied];
      const std::int64_t i = static_cast<std::int64_t>(key % this->Cells[0]);
      key /= this->Cells[0];
      const std::int64_t j = static_cast<std::int64_t>(key % this->Cells[1]);
      const std::int64_t k = static_cast<std::int64_t>(key / this->Cells[1]);
      if (i >= low[0] && i <= high[0] && j >= low[1] && j <= high[1] && k >= low[2] && k <= high[2])
      {
        visit(occupied);
      }
    }
    return best;
  }
  for (std::int64_t k = low[2]; k <= high[2]; ++k)
  {
    for (std::int64_t j = low[1]; j <= high[1]; ++j)
    {
      for (std::int64_t i = low[0]; i <= high[0]; ++i)
      {
        const std::uint64_t key = this->KeyOf({ i, j, k });
        const auto found = std::lower_bound(this->GridKeys.begin(), this->GridKeys.end(), key);
        if (found != this->GridKeys.end() && *found == key)
        {
          visit(static_cast<std::size_t>(found - this->GridKeys.begin()));
        }
      }
    }
  }
  return best;
}
} // namespace ElasticQuad
