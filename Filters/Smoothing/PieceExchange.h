// A distributed run's messages: every rank's piece to rank 0, which merges them
// (Mesh/MergePieces.h) and prepares the mesh; the prepared mesh to every rank when the ranks
// share the sweeps (Solve/SweepPartition.h); each rank's share of the result back. Sent
// through the vtkMultiProcessController the filter was given (ParaView's: MPI under pvserver,
// pvbatch).
#ifndef ElasticQuad_PieceExchange_h
#define ElasticQuad_PieceExchange_h

#include "PieceInput.h"

#include "Mesh/QuadMesh.h"
#include "Pipeline/PieceSmoothing.h"
#include "Solve/SmoothingSettings.h"

#include <string>
#include <vector>

class vtkMultiProcessController;

namespace ElasticQuadPiece
{
/// What every rank needs to share the sweeps: the mesh, inputs and settings of SmoothMesh as
/// rank 0 prepared them (merged, canonically numbered, oriented, sized).
struct SweepJob
{
  ElasticQuad::QuadMesh Mesh;
  std::vector<ElasticQuad::Vector2> Positions;
  std::vector<double> Size;
  std::vector<std::uint8_t> Movable;
  ElasticQuad::SmoothingSettings Settings;
};

/// Rank 0 receives every rank's piece (its own moved in first), each rank's error ("" when
/// its piece was read fine) and the point type of the first piece with quads; the other
/// ranks send theirs and get nothing back here.
void GatherPieces(vtkMultiProcessController* controller, InputPiece& local,
  const std::string& localError, std::vector<ElasticQuad::MeshPiece>& pieces,
  std::vector<std::string>& errors, int& pointType);

/// Rank 0, once per run: tells every rank whether the sweeps are shared and, when `mesh` is
/// given, broadcasts the job. Every other rank calls ReceiveSweepJob once, after
/// GatherPieces: true when a job came (then in `job`).
void BroadcastSweepJob(vtkMultiProcessController* controller, const ElasticQuad::QuadMesh* mesh,
  const std::vector<ElasticQuad::Vector2>& positions, const std::vector<double>& size,
  const std::vector<std::uint8_t>& movable, const ElasticQuad::SmoothingSettings& settings);
/// `announced` is set as soon as rank 0's header says whether a job comes, so a caller that
/// catches an exception from the rest still knows it (the ranks then vote on the job).
bool ReceiveSweepJob(vtkMultiProcessController* controller, SweepJob& job, bool& announced);

/// Rank 0: sends rank r its results[r] and the run's report, or to every rank the error that
/// stopped the run.
void SendResults(vtkMultiProcessController* controller,
  std::vector<ElasticQuad::PieceResult>& results, const ElasticQuad::RunReport& report,
  const std::string& error);

/// Ranks other than 0: receives what SendResults sent; returns the error ("" on success).
std::string ReceiveResult(vtkMultiProcessController* controller,
  ElasticQuad::PieceResult& result, ElasticQuad::RunReport& report);
} // namespace ElasticQuadPiece

#endif
