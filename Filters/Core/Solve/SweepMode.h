// How the sweeps visit the vertices: the paper's Listing 1 (Gauss-Seidel), Listing 2
// (Jacobi), or Gauss-Seidel in colour order. The one enum of the concept, with its one name
// table; the VTK filter's SweepModes mirror it value for value.
#ifndef ElasticQuad_SweepMode_h
#define ElasticQuad_SweepMode_h

namespace ElasticQuad
{
enum class SweepMode
{
  /// Every vertex solves against the previous sweep's positions and moves by
  /// RelaxationFactor of its step at the end of the sweep (Listing 2, under-relaxed).
  Jacobi,
  /// Each vertex moves by its full step as soon as it is solved (Listing 1).
  GaussSeidel,
  /// Gauss-Seidel in colour order: vertices that share no quad get the same colour and are
  /// solved together in parallel, each against its (differently coloured, resting)
  /// neighbours. Converges like Gauss-Seidel, runs on every core like Jacobi, and is
  /// independent of the thread count because the colouring depends only on the mesh.
  ColoredGaussSeidel
};

/// The command-line spelling: "jacobi", "gauss-seidel", "colored-gauss-seidel".
const char* SweepModeName(SweepMode mode);
} // namespace ElasticQuad

#endif
