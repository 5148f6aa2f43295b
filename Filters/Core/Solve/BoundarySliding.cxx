#include "Solve/BoundarySliding.h"

#include "Elastic/Guard.h"
#include "Solve/VertexStep.h"

#include <algorithm>
#include <stdexcept>

namespace ElasticQuad
{
namespace
{
// A sliding vertex keeps at least this share of the arc between its neighbours to each
// side, so it never reaches one (a corner of zero area the guard would refuse anyway).
constexpr double NeighbourMargin = 0.01;
// Halvings of a step the guard refuses before the vertex stays where it is.
constexpr int MaximumStepHalvings = 8;

bool Slides(const std::vector<std::uint8_t>& movable, Index v)
{
  return v >= 0 && movable[v] == SlidesAlongBoundary;
}
} // namespace

Index MarkSlidingVertices(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<std::uint8_t>& pinned, double featureAngleDegrees,
  std::vector<std::uint8_t>& movable)
{
  const BoundaryLinks links = LinkBoundary(mesh);
  Index marked = 0;
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const bool isPinned = !pinned.empty() && pinned[v];
    if (mesh.OnBoundary[v] && !isPinned && links.Next[v] >= 0 && links.Previous[v] >= 0 &&
      TurningAngleDegrees(links, positions, v) <= featureAngleDegrees)
    {
      movable[v] = SlidesAlongBoundary;
      ++marked;
    }
  }
  // Loops where everything slides: walk each once from its lowest vertex (the first met).
  std::vector<std::uint8_t> walked(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!Slides(movable, v) || walked[v])
    {
      continue;
    }
    Index u = v;
    while (Slides(movable, u) && !walked[u])
    {
      walked[u] = 1;
      u = links.Next[u];
    }
    if (u == v) // back at the start through sliding vertices only
    {
      movable[v] = 0;
      --marked;
    }
  }
  return marked;
}

BoundarySlider::BoundarySlider(const QuadMesh& mesh, const std::vector<Vector2>& positions,
  const std::vector<std::uint8_t>& movable)
{
  if (std::find(movable.begin(), movable.end(), SlidesAlongBoundary) == movable.end())
  {
    return;
  }
  const BoundaryLinks links = LinkBoundary(mesh);
  std::vector<std::uint8_t> placed(mesh.NumberOfPoints, 0);
  for (Index v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (!Slides(movable, v) || placed[v])
    {
      continue;
    }
    // Back to the first sliding vertex of v's curve (MarkSlidingVertices left every loop
    // an end), then forward to the fixed vertex that ends it.
    Index first = v;
    for (Index steps = 0; Slides(movable, links.Previous[first]); ++steps)
    {
      if (steps == mesh.NumberOfPoints)
      {
        throw std::invalid_argument("a closed boundary loop where every vertex slides (see "
                                    "MarkSlidingVertices)");
      }
      first = links.Previous[first];
    }
    BoundaryCurve curve;
    curve.Points.push_back(positions[links.Previous[first]]);
    curve.ArcLength.push_back(0.0);
    const Index curveIndex = static_cast<Index>(this->Curves.size());
    Index u = first;
    for (; Slides(movable, u); u = links.Next[u])
    {
      curve.ArcLength.push_back(
        curve.ArcLength.back() + (positions[u] - curve.Points.back()).norm());
      curve.Points.push_back(positions[u]);
      placed[u] = 1;
      const Index self = static_cast<Index>(this->Sliders.size());
      const bool firstOfCurve = u == first;
      this->Sliders.push_back(
        { u, curveIndex, firstOfCurve ? -1 : self - 1, -1, curve.ArcLength.back() });
      if (!firstOfCurve)
      {
        this->Sliders[self - 1].NextSlider = self;
      }
    }
    curve.ArcLength.push_back(curve.ArcLength.back() + (positions[u] - curve.Points.back()).norm());
    curve.Points.push_back(positions[u]);
    this->Curves.push_back(std::move(curve));
  }
}

double BoundarySlider::Sweep(const QuadMesh& mesh, const std::vector<double>& size,
  const SmoothingSettings& settings, VertexSprings& springs, std::vector<Vector2>& positions)
{
  double largest = 0.0;
  for (Slider& slider : this->Sliders)
  {
    const BoundaryCurve& curve = this->Curves[slider.Curve];
    const double before =
      slider.PreviousSlider >= 0 ? this->Sliders[slider.PreviousSlider].ArcLength : 0.0;
    const double after =
      slider.NextSlider >= 0 ? this->Sliders[slider.NextSlider].ArcLength : curve.ArcLength.back();
    const Index v = slider.Vertex;
    const VertexSolution solution = ComputeVertexStep(mesh, positions, size, settings, v, springs);
    if (solution.Displacement.isZero(0.0))
    {
      continue;
    }
    const double margin = NeighbourMargin * (after - before);
    double target =
      curve.NearestArcLength(positions[v] + solution.Displacement, before + margin, after - margin);
    for (int halving = 0; halving <= MaximumStepHalvings && target != slider.ArcLength; ++halving)
    {
      const Vector2 to = curve.PointAt(target);
      if (KeepsQuadsAcceptable(springs, positions[v], to, settings.Newton.DistortionBound))
      {
        largest = std::max(largest, (to - positions[v]).norm() / size[v]);
        positions[v] = to;
        slider.ArcLength = target;
        break;
      }
      target = 0.5 * (target + slider.ArcLength);
    }
  }
  return largest;
}

void BoundarySlider::CopyPositions(const std::vector<Vector2>& from, std::vector<Vector2>& to) const
{
  for (const Slider& slider : this->Sliders)
  {
    to[slider.Vertex] = from[slider.Vertex];
  }
}
} // namespace ElasticQuad
