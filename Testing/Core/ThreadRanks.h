// Ranks as threads for the core tests: a RankLink (Base/RankLink.h) over a mailbox of
// point-to-point buffers and one reduction slot per rank, where the filter's
// ControllerRankLink has MPI.
#ifndef ElasticQuad_ThreadRanks_h
#define ElasticQuad_ThreadRanks_h

#include "Base/RankLink.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

namespace ElasticQuadTest
{
using ElasticQuad::RankLink;

// What the linked threads share: a mailbox of point-to-point buffers and one reduction slot
// per rank.
class Hub
{
public:
  explicit Hub(int ranks)
    : Slots(ranks)
  {
  }

  void Post(int from, int to, long sequence, std::vector<double> buffer)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Mail[{ from, to, sequence }] = std::move(buffer);
    ++this->Messages;
    this->Changed.notify_all();
  }

  std::vector<double> Take(int from, int to, long sequence)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const std::tuple<int, int, long> key{ from, to, sequence };
    this->Changed.wait(lock, [&] { return this->Mail.count(key) > 0; });
    std::vector<double> buffer = std::move(this->Mail[key]);
    this->Mail.erase(key);
    return buffer;
  }

  // Every rank's `values` combined in rank order by `combine`, returned to every rank.
  template <typename Combine>
  std::vector<double> Reduce(int rank, const std::vector<double>& values, Combine combine)
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Slots[rank] = values;
    const long generation = this->Generation;
    if (++this->Arrived == static_cast<int>(this->Slots.size()))
    {
      this->Result = this->Slots[0];
      for (std::size_t r = 1; r < this->Slots.size(); ++r)
      {
        for (std::size_t i = 0; i < this->Result.size(); ++i)
        {
          this->Result[i] = combine(this->Result[i], this->Slots[r][i]);
        }
      }
      this->Arrived = 0;
      ++this->Generation;
      this->Changed.notify_all();
    }
    else
    {
      this->Changed.wait(lock, [&] { return this->Generation != generation; });
    }
    return this->Result;
  }

  long Messages = 0;

private:
  std::mutex Mutex;
  std::condition_variable Changed;
  std::map<std::tuple<int, int, long>, std::vector<double>> Mail;
  std::vector<std::vector<double>> Slots;
  std::vector<double> Result;
  int Arrived = 0;
  long Generation = 0;
};

class ThreadLink : public RankLink
{
public:
  ThreadLink(Hub& hub, int rank, int ranks)
    : Shared(hub)
    , Me(rank)
    , Count(ranks)
    , Sent(ranks, 0)
    , Received(ranks, 0)
  {
  }
  int Rank() const override { return this->Me; }
  int NumberOfRanks() const override { return this->Count; }

  void Exchange(const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& receive) override
  {
    for (int r = 0; r < this->Count; ++r)
    {
      if (r != this->Me && !send[r].empty())
      {
        this->Shared.Post(this->Me, r, this->Sent[r]++, send[r]);
      }
    }
    for (int r = 0; r < this->Count; ++r)
    {
      if (r != this->Me && !receive[r].empty())
      {
        std::vector<double> buffer = this->Shared.Take(r, this->Me, this->Received[r]++);
        ASSERT_EQ(buffer.size(), receive[r].size()) << "from rank " << r << " to " << this->Me;
        receive[r] = std::move(buffer);
      }
    }
  }

  void SumOverRanks(std::vector<double>& values) override
  {
    values = this->Shared.Reduce(this->Me, values, [](double a, double b) { return a + b; });
  }

  double MaximumOverRanks(double value) override
  {
    return this->Shared.Reduce(
      this->Me, { value }, [](double a, double b) { return std::max(a, b); })[0];
  }

private:
  Hub& Shared;
  int Me;
  int Count;
  std::vector<long> Sent;
  std::vector<long> Received;
};
} // namespace ElasticQuadTest

#endif
