/**
 * @class   vtkElasticQuadSmoother
 * @brief   smooth a quadrilateral mesh, planar or on a curved surface, with Blecua & Falco's
 * elastic springs
 *
 * vtkElasticQuadSmoother moves the interior vertices of a planar quad mesh to the
 * equilibrium of nonlinear springs (C. Blecua, A. Falco, "An elasticity-based smoothing
 * post-processing algorithm for the quality improvement of quadrilateral elements"):
 * every quad side is a spring whose rest length comes from a per-vertex size field, and
 * every quad diagonal is a spring whose rest length minimises the Oddy distortion of its
 * quad and whose stiffness grows with that distortion. Each vertex is solved on its own by
 * a semi-smooth Newton method, in parallel (Jacobi, or Gauss-Seidel over a vertex colouring)
 * or sequential (Gauss-Seidel) sweeps,
 * until the measured quality stops improving by more than a small share of its gain so far
 * (QualityPatience; the best sweep is output) or the largest move falls below
 * ConvergenceTolerance times the local size.
 * Topology never changes. SetMethod() swaps the per-vertex rule for one of the baselines of
 * the paper's Table 1 (Laplacian, Giuliani, Giuliani as modified by Sarrate & Huerta, the
 * distortion x size-error product), run with the same sweeps and guarantees.
 *
 * Input: a vtkPolyData whose polys are all quads, or a vtkUnstructuredGrid of VTK_QUAD cells,
 * lying in one plane (any plane: the mesh is smoothed in a 2D frame of that plane and mapped
 * back). The output is of the input's type. The result depends on the mesh alone, not on
 * the order of its points and cells (they are numbered by their geometry before smoothing),
 * nor, in a distributed run, on the number of ranks or the partition (SetController).
 * Triangles (of a quad-dominant mesh) are smoothed with the quads by the elastic method (side
 * springs and a shape spring per triangle, docs/method.md); the baselines leave their points
 * fixed, with a warning. Vertex and line cells (gmsh writes
 * its point and boundary line elements along with the mesh) pass through unchanged, and
 * their points never move. The desired element side length per vertex comes from the
 * point-data array selected with
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name)
 * (default: "size") or, where the input has none, from the mesh itself (SizeSource). An
 * optional point-data mask selected with index 1 pins vertices (non-zero = fixed; one
 * component and one value per point; a cell or field array chosen there is an error, never
 * replaced by a point array of the same name). Vertices on the boundary (edges used by
 * exactly one quad) never move: their coordinates are copied bit for bit.
 *
 * Output port 0 (GetPointSetOutput(); GetOutput() for a vtkPolyData input only): the input
 * with moved points, its point and cell data passed through, and
 * - cell array "OddyDistortion", the active cell scalars (the point data has none then, so
 *   ParaView colours the output by it): max over the 4 corners of 2(Q^2-1),
 *   Q=(|a|^2+|b|^2)/(2 a x b) (eq. 12-13); a corner with a x b <= 0 counts
 *   InvertedCornerDistortion (1e6);
 * - cell array "SideSizeError": the worst of the cell's four relative side errors
 *   |length - L| / L, with L the mean of the desired sizes at the side's ends;
 * - cell array "GrowthError" (degrees): at interior vertices with exactly four edges, each
 *   pair of opposite edges e1, e2 has growth slope error
 *   atan((|e2|-|e1|)/((|e1|+|e2|)/2)) - atan((L2-L1)/((L1+L2)/2)); a cell holds the largest
 *   absolute value over the pairs at its corners, NaN where no corner has such pairs;
 * - field array "QualitySummary": 2 tuples (0 = input, 1 = output), one named component
 *   per figure of the paper's Table 1 plus bookkeeping (see
 *   GetQualitySummaryComponentName()), and the field arrays "SizeSource" and "SweepRanks".
 *
 * Output port 1 (GetQualitySummaryOutput()): the QualitySummary as a vtkTable, one row per
 * stage: a string column "Stage" ("input", "output") and one double column per component,
 * named as the components. No rows when nothing was smoothed (no quad); in a distributed
 * run every rank's table is the whole mesh's.
 *
 * A triangle holds its Oddy-like triangle distortion (0 for an equilateral triangle), its
 * worst side's size error, and NaN for the growth error. A vertex or line cell (gmsh's
 * points and boundary curves) holds, for each of the three arrays, the largest value of the
 * quads and triangles it touches, NaN values skipped: a line cell those that have one of
 * its segments as a side (a boundary line the one cell it borders, an embedded curve the
 * worse of the two it runs between), a vertex cell those at its point; NaN where it touches
 * none. So the outline is drawn in the mesh's colours and never hides a bad cell; the
 * QualitySummary measures the quads and triangles only.
 *
 * Clockwise cells (or a wholly clockwise mesh) are re-oriented with a warning. Bad input
 * (polygons of 5 or more points, triangle strips, other cell types, a missing size array
 * where one is required, non-positive or non-finite sizes, non-finite coordinates, points
 * neither float nor double, an edge shared by more than two quads) is an
 * error and both outputs are empty; so is running out of memory (or any other exception)
 * while smoothing: nothing is thrown out of Update(), not from a vtkSMPTools worker either.
 * An empty input gives an empty output (and a summary table without rows).
 *
 * A mesh that does not lie in one plane (a shell, a CFD surface grid, a gmsh mesh of CAD
 * faces; open or closed) is smoothed on its own input surface (docs/surfaces.md): each
 * vertex solves the springs in its tangent plane and is put back on the input's faces; the
 * points of edges whose cells meet at more than FeatureAngle degrees stay fixed like the
 * boundary; no cell is folded or turned over against the surface; the quality arrays are
 * measured in space (each cell's distortion in its own plane). A non-orientable surface (a
 * Moebius strip) and a degenerate cell are errors, and so are, on a surface, the baseline
 * methods and BoundarySliding (not supported there yet); Jacobi sweeps run as coloured
 * Gauss-Seidel sweeps, and the shape phase and untangling are skipped, each with a warning.
 *
 * A composite input (vtkMultiBlockDataSet, ...) is smoothed block by block, each block as a
 * mesh of its own, in a run of one process; in a distributed run (a Controller with more
 * than one rank) it is an error that says to merge the blocks first, since the ranks may hold
 * different blocks and a block split over ranks would be smoothed piece by piece. In a
 * distributed run every stage that ends in an exchange ends in a vote first: a rank that
 * fails (a bad piece, an exception, an out-of-memory) makes every rank report the same error
 * naming it, and no rank waits for another. An abort (CheckAbort) is answered within a block
 * of vertices of a sweep (Base/Progress.h) and leaves the output empty, with a warning.
 *
 * Every numeric setter clamps its value to the range its documentation gives (the VTK
 * idiom: the value read back is the value used, Get<Setting>MinValue()/MaxValue() return
 * the range, and every value inside it was measured to give a valid, finite result in
 * bounded time; ROBUSTNESS.md, "Setting ranges"). A NaN, which a clamp lets through, is an
 * error naming the setting, and the output is empty.
 *
 * @warning Full-step Jacobi (the paper's Listing 2) oscillates on graded unstructured meshes,
 * so the Jacobi sweep moves each vertex by RelaxationFactor (default 0.5) of its step. Each
 * vertex step is safeguarded so no corner of its quads becomes inverted and no quad's
 * distortion rises above both the worst around the vertex and DistortionBound (a guard the paper does not
 * have; see there), and after every Jacobi sweep quads that the simultaneous moves of their
 * vertices would spoil are pulled back.
 *
 * The cost of one sweep is linear in the number of vertices (a few Newton iterations of
 * 2x2 systems per vertex); the number of sweeps to equilibrium grows with mesh size
 * (BENCHMARKS.md has the measurements).
 *
 * @sa vtkConstrainedSmoothingFilter vtkSmoothPolyDataFilter vtkMeshQuality
 */

