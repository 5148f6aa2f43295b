// The processes of a distributed run as the sweeps see them (Solve/SweepPartition.h): a rank
// number, point-to-point buffers and two reductions. The VTK filter adapts its
// vtkMultiProcessController to this; the core's tests link threads. Every rank makes the same
// calls in the same order.
#ifndef ElasticQuad_RankLink_h
#define ElasticQuad_RankLink_h

#include "Base/Geometry.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace ElasticQuad
{
class RankLink
{
public:
  virtual ~RankLink() = default;
  virtual int Rank() const = 0;
  virtual int NumberOfRanks() const = 0;
  /// Sends send[r] to every other rank r and receives receive[r] from it; each receive
  /// buffer comes sized to what rank r sends (both sides know the lengths), and an empty
  /// buffer either way is no message.
  virtual void Exchange(
    const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& receive) = 0;
  /// Replaces every value by its sum over the ranks. The sweeps give each value on one rank
  /// only (0 elsewhere), so the sum is exact in any order.
  virtual void SumOverRanks(std::vector<double>& values) = 0;
  virtual double MaximumOverRanks(double value) = 0;
};

/// What a rank throws when it stops because another rank failed (that rank throws its own
/// error): a caller that collects the ranks' errors counts this one as no error of its own.
class AnotherRankFailed : public std::runtime_error
{
public:
  AnotherRankFailed()
    : std::runtime_error("another rank failed during the shared sweeps")
  {
  }
};

/// The even split of `count` items (the vertices, in order) over `ranks`: the rank of item i.
inline int ShareOwner(std::int64_t item, int ranks, std::int64_t count)
{
  return static_cast<int>(item * ranks / count);
}
} // namespace ElasticQuad

#endif
