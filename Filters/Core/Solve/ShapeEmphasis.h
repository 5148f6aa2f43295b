// Shape Emphasis (issue 26; not in the paper): one number from 0 to 1 that walks the trade-off
// between element size and element shape, setting the expert knobs together: the diagonal
// stiffness law's exponent p and extra weight m_s (Elastic/Springs.h), and the final shape
// phase's sweeps, threshold and error allowance (Solve/ShapePhase.h). The mapping and why is
// in docs/method.md ("Shape Emphasis"), its measurements in docs/results.md.
#ifndef ElasticQuad_ShapeEmphasis_h
#define ElasticQuad_ShapeEmphasis_h

#include "Solve/ShapePhase.h"

namespace ElasticQuad
{
/// The emphasis of the default: the setting issue 18 measured best (p 2, m_s 0, 20 sweeps of
/// the shape phase that raises no error, threshold 0.5).
inline constexpr double DefaultShapeEmphasis = 0.5;

/// What an emphasis sets.
struct ShapeEmphasisKnobs
{
  double ShapeWeight = 0.0;   ///< m_s
  double ShapeExponent = 2.0; ///< p
  ShapePhaseSettings Phase;
};

/// The knobs of emphasis e, clamped to [0, 1] (NaN: the default's):
/// - [0, 0.5]: p = 1 + 2e (0: the paper's stiffness), m_s 0, the shape phase's 20 sweeps at
///   threshold 0.5 that raise no error;
/// - (0.5, 1]: p 2, m_s = 2 (e - 0.5) (1 at e = 1), and the phase trades errors for shape:
///   allowance a = 0.1 s / (1 - s) with s = 2 (e - 0.5) (0.025 at e = 0.6, 0.1 at 0.75, 0.9
///   at 0.95, infinity at 1, where the worst distortion alone decides), threshold 0.5,
///   20 + 80 s sweeps.
ShapeEmphasisKnobs ShapeEmphasisSettings(double emphasis);
} // namespace ElasticQuad

#endif
