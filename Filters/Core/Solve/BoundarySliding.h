// Boundary sliding (not in the paper; off unless asked for): boundary vertices move along
// the input's boundary polyline, so the boundary cells get the same care as the interior
// ones while the domain keeps its shape. Corners sharper than a feature angle, pinned
// points and the ends of each boundary curve stay fixed.
//
// Each sliding vertex takes the step its method computes for a free vertex (VertexStep.h)
// and goes to the point of its boundary curve nearest to where that step leads, kept
// strictly between its two boundary neighbours along the curve and cut back by halves until
// the guard (Guard.h) accepts it. The sliding vertices move one at a time, in a fixed order,
// after each sweep of the free vertices: a Gauss-Seidel pass over a few per cent of the
// vertices, the same for any number of threads.
#ifndef ElasticQuad_BoundarySliding_h
#define ElasticQuad_BoundarySliding_h

#include "Mesh/BoundaryCurves.h"
#include "Solve/SmoothingSettings.h"

#include <cstdint>
#include <vector>

namespace ElasticQuad
{
/// The value of the movable mask (MovableVertices) for a vertex that slides along the
/// boundary; 1 is a free vertex, 0 a fixed one.
inline constexpr std::uint8_t SlidesAlongBoundary = 2;

/// Marks in `movable` the boundary vertices that slide: used, not pinned, with one boundary
/// side arriving and one leaving, and where the boundary turns by at most
/// featureAngleDegrees. On a closed boundary loop where every vertex would slide, its
/// lowest-numbered vertex stays fixed: the loop needs an end, and without one the whole
/// loop could turn round the hole. Returns the number marked.
Index MarkSlidingVertices(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<std::uint8_t>& pinned, double featureAngleDegrees,
  std::vector<std::uint8_t>& movable);

/// The sliding vertices of a mesh and the curves they slide on, taken from the positions the
/// run starts from.
class BoundarySlider
{
public:
  BoundarySlider(const QuadMesh& mesh, const std::vector<Vector2>& positions,
    const std::vector<std::uint8_t>& movable);

  bool Empty() const { return this->Sliders.empty(); }

  /// One pass over the sliding vertices; returns the largest move relative to its size.
  double Sweep(const QuadMesh& mesh, const std::vector<double>& size,
    const SmoothingSettings& settings, VertexSprings& springs, std::vector<Vector2>& positions);

  /// Copies the sliding vertices' positions from `from` into `to` (the Jacobi sweep's second
  /// buffer, which must see them where they are).
  void CopyPositions(const std::vector<Vector2>& from, std::vector<Vector2>& to) const;

private:
  struct Slider
  {
    Index Vertex;
    Index Curve;
    /// The sliding neighbours along the curve (indices into Sliders), or -1 where the
    /// neighbour is the curve's fixed end.
    Index PreviousSlider;
    Index NextSlider;
    double ArcLength; ///< where the vertex is now on its curve
  };
  std::vector<BoundaryCurve> Curves;
  std::vector<Slider> Sliders; ///< curve by curve, in order along each
};
} // namespace ElasticQuad

#endif
