// Every setting of a smoothing run, in one record: the per-vertex rule, the sweep mode, the
// stopping rules, the damping, the springs and the per-vertex Newton solve.
#ifndef ElasticQuad_SmoothingSettings_h
#define ElasticQuad_SmoothingSettings_h

#include "Elastic/VertexSolver.h"
#include "Solve/GlobalPredictor.h"
#include "Solve/OscillationDamping.h"
#include "Solve/ShapePhase.h"
#include "Solve/SmoothingMethod.h"
#include "Solve/SweepMode.h"
#include "Untangle/Untangling.h"

namespace ElasticQuad
{
struct SmoothingSettings
{
  /// The per-vertex rule (VertexStep.h). Springs below apply to the elastic method only;
  /// Newton (iteration cap, tolerances, DistortionBound) to the baselines' minimiser and
  /// guard too.
  SmoothingMethod Method = SmoothingMethod::Elastic;
  SweepMode Mode = SweepMode::Jacobi;
  /// Full-step Jacobi (1.0, as the paper prints it) oscillates on graded unstructured meshes;
  /// half steps settle close to the Gauss-Seidel result.
  double RelaxationFactor = 0.5;
  int MaximumSweeps = 1000;
  /// Converged when every vertex's Newton displacement |t| is below this times its size.
  double Tolerance = 1e-4;
  /// The stopping rule on the measured quality (StoppingRule.h; not in the paper): when > 0,
  /// the mesh is measured after every sweep, the best iterate is kept, and the run stops once
  /// the best objective's fall over the last QualityPatience sweeps is at most QualityPlateau
  /// times its whole fall so far; the positions returned are the best iterate's. 0: sweep
  /// until Tolerance, as the paper does.
  int QualityPatience = 0;
  double QualityPlateau = 0.01;
  /// Under-relaxation of vertices that swing back and forth (OscillationDamping.h; not in the
  /// paper, on by default).
  DampingSettings Damping;
  /// Untangle first (Untangle/Untangling.h; not in the paper, on by default): when the input
  /// has inverted cells, SmoothMesh runs the untangling stage before the sweeps. A mesh
  /// without inverted cells is not touched by it.
  bool Untangle = true;
  UntangleSettings Untangling;
  /// The global predictor before the sweeps (GlobalPredictor.h; not in the paper; elastic
  /// method only, off when Enabled is false, the default here: the filter's default comes
  /// from its GlobalPredictor property).
  GlobalPredictorSettings Predictor;
  SpringParameters Springs;
  NewtonSettings Newton;
  /// The final shape phase after the sweeps (ShapePhase.h; not in the paper; off when
  /// ShapePhase.Sweeps is 0, the default here: the filter's default, 20, comes from its
  /// Shape Emphasis, Solve/ShapeEmphasis.h). Every method gets it.
  ShapePhaseSettings ShapePhase;
};

/// Whether SmoothMesh runs the global predictor before the sweeps: the elastic method only, and
/// not when no sweep may run.
inline bool RunsGlobalPredictor(const SmoothingSettings& settings)
{
  return settings.Predictor.Enabled && settings.Method == SmoothingMethod::Elastic &&
    settings.MaximumSweeps > 0;
}

} // namespace ElasticQuad

#endif
