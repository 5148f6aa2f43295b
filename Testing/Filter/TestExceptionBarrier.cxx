// No exception leaves the filter: one thrown in a vtkSMPTools worker reaches the calling
// thread (instead of std::terminate), and RequestData turns any exception, a real
// std::bad_alloc above all, into one error and an empty output.
#include "ElasticQuadSMPFor.h"
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkGenericDataArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifndef __has_feature
#define __has_feature(x) 0
#endif
#if defined(__SANITIZE_ADDRESS__) || __has_feature(address_sanitizer) || \
  defined(ELASTICQUAD_TEST_ASAN_RUNTIME)
#define ELASTICQUAD_TEST_UNDER_ASAN 1
#else
#define ELASTICQUAD_TEST_UNDER_ASAN 0
#endif

namespace
{
// A real exception from a library call, with no allocation (so also under AddressSanitizer):
// std::vector refuses a length above max_size() with std::length_error.
void ThrowLengthError()
{
  std::vector<double> tooLong(std::numeric_limits<std::size_t>::max() / 2);
  (void)tooLong;
}

TEST(SMPFor, AnExceptionInAWorkerReachesTheCallingThread)
{
  // Two STDThread workers run every range of a 1000-long loop; the range holding index 500
  // throws. Without the adapter's catch, the exception reaches the worker thread's entry
  // point and std::terminate() ends this test program.
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> thrownOnAWorker{ false };
  std::atomic<int> running{ 0 };
  std::atomic<int> runningAtReturn{ -1 };
  bool caught = false;
  std::string what;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false }, [&]() {
    ASSERT_STREQ(vtkSMPTools::GetBackend(), "STDThread");
    try
    {
      ElasticQuadSMP::For<int>(1000, [&](int begin, int end) {
        ++running;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (begin <= 500 && 500 < end)
        {
          thrownOnAWorker = std::this_thread::get_id() != caller;
          --running;
          ThrowLengthError();
        }
        --running;
      });
    }
    catch (const std::length_error& error)
    {
      caught = true;
      what = error.what();
      runningAtReturn = running.load();
    }
  });
  EXPECT_TRUE(caught) << "the worker's std::length_error did not reach the caller";
  EXPECT_TRUE(thrownOnAWorker) << "the throwing range ran on the calling thread";
  EXPECT_EQ(runningAtReturn, 0) << "the exception was rethrown while ranges still ran";
  EXPECT_FALSE(what.empty());
}

TEST(SMPFor, OnlyTheFirstOfSeveralExceptionsIsRethrownAndLaterRangesAreSkipped)
{
  std::atomic<int> calls{ 0 };
  int caught = 0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false }, [&]() {
    try
    {
      ElasticQuadSMP::For<int>(100000, [&](int, int) {
        ++calls;
        throw std::runtime_error("every range fails");
      });
    }
    catch (const std::runtime_error&)
    {
      ++caught;
    }
  });
  EXPECT_EQ(caught, 1);
  // Each of the two workers may have entered one range before it saw a failure (its own
  // at the latest); the rest of the 8 ranges return without calling the body.
  EXPECT_GE(calls.load(), 1);
  EXPECT_LE(calls.load(), 2);
}

TEST(SMPFor, WithoutExceptionsEveryIndexRunsOnceOnEveryBackend)
{
  for (const char* backend : { "Sequential", "STDThread" })
  {
    std::vector<int> hits(777, 0);
    std::mutex hitsMutex;
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, backend, false }, [&]() {
      ElasticQuadSMP::For<int>(777, [&](int begin, int end) {
        const std::lock_guard<std::mutex> lock(hitsMutex);
        for (int i = begin; i < end; ++i)
        {
          ++hits[i];
        }
      });
      ElasticQuadSMP::For<int>(0, [&](int, int) { ADD_FAILURE() << "called for n = 0"; });
    });
    EXPECT_EQ(std::set<int>(hits.begin(), hits.end()), std::set<int>{ 1 }) << backend;
  }
}

// A read-only array computed on the fly, taking no memory whatever its length (as a
// memory-mapped or implicit array of a pipeline would): point v of a 3-component array sits
// on a lattice (v % 1024, v / 1024, 0); a 1-component array holds 1 everywhere.
class LatticeArray : public vtkGenericDataArray<LatticeArray, double>
{
  using GenericBase = vtkGenericDataArray<LatticeArray, double>;

public:
  vtkTypeMacro(LatticeArray, GenericBase);
  static LatticeArray* New() { VTK_STANDARD_NEW_BODY(LatticeArray); }

