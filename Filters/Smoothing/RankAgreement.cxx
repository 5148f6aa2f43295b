#include "RankAgreement.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace ElasticQuadPiece
{
std::string AgreeOnError(vtkMultiProcessController* controller, const std::string& localError)
{
  const int ranks = controller->GetNumberOfProcesses();
  const int me = controller->GetLocalProcessId();
  int mine = localError.empty() ? ranks : me;
  int lowest = ranks;
  controller->AllReduce(&mine, &lowest, 1, vtkCommunicator::MIN_OP);
  if (lowest == ranks)
  {
    return {};
  }
  // The failed rank's words to every rank: their length, then the characters.
  long length = me == lowest ? static_cast<long>(localError.size()) : 0;
  controller->Broadcast(&length, 1, lowest);
  std::vector<char> text(static_cast<std::size_t>(length) + 1, '\0');
  if (me == lowest)
  {
    localError.copy(text.data(), localError.size());
  }
  if (length > 0)
  {
    controller->Broadcast(text.data(), length, lowest);
  }
  return "rank " + std::to_string(lowest) + ": " + std::string(text.data(), length);
}

void InjectTestFailure(int rank, const char* stage)
{
  // Read at every call, so that one test process can move the failure from stage to stage.
  const char* chosen = std::getenv("ELASTICQUAD_TEST_FAIL");
  if (chosen && std::to_string(rank) + ":" + stage == chosen)
  {
    throw std::runtime_error(
      "injected failure on rank " + std::to_string(rank) + " while " + stage);
  }
}
} // namespace ElasticQuadPiece
