// The smoothed points as the caller will store them. A caller that stores float points
// rounds every coordinate, and rounding can turn a corner the guard left with a tiny positive
// area non-positive: the output would have an inverted cell the run never made. So the
// output is measured, and checked, as stored.
#ifndef ElasticQuad_StoredPoints_h
#define ElasticQuad_StoredPoints_h

#include "Mesh/PlanarFrame.h"
#include "Mesh/QuadMesh.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The precision of the caller's points: the input's, which the output keeps.
enum class PointPrecision
{
  Float,
  Double
};

/// `value` as a point coordinate of `precision` holds it: rounded to the nearest float for
/// Float (what vtkPoints of type float does with a double), unchanged for Double.
inline double StoredCoordinate(double value, PointPrecision precision)
{
  if (precision == PointPrecision::Double)
  {
    return value;
  }
  // Through a volatile float: GCC 12.2 at -O2 and -O3 turns a vectorised
  // static_cast<double>(static_cast<float>(x)) of two or more coordinates into a plain copy,
  // which measured the unrounded points (StoredPointsTest catches it).
  const volatile float stored = static_cast<float>(value);
  return stored;
}

struct StoredPositions
{
  /// Per vertex, in the plane: the smoothed point as stored where the caller writes it, the
  /// input's point elsewhere. What the output's quality is measured on.
  std::vector<Vector2> Positions;
  /// Per vertex, 1 where the caller writes the smoothed point: a movable vertex whose
  /// stored point leaves every cell around it as valid as the input had it.
  std::vector<std::uint8_t> Written;
};

/// The movable vertices' `smoothed` positions (in `frame`'s plane, the others as the input
/// had them) mapped to space over their `inputPoints` and stored at `precision`. Where
/// rounding inverts a cell the input had valid, that cell's written points go back to the
/// input's, until no such cell is left: the inverted cells never outnumber the input's (in
/// the worst case the input itself is the end).
StoredPositions StorePositions(const QuadMesh& mesh, const PlanarFrame& frame,
  const std::vector<Vector3>& inputPoints, const std::vector<Vector2>& smoothed,
  const std::vector<std::uint8_t>& movable, PointPrecision precision);
} // namespace ElasticQuad

#endif
