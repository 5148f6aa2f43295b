#include "Pipeline/RunSteps.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ElasticQuad
{
namespace
{
std::string FlippedWarning(Index flipped, std::size_t cells, const char* kind, bool onSurface)
{
  std::ostringstream text;
  text << flipped << " of " << cells << " " << kind
       << (onSurface ? " disagreed with the orientation of their neighbours and have been "
                       "re-oriented"
                     : " were clockwise and have been re-oriented counter-clockwise");
  return text.str();
}
} // namespace

std::vector<std::uint8_t> NoteReorientation(const OrientationResult& orientation,
  const QuadMesh& mesh, MergedMesh& merged, std::vector<std::string>& warnings, bool onSurface)
{
  if (orientation.FlippedQuads > 0)
  {
    warnings.push_back(
      FlippedWarning(orientation.FlippedQuads, mesh.Quads.size(), "quads", onSurface));
  }
  if (orientation.FlippedTriangles > 0)
  {
    warnings.push_back(
      FlippedWarning(orientation.FlippedTriangles, mesh.Triangles.size(), "triangles", onSurface));
  }
  // Orientation turns {a, b, c, d} into {a, d, c, b} and {a, b, c} into {a, c, b}.
  const std::size_t numberOfQuads = mesh.Quads.size();
  std::vector<std::uint8_t> flipped(numberOfQuads + mesh.Triangles.size());
  for (std::size_t k = 0; k < numberOfQuads; ++k)
  {
    flipped[k] = mesh.Quads[k][1] != merged.Quads[k][1] ? 1 : 0;
  }
  for (std::size_t k = 0; k < mesh.Triangles.size(); ++k)
  {
    flipped[numberOfQuads + k] = mesh.Triangles[k][1] != merged.Triangles[k][1] ? 1 : 0;
  }
  std::vector<Quad>().swap(merged.Quads);
  std::vector<Triangle>().swap(merged.Triangles);
  return flipped;
}

std::vector<double> DesiredSizes(const PieceSmoothingOptions& options, MergedMesh& merged,
  const std::function<std::vector<double>(int rings)>& ownSize, std::string& description,
  bool& given)
{
  given = !merged.Size.empty();
  if (given)
  {
    const std::string& name = options.SizeArrayName;
    description = "point array '" + (name.empty() ? std::string("size") : name) + "'";
    return std::move(merged.Size);
  }
  if (options.Size == SizeSource::Constant)
  {
    description = "constant " + std::to_string(options.ConstantSize);
    return std::vector<double>(merged.Points.size(), options.ConstantSize);
  }
  const int rings = options.SizeSmoothingRings;
  description = "the mesh's own local size (mean side length at each point, averaged over " +
    std::to_string(rings) + " rings)";
  return ownSize(rings);
}

std::string RunWarning(const SmoothingResult& run, const SmoothingSettings& settings,
  const std::vector<std::uint8_t>& movable)
{
  std::ostringstream text;
  if (run.Aborted)
  {
    text << "smoothing aborted after " << run.Sweeps << " sweeps";
  }
  else if (!run.Converged && !run.StoppedOnQuality && settings.MaximumSweeps > 0 &&
    std::find(movable.begin(), movable.end(), 1) != movable.end())
  {
    text << "not converged after " << run.Sweeps << " sweeps: the largest move is "
         << run.LargestRelativeMove << " of the local size (tolerance " << settings.Tolerance
         << ")";
  }
  return text.str();
}

void FillPieceResults(const MergedMesh& merged, const PieceSmoothingOptions& options,
  const MergedResults& run, std::vector<PieceResult>& results)
{
  for (std::size_t p = 0; p < results.size(); ++p)
  {
    PieceResult& result = results[p];
    const std::vector<Index>& pointOf = merged.PointOf[p];
    result.Points.assign(3 * pointOf.size(), 0.0);
    if (!run.SizeGiven)
    {
      // The points no cell uses have no size: NaN, but the constant where it is one.
      result.DesiredSize.assign(pointOf.size(),
        options.Size == SizeSource::Constant ? options.ConstantSize : std::nan(""));
    }
    for (std::size_t i = 0; i < pointOf.size(); ++i)
    {
      const Index m = pointOf[i];
      if (m < 0)
      {
        continue;
      }
      result.Moved[i] = run.Written[m] ? 1 : 0; // free or sliding, and kept
      if (run.Written[m])
      {
        std::copy_n(run.SmoothedPoint(m).data(), 3, &result.Points[3 * i]);
      }
      if (!result.DesiredSize.empty())
      {
        result.DesiredSize[i] = run.Size[m];
      }
    }
    const std::vector<Index>& quadOf = merged.QuadOf[p];
    const std::vector<Index>& triangleOf = merged.TriangleOf[p];
    const std::size_t pieceCells = quadOf.size() + triangleOf.size();
    result.CellValues.resize(3 * pieceCells);
    result.Flipped.resize(pieceCells);
    for (std::size_t c = 0; c < pieceCells; ++c)
    {
      // The piece's quads, then its triangles, as the merged cells they became.
      const std::size_t k = c < quadOf.size()
        ? static_cast<std::size_t>(quadOf[c])
        : run.NumberOfQuads + static_cast<std::size_t>(triangleOf[c - quadOf.size()]);
      result.CellValues[3 * c] = run.Oddy[k];
      result.CellValues[3 * c + 1] = run.SideSize[k];
      result.CellValues[3 * c + 2] = run.Growth[k];
      result.Flipped[c] = run.Flipped[k];
    }
  }
}
} // namespace ElasticQuad