#ifndef vtkElasticQuadSmoother_h
#define vtkElasticQuadSmoother_h

#include "ElasticQuadSmoothingModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkWeakPointer.h" // for CompositeInput

class vtkCompositeDataSet;
class vtkMultiProcessController;
class vtkPointSet;
class vtkTable;
class vtkUnstructuredGrid;

class ELASTICQUADSMOOTHING_EXPORT vtkElasticQuadSmoother : public vtkPolyDataAlgorithm
{
public:
  static vtkElasticQuadSmoother* New();
  vtkTypeMacro(vtkElasticQuadSmoother, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The per-vertex rule. ELASTIC is the paper's method; the others are the baselines its
   * Table 1 compares against, run through the same sweeps, convergence test, boundary and
   * pinning rules and no-inversion safeguard (docs/method.md, "Smoothing methods", gives each
   * formula and where it had to be reconstructed).
   */
  enum Methods
  {
    /** Blecua & Falco's elastic springs (default). */
    ELASTIC = 0,
    /** Each vertex moves to the mean of its side neighbours. */
    LAPLACIAN = 1,
    /** Giuliani (1982): the mean of the minimisers of a distortion and a squeeze function of
     * the corner triangles around the vertex (reconstructed). */
    GIULIANI = 2,
    /** Sarrate & Huerta's (2000) size-respecting variant of Giuliani (reconstructed). */
    GIULIANI_SARRATE_HUERTA = 3,
    /** Per-vertex minimisation of (1 + mean Oddy corner distortion) x size error, after
     * Gargallo-Peiro, Roca & Sarrate (2014) as Blecua & Falco re-implemented it. */
    PRODUCT = 4
  };

  ///@{
  /**
   * Smoothing method, default ELASTIC. The spring settings (SideStiffness*, DiagonalWeight,
   * DiagonalRescaling, DiagonalJacobian) apply to ELASTIC only; the sweep settings, the
   * Newton settings (for the baselines: MaximumNewtonIterations caps the minimiser's
   * iterations, NewtonResidualTolerance bounds |gradient| x size, NewtonStepTolerance the
   * last step) and DistortionBound to all.
   */
  vtkSetClampMacro(Method, int, ELASTIC, PRODUCT);
  vtkGetMacro(Method, int);
  void SetMethodToElastic() { this->SetMethod(ELASTIC); }
  void SetMethodToLaplacian() { this->SetMethod(LAPLACIAN); }
  void SetMethodToGiuliani() { this->SetMethod(GIULIANI); }
  void SetMethodToGiulianiSarrateHuerta() { this->SetMethod(GIULIANI_SARRATE_HUERTA); }
  void SetMethodToProduct() { this->SetMethod(PRODUCT); }
  /** "elastic", "laplacian", "giuliani", "giuliani-sarrate-huerta", "product" (the
   * quadsmooth --method names); nullptr outside ELASTIC..PRODUCT. */
  static const char* GetMethodName(int method);
  const char* GetMethodName() { return GetMethodName(this->Method); }
  ///@}

  /** Where the desired side length at each point comes from. */
  enum SizeSources
  {
    /** The size point array if the input has it (SetInputArrayToProcess index 0, default
     * "size"), otherwise the mesh's own local size (default). */
    SIZE_AUTOMATIC = 0,
    /** The size point array; an error if the input has none. */
    SIZE_FROM_POINT_ARRAY = 1,
    /** The mesh's own local size: at each point the mean length of its sides, averaged over
     * SizeSmoothingRings rings of side neighbours (keeps the grading, removes the
     * cell-to-cell noise). */
    SIZE_FROM_MESH = 2,
    /** ConstantSize everywhere. */
    SIZE_CONSTANT = 3
  };

  ///@{
  /**
   * Size source, default SIZE_AUTOMATIC. When the size is not a point array of the input,
   * the output carries the one used as the point array "DesiredSize"; the field array
   * "SizeSource" always says which was used.
   */
  vtkSetClampMacro(SizeSource, int, SIZE_AUTOMATIC, SIZE_CONSTANT);
  vtkGetMacro(SizeSource, int);
  void SetSizeSourceToAutomatic() { this->SetSizeSource(SIZE_AUTOMATIC); }
  void SetSizeSourceToPointArray() { this->SetSizeSource(SIZE_FROM_POINT_ARRAY); }
  void SetSizeSourceToMesh() { this->SetSizeSource(SIZE_FROM_MESH); }
  void SetSizeSourceToConstant() { this->SetSizeSource(SIZE_CONSTANT); }
  ///@}

  ///@{
  /** Rings of side neighbours the mesh's own size is averaged over (SIZE_FROM_MESH and the
   * automatic fallback). Default 2; 0 keeps each point's mean side length. */
  vtkSetClampMacro(SizeSmoothingRings, int, 0, 1000);
  vtkGetMacro(SizeSmoothingRings, int);
  ///@}

  ///@{
  /** The desired side length everywhere for SIZE_CONSTANT. Default 1. */
  vtkSetClampMacro(ConstantSize, double, VTK_DBL_MIN, VTK_DOUBLE_MAX);
  vtkGetMacro(ConstantSize, double);
  ///@}

  /** How vertices are updated within one sweep. */
  enum SweepModes
  {
    /** Every vertex solves against the positions of the previous sweep; parallel. */
    JACOBI = 0,
    /** Each vertex moves as soon as it is solved (the paper's Listing 1); sequential. */
    GAUSS_SEIDEL = 1,
    /**
     * Gauss-Seidel in vertex-colour order: vertices sharing no quad are solved together in
     * parallel. Converges in about as few sweeps as GAUSS_SEIDEL and uses every core.
     */
    COLORED_GAUSS_SEIDEL = 2
  };

  /** Which generalized Jacobian the per-vertex semi-smooth Newton uses for diagonals. */
  enum DiagonalJacobians
  {
    /** Gradient of the active (maximum) corner distortion: an element of the B-subdifferential. */
    ACTIVE_CORNER = 0,
    /** The paper's secant-like matrix g * deltaD * t^T (section 4). */
    PAPER_SECANT = 1
  };

  ///@{
  /**
   * Sweep mode: COLORED_GAUSS_SEIDEL (default: parallel, converges like Gauss-Seidel),
   * GAUSS_SEIDEL (sequential) or JACOBI (parallel, keeps symmetric meshes symmetric, but
   * needs several times more sweeps).
   */
  vtkSetClampMacro(SweepMode, int, JACOBI, COLORED_GAUSS_SEIDEL);
  vtkGetMacro(SweepMode, int);
  void SetSweepModeToJacobi() { this->SetSweepMode(JACOBI); }
  void SetSweepModeToGaussSeidel() { this->SetSweepMode(GAUSS_SEIDEL); }
  void SetSweepModeToColoredGaussSeidel() { this->SetSweepMode(COLORED_GAUSS_SEIDEL); }
  /** "jacobi", "gauss-seidel", "colored-gauss-seidel" (the quadsmooth --sweep names);
   * nullptr outside JACOBI..COLORED_GAUSS_SEIDEL. */
  static const char* GetSweepModeName(int mode);
  ///@}

  ///@{
  /** Fraction of its Newton step a vertex moves in a Jacobi sweep, in (0, 1]. Default 0.5. */
  vtkSetClampMacro(RelaxationFactor, double, 0.01, 1.0);
  vtkGetMacro(RelaxationFactor, double);
  ///@}

  ///@{
  /** Sweep cap. Default 5000: a safety net; the stopping rules end a run long before it. */
  vtkSetClampMacro(MaximumNumberOfSweeps, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSweeps, int);
  ///@}

  ///@{
  /**
   * Stop when every vertex's Newton displacement is below this fraction of its desired
   * size. Default 1e-4.
   */
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Stopping rule on the measured quality (not in the paper). When > 0, the mesh is measured
   * after every sweep by mean side size error + mean |growth error| (radians) + mean
   * sqrt(D_Oddy/2), the best iterate is kept, and smoothing stops once the best value's fall
   * over the last QualityPatience sweeps is at most 1 % of its whole fall since the input
   * (never while the best iterate has an inverted cell); the output is the best iterate.
   * The share is relative, so the number of sweeps does not grow with the mesh: on large
   * meshes the value keeps falling by tiny amounts for thousands of sweeps. On graded meshes
   * the side size error is lowest after 5-50 sweeps and rises again as the springs settle
   * (plate_with_hole: 8.2 % after 8 sweeps, 9.8 % at equilibrium). 0 sweeps to
   * ConvergenceTolerance as the paper does. Default 10.
   */
  vtkSetClampMacro(QualityPatience, int, 0, VTK_INT_MAX);
  vtkGetMacro(QualityPatience, int);
  ///@}

  ///@{
  /**
   * Damping of vertices that swing back and forth (not in the paper): a vertex whose step
   * points against its previous move halves its factor (down to 1/16), which otherwise grows
   * back by 10 % per sweep up to 1; each vertex moves by the smallest factor among the
   * vertices of its quads times its step. On graded unstructured meshes
   * the plain sweeps can end in a limit cycle (the ideal diagonals of Prop. 3.1 react to a
   * neighbour's move up to ~20 times over); damping ends it there. Convergence is still
   * tested on the full Newton step, so the equilibrium is the same. Default on; off gives
   * the paper's iteration.
   */
  vtkSetMacro(OscillationDamping, bool);
  vtkGetMacro(OscillationDamping, bool);
  vtkBooleanMacro(OscillationDamping, bool);
  ///@}

  ///@{
  /**
   * Untangle first (not in the paper): when the input has inverted cells, the vertices
   * around them are first moved to lower a regularised distortion that stays finite through
   * a fold (Escobar et al. 2003), until no inverted cell is left that a move can fix; then
   * the smoothing runs as usual. A mesh without inverted cells is not touched by this stage.
   * Default on.
   */
  vtkSetMacro(Untangling, bool);
  vtkGetMacro(Untangling, bool);
  vtkBooleanMacro(Untangling, bool);
  ///@}

  ///@{
  /**
   * Global predictor (not in the paper; elastic method, planar meshes): before the sweeps,
   * the whole interior is solved at once for a linearised model of the springs (sides and
   * diagonals at their desired lengths, directions frozen, a few rounds of a sparse
   * symmetric system solved by conjugate gradients), moves that would invert a cell or raise
   * its distortion above both its own and the distortion bound put back; then the sweeps
   * finish. It removes the smooth, mesh-wide part of the error the sweeps take longest over:
   * about half the sweeps, but on 4 of the 9 sample meshes a p99 Oddy distortion or growth
   * error more than 5 % above the 500-sweep reference's (BENCHMARKS.md). Default off.
   */
  vtkSetMacro(GlobalPredictor, bool);
  vtkGetMacro(GlobalPredictor, bool);
  vtkBooleanMacro(GlobalPredictor, bool);
  ///@}

  ///@{
  /**
   * Boundary sliding (not in the paper): when on, boundary points move along the input's
   * boundary polyline instead of staying fixed, so the cells along the boundary get sized and
   * shaped too while the domain keeps its outline. Each takes the step of a free point and
   * goes to the nearest point of the polyline between its two boundary neighbours, after
   * every sweep of the interior. These stay fixed: corners where the boundary turns by more
   * than FeatureAngle degrees, points of the Fixed Points mask, of vertex cells (gmsh's
   * geometric points) and of triangles, points of line cells that are not on the boundary
   * (embedded curves), and one point of each closed boundary loop without a corner. Line
   * cells on the boundary no longer pin their points. Default off, feature angle 30.
   */
  vtkSetMacro(BoundarySliding, bool);
  vtkGetMacro(BoundarySliding, bool);
  vtkBooleanMacro(BoundarySliding, bool);
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Final shape phase (not in the paper): after the sweeps, ShapePhaseSweeps sweeps in which
   * every movable vertex of a quad with Oddy distortion above ShapePhaseThreshold takes the
   * small move (1-10 % of its edge length) that lowers its quads' worst distortion most
   * among the moves that raise neither the side size errors of its edges (summed) nor the
   * |growth errors| at it and its side neighbours (summed). So the mean side size error and
   * mean |growth error| never rise. Every method gets it. On the sample meshes 20 sweeps
   * with threshold 0.5 lower the p99 Oddy distortion by 4-19 % and both errors
   * (docs/results.md, "Shape against size"). The vertices move in parallel over the classes
   * of a colouring in which no two vertices of a class are within two sides of each other,
   * so the result is the same bits on any number of threads. ShapePhaseSweeps is clamped to
   * -1..1000 (the phase ends earlier once a sweep moves nothing); 0 turns it off.
   * A negative value (the default, -1, for both) takes the value ShapeEmphasis gives
   * (20 sweeps and threshold 0.5 at its default).
   */
  vtkSetClampMacro(ShapePhaseSweeps, int, -1, 1000);
  vtkGetMacro(ShapePhaseSweeps, int);
  vtkSetClampMacro(ShapePhaseThreshold, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShapePhaseThreshold, double);
  ///@}

  ///@{
  /**
   * The paper's method as printed: when on, every addition that is not in the paper is
   * off for the run, whatever its own property says: the distortion guard
   * (DistortionBound taken as VTK_DOUBLE_MAX), OscillationDamping, the quality stop
   * (QualityPatience taken as 0: sweep to ConvergenceTolerance), Untangling, the
   * GlobalPredictor and the
   * diagonal stiffness law (DiagonalShapeWeight taken as 0 and DiagonalShapeExponent as 1:
   * the paper's eq. 14) and the final shape phase (ShapePhaseSweeps taken as 0). Every
   * other setting applies as
   * set. The properties themselves keep their values, so turning the preset off restores
   * them. Default off.
   */
  vtkSetMacro(PaperPreset, bool);
  vtkGetMacro(PaperPreset, bool);
  vtkBooleanMacro(PaperPreset, bool);
  ///@}

  ///@{
  /**
   * The values a run uses: the properties, or the paper's where PaperPreset overrides them.
   */
  double GetEffectiveDistortionBound() const;
  bool GetEffectiveOscillationDamping() const;
  int GetEffectiveQualityPatience() const;
  bool GetEffectiveUntangling() const;
  bool GetEffectiveGlobalPredictor() const;
  double GetEffectiveDiagonalShapeWeight() const;
  double GetEffectiveDiagonalShapeExponent() const;
  int GetEffectiveShapePhaseSweeps() const;
  double GetEffectiveShapePhaseThreshold() const;
  /// How far one shape-phase move may raise the errors it is judged on (ShapeEmphasis above
  /// 0.5 only; 0 keeps the phase's guarantee that no error rises).
  double GetEffectiveShapePhaseErrorAllowance() const;
  ///@}
  ///@{
  /**
   * Side stiffness E = 1 + exp(c(|1 - L/l| - d)) (eq. 8). Defaults c = 1, d = 0, the paper's.
   * c is clamped to [0, 100]: the stiffness grows with the strain |1 - L/l| as the paper
   * intends (c < 0 would soften strained sides), and beyond c ~ 1e4 the Newton steps, about
   * 1/c of a strain, crawl and the mesh hardly moves (ROBUSTNESS.md, "Setting ranges"); on
   * the sample meshes every c above 30 already gave a higher distortion and no lower size
   * error. d, the strain from which sides stiffen, is clamped to [0, 10]: a negative d only
   * multiplies the exponential by e^(c|d|), and at d = 10 only sides 11 times too short are
   * stiffened.
   */
  vtkSetClampMacro(SideStiffnessC, double, 0.0, 100.0);
  vtkGetMacro(SideStiffnessC, double);
  vtkSetClampMacro(SideStiffnessD, double, 0.0, 10.0);
  vtkGetMacro(SideStiffnessD, double);
  ///@}

  ///@{
  /**
   * Diagonal weight m_d in E = m_d D_Oddy + 1 (eq. 14). Default 0.5, clamped to [0, 1e6]:
   * from about 1e4 on the diagonals outweigh the sides entirely and the result no longer
   * changes (measured the same to 3 digits up to 1e150, where the vertex solve's products
   * begin to leave double range; ROBUSTNESS.md, "Setting ranges").
   */
  vtkSetClampMacro(DiagonalWeight, double, 0.0, 1e6);
  vtkGetMacro(DiagonalWeight, double);
  ///@}

  ///@{
  /**
   * The diagonal stiffness law (p != 1 is not in the paper): E = (m_d + m_s) D^p + 1, m_d =
   * DiagonalWeight, m_s = DiagonalShapeWeight (an expert knob that adds to m_d), p =
   * DiagonalShapeExponent; a triangle's shape spring uses the same law. p = 2 (the default
   * since issue 26) gives the most distorted quads more shape force and the nearly square
   * ones less than the paper's eq. (14), which is p = 1, m_s = 0 (the paper preset). At
   * m_d = 0.5 it is the setting measured best in issue 18 (docs/results.md, "Shape against
   * size"). p is clamped to [0, 4], a value below 1 (the default, 0) taking the p that
   * ShapeEmphasis gives (2 at its default); m_s is clamped to [-1, 1e6] (the upper bound like
   * DiagonalWeight's and for the same reason), a negative value (the default, -1) taking the
   * m_s ShapeEmphasis gives (0 at its default).
   */
  vtkSetClampMacro(DiagonalShapeWeight, double, -1.0, 1e6);
  vtkGetMacro(DiagonalShapeWeight, double);
  vtkSetClampMacro(DiagonalShapeExponent, double, 0.0, 4.0);
  vtkGetMacro(DiagonalShapeExponent, double);
  ///@}

  ///@{
  /**
   * Shape Emphasis (issue 26; not in the paper), 0 to 1: one knob that walks the trade-off
   * between element size and element shape by setting the expert knobs the user left at
   * their "from Shape Emphasis" defaults (DiagonalShapeExponent p, DiagonalShapeWeight m_s,
   * ShapePhaseSweeps, ShapePhaseThreshold) and the shape phase's error allowance. 0: size
   * first (the paper's stiffness, p = 1, with the shape phase that raises no error); 0.5
   * (the default): p = 2, the phase's 20 sweeps; above 0.5 m_s rises to 1 and the phase may
   * raise the size and growth errors to lower the worst distortion, up to 1, where the worst
   * distortion alone decides (Solve/ShapeEmphasis.h; docs/method.md, "Shape Emphasis").
   * Paper Preset overrides it.
   */
  vtkSetClampMacro(ShapeEmphasis, double, 0.0, 1.0);
  vtkGetMacro(ShapeEmphasis, double);
  ///@}

  ///@{
  /**
   * Scale each ideal diagonal length by mean(desired side lengths) / mean(actual side
   * lengths) of its quad (the paper's optional step, Listing 1 line 21). Default on.
   */
  vtkSetMacro(DiagonalRescaling, bool);
  vtkGetMacro(DiagonalRescaling, bool);
  vtkBooleanMacro(DiagonalRescaling, bool);
  ///@}

  ///@{
  /** Generalized Jacobian for the diagonal springs. Default ACTIVE_CORNER. */
  vtkSetClampMacro(DiagonalJacobian, int, ACTIVE_CORNER, PAPER_SECANT);
  vtkGetMacro(DiagonalJacobian, int);
  void SetDiagonalJacobianToActiveCorner() { this->SetDiagonalJacobian(ACTIVE_CORNER); }
  void SetDiagonalJacobianToPaperSecant() { this->SetDiagonalJacobian(PAPER_SECANT); }
  ///@}

  ///@{
  /**
   * Per-vertex Newton: iteration cap (default 20, clamped to [1, 1000]), residual tolerance
   * on |f| (the force sum is dimensionless; default 1e-10, clamped to [0, 0.01]: at 1 most
   * vertices already count as in equilibrium where they stand, and above it none moves) and
   * step tolerance relative to the local size (default 1e-8, >= 0; a large one only ends
   * each vertex's solve after one Newton step).
   */
  vtkSetClampMacro(MaximumNewtonIterations, int, 1, 1000);
  vtkGetMacro(MaximumNewtonIterations, int);
  vtkSetClampMacro(NewtonResidualTolerance, double, 0.0, 0.01);
  vtkGetMacro(NewtonResidualTolerance, double);
  vtkSetClampMacro(NewtonStepTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NewtonStepTolerance, double);
  ///@}

  ///@{
  /**
   * Distortion guard (not in the paper): a vertex move may not raise a quad's Oddy
   * distortion above both the worst distortion among the vertex's quads before the move and
   * this bound. Without it, rough graded
   * meshes (thin cells along a wall) drift towards slivers over hundreds of sweeps; with it
   * the worst output cell is never worse than max(worst input cell, bound). Default 2 (a 2:1
   * rectangle scores 1.125). VTK_DOUBLE_MAX turns the guard off (validity is still kept).
   */
  vtkSetClampMacro(DistortionBound, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DistortionBound, double);
  ///@}

  ///@{
  /**
   * Threads for the parallel sweeps; 0 (default) lets the SMP backend choose (every core).
   * The backend is STDThread (ParaView's VTK starts on Sequential), unless the environment
   * variable VTK_SMP_BACKEND_IN_USE names one: that choice, Sequential included, is kept.
   * The result is the same bit for bit for any number of threads and any backend.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /**
   * Components of the "QualitySummary" field array, in order: MeanOddyDistortion,
   * P99OddyDistortion, MeanSideSizeError (fraction), SidesWithin10Percent (fraction),
   * MaxGrowthError (degrees), MeanAbsGrowthError (degrees), InvertedCells, Sweeps,
   * Converged (0/1: the run ended on a stopping rule, the moves falling below
   * ConvergenceTolerance or the quality rule's plateau, not on the sweep cap), SmoothingSeconds,
   * MaxGrowthErrorStructured and MeanAbsGrowthErrorStructured (degrees: the growth error
   * at structured vertices only, those with four edges whose four side neighbours have four
   * edges too, the paper's figure). Sweeps, Converged and SmoothingSeconds are 0 in the
   * input tuple.
   */
  static int GetQualitySummaryNumberOfComponents();
  static const char* GetQualitySummaryComponentName(int component);

  /** Distortion counted for a corner whose local area is zero or negative. */
  static double InvertedCornerDistortion();

  ///@{
  /**
   * The outputs. Port 0 is the smoothed mesh, of the input's type: GetOutput() (of
   * vtkPolyDataAlgorithm) returns it for a vtkPolyData input only and nullptr for a
   * vtkUnstructuredGrid input; GetPointSetOutput() returns it for both,
   * GetUnstructuredGridOutput() for a vtkUnstructuredGrid input (nullptr otherwise). Port 1,
   * GetQualitySummaryOutput(), is the QualitySummary as a vtkTable (see the class
   * documentation). All are nullptr before the pipeline has made the output objects
   * (Update(), or UpdateDataObject()).
   */
  vtkPointSet* GetPointSetOutput();
  vtkUnstructuredGrid* GetUnstructuredGridOutput();
  vtkTable* GetQualitySummaryOutput();
  ///@}

  ///@{
  /**
   * The controller of a distributed run; default the global one (ParaView's under pvserver
   * and pvbatch). When it has more than one process and the pipeline asks for one piece per
   * process, every rank's piece goes to rank 0, which merges and prepares the whole mesh and
   * sends every other rank its sub-mesh (what that rank sweeps and reads); the ranks share
   * the sweeps (Colored Gauss-Seidel without
   * Boundary Sliding; otherwise rank 0 sweeps alone) and rank 0 sends each rank its share of
   * the result: the output is the serial one bit for bit, on any number of ranks and any
   * partition (seams are not boundary; points shared by pieces are matched by the point
   * data's global ids alone: pieces without them are an error when more than one rank holds
   * cells). The output's field data SweepRanks
   * says how many ranks shared the sweeps. Set nullptr to smooth each piece on its own, with
   * its seams fixed.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkElasticQuadSmoother();
  ~vtkElasticQuadSmoother() override;

  /**
   * The exception barrier: runs SmoothInput() and turns any exception (std::bad_alloc from
   * the core's or Eigen's allocations above all) into an error and empty outputs, so that
   * none escapes through the executive into the caller (ParaView, pvserver).
   */
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Port 0's output is of the input's type (vtkPolyData or vtkUnstructuredGrid). */
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;

  /** The controller when this request is a distributed one, else nullptr. */
  vtkMultiProcessController* DistributedController(vtkInformationVector* outputVector);

  /**
   * Whether `input` is a leaf of the composite input (vtkMultiBlockDataSet, ...) an
   * information request last saw: the executive hands RequestData one leaf at a time.
   */
  bool IsBlockOfCompositeInput(vtkDataObject* input);
  vtkWeakPointer<vtkCompositeDataSet> CompositeInput;

  /**
   * Reads and checks the input, smooths and writes the outputs; keeps `stage` ("reading the
   * input", "smoothing", "writing the output") up to date for RequestData's messages.
   */
  int SmoothInput(vtkInformationVector** inputVector, vtkInformationVector* outputVector,
    const char*& stage);

  int Method = ELASTIC;
  int SweepMode = COLORED_GAUSS_SEIDEL;
  double RelaxationFactor = 0.5;
  int MaximumNumberOfSweeps = 5000;
  double ConvergenceTolerance = 1e-4;
  int QualityPatience = 10;
  bool OscillationDamping = true;
  bool Untangling = true;
  bool GlobalPredictor = false;
  bool BoundarySliding = false;
  double FeatureAngle = 30.0;
  bool PaperPreset = false;
  int ShapePhaseSweeps = -1;
  double ShapePhaseThreshold = -1.0;
  double ShapeEmphasis = 0.5;
  double SideStiffnessC = 1.0;
  double SideStiffnessD = 0.0;
  double DiagonalWeight = 0.5;
  double DiagonalShapeWeight = -1.0;
  double DiagonalShapeExponent = 0.0;
  bool DiagonalRescaling = true;
  int DiagonalJacobian = ACTIVE_CORNER;
  int MaximumNewtonIterations = 20;
  double NewtonResidualTolerance = 1e-10;
  double NewtonStepTolerance = 1e-8;
  double DistortionBound = 2.0;
  int NumberOfThreads = 0;
  int SizeSource = SIZE_AUTOMATIC;
  int SizeSmoothingRings = 2;
  double ConstantSize = 1.0;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkElasticQuadSmoother(const vtkElasticQuadSmoother&) = delete;
  void operator=(const vtkElasticQuadSmoother&) = delete;
};

#endif
