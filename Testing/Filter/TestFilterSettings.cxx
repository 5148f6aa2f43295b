// The filter's settings and guarantees: thread-count independence, Gauss-Seidel, pinned
// points, any plane, abort, progress, PrintSelf.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkTransform.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <sstream>

namespace
{
vtkSmartPointer<vtkPolyData> Smoothed(vtkPolyData* input, int threads, int mode, int sweeps = 60)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  smoother->SetNumberOfThreads(threads);
  smoother->SetSweepMode(mode);
  smoother->SetMaximumNumberOfSweeps(sweeps);
  smoother->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(smoother->GetOutput());
  return output;
}

TEST(Settings, ParallelSweepsAreIndependentOfThreadCount)
{
  auto input = ReadSampleMesh("rectangle_circle.vtp");
  for (const int mode : { vtkElasticQuadSmoother::JACOBI, vtkElasticQuadSmoother::COLORED_GAUSS_SEIDEL })
  {
    auto one = Smoothed(input, 1, mode);
    for (const int threads : { 2, 3, 8 })
    {
      auto many = Smoothed(input, threads, mode);
      EXPECT_TRUE(SamePointsBitwise(one, many, AllPoints(one)))
        << "mode " << mode << ", " << threads << " threads";
    }
    EXPECT_FALSE(SamePointsBitwise(one, input, AllPoints(one))) << "the mesh must have moved";
  }
}

TEST(Settings, GaussSeidelImprovesAndKeepsTheMeshValid)
{
  auto input = ReadSampleMesh("plate_with_hole.vtp");
  for (const int mode : { vtkElasticQuadSmoother::GAUSS_SEIDEL })
  {
    auto output = Smoothed(input, 0, mode, 1000);
    EXPECT_EQ(CountInvertedQuads(output), 0) << "mode " << mode;
    EXPECT_TRUE(SamePointsBitwise(input, output, BoundaryPoints(input))) << "mode " << mode;
    EXPECT_EQ(Summary(output, 1, "Converged"), 1.0) << "mode " << mode;
    EXPECT_LT(Summary(output, 1, "P99OddyDistortion"), Summary(output, 0, "P99OddyDistortion"));
    std::cout << "[ info ] plate_with_hole, mode " << mode << ": "
              << Summary(output, 1, "Sweeps") << " sweeps\n";
  }
}

TEST(Settings, FullStepJacobiStillNeverInverts)
{
  // The paper's Listing 2 as printed (relaxation 1): it need not settle, but the
  // simultaneous-move safeguard must keep every quad valid.
  auto input = ReadSampleMesh("l_shape.vtp");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  smoother->SetRelaxationFactor(1.0);
  smoother->SetMaximumNumberOfSweeps(100);
  smoother->Update();
  EXPECT_EQ(CountInvertedQuads(smoother->GetOutput()), 0);
  EXPECT_TRUE(SamePointsBitwise(input, smoother->GetOutput(), BoundaryPoints(input)));
}

TEST(Settings, FixedPointsDoNotMove)
{
  auto input = MakeGrid(8, 8, 0.25);
  vtkNew<vtkIntArray> pins;
  pins->SetName("pins");
  pins->SetNumberOfTuples(input->GetNumberOfPoints());
  pins->Fill(0);
  const std::vector<vtkIdType> pinned = { 10, 30, 40 };
  for (const vtkIdType id : pinned)
  {
    pins->SetValue(id, 1);
  }
  input->GetPointData()->AddArray(pins);
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  smoother->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "pins");
  smoother->Update();
  EXPECT_TRUE(SamePointsBitwise(input, smoother->GetOutput(), pinned));
  EXPECT_FALSE(SamePointsBitwise(input, smoother->GetOutput(), { 11 }));
}

