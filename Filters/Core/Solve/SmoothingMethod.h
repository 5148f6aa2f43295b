// Which per-vertex rule the sweeps apply: the paper's elastic springs or one of the baselines
// its Table 1 compares against. docs/method.md ("Smoothing methods") gives each formula, its
// source, and where the formula is a reconstruction.
#ifndef ElasticQuad_SmoothingMethod_h
#define ElasticQuad_SmoothingMethod_h

namespace ElasticQuad
{
enum class SmoothingMethod
{
  /// Blecua & Falco's springs (VertexSolver.h). The default.
  Elastic,
  /// Each interior vertex moves to the mean of its side neighbours (LaplacianSmoothing.h).
  Laplacian,
  /// Giuliani (1982): the mean of the minimisers of a distortion and a squeeze function of
  /// the corner triangles around the vertex (GiulianiSmoothing.h; reconstructed, see there).
  Giuliani,
  /// Sarrate & Huerta's (2000) size-respecting variant of Giuliani (SarrateHuertaSmoothing.h;
  /// reconstructed, see there).
  GiulianiSarrateHuerta,
  /// Per-element (1 + mean Oddy corner distortion) x size error, summed over the vertex's
  /// quads, after Gargallo-Peiro, Roca & Sarrate (2014) as Blecua & Falco re-implemented it
  /// with the Oddy distortion (ProductSmoothing.h; reconstructed, see there).
  Product
};

/// The command-line spelling: "elastic", "laplacian", "giuliani", "giuliani-sarrate-huerta",
/// "product".
const char* SmoothingMethodName(SmoothingMethod method);
} // namespace ElasticQuad

#endif
