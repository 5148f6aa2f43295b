// The backend the smoothing runs on: STDThread unless the user chose one with
// VTK_SMP_BACKEND_IN_USE, and then that one, Sequential included. Checked inside the run
// (a ProgressEvent observer runs inside the filter's vtkSMPTools::LocalScope), so a filter
// that ignored the choice, as one once forced STDThread over a chosen Sequential, fails.
//
// ctest runs this test three times (Testing/Filter/CMakeLists.txt): as discovered, with
// VTK_SMP_BACKEND_IN_USE=Sequential and with the variable unset. The variable is read before
// the first use of vtkSMPTools, as a user's environment would be.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace
{
struct Recorded
{
  std::vector<std::string> Backends; ///< vtkSMPTools::GetBackend() at each sweep's progress
};

void RecordBackend(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const double progress = *static_cast<double*>(callData);
  if (progress > 0.0 && progress < 1.0) // 0 and 1 come from the executive, outside the run
  {
    static_cast<Recorded*>(clientData)->Backends.emplace_back(vtkSMPTools::GetBackend());
  }
}

TEST(SMPBackend, TheRunUsesTheChosenBackendOrElseSTDThread)
{
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const std::string expected = (chosen && *chosen) ? chosen : "STDThread";
  const std::string before = vtkSMPTools::GetBackend();

  Recorded recorded;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(RecordBackend);
  observer->SetClientData(&recorded);
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->AddObserver(vtkCommand::ProgressEvent, observer);
  vtkNew<MessageRecorder> messages; // "not converged after 3 sweeps": expected, kept quiet
  smoother->AddObserver(vtkCommand::WarningEvent, messages);
  smoother->AddObserver(vtkCommand::ErrorEvent, messages);
  smoother->SetInputData(MakeGrid(6, 6, 0.25));
  smoother->SetNumberOfThreads(2);
  smoother->SetMaximumNumberOfSweeps(3);
  smoother->SetConvergenceTolerance(0.0);
  smoother->Update();

  EXPECT_TRUE(messages->Errors.empty());
  ASSERT_FALSE(recorded.Backends.empty()) << "no progress report during the sweeps";
  for (const std::string& backend : recorded.Backends)
  {
    EXPECT_EQ(backend, expected) << "VTK_SMP_BACKEND_IN_USE=" << (chosen ? chosen : "(unset)");
  }
  EXPECT_EQ(vtkSMPTools::GetBackend(), before) << "the run must not change the backend";
}
} // namespace