// The plugin's array choosers send "None" or "(none)" for "no array": neither may be taken for
// an array name (a mask named so would be missing, an error).
TEST(Settings, TheNoArrayEntriesSelectNoArray)
{
  auto input = ReadSampleMesh("plate_with_hole.vtp");
  vtkNew<vtkElasticQuadSmoother> plain;
  plain->SetInputData(input);
  plain->SetMaximumNumberOfSweeps(20);
  plain->Update();
  for (const char* none : { "None", "(none)" })
  {
    vtkNew<vtkElasticQuadSmoother> smoother;
    smoother->SetInputData(input);
    smoother->SetMaximumNumberOfSweeps(20);
    smoother->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, none);
    smoother->Update();
    ASSERT_EQ(smoother->GetOutput()->GetNumberOfPoints(), input->GetNumberOfPoints()) << none;
    EXPECT_TRUE(SamePointsBitwise(plain->GetOutput(), smoother->GetOutput(),
      AllPoints(input))) << none;
  }
  // "(none)" as the size array under Automatic: the mesh's own size, as for an input without
  // one.
  vtkNew<vtkElasticQuadSmoother> meshSize;
  meshSize->SetInputData(input);
  meshSize->SetMaximumNumberOfSweeps(20);
  meshSize->SetSizeSourceToMesh();
  meshSize->Update();
  vtkNew<vtkElasticQuadSmoother> automatic;
  automatic->SetInputData(input);
  automatic->SetMaximumNumberOfSweeps(20);
  automatic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "(none)");
  automatic->Update();
  ASSERT_EQ(automatic->GetOutput()->GetNumberOfPoints(), input->GetNumberOfPoints());
  EXPECT_TRUE(SamePointsBitwise(meshSize->GetOutput(), automatic->GetOutput(), AllPoints(input)));
}

TEST(Settings, ATiltedPlaneSmoothsLikeTheXYPlane)
{
  auto flat = MakeGrid(6, 5, 0.3);
  vtkNew<vtkTransform> tilt;
  tilt->Translate(3.0, -2.0, 7.0);
  tilt->RotateWXYZ(37.0, 1.0, 2.0, 0.5);
  vtkNew<vtkPoints> tiltedPoints;
  tiltedPoints->SetDataTypeToDouble();
  tilt->TransformPoints(flat->GetPoints(), tiltedPoints);
  auto tilted = vtkSmartPointer<vtkPolyData>::New();
  tilted->DeepCopy(flat);
  tilted->SetPoints(tiltedPoints);

  auto flatOut = Smoothed(flat, 0, vtkElasticQuadSmoother::JACOBI, 30);
  auto tiltedOut = Smoothed(tilted, 0, vtkElasticQuadSmoother::JACOBI, 30);
  ASSERT_EQ(tiltedOut->GetNumberOfPoints(), flat->GetNumberOfPoints());
  for (vtkIdType v = 0; v < flat->GetNumberOfPoints(); ++v)
  {
    double expected[3], got[3];
    tilt->TransformPoint(flatOut->GetPoint(v), expected);
    tiltedOut->GetPoint(v, got);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(got[k], expected[k], 1e-9) << "point " << v;
    }
  }
}

TEST(Settings, AbortStopsAfterTheCurrentSweep)
{
  // VTK's CheckAbort contract: the filter stops at the next check (here, the end of the
  // sweep in progress) and the executive hands downstream an empty output.
  auto input = ReadSampleMesh("rectangle_circle.vtp");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  struct AbortOnFirstProgress : vtkCommand
  {
    static AbortOnFirstProgress* New() { return new AbortOnFirstProgress; }
    void Execute(vtkObject* caller, unsigned long, void* progress) override
    {
      const double value = *static_cast<double*>(progress);
      this->Last = value;
      if (value > 0.0 && value < 1.0)
      {
        ++this->SweepReports;
        vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
      }
    }
    int SweepReports = 0;
    double Last = -1.0;
  };
  vtkNew<AbortOnFirstProgress> abort;
  smoother->AddObserver(vtkCommand::ProgressEvent, abort);
  smoother->Update();
  EXPECT_EQ(abort->SweepReports, 1) << "one sweep, then stop";
  EXPECT_EQ(abort->Last, 1.0) << "an aborted run still ends its progress at 1";
  EXPECT_EQ(smoother->GetOutput()->GetNumberOfCells(), 0);
  smoother->SetAbortExecute(0);
  smoother->RemoveAllObservers();
  smoother->SetMaximumNumberOfSweeps(3);
  smoother->Update();
  EXPECT_EQ(smoother->GetOutput()->GetNumberOfCells(), input->GetNumberOfCells())
    << "runs normally once the abort is cleared";
}

