<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- The panel: properties are listed in the order of the groups at the end (ParaView
         puts a group's members together at its first member, so the XML order below is the
         panel order too). Experts' knobs are panel_visibility="advanced" (the gear button).
         A property is shown only where it acts: Size Smoothing Rings when the size comes
         from the mesh, Feature Angle with Boundary Sliding, Relaxation Factor for Jacobi, the
         springs for Method Elastic, the per-vertex solve settings for every method but
         Laplacian (whose target is closed-form), the paper's omissions while Paper Preset is
         off. Testing/Python/TestPlugin.py checks the groups and these rules, TestPanelInGUI.py
         the panel the GUI builds from them.
         The help page (the "?" button) is made from the <Documentation> texts by ParaView's
         XSL, which copies them as plain text into one block: markup is not kept, so the
         filter's text is in short parts that each start with what they are about. -->
    <SourceProxy name="ElasticQuadSmoother"
                 class="vtkElasticQuadSmoother"
                 label="Elastic Quad Smoother">
      <Documentation
        long_help="Move the interior vertices of a planar quad mesh so that element sides follow a size field and elements become well shaped: nonlinear side and diagonal springs (Blecua and Falco) or one of four baseline rules."
        short_help="Smooth a planar quad mesh towards a size field.">
        Moves the interior vertices of a planar quadrilateral mesh so that element sides take
        their desired length and elements become well shaped; the topology never changes.
        The default method, Elastic (C. Blecua and A. Falco), makes every side and diagonal a
        nonlinear spring and solves each vertex's equilibrium in sweeps over the mesh; the
        four other methods are the baselines the paper compares against.
        INPUT: a vtkPolyData or vtkUnstructuredGrid of quads (triangles too) lying in one
        plane; vertex and line cells pass through and their points never move. Optional: a
        point array of desired side lengths (Size Array; without one the mesh's own size is
        used) and a mask of points to keep (Fixed Points Array). Boundary points never move,
        unless Boundary Sliding is on. Bad input is reported in the Output Messages window
        and gives an empty output.
        OUTPUT: the input with moved points (a valid input never gives an inverted cell) and
        the cell arrays OddyDistortion (each cell's worst corner value 2(Q^2 - 1),
        Q = (|a|^2 + |b|^2) / (2 a x b) for the corner's edges a and b: 0 for a square, 1e6
        for an inverted corner), SideSizeError (the worst of the cell's |length - L| / L, L
        the desired length of the side) and GrowthError (degrees: how far the size change
        across each interior vertex with four edges differs from the size field's; NaN where
        no corner has four edges), and the field array QualitySummary: tuple 0 measures the
        input and tuple 1 the output (mean and 99th percentile Oddy distortion, side size and
        growth errors, inverted cells, sweeps, convergence, time). Output port 1 holds the
        same figures as a table, one row per stage (input, output), which Apply opens in a
        spreadsheet view.
        MAIN SETTINGS: Size Source (where the desired lengths come from), Method, Sweep Mode,
        and when to stop: Max Sweeps, Convergence Tolerance and Quality Patience. Paper
        Preset runs the paper's method as printed. The result is the same for any number of
        threads or ranks and any numbering of the input.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkUnstructuredGrid" />
        </DataTypeDomain>
        <!-- The arrays Size Array and Fixed Points Array offer: one-component point arrays.
             Both are optional (optional="1": an input without such an array can still be
             smoothed). ParaView's help page prints every InputArrayDomain as "The dataset
             must contain a field array (point) with 1 component(s)" whatever optional says;
             one domain for both choosers prints it once, and the Documentation below says
             what it means. -->
        <InputArrayDomain name="point_arrays" attribute_type="point" number_of_components="1"
                          optional="1" />
        <Documentation>A vtkPolyData or vtkUnstructuredGrid of quads lying in one plane.
        Triangles are smoothed with the quads; vertex and line cells (gmsh writes its point
        and boundary line elements with the mesh) pass through unchanged and their points
        never move. Point arrays are optional: the restriction below only says which arrays
        Size Array and Fixed Points Array offer (one-component point arrays).</Documentation>
      </InputProperty>

      <!-- ================================== Size ================================== -->

      <IntVectorProperty name="SizeSource"
                         label="Size Source"
                         command="SetSizeSource"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Point Array" />
          <Entry value="2" text="Mesh" />
          <Entry value="3" text="Constant" />
        </EnumerationDomain>
        <Documentation>Where the desired side length at each vertex comes from. Automatic
        (default): the Size Array if the input has it, otherwise the mesh's own local size.
        Point Array: the Size Array, which must exist. Mesh: at each vertex the mean length of
        its sides, averaged over Size Smoothing Rings rings of neighbours, which keeps the
        mesh's grading and removes its cell-to-cell noise. Constant: Constant Size everywhere.
        When the size is not a point array of the input, the output carries the one used as
        the point array DesiredSize; the field array SizeSource always names the source
        used.</Documentation>
      </IntVectorProperty>

      <!-- SetInputArrayToProcess(idx, port, connection, association, name). Its default is
           the full-length form (ParaView's own for a named array, as in its particle
           tracker's): "size" when the input has such an array. Otherwise ParaView falls back
           to the input's active array of the domain's attribute_type, then to the first entry
           of the list: attribute_type names an attribute no array here can be
           (HigherOrderDegrees: three components, and only higher-order cells, which the
           filter does not take, have it), and the list, sorted by name, starts with the
           "no array" entry "(none)" ("(" sorts before digits and letters). So the default
           is "size" or "(none)" (the mesh's own size), never some other array (gmsh's node
           tags, say): the vtkElasticQuadSmoother default. data_type: floating-point arrays
           only (integer arrays are ids and flags, not lengths). -->
      <StringVectorProperty name="SizeArray"
                            label="Size Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="0;0;0;0;size"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="point_arrays"
                         attribute_type="HigherOrderDegrees" data_type="VTK_FLOAT VTK_DOUBLE"
                         none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>One-component floating-point point array with the desired element
        side length at each vertex; every value must be positive and finite. Default: the
        array named "size" if the input has one, otherwise (none), which under Size Source
        Automatic means the mesh's own size. A side's desired length is the mean of the
        values at its two ends. Elastic and Product move the vertices towards these sizes;
        Laplacian, Giuliani and Giuliani (Sarrate-Huerta) do not read them in their rule,
        but every method uses them to scale Convergence Tolerance and the per-vertex solve's
        tolerances, for Quality Patience's measure and for the output quality arrays. Used
        when Size Source is Automatic or Point Array (hidden otherwise).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SizeSource" values="0 1" />
        </Hints>
      </StringVectorProperty>

      <!-- No max in the domain: ParaView 5.11 gives an integer with both ends a slider, and
           the useful values (0 to a few) would be a sliver of 0..1000; the setter clamps to
           1000 (vtkSetClampMacro). -->
      <IntVectorProperty name="SizeSmoothingRings"
                         label="Size Smoothing Rings"
                         command="SetSizeSmoothingRings"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>When the size comes from the mesh (Size Source Mesh, or Automatic
        with Size Array (none) or an array the input does not have; hidden otherwise): how
        many rings of side neighbours each vertex's mean side length is averaged over, from 0
        to 1000. 0 keeps every vertex's own mean side length; the default 2 keeps the mesh's
        grading and removes the cell-to-cell noise.</Documentation>
        <Hints>
          <!-- Mesh, or Automatic while Size Array names no array of the input (the
               decorator's number_of_components="0": "(none)" or a name the input lacks). -->
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="SizeSource" value="2" />
              <Expression type="and">
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                         property="SizeSource" value="0" />
                <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                         property="SizeArray" index="4"
                                         number_of_components="0" />
              </Expression>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConstantSize"
                            label="Constant Size"
                            command="SetConstantSize"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="2.2250738585072014e-308" />
        <Documentation>Size Source Constant only: the desired side length at every vertex,
        in the mesh's units.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SizeSource" value="3" />
        </Hints>
      </DoubleVectorProperty>

      <!-- ============================== Fixed Points ============================== -->

      <!-- Default: GmshGeometricPoint (the gmsh Mesh Reader's mask of the nodes on gmsh's
           geometric points) when the input has it, else "(none)": the same fallbacks as
           Size Array's, for the same reasons (the samples' active scalars are "size", which
           as a mask would pin every point). Any numeric type: a Calculator's mask is
           double. -->
      <StringVectorProperty name="FixedPointsArray"
                            label="Fixed Points Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="1;0;0;0;GmshGeometricPoint"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="point_arrays"
                         attribute_type="HigherOrderDegrees" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Optional one-component point array that pins vertices: where it is
        non-zero the vertex never moves (its coordinates are copied exactly). Default:
        GmshGeometricPoint when the input has it (the gmsh Mesh Reader writes it: 1 on the
        nodes where gmsh's curves end, which keeps them in place with Boundary Sliding),
        otherwise (none), which pins no vertex. Boundary vertices are fixed either way unless
        Boundary Sliding is on.</Documentation>
      </StringVectorProperty>

      <!-- ================================ Boundary ================================ -->

      <IntVectorProperty name="BoundarySliding"
                         label="Boundary Sliding"
                         command="SetBoundarySliding"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Boundary points slide along the input's boundary polyline instead of
        staying fixed (not in the paper), so the cells along the boundary are sized and shaped
        too while the domain keeps its outline. These stay fixed: corners where the boundary
        turns by more than Feature Angle, points of the Fixed Points mask, of vertex cells
        (gmsh's point elements) and of triangles, points of line cells off the boundary, and
        one point of each closed boundary loop without a corner. Off by default.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle"
                            label="Feature Angle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="30.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>From 0 to 180 degrees. On a mesh that is not planar (smoothed on its own
        surface): the angle between two cells above which their edge is a feature edge, whose
        points stay fixed, with or without Boundary Sliding. With Boundary Sliding: a boundary
        point where the boundary turns by more than this angle is a corner and stays fixed.</Documentation>
      </DoubleVectorProperty>

      <!-- ================================= Method ================================= -->

      <IntVectorProperty name="Method"
                         label="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Elastic" />
          <Entry value="1" text="Laplacian" />
          <Entry value="2" text="Giuliani" />
          <Entry value="3" text="Giuliani (Sarrate-Huerta)" />
          <Entry value="4" text="Product" />
        </EnumerationDomain>
        <Documentation>The rule that moves each vertex. Elastic (default): Blecua and Falco's
        side and diagonal springs (see Springs); follows the size field. The others are the baselines of the paper's Table 1. Laplacian: to the
        mean of the vertex's side neighbours; ignores the size field. Giuliani (1982): to the
        mean of the minimisers of a distortion and a squeeze function of the corner triangles
        around the vertex; ignores the size field and equalises areas, so it flattens size
        gradations. Giuliani (Sarrate-Huerta, 2000): the same with each corner's squeeze
        weighted by its own element's area, which respects the existing element sizes;
        ignores the size field too. Product:
        minimises, over the vertex's quads, (1 + mean Oddy corner distortion) x size error
        (sigma + 1/sigma)/2, sigma = quad area / desired side^2 (after Gargallo-Peiro, Roca and
        Sarrate 2014); follows the size field. The Giuliani, Sarrate-Huerta and Product
        formulas are reconstructions from the paper's descriptions, not the original
        authors' code. Every method gets the same sweeps, stopping rules, fixed vertices and
        no-inversion safeguard (Distortion Bound). The Springs group applies to Elastic only
        and the Per-Vertex Solve group to every method but Laplacian; each is hidden where it
        does not apply.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PaperPreset"
                         label="Paper Preset"
                         command="SetPaperPreset"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The paper's method as printed: every addition that is not in the paper
        is off for the run, and its property is hidden while this is on: the distortion
        guard (Distortion Bound), Oscillation Damping, the quality stop (Quality Patience:
        the run sweeps to Convergence Tolerance), Untangling, Global Predictor, the stiffness
        law's additions
        (Diagonal Shape Weight taken as 0, Diagonal Shape Exponent as 1: the paper's eq. 14)
        and the final shape phase (Shape Phase Sweeps). Every other
        property applies as set, Sweep Mode and Relaxation Factor included: the paper has two
        procedures, its sequential one (Sweep Mode Gauss-Seidel) and its parallel one (Jacobi
        with Relaxation Factor 1), and the default Colored Gauss-Seidel is neither, so choose
        the one to reproduce. Turning the preset off again restores the hidden properties'
        own values. Off by default.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ShapeEmphasis"
                            label="Shape Emphasis"
                            command="SetShapeEmphasis"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>One knob from element size first to element shape first (not in the
        paper): 0 is the paper's stiffness law (with the shape phase that raises no size or
        growth error), 0.5 (the default) the law m_d D^2 + 1 with 20 sweeps of that phase, and
        above 0.5 the diagonals get more shape weight and the phase may raise the size and
        growth errors to lower the worst distortion, up to 1, where the worst distortion
        alone decides. It sets Diagonal Shape Weight, Diagonal Shape Exponent, Shape Phase
        Sweeps and Shape Phase Threshold where those are left at their "from Shape
        Emphasis" defaults.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="SweepMode"
                         label="Sweep Mode"
                         command="SetSweepMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Colored Gauss-Seidel" />
          <Entry value="1" text="Gauss-Seidel" />
          <Entry value="0" text="Jacobi" />
        </EnumerationDomain>
        <Documentation>How the vertices are updated in one sweep over the mesh. Colored
        Gauss-Seidel (default): vertices that share no quad are solved together on all cores,
        each moving as soon as it is solved; about as few sweeps as Gauss-Seidel. Gauss-Seidel: one
        vertex after the other on a single thread (the paper's sequential procedure).
        Jacobi: every vertex solves against the previous sweep's positions and moves by
        Relaxation Factor of its step, on all cores (the paper's parallel procedure); keeps
        symmetric meshes symmetric but needs about three times as many sweeps or more. All three reach
        about the same quality, and each gives the same result for any number of
        threads.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RelaxationFactor"
                            label="Relaxation Factor"
                            command="SetRelaxationFactor"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1.0" />
        <Documentation>Jacobi only (hidden for the other sweep modes): the fraction of its
        step a vertex moves in a Jacobi sweep, from 0.01 to 1. Full steps (1, the paper's
        procedure) oscillate on graded unstructured meshes; the default 0.5 settles close to
        the Gauss-Seidel result.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SweepMode" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <!-- ======================== Springs (Elastic only) ========================= -->

      <DoubleVectorProperty name="DiagonalWeight"
                            label="Diagonal Weight"
                            command="SetDiagonalWeight"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>m_d in the diagonal spring stiffness E = m_d D_Oddy^p + 1 (p = 2 by
        default, Diagonal Shape Exponent; p = 1 is the paper's eq. 14), D_Oddy the Oddy
        distortion of the spring's quad: the weight of element shape against element size. Larger values give better-shaped cells at a larger side size
        error; 0 makes the diagonals plain springs of constant stiffness.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DiagonalShapeWeight"
                            label="Diagonal Shape Weight"
                            command="SetDiagonalShapeWeight"
                            number_of_elements="1"
                            default_values="-1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" />
        <Documentation>m_s, an expert knob of the diagonal stiffness (not in the paper):
        E = (m_d + m_s) D_Oddy^p + 1, so m_s adds shape weight to Diagonal Weight's m_d
        (also in a triangle's shape spring). -1 (the default): the value Shape Emphasis
        gives (0 at its default, up to 1 at Shape Emphasis 1).</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DiagonalShapeExponent"
                            label="Diagonal Shape Exponent"
                            command="SetDiagonalShapeExponent"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>p of the diagonal stiffness E = (m_d + m_s) D_Oddy^p + 1, from 1 to 4;
        below 1 (the default 0): the p Shape Emphasis gives (2 at its default; p = 2 is not
        in the paper: the most distorted quads get more shape force than
        the paper's eq. 14, p = 1, gives them, the nearly square ones less). At m_d = 0.5 it
        lowered the 99th percentile of the Oddy distortion by 7-31 % on the sample meshes and
        kept the mean side size and growth errors below every baseline method's. Paper
        Preset takes it as 1.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <!-- c and d of the paper's eq. (8). The domains say what the formula is for (a side
           stiffens, not softens, as its length error grows: c >= 0; d is a relative length
           error: d >= 0); the setters take any value today (vtkSetMacro), so a script may
           still set a negative one. -->
      <DoubleVectorProperty name="SideStiffnessC"
                            label="Side Stiffening Rate"
                            command="SetSideStiffnessC"
                            number_of_elements="1"
                            default_values="1.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>c in the side spring stiffness E = 1 + exp(c (|1 - L/l| - d)) (the
        paper's eq. 8), L the side's desired length and l its current length: how fast a side
        stiffens as its length departs from the desired one, 0 or more (default 1, the
        paper's). 0 gives every side the constant stiffness 2.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SideStiffnessD"
                            label="Side Stiffening Onset"
                            command="SetSideStiffnessD"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>d in the side spring stiffness E = 1 + exp(c (|1 - L/l| - d)) (the
        paper's eq. 8): the relative length error |1 - L/l|, 0 or more, beyond which the
        exponential stiffening dominates (default 0, the paper's).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DiagonalRescaling"
                         label="Diagonal Rescaling"
                         command="SetDiagonalRescaling"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Scale each diagonal's ideal length by the ratio of the mean desired to
        the mean current side length of its quad (the paper's optional step, Listing 1, line
        21), so the diagonals pull towards the desired size rather than the current
        one.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DiagonalJacobian"
                         label="Diagonal Jacobian"
                         command="SetDiagonalJacobian"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Active corner" />
          <Entry value="1" text="Paper secant" />
        </EnumerationDomain>
        <Documentation>Which generalized Jacobian of the diagonal springs each vertex's
        semi-smooth Newton solve uses (the diagonal stiffness has a kink where the quad's
        most distorted corner changes). Active corner (default): the gradient of the
        currently largest corner distortion. Paper secant: the paper's secant-like matrix g
        deltaD t^T (its section 4). The spring forces are the same either way; only the
        Newton steps towards their equilibrium differ.</Documentation>
      </IntVectorProperty>

      <!-- =========================== Sweeps and Stopping =========================== -->

      <IntVectorProperty name="MaximumNumberOfSweeps"
                         label="Max Sweeps"
                         command="SetMaximumNumberOfSweeps"
                         number_of_elements="1"
                         default_values="5000">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Upper bound on the number of sweeps over the mesh. A run that reaches
        it without meeting Convergence Tolerance or Quality Patience ends with a "not
        converged" warning and QualitySummary Converged = 0. 0 moves nothing and only
        measures the input.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceTolerance"
                            label="Convergence Tolerance"
                            command="SetConvergenceTolerance"
                            number_of_elements="1"
                            default_values="1e-4">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Stop when, in one sweep, every vertex's full step (the move its rule
        asks for, before damping or relaxation) is below this fraction of its desired size:
        every vertex is then at its own equilibrium. 0 never stops on this
        test.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="QualityPatience"
                         label="Quality Patience"
                         command="SetQualityPatience"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Stopping rule on the measured quality (not in the paper). After every
        sweep the mesh is scored by mean side size error + mean growth error (in radians) +
        mean shape error sqrt(Oddy distortion / 2); the best-scoring sweep is kept, and the run
        stops once the score's gain over the last this many sweeps is at most 1 % of its gain
        since the input (a plateau, whatever the mesh's size); the output is that best sweep.
        The rule does not stop while the best sweep still has an inverted cell. On graded
        meshes the side size error is lowest after a few dozen sweeps and rises again as the
        springs settle, so this gives a better mesh in fewer sweeps. 0 turns the rule off:
        sweep until Convergence Tolerance or Max Sweeps, as the paper does, and
        output the last sweep.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GlobalPredictor"
                         label="Global Predictor"
                         command="SetGlobalPredictor"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Global predictor (not in the paper; elastic method, planar meshes):
        before the sweeps the whole interior is solved at once for a linearised model of the
        springs (sides and diagonals at their desired lengths, directions frozen, a sparse
        symmetric system solved by conjugate gradients); moves that would invert a cell or
        raise its distortion above both its own and Distortion Bound are put back. The sweeps
        then finish. It removes the smooth, mesh-wide part of the error that the sweeps take
        longest over: about half the sweeps, but a p99 Oddy distortion or growth error more
        than 5 % above the 500-sweep reference's on some sample meshes. Off by
        default.</Documentation>
        <Hints>
          <!-- Method Elastic only, and hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="and">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Method" value="0" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="PaperPreset" value="0" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="OscillationDamping"
                         label="Oscillation Damping"
                         command="SetOscillationDamping"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Damp vertices that swing back and forth (not in the paper): a vertex
        whose step reverses its previous move halves its factor (down to 1/16), which
        otherwise grows back by 10 % per sweep up to 1; each vertex moves by the smallest
        factor among the vertices of its quads times its step. Ends the limit cycles the
        plain sweeps can fall into on graded unstructured meshes, where they would otherwise
        never meet Convergence Tolerance; the convergence test still uses the full step, so
        the equilibrium is the same. Off gives the paper's iteration.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="ShapePhaseSweeps"
                         label="Shape Phase Sweeps"
                         command="SetShapePhaseSweeps"
                         number_of_elements="1"
                         default_values="-1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="1000" />
        <Documentation>Final shape phase (not in the paper), for every method: after the
        sweeps, this many sweeps in which every vertex of a quad whose Oddy distortion is above
        Shape Phase Threshold takes the small move that lowers its quads' worst distortion
        most among the moves that raise neither the side size errors of its edges nor the
        growth errors at it and its neighbours (each summed), so the mean side size and
        growth errors never rise. On the sample meshes 20 sweeps lower the 99th percentile
        of the Oddy distortion by 4-19 % and both errors. 0 to 1000 (the phase ends earlier
        once a sweep moves nothing); 0 turns it off; -1 (the default): the count Shape
        Emphasis gives (20 at its default). The vertices move in
        parallel, with the same result on any number of threads.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ShapePhaseThreshold"
                            label="Shape Phase Threshold"
                            command="SetShapePhaseThreshold"
                            number_of_elements="1"
                            default_values="-1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" />
        <Documentation>The Oddy distortion above which a quad's vertices try to move in the
        final shape phase (-1, the default: Shape Emphasis's, 0.5; a 2:1 rectangle scores 1.125). Has no effect while
        Shape Phase Sweeps is 0.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <!-- ================================ Safeguards ================================ -->

      <DoubleVectorProperty name="DistortionBound"
                            label="Distortion Bound"
                            command="SetDistortionBound"
                            number_of_elements="1"
                            default_values="2.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distortion guard (not in the paper), for every method: a vertex move
        may not raise a quad's Oddy distortion above both the worst distortion among the
        vertex's quads before the move and this bound, so the worst output cell is never
        worse than max(worst input cell, bound). A 2:1 rectangle scores 1.125. Without it,
        rough graded meshes drift towards slivers over many sweeps. A huge value (e.g. 1e300)
        turns the guard off; a move that would invert a corner is refused
        regardless.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="Untangling"
                         label="Untangling"
                         command="SetUntangling"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Untangle first (not in the paper): when the input has inverted cells,
        the points around them are first moved to lower a regularised distortion that stays
        finite through a fold (Escobar et al. 2003), until no inverted cell is left that a
        move can fix; then the smoothing runs as usual. A mesh without inverted cells is not
        touched by this stage.</Documentation>
        <Hints>
          <!-- Hidden while Paper Preset overrides it. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PaperPreset" value="0" />
        </Hints>
      </IntVectorProperty>

      <!-- ============================= Per-Vertex Solve ============================= -->

      <!-- A plain entry: no max in the domain (ParaView 5.11 makes an integer with both ends
           a slider); the setter clamps to 1000. -->
      <IntVectorProperty name="MaximumNewtonIterations"
                         label="Max Newton Iterations"
                         command="SetMaximumNewtonIterations"
                         number_of_elements="1"
                         default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Iteration cap of each vertex's solve in a sweep, from 1 to 1000
        (default 20): the semi-smooth Newton solve of the spring forces (Elastic), or the
        Newton minimisation of the vertex objective (the distortion term of both Giuliani
        methods, Product). Not used by Laplacian, whose target is the neighbours' mean
        (hidden there).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="NewtonResidualTolerance"
                            label="Newton Residual Tolerance"
                            command="SetNewtonResidualTolerance"
                            number_of_elements="1"
                            default_values="1e-10"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A vertex's solve stops when its residual falls below this: the
        (dimensionless) spring force sum |f| for Elastic, the objective's gradient norm
        times the local desired size for Giuliani, Giuliani (Sarrate-Huerta) and
        Product.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NewtonStepTolerance"
                            label="Newton Step Tolerance"
                            command="SetNewtonStepTolerance"
                            number_of_elements="1"
                            default_values="1e-8"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A vertex's solve stops when its last Newton step is below this
        fraction of the local desired size.</Documentation>
      </DoubleVectorProperty>

      <!-- =============================== Performance =============================== -->

      <!-- A plain entry: no max in the domain (see Max Newton Iterations); the setter
           clamps to 1024. Shown for every sweep mode: under Gauss-Seidel the sweeps are
           sequential, but untangling, the quality scoring of every sweep and the damping
           still run on the threads. -->
      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Threads of the smoothing's parallel loops on each process (every
        pvserver or pvbatch rank has its own), from 0 to 1024: the sweeps of Colored
        Gauss-Seidel and Jacobi, and in every sweep mode untangling, the quality scoring
        after each sweep (Quality Patience) and the oscillation damping; Gauss-Seidel's
        sweeps themselves run one vertex after the other. 0 (the default) leaves the number
        to VTK's thread backend: every core. The filter runs on the STDThread backend, or on
        the one the environment variable VTK_SMP_BACKEND_IN_USE names (Sequential: one
        thread). The result is the same bit for bit for any number of
        threads.</Documentation>
      </IntVectorProperty>

      <!-- The groups, in panel order. A group's Hints apply to each of its properties. -->
      <PropertyGroup label="Size">
        <Property name="SizeSource" />
        <Property name="SizeArray" />
        <Property name="SizeSmoothingRings" />
        <Property name="ConstantSize" />
      </PropertyGroup>
      <PropertyGroup label="Fixed Points">
        <Property name="FixedPointsArray" />
      </PropertyGroup>
      <PropertyGroup label="Boundary">
        <Property name="BoundarySliding" />
        <Property name="FeatureAngle" />
      </PropertyGroup>
      <PropertyGroup label="Method">
        <Property name="Method" />
        <Property name="PaperPreset" />
        <Property name="ShapeEmphasis" />
        <Property name="SweepMode" />
        <Property name="RelaxationFactor" />
      </PropertyGroup>
      <PropertyGroup label="Springs">
        <Property name="DiagonalWeight" />
        <Property name="DiagonalShapeWeight" />
        <Property name="DiagonalShapeExponent" />
        <Property name="SideStiffnessC" />
        <Property name="SideStiffnessD" />
        <Property name="DiagonalRescaling" />
        <Property name="DiagonalJacobian" />
        <Hints>
          <!-- Method Elastic only. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Sweeps and Stopping">
        <Property name="MaximumNumberOfSweeps" />
        <Property name="ConvergenceTolerance" />
        <Property name="QualityPatience" />
        <Property name="GlobalPredictor" />
        <Property name="OscillationDamping" />
        <Property name="ShapePhaseSweeps" />
        <Property name="ShapePhaseThreshold" />
      </PropertyGroup>
      <PropertyGroup label="Safeguards">
        <Property name="DistortionBound" />
        <Property name="Untangling" />
      </PropertyGroup>
      <PropertyGroup label="Per-Vertex Solve">
        <Property name="MaximumNewtonIterations" />
        <Property name="NewtonResidualTolerance" />
        <Property name="NewtonStepTolerance" />
        <Hints>
          <!-- Every method but Laplacian (a closed-form target, no iterations). -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="1" inverse="1" />
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Performance">
        <Property name="NumberOfThreads" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Quad Mesh" />
      </Hints>
      <OutputPort name="Smoothed Mesh" index="0" />
      <OutputPort name="Quality Summary" index="1" />
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
