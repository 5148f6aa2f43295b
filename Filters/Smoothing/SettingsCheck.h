// The check of the filter's own settings that RequestData makes before it reads the input.
#ifndef ElasticQuad_SettingsCheck_h
#define ElasticQuad_SettingsCheck_h

#include <string>

class vtkElasticQuadSmoother;

namespace ElasticQuadPiece
{
/// "" when every real-valued setting lies in the range its setter clamps to, else one message
/// naming the first that does not, e.g. "the setting DiagonalWeight is nan: expected a number
/// from 0 to 1e+06". The setters' vtkSetClampMacro cannot catch a NaN (every comparison with
/// it is false, so it is stored as given), and a NaN turned runs into silent no-ops: a NaN
/// weight, tolerance or exponent made every vertex stay put and the run report convergence.
std::string SettingOutOfRange(vtkElasticQuadSmoother* filter);
} // namespace ElasticQuadPiece

#endif