TEST(Settings, ProgressNeverGoesBackAndReachesOne)
{
  auto input = ReadSampleMesh("holdout_channel.vtp");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  std::vector<double> reports;
  struct RecordProgress : vtkCommand
  {
    static RecordProgress* New() { return new RecordProgress; }
    void Execute(vtkObject*, unsigned long, void* progress) override
    {
      this->Reports->push_back(*static_cast<double*>(progress));
    }
    std::vector<double>* Reports = nullptr;
  };
  vtkNew<RecordProgress> record;
  record->Reports = &reports;
  smoother->AddObserver(vtkCommand::ProgressEvent, record);
  smoother->Update();
  ASSERT_GT(reports.size(), 10u);
  for (std::size_t i = 1; i < reports.size(); ++i)
  {
    EXPECT_GE(reports[i], reports[i - 1]) << "report " << i;
  }
  EXPECT_EQ(reports.back(), 1.0);
}

TEST(Settings, ProgressIsNearlyFullWhenTheQualityRuleStops)
{
  // The default run ends on the quality rule's plateau long before the sweep cap or the
  // tolerance: the bar follows the rule, so it is nearly full at its last sweep, not at a
  // few per cent of the cap.
  auto input = ReadSampleMesh("plate_with_hole.vtp");
  vtkNew<vtkElasticQuadSmoother> smoother;
  smoother->SetInputData(input);
  std::vector<double> reports;
  struct RecordProgress : vtkCommand
  {
    static RecordProgress* New() { return new RecordProgress; }
    void Execute(vtkObject*, unsigned long, void* progress) override
    {
      this->Reports->push_back(*static_cast<double*>(progress));
    }
    std::vector<double>* Reports = nullptr;
  };
  vtkNew<RecordProgress> record;
  record->Reports = &reports;
  smoother->AddObserver(vtkCommand::ProgressEvent, record);
  smoother->Update();
  vtkPolyData* output = smoother->GetOutput();
  ASSERT_LT(Summary(output, 1, "Sweeps"), smoother->GetMaximumNumberOfSweeps());
  ASSERT_GT(reports.size(), 2u);
  EXPECT_EQ(reports.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
  // The report of the last sweep: the largest below 1 (the end of the run reports 1).
  const auto lastSweep = std::find(reports.begin(), reports.end(), 1.0);
  ASSERT_NE(lastSweep, reports.begin());
  EXPECT_GE(*(lastSweep - 1), 0.9);
}

TEST(Settings, PrintSelfShowsEverySetting)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  std::ostringstream printed;
  smoother->Print(printed);
  for (const char* name : { "Method", "SweepMode", "RelaxationFactor", "MaximumNumberOfSweeps",
         "ConvergenceTolerance", "QualityPatience", "OscillationDamping", "SideStiffnessC", "SideStiffnessD",
         "DiagonalWeight",
         "DiagonalRescaling", "DiagonalJacobian", "MaximumNewtonIterations",
         "NewtonResidualTolerance", "NewtonStepTolerance", "DistortionBound", "NumberOfThreads" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}

TEST(Settings, QualitySummaryComponentsAreNamed)
{
  auto output = Smoothed(MakeGrid(3, 3, 0.1), 0, vtkElasticQuadSmoother::JACOBI);
  for (int c = 0; c < vtkElasticQuadSmoother::GetQualitySummaryNumberOfComponents(); ++c)
  {
    const char* name = vtkElasticQuadSmoother::GetQualitySummaryComponentName(c);
    ASSERT_NE(name, nullptr);
    EXPECT_FALSE(std::isnan(Summary(output, 1, name))) << name;
  }
}
} // namespace

namespace
{
std::string Printed(vtkElasticQuadSmoother* smoother)
{
  std::ostringstream out;
  smoother->Print(out);
  return out.str();
}

std::vector<std::string> LinesOf(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    if (line.find("Modified Time") == std::string::npos) // Modified() moves it
    {
      lines.push_back(line);
    }
  }
  return lines;
}
} // namespace

