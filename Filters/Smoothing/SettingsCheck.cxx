#include "SettingsCheck.h"

#include "vtkElasticQuadSmoother.h"

#include <sstream>
#include <vector>

namespace ElasticQuadPiece
{
namespace
{
struct RangedSetting
{
  const char* Name;
  double Value;
  double Minimum;
  double Maximum;
};
} // namespace

std::string SettingOutOfRange(vtkElasticQuadSmoother* filter)
{
  // Every real-valued setting with its setter's clamp range (the integers cannot be NaN and
  // are clamped on the way in).
#define ELASTICQUAD_RANGED_SETTING(name)                                                        \
  RangedSetting                                                                                 \
  {                                                                                             \
    #name, filter->Get##name(), filter->Get##name##MinValue(), filter->Get##name##MaxValue()  \
  }
  const std::vector<RangedSetting> settings = { ELASTICQUAD_RANGED_SETTING(RelaxationFactor),
    ELASTICQUAD_RANGED_SETTING(ConvergenceTolerance), ELASTICQUAD_RANGED_SETTING(FeatureAngle),
    ELASTICQUAD_RANGED_SETTING(ShapePhaseThreshold), ELASTICQUAD_RANGED_SETTING(SideStiffnessC),
    ELASTICQUAD_RANGED_SETTING(SideStiffnessD), ELASTICQUAD_RANGED_SETTING(DiagonalWeight),
    ELASTICQUAD_RANGED_SETTING(DiagonalShapeWeight),
    ELASTICQUAD_RANGED_SETTING(DiagonalShapeExponent), ELASTICQUAD_RANGED_SETTING(ShapeEmphasis),
    ELASTICQUAD_RANGED_SETTING(NewtonResidualTolerance),
    ELASTICQUAD_RANGED_SETTING(NewtonStepTolerance),
    ELASTICQUAD_RANGED_SETTING(DistortionBound), ELASTICQUAD_RANGED_SETTING(ConstantSize) };
#undef ELASTICQUAD_RANGED_SETTING
  for (const RangedSetting& setting : settings)
  {
    if (setting.Value >= setting.Minimum && setting.Value <= setting.Maximum)
    {
      continue;
    }
    std::ostringstream message;
    message << "the setting " << setting.Name << " is " << setting.Value
            << ": expected a number ";
    if (setting.Maximum >= VTK_DOUBLE_MAX)
    {
      message << ">= " << setting.Minimum;
    }
    else
    {
      message << "from " << setting.Minimum << " to " << setting.Maximum;
    }
    return message.str();
  }
  return {};
}
} // namespace ElasticQuadPiece
