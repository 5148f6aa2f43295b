// Writing one piece's output from the run's results (Pipeline/PieceSmoothing.h): the smoothed
// mesh on the filter's port 0 and the quality summary table on its port 1.
#ifndef ElasticQuad_PieceOutput_h
#define ElasticQuad_PieceOutput_h

#include "PieceInput.h"

#include "Pipeline/PieceSmoothing.h"

class vtkPointSet;
class vtkTable;

namespace ElasticQuadPiece
{
/// The input with the moved points (same precision as the input's points; the points that
/// did not move are copied untouched), re-oriented cells where any were flipped, the cell
/// arrays OddyDistortion (the active cell scalars), SideSizeError and GrowthError, the
/// point array DesiredSize when the size was not given, and the field arrays QualitySummary,
/// SizeSource and SweepRanks. A vertex or line cell takes, measure by measure, the largest
/// value of the quads and triangles it touches (NaN values skipped): those at its points
/// for a vertex cell, those with one of its segments as a side for a line cell (the one cell
/// a boundary line borders). One that touches none holds NaN. With an empty Summary (nothing
/// was smoothed) the output is the input. Each part of `result` is freed once written.
void WriteSmoothedMesh(vtkPointSet* input, const InputPiece& piece,
  ElasticQuad::PieceResult& result, const ElasticQuad::RunReport& report, vtkPointSet* output);

/// The quality summary as a table: a string column "Stage" ("input", "output") and one
/// double column per figure named as the QualitySummary components
/// (ElasticQuad::SummaryFigureNames), one row per stage; no rows when nothing was smoothed.
void WriteSummaryTable(const ElasticQuad::RunReport& report, vtkTable* table);
} // namespace ElasticQuadPiece

#endif