TEST(Settings, PaperPresetTurnsOffExactlyTheAdditions)
{
  vtkNew<vtkElasticQuadSmoother> smoother;
  // Non-default values everywhere the preset acts, so "off" is visible.
  smoother->SetDistortionBound(3.0);
  smoother->SetQualityPatience(7);
  smoother->SetDiagonalShapeWeight(0.2);
  smoother->SetShapePhaseSweeps(5);
  EXPECT_EQ(smoother->GetEffectiveShapePhaseSweeps(), 5);
  EXPECT_EQ(smoother->GetEffectiveDistortionBound(), 3.0);
  EXPECT_TRUE(smoother->GetEffectiveOscillationDamping());
  EXPECT_EQ(smoother->GetEffectiveQualityPatience(), 7);
  EXPECT_TRUE(smoother->GetEffectiveUntangling());
  EXPECT_EQ(smoother->GetEffectiveDiagonalShapeWeight(), 0.2);
  EXPECT_EQ(smoother->GetEffectiveDiagonalShapeExponent(), 2.0);
  const std::vector<std::string> before = LinesOf(Printed(smoother));

  smoother->PaperPresetOn();
  EXPECT_EQ(smoother->GetEffectiveDistortionBound(), VTK_DOUBLE_MAX);
  EXPECT_FALSE(smoother->GetEffectiveOscillationDamping());
  EXPECT_EQ(smoother->GetEffectiveQualityPatience(), 0);
  EXPECT_FALSE(smoother->GetEffectiveUntangling());
  EXPECT_EQ(smoother->GetEffectiveDiagonalShapeWeight(), 0.0);
  EXPECT_EQ(smoother->GetEffectiveDiagonalShapeExponent(), 1.0);
  EXPECT_EQ(smoother->GetEffectiveShapePhaseSweeps(), 0);
  // The properties keep their own values: of every printed setting only PaperPreset changed.
  const std::vector<std::string> after = LinesOf(Printed(smoother));
  ASSERT_EQ(before.size(), after.size());
  std::vector<std::string> changed;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if (before[i] != after[i])
    {
      changed.push_back(after[i]);
    }
  }
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_NE(changed[0].find("PaperPreset: On"), std::string::npos) << changed[0];
  smoother->PaperPresetOff();
  EXPECT_EQ(smoother->GetEffectiveDistortionBound(), 3.0);
  EXPECT_EQ(smoother->GetEffectiveQualityPatience(), 7);
  EXPECT_EQ(smoother->GetEffectiveDiagonalShapeWeight(), 0.2);
}

TEST(Settings, PaperPresetRunsAsTheAdditionsSwitchedOffByHand)
{
  // A rough grid, where the guard, the damping, the quality stop, the stiffness law and the
  // shape phase all
  // change the result: the preset's output equals the one with each turned off by hand, bit
  // for bit, and the other settings (here m_d and the sweep cap) still apply.
  auto input = MakeGrid(12, 12, 0.35, 11);
  auto run = [&](const std::function<void(vtkElasticQuadSmoother*)>& setup) {
    vtkNew<vtkElasticQuadSmoother> smoother;
    smoother->SetInputData(input);
    smoother->SetMaximumNumberOfSweeps(80);
    smoother->SetDiagonalWeight(0.8);
    smoother->SetDiagonalShapeWeight(0.5);
    smoother->SetShapePhaseSweeps(5);
    setup(smoother);
    smoother->Update();
    auto output = vtkSmartPointer<vtkPolyData>::New();
    output->DeepCopy(smoother->GetOutput());
    return output;
  };
  auto preset = run([](vtkElasticQuadSmoother* s) { s->PaperPresetOn(); });
  auto byHand = run([](vtkElasticQuadSmoother* s) {
    s->SetDistortionBound(VTK_DOUBLE_MAX);
    s->OscillationDampingOff();
    s->SetQualityPatience(0);
    s->UntanglingOff();
    s->GlobalPredictorOff();
    s->SetDiagonalShapeWeight(0.0);
    s->SetDiagonalShapeExponent(1.0);
    s->SetShapePhaseSweeps(0);
  });
  auto defaults = run([](vtkElasticQuadSmoother*) {});
  EXPECT_TRUE(SamePointsBitwise(preset, byHand, AllPoints(preset)));
  EXPECT_FALSE(SamePointsBitwise(preset, defaults, AllPoints(preset)));
  EXPECT_EQ(Summary(preset, 1, "Sweeps"), Summary(byHand, 1, "Sweeps"));
  EXPECT_EQ(CountInvertedQuads(preset), 0);
}

