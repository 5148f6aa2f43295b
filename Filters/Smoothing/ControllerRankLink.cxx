#include "ControllerRankLink.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

namespace ElasticQuadPiece
{
namespace
{
// Apart from the tags of PieceExchange.cxx.
constexpr int SweepPositionsTag = 73200;
} // namespace

ControllerRankLink::ControllerRankLink(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

int ControllerRankLink::Rank() const
{
  return this->Controller->GetLocalProcessId();
}

int ControllerRankLink::NumberOfRanks() const
{
  return this->Controller->GetNumberOfProcesses();
}

void ControllerRankLink::Exchange(
  const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& receive)
{
  const int me = this->Rank();
  for (int other = 0; other < this->NumberOfRanks(); ++other)
  {
    if (other == me)
    {
      continue;
    }
    auto sendTo = [&]() {
      if (!send[other].empty())
      {
        this->Controller->Send(send[other].data(), static_cast<vtkIdType>(send[other].size()),
          other, SweepPositionsTag);
      }
    };
    auto receiveFrom = [&]() {
      if (!receive[other].empty())
      {
        this->Controller->Receive(receive[other].data(),
          static_cast<vtkIdType>(receive[other].size()), other, SweepPositionsTag);
      }
    };
    if (me < other)
    {
      sendTo();
      receiveFrom();
    }
    else
    {
      receiveFrom();
      sendTo();
    }
  }
}

void ControllerRankLink::SumOverRanks(std::vector<double>& values)
{
  if (values.empty())
  {
    return;
  }
  std::vector<double> sums(values.size());
  this->Controller->AllReduce(
    values.data(), sums.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::SUM_OP);
  values.swap(sums);
}

double ControllerRankLink::MaximumOverRanks(double value)
{
  double largest = value;
  this->Controller->AllReduce(&value, &largest, 1, vtkCommunicator::MAX_OP);
  return largest;
}
} // namespace ElasticQuadPiece