  double GetValue(vtkIdType valueIdx) const
  {
    const int components = this->NumberOfComponents;
    return this->GetTypedComponent(valueIdx / components, valueIdx % components);
  }
  void SetValue(vtkIdType, double) {}
  void GetTypedTuple(vtkIdType tupleIdx, double* tuple) const
  {
    for (int c = 0; c < this->NumberOfComponents; ++c)
    {
      tuple[c] = this->GetTypedComponent(tupleIdx, c);
    }
  }
  void SetTypedTuple(vtkIdType, const double*) {}
  double GetTypedComponent(vtkIdType tupleIdx, int comp) const
  {
    if (this->NumberOfComponents == 1)
    {
      return 1.0;
    }
    return comp == 0 ? static_cast<double>(tupleIdx % 1024)
                     : comp == 1 ? static_cast<double>(tupleIdx / 1024) : 0.0;
  }
  void SetTypedComponent(vtkIdType, int, double) {}

protected:
  LatticeArray() = default;
  ~LatticeArray() override = default;
  bool AllocateTuples(vtkIdType) { return true; }
  bool ReallocateTuples(vtkIdType) { return true; }

private:
  friend class vtkGenericDataArray<LatticeArray, double>;
  LatticeArray(const LatticeArray&) = delete;
  void operator=(const LatticeArray&) = delete;
};

// The address space this process maps now, in bytes (VmSize of /proc/self/status).
rlim_t MappedBytes()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmSize:")
    {
      unsigned long long kilobytes = 0;
      status >> kilobytes;
      return static_cast<rlim_t>(kilobytes) * 1024;
    }
    status.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

// Lowers RLIMIT_AS to what is mapped now plus `headroom` for its lifetime; the old limit
// comes back in the destructor, also when the code under test throws past the test.
class AddressSpaceLimit
{
public:
  explicit AddressSpaceLimit(rlim_t headroom)
  {
    this->Valid = getrlimit(RLIMIT_AS, &this->Old) == 0;
    const rlim_t mapped = MappedBytes();
    if (!this->Valid || mapped == 0)
    {
      this->Valid = false;
      return;
    }
    rlimit lowered = this->Old;
    lowered.rlim_cur = mapped + headroom;
    if (this->Old.rlim_max != RLIM_INFINITY && lowered.rlim_cur > this->Old.rlim_max)
    {
      lowered.rlim_cur = this->Old.rlim_max;
    }
    this->Valid = setrlimit(RLIMIT_AS, &lowered) == 0;
  }
  ~AddressSpaceLimit()
  {
    if (this->Valid)
    {
      setrlimit(RLIMIT_AS, &this->Old);
    }
  }
  bool Valid = false;

private:
  rlimit Old{};
};

TEST(ExceptionBarrier, OutOfMemoryIsAnErrorAndAnEmptyOutputNotAnException)
{
#if ELASTICQUAD_TEST_UNDER_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space up front and "
                  "reports a failed allocation itself, so an address-space limit cannot "
                  "make the smoother's allocations throw std::bad_alloc under it";
#else
  // 2^30 points (on the fly, no memory) and two quads: the filter's per-point arrays alone
  // take gigabytes, 24 GB for the 3D points. With the address space limited to what is
  // mapped now plus 256 MB, the first of them fails for real with std::bad_alloc, without
  // touching any memory.
  const vtkIdType numberOfPoints = vtkIdType(1) << 30;
  vtkNew<LatticeArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfPoints);
  vtkNew<LatticeArray> size;
  size->SetName("size");
  size->SetNumberOfComponents(1);
  size->SetNumberOfTuples(numberOfPoints);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkCellArray> quads;
  const vtkIdType first[4] = { 0, 1, 1025, 1024 };
  const vtkIdType second[4] = { 1, 2, 1026, 1025 };
  quads->InsertNextCell(4, first);
  quads->InsertNextCell(4, second);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(quads);
  input->GetPointData()->AddArray(size);
  ASSERT_EQ(input->GetNumberOfPoints(), numberOfPoints);

  vtkNew<MessageRecorder> messages;
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->AddObserver(vtkCommand::ErrorEvent, messages);
  smoother->AddObserver(vtkCommand::WarningEvent, messages);
  smoother->SetInputData(input);
  smoother->SetNumberOfThreads(1);
  smoother->SetMaximumNumberOfSweeps(1);
  int status = -1;
  {
    AddressSpaceLimit limit(256u << 20);
    ASSERT_TRUE(limit.Valid) << "could not lower RLIMIT_AS";
    status = smoother->GetExecutive()->Update(); // before the barrier: std::bad_alloc here
  }
  EXPECT_EQ(status, 0);
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find("out of memory while reading the input (1073741824 "
                                     "points, 2 cells); the output is empty"),
    std::string::npos)
    << messages->Errors[0];
  EXPECT_EQ(smoother->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(smoother->GetOutput()->GetNumberOfCells(), 0);

  // The filter is still usable: the next run on a normal mesh works.
  smoother->SetInputData(MakeGrid(4, 4, 0.2));
  messages->Errors.clear();
  smoother->Update();
  EXPECT_TRUE(messages->Errors.empty());
  EXPECT_EQ(smoother->GetOutput()->GetNumberOfCells(), 16);
#endif
}
} // namespace