// The default since issue 26 (m_d 0.5, p 2, the shape phase's 20 sweeps) is the setting issue
// 18 measured best under the old law m_d D + 1 + m_s D^p, m_d 0, m_s 0.5, p 2: its stiffness
// 0.5 D^2 + 1 is now (m_d + m_s) D^p + 1 with m_d 0, m_s 0.5 too, to the bit. And the
// default differs from the paper's law (p = 1) and from the run without the phase.
TEST(Settings, TheDefaultIsTheSettingMeasuredInIssue18)
{
  auto input = ReadSampleMesh("l_shape.vtp");
  auto run = [&](const std::function<void(vtkElasticQuadSmoother*)>& setup) {
    vtkNew<vtkElasticQuadSmoother> smoother;
    smoother->SetInputData(input);
    setup(smoother);
    smoother->Update();
    auto output = vtkSmartPointer<vtkPolyData>::New();
    output->DeepCopy(smoother->GetOutput());
    return output;
  };
  auto defaults = run([](vtkElasticQuadSmoother* s) {
    EXPECT_EQ(s->GetDiagonalWeight(), 0.5);
    EXPECT_EQ(s->GetShapeEmphasis(), 0.5);
    EXPECT_EQ(s->GetEffectiveDiagonalShapeWeight(), 0.0);
    EXPECT_EQ(s->GetEffectiveDiagonalShapeExponent(), 2.0);
    EXPECT_EQ(s->GetEffectiveShapePhaseSweeps(), 20);
    EXPECT_EQ(s->GetEffectiveShapePhaseThreshold(), 0.5);
    EXPECT_EQ(s->GetEffectiveShapePhaseErrorAllowance(), 0.0);
  });
  auto measured = run([](vtkElasticQuadSmoother* s) {
    s->SetDiagonalWeight(0.0);
    s->SetDiagonalShapeWeight(0.5);
    s->SetDiagonalShapeExponent(2.0);
    s->SetShapePhaseSweeps(20);
    s->SetShapePhaseThreshold(0.5);
  });
  auto paperLaw = run([](vtkElasticQuadSmoother* s) { s->SetDiagonalShapeExponent(1.0); });
  auto noPhase = run([](vtkElasticQuadSmoother* s) { s->SetShapePhaseSweeps(0); });
  EXPECT_TRUE(SamePointsBitwise(defaults, measured, AllPoints(defaults)));
  EXPECT_FALSE(SamePointsBitwise(defaults, paperLaw, AllPoints(defaults)));
  EXPECT_FALSE(SamePointsBitwise(defaults, noPhase, AllPoints(defaults)));
  EXPECT_LT(Summary(defaults, 1, "P99OddyDistortion"), Summary(paperLaw, 1, "P99OddyDistortion"));
}

TEST(Settings, DiagonalShapeTermLowersTheWorstDistortion)
{
  // m_s adds to m_d and puts more force on the worst quads: on a rough graded sample mesh the
  // p99 Oddy distortion falls, no cell inverts, the boundary stays. The sweeps alone, without
  // the global predictor: with it the runs stop after 16-17 sweeps instead of 34-37 and the
  // fall is 8.8 % (0.922 against 1.011), not the more than 10 % asked here of the sweeps.
  auto input = ReadSampleMesh("l_shape.vtp");
  auto run = [&](double shapeWeight) {
    vtkNew<vtkElasticQuadSmoother> smoother;
    smoother->SetInputData(input);
    smoother->GlobalPredictorOff();
    smoother->SetDiagonalShapeWeight(shapeWeight);
    smoother->Update();
    auto output = vtkSmartPointer<vtkPolyData>::New();
    output->DeepCopy(smoother->GetOutput());
    return output;
  };
  auto plain = run(0.0), shaped = run(0.5);
  EXPECT_LT(Summary(shaped, 1, "P99OddyDistortion"), 0.9 * Summary(plain, 1, "P99OddyDistortion"));
  EXPECT_EQ(CountInvertedQuads(shaped), 0);
  EXPECT_TRUE(SamePointsBitwise(input, shaped, BoundaryPoints(input)));
}
