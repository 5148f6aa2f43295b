// Every numeric setting of the filter at absurd values (ROBUSTNESS.md, "Setting ranges"):
// the setter clamps into its documented range (the value read back is inside it) and the run
// gives a finite, valid mesh that is smoother than the input, in bounded time; a NaN, which a
// clamp lets through, is an error naming the setting, with an empty output.
#include "FilterTestUtilities.h"
#include "vtkElasticQuadSmoother.h"

#include <gtest/gtest.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace
{
using Filter = vtkElasticQuadSmoother;

// One setting: how to set and read it, its clamp range, the other settings it needs to have
// an effect at all, and whether a run must still smooth the mesh at every clamped value.
struct Setting
{
  const char* Name;
  std::function<void(Filter*, double)> Set;
  std::function<double(Filter*)> Get;
  std::function<double(Filter*)> Minimum;
  std::function<double(Filter*)> Maximum;
  std::function<void(Filter*)> Context;
  bool Real;
  /// false where a value in range legitimately leaves the mesh as it is (0 sweeps; a constant
  /// size 1e299 times the mesh's, where every side wants to grow alike).
  std::function<bool(double)> MustSmooth;
};

#define ELASTICQUAD_SETTING(name, type, context, mustSmooth)                                     \
  Setting                                                                                         \
  {                                                                                               \
    #name, [](Filter* f, double v) { f->Set##name(static_cast<type>(v)); },                      \
      [](Filter* f) { return static_cast<double>(f->Get##name()); },                             \
      [](Filter* f) { return static_cast<double>(f->Get##name##MinValue()); },                   \
      [](Filter* f) { return static_cast<double>(f->Get##name##MaxValue()); }, context,          \
      std::is_floating_point<type>::value, mustSmooth                                            \
  }

const auto Nothing = [](Filter*) {};
const auto Always = [](double) { return true; };

std::vector<Setting> Settings()
{
  return {
    ELASTICQUAD_SETTING(Method, int, Nothing, Always),
    ELASTICQUAD_SETTING(SizeSource, int, Nothing, Always),
    ELASTICQUAD_SETTING(SizeSmoothingRings, int, [](Filter* f) { f->SetSizeSourceToMesh(); },
      Always),
    ELASTICQUAD_SETTING(ConstantSize, double, [](Filter* f) { f->SetSizeSourceToConstant(); },
      [](double) { return false; }),
    ELASTICQUAD_SETTING(SweepMode, int, Nothing, Always),
    ELASTICQUAD_SETTING(RelaxationFactor, double, [](Filter* f) { f->SetSweepModeToJacobi(); },
      Always),
    ELASTICQUAD_SETTING(MaximumNumberOfSweeps, int, Nothing, [](double v) { return v >= 1; }),
    ELASTICQUAD_SETTING(ConvergenceTolerance, double, Nothing, Always),
    ELASTICQUAD_SETTING(QualityPatience, int, Nothing, Always),
    ELASTICQUAD_SETTING(FeatureAngle, double, [](Filter* f) { f->BoundarySlidingOn(); }, Always),
    ELASTICQUAD_SETTING(ShapePhaseSweeps, int, Nothing, Always),
    ELASTICQUAD_SETTING(ShapePhaseThreshold, double,
      [](Filter* f) { f->SetShapePhaseSweeps(5); }, Always),
    ELASTICQUAD_SETTING(SideStiffnessC, double, Nothing, Always),
    ELASTICQUAD_SETTING(SideStiffnessD, double, Nothing, Always),
    ELASTICQUAD_SETTING(DiagonalWeight, double, Nothing, Always),
    ELASTICQUAD_SETTING(DiagonalShapeWeight, double, Nothing, Always),
    ELASTICQUAD_SETTING(DiagonalShapeExponent, double,
      [](Filter* f) { f->SetDiagonalShapeWeight(1.0); }, Always),
    ELASTICQUAD_SETTING(DiagonalJacobian, int, Nothing, Always),
    ELASTICQUAD_SETTING(MaximumNewtonIterations, int, Nothing, Always),
    ELASTICQUAD_SETTING(NewtonResidualTolerance, double, Nothing, Always),
    ELASTICQUAD_SETTING(NewtonStepTolerance, double, Nothing, Always),
    ELASTICQUAD_SETTING(DistortionBound, double, Nothing, Always),
    ELASTICQUAD_SETTING(NumberOfThreads, int, Nothing, Always),
  };
}
#undef ELASTICQUAD_SETTING

std::vector<double> AbsurdValues(bool real)
{
  if (!real)
  {
    return { static_cast<double>(INT_MIN), -1.0, 0.0, 1.0, static_cast<double>(INT_MAX) };
  }
  const double infinity = std::numeric_limits<double>::infinity();
  return { 1e300, -1e300, 0.0, -1.0, infinity, -infinity, 2147483647.0, 1e20,
    std::numeric_limits<double>::denorm_min() };
}

std::string Label(const Setting& setting, double value)
{
  std::ostringstream label;
  label << setting.Name << " = " << value;
  return label.str();
}
} // namespace

TEST(SettingRanges, AbsurdValuesAreClampedAndStillSmooth)
{
  const auto input = MakeGrid(6, 6, 0.3);
  // (row 0 of QualitySummary is the input's)
  const double inputDistortion = Summary(Smooth(input).Output, 0, "MeanOddyDistortion");
  ASSERT_GT(inputDistortion, 0.0);
  for (const Setting& setting : Settings())
  {
    for (const double value : AbsurdValues(setting.Real))
    {
      SCOPED_TRACE(Label(setting, value));
      vtkNew<Filter> probe;
      setting.Set(probe, value);
      const double used = setting.Get(probe);
      EXPECT_TRUE(used >= setting.Minimum(probe) && used <= setting.Maximum(probe))
        << "read back " << used << ", range " << setting.Minimum(probe) << " .. "
        << setting.Maximum(probe);

      const auto start = std::chrono::steady_clock::now();
      const Outcome outcome = Smooth(input, [&](Filter* f) {
        setting.Context(f);
        setting.Set(f, value);
      });
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LT(seconds, 60.0);
      ASSERT_TRUE(outcome.Errors.empty()) << outcome.Errors.front();
      vtkPolyData* output = outcome.Output;
      ASSERT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints());
      for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
      {
        double p[3];
        output->GetPoint(v, p);
        ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
          << "point " << v;
      }
      EXPECT_EQ(CountInvertedQuads(output), 0);
      vtkNew<Filter> asRun;
      setting.Context(asRun);
      if (!asRun->GetBoundarySliding())
      {
        EXPECT_TRUE(SamePointsBitwise(input, output, BoundaryPoints(input)));
      }
      const double distortion = Summary(output, 1, "MeanOddyDistortion");
      EXPECT_TRUE(std::isfinite(distortion));
      if (setting.MustSmooth(used))
      {
        EXPECT_LT(distortion, 0.5 * inputDistortion)
          << "the run did not smooth the mesh (mean Oddy distortion " << inputDistortion
          << " -> " << distortion << ")";
      }
    }
  }
}

TEST(SettingRanges, NaNIsAnErrorNamingTheSetting)
{
  const auto input = MakeGrid(4, 4, 0.3);
  for (const Setting& setting : Settings())
  {
    if (!setting.Real)
    {
      continue;
    }
    SCOPED_TRACE(setting.Name);
    const Outcome outcome = Smooth(input, [&](Filter* f) {
      setting.Context(f);
      setting.Set(f, std::numeric_limits<double>::quiet_NaN());
    });
    ASSERT_EQ(outcome.Errors.size(), 1u);
    EXPECT_NE(outcome.Errors[0].find(std::string("the setting ") + setting.Name + " is nan"),
      std::string::npos)
      << outcome.Errors[0];
    EXPECT_NE(outcome.Errors[0].find("expected a number"), std::string::npos)
      << outcome.Errors[0];
    EXPECT_EQ(outcome.Output->GetNumberOfPoints(), 0);
  }
}
