#include "Pipeline/StoredPoints.h"

#include "Quality/OddyDistortion.h"

#include <array>

namespace ElasticQuad
{
namespace
{
// Puts the cell's written points back to the input's when it is inverted as stored but
// valid in the input; true if it put any back.
template <std::size_t N>
bool RevertRoundingInversion(const std::array<Index, N>& cell, const PlanarFrame& frame,
  const std::vector<Vector3>& inputPoints, StoredPositions& stored)
{
  std::array<Vector2, N> now;
  std::array<Vector2, N> input;
  for (std::size_t i = 0; i < N; ++i)
  {
    now[i] = stored.Positions[cell[i]];
    input[i] = frame.ToPlane(inputPoints[cell[i]]);
  }
  const auto inverted = [](const std::array<Vector2, N>& corners) {
    if constexpr (N == 4)
    {
      return IsInvertedQuad(corners);
    }
    else
    {
      return IsInvertedTriangle(corners);
    }
  };
  if (!inverted(now) || inverted(input))
  {
    return false;
  }
  bool reverted = false;
  for (std::size_t i = 0; i < N; ++i)
  {
    if (stored.Written[cell[i]])
    {
      stored.Written[cell[i]] = 0;
      stored.Positions[cell[i]] = input[i];
      reverted = true;
    }
  }
  return reverted;
}
} // namespace

StoredPositions StorePositions(const QuadMesh& mesh, const PlanarFrame& frame,
  const std::vector<Vector3>& inputPoints, const std::vector<Vector2>& smoothed,
  const std::vector<std::uint8_t>& movable, PointPrecision precision)
{
  StoredPositions stored{ smoothed, movable };
  for (std::size_t v = 0; v < smoothed.size(); ++v)
  {
    if (movable[v])
    {
      // Through space even at double precision: the output is measured on the points it
      // holds, and ToPlane(FromPlane(p)) need not be p to the last bit.
      Vector3 point = frame.FromPlane(smoothed[v], inputPoints[v]);
      for (int axis = 0; axis < 3; ++axis)
      {
        point[axis] = StoredCoordinate(point[axis], precision);
      }
      stored.Positions[v] = frame.ToPlane(point);
    }
  }
  for (bool reverted = precision != PointPrecision::Double; reverted;)
  {
    reverted = false;
    for (const Quad& quad : mesh.Quads)
    {
      reverted |= RevertRoundingInversion(quad, frame, inputPoints, stored);
    }
    for (const Triangle& triangle : mesh.Triangles)
    {
      reverted |= RevertRoundingInversion(triangle, frame, inputPoints, stored);
    }
  }
  return stored;
}
} // namespace ElasticQuad
