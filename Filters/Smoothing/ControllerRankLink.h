// The core's RankLink (Base/RankLink.h) over a vtkMultiProcessController: ParaView's MPI
// controller under pvserver and pvbatch.
#ifndef ElasticQuad_ControllerRankLink_h
#define ElasticQuad_ControllerRankLink_h

#include "Base/RankLink.h"

class vtkMultiProcessController;

namespace ElasticQuadPiece
{
class ControllerRankLink : public ElasticQuad::RankLink
{
public:
  explicit ControllerRankLink(vtkMultiProcessController* controller);
  int Rank() const override;
  int NumberOfRanks() const override;
  /// Pairs of ranks exchange in ascending order of the pair, the lower rank sending first, so
  /// blocking sends never wait on each other in a cycle.
  void Exchange(const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& receive) override;
  void SumOverRanks(std::vector<double>& values) override;
  double MaximumOverRanks(double value) override;

private:
  vtkMultiProcessController* Controller;
};
} // namespace ElasticQuadPiece

#endif
