// A distributed run's messages: every rank's piece to rank 0, which merges them
// (Mesh/MergePieces.h) and prepares the mesh; to every other rank its own sub-mesh of the
// prepared mesh when the ranks share the sweeps (Solve/SweepShare.h); each rank's share of
// the result back. Sent
// through the vtkMultiProcessController the filter was given (ParaView's: MPI under pvserver,
// pvbatch).
#ifndef ElasticQuad_PieceExchange_h
#define ElasticQuad_PieceExchange_h

#include "PieceInput.h"

#include "Mesh/QuadMesh.h"
#include "Pipeline/PieceSmoothing.h"
#include "Solve/SmoothingSettings.h"
#include "Solve/SweepShare.h"

#include <string>
#include <vector>

class vtkMultiProcessController;

namespace ElasticQuadPiece
{
/// What a rank other than 0 needs to share the sweeps: its sub-mesh of the mesh rank 0
/// prepared (merged, canonically numbered, oriented, sized), its inputs there, its share and
/// the settings (SmoothMesh with a SweepShare).
struct SweepJob
{
  ElasticQuad::QuadMesh Mesh;
  std::vector<ElasticQuad::Vector2> Positions;
  std::vector<double> Size;
  std::vector<std::uint8_t> Movable;
  ElasticQuad::SmoothingSettings Settings;
  ElasticQuad::SweepShare Share;
};

/// Rank 0 receives every rank's piece (its own moved in first), each rank's error ("" when
/// its piece was read fine) and the point type of the first piece with quads; the other
/// ranks send theirs and get nothing back here.
void GatherPieces(vtkMultiProcessController* controller, InputPiece& local,
  const std::string& localError, std::vector<ElasticQuad::MeshPiece>& pieces,
  std::vector<std::string>& errors, int& pointType);

/// Rank 0, once per run: tells every rank whether the sweeps are shared (`settings` given:
/// then with these settings, and SendSubMeshJob follows to every rank). Every other rank
/// calls ReceiveSweepJob once, after GatherPieces: true when a job came (then in `job`).
void AnnounceSweepJobs(
  vtkMultiProcessController* controller, const ElasticQuad::SmoothingSettings* settings);
/// Rank 0, after AnnounceSweepJobs with settings: rank `rank`'s job (PrepareSubMeshJobs).
void SendSubMeshJob(
  vtkMultiProcessController* controller, int rank, const ElasticQuad::SubMeshJob& job);
/// Rank 0, instead of SendSubMeshJob when it could not make rank `rank`'s job: that rank's
/// ReceiveSweepJob throws AnotherRankFailed (after AnnounceSweepJobs said a job comes), and
/// rank 0 reports its own error in the vote that follows.
void SendNoSubMeshJob(vtkMultiProcessController* controller, int rank);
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
