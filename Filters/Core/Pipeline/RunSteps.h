// The steps a planar run and a surface run (Pipeline/SurfaceSmoothing.h) share around their
// sweeps: the re-oriented cells, the desired sizes, the warnings, and what each piece's
// output takes from the run.
#ifndef ElasticQuad_RunSteps_h
#define ElasticQuad_RunSteps_h

#include "Mesh/Orientation.h"
#include "Pipeline/PieceSmoothing.h"

#include <functional>
#include <string>
#include <vector>

namespace ElasticQuad
{
/// The orientation step's warnings (cells re-oriented: clockwise in the plane, against their
/// neighbours on a surface) added to `warnings`, and per cell
/// (quads, then triangles) 1 where the oriented mesh turned the merged cell; the merged
/// cells are freed (they are not needed beyond this).
std::vector<std::uint8_t> NoteReorientation(const OrientationResult& orientation,
  const QuadMesh& mesh, MergedMesh& merged, std::vector<std::string>& warnings,
  bool onSurface = false);

/// The desired sizes: the pieces' own if they gave any (moved out of `merged`), else the
/// constant or `ownSize(rings)`, the mesh's own local size. Sets `description` for the
/// run's report; `given` says whether the pieces gave them.
std::vector<double> DesiredSizes(const PieceSmoothingOptions& options, MergedMesh& merged,
  const std::function<std::vector<double>(int rings)>& ownSize, std::string& description,
  bool& given);

/// The warning a finished run deserves (an abort, the sweep cap), or "".
std::string RunWarning(const SmoothingResult& run, const SmoothingSettings& settings,
  const std::vector<std::uint8_t>& movable);

/// What the run's results are, per merged vertex and cell, for FillPieceResults.
struct MergedResults
{
  const std::vector<double>& Size;
  bool SizeGiven;
  const std::vector<std::uint8_t>& Written; ///< per vertex: the smoothed point is written
  std::function<Vector3(Index)> SmoothedPoint; ///< of a written vertex, in space
  const std::vector<double>& Oddy;     ///< per cell, quads then triangles
  const std::vector<double>& SideSize;
  const std::vector<double>& Growth;
  const std::vector<std::uint8_t>& Flipped;
  std::size_t NumberOfQuads;
};

/// Each piece's share of the results, in its own numbering.
void FillPieceResults(const MergedMesh& merged, const PieceSmoothingOptions& options,
  const MergedResults& run, std::vector<PieceResult>& results);
} // namespace ElasticQuad

#endif
