// Internal to the ElasticQuad::Smoothing module (not wrapped, not installed): the core's
// ParallelFor on vtkSMPTools::For, as the filter hands it to the core. In a header of its
// own so the tests can run it directly (SMPFor.* in Testing/Filter/TestExceptionBarrier.cxx).
//
// An exception must never leave a worker: inside an STDThread (or TBB, OpenMP) worker it
// reaches the thread's entry point and std::terminate() ends the whole process (pvserver
// included). Each range therefore runs inside a try block; the first exception is kept, the
// ranges that start after it return at once, and once vtkSMPTools::For has returned (every
// worker is done) that exception is rethrown on the calling thread, where the filter's
// RequestData turns it into an error.
#ifndef ElasticQuadSMPFor_h
#define ElasticQuadSMPFor_h

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>

namespace ElasticQuadSMP
{
/// Runs body(begin, end) over sub-ranges covering [0, n) with vtkSMPTools::For (the backend
/// and thread count of the current vtkSMPTools scope). The first exception a range throws is
/// rethrown here after all ranges are done or skipped.
template <typename IndexType>
void For(IndexType n, const std::function<void(IndexType, IndexType)>& body)
{
  if (n <= 0)
  {
    return;
  }
  std::exception_ptr first;
  std::mutex firstMutex;
  std::atomic<bool> failed{ false };
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) {
    if (failed.load(std::memory_order_relaxed))
    {
      return; // the result is lost anyway: do not spend the time
    }
    try
    {
      body(static_cast<IndexType>(begin), static_cast<IndexType>(end));
    }
    catch (...)
    {
      const std::lock_guard<std::mutex> lock(firstMutex);
      if (!first)
      {
        first = std::current_exception();
      }
      failed.store(true, std::memory_order_relaxed);
    }
  });
  if (first)
  {
    std::rethrow_exception(first);
  }
}
} // namespace ElasticQuadSMP

#endif
