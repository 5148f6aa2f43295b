// A distributed run's two messages: every rank's piece to rank 0, which smooths the merged
// mesh (Mesh/MergePieces.h), and each rank's share of the result back. Sent through the
// vtkMultiProcessController the filter was given (ParaView's: MPI under pvserver, pvbatch).
#ifndef ElasticQuad_PieceExchange_h
#define ElasticQuad_PieceExchange_h

#include "PieceInput.h"

#include <string>
#include <vector>

class vtkMultiProcessController;

namespace ElasticQuadPiece
{
/// What one piece's output takes from the smoothing of the whole mesh.
struct PieceResult
{
  std::vector<std::uint8_t> Moved;   ///< per piece point: it has a new position
  std::vector<double> Points;        ///< 3 per piece point: the new position where Moved
  std::vector<double> DesiredSize;   ///< per piece point when the size was computed, else empty
  /// 3 per piece quad, then per piece triangle: Oddy, side size error, growth error.
  std::vector<double> CellValues;
  std::vector<std::uint8_t> Flipped; ///< per piece quad, then triangle: re-oriented
  std::vector<double> Summary;       ///< the QualitySummary tuples, input then output
  std::string SizeDescription;
};

/// Rank 0 receives every rank's piece (its own moved in first), each rank's error ("" when
/// its piece was read fine) and the point type of the first piece with quads; the other
/// ranks send theirs and get nothing back here.
void GatherPieces(vtkMultiProcessController* controller, InputPiece& local,
  const std::string& localError, std::vector<ElasticQuad::MeshPiece>& pieces,
  std::vector<std::string>& errors, int& pointType);

/// Rank 0: sends rank r its results[r], or to every rank the error that stopped the run.
void SendResults(vtkMultiProcessController* controller, std::vector<PieceResult>& results,
  const std::string& error);

/// Ranks other than 0: receives what SendResults sent; returns the error ("" on success).
std::string ReceiveResult(vtkMultiProcessController* controller, PieceResult& result);
} // namespace ElasticQuadPiece

#endif
