<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ElasticQuadSmoother"
                 class="vtkElasticQuadSmoother"
                 label="Elastic Quad Smoother">
      <Documentation
        long_help="Smooth a planar quadrilateral mesh with nonlinear side and diagonal springs (Blecua and Falco)."
        short_help="Elastic smoothing of planar quad meshes.">
        Moves the interior vertices of a planar quad mesh to the equilibrium of nonlinear
        springs: every quad side is a spring whose rest length comes from a per-vertex size
        field, and every diagonal is a spring whose rest length minimises the Oddy distortion
        of its quad. Boundary vertices and vertices flagged in the optional fixed-points array
        never move; topology never changes. The output carries the cell arrays OddyDistortion,
        SideSizeError and GrowthError (degrees) and the field array QualitySummary (tuple 0:
        input, tuple 1: output).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <!-- The size field is required: the filter is greyed out without a point array. -->
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <!-- The mask is optional, so its domain must not make the filter unavailable. -->
        <InputArrayDomain name="fixed_array" attribute_type="point" number_of_components="1"
                          optional="1" />
        <Documentation>A vtkPolyData made only of quads lying in one plane, with a
        point-data size array.</Documentation>
      </InputProperty>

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
        <Documentation>The per-vertex rule. Elastic (default): Blecua and Falco's side and
        diagonal springs. The others are the baselines of the paper's Table 1, run through the
        same sweeps, convergence test and no-inversion guard: Laplacian (each vertex to the
        mean of its side neighbours); Giuliani (1982: the mean of the minimisers of a
        distortion and a squeeze function of the corner triangles around the vertex); Giuliani (Sarrate-Huerta) (the 2000
        size-respecting variant); Product (per-vertex minimisation of distortion times size
        error, after Gargallo-Peiro, Roca and Sarrate 2014, with the Oddy distortion). The
        exact Giuliani, Sarrate-Huerta and Product functionals are reconstructions; the
        README's "Smoothing methods" gives the formulas used. The spring properties apply to
        Elastic only and are hidden for the others.</Documentation>
      </IntVectorProperty>

      <!-- SetInputArrayToProcess(idx, port, connection, association, name). The full-length
           default (";"-separated) carries idx 0 and prefers an array called "size". -->
      <StringVectorProperty name="SizeArray"
                            label="Size Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="0;0;0;0;size"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array with the desired element side length at each vertex
        (positive, finite). Defaults to the array named "size".</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="FixedPointsArray"
                            label="Fixed Points Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="1;0;0;0;None"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="fixed_array"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Optional point array; vertices where it is non-zero never move.
        "None" pins no vertex (boundary vertices are always fixed).</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="SweepMode"
                         label="Sweep Mode"
                         command="SetSweepMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Colored Gauss-Seidel" />
          <Entry value="1" text="Gauss-Seidel" />
          <Entry value="0" text="Jacobi" />
          <Entry value="3" text="Global Newton" />
        </EnumerationDomain>
        <Documentation>Colored Gauss-Seidel (default): vertices that share no quad are solved
        together on all cores, each moving as soon as it is solved; few sweeps. Gauss-Seidel:
        one vertex after the other (the paper's sequential procedure). Jacobi: every vertex
        solves against the previous sweep's positions (the paper's parallel procedure, relaxed
        by Relaxation Factor); keeps symmetric meshes symmetric but needs many more
        sweeps. Global Newton: all vertices at once by Newton's method with a sparse linear
        solve per iteration, under the same guard, coloured Gauss-Seidel finishing if Newton
        stalls; tens of iterations where the sweeps need hundreds only where the guard is
        inactive, slower than the default on guarded and large meshes (its preconditioner's
        cost grows faster than the mesh: README.md).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RelaxationFactor"
                            label="Relaxation Factor"
                            command="SetRelaxationFactor"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1.0" />
        <Documentation>Fraction of its Newton step a vertex moves in a Jacobi sweep. Full
        steps (1) oscillate on graded unstructured meshes.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SweepMode" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaximumNumberOfSweeps"
                         label="Maximum Number Of Sweeps"
                         command="SetMaximumNumberOfSweeps"
                         number_of_elements="1"
                         default_values="5000">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Upper bound on the number of sweeps over the mesh.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceTolerance"
                            label="Convergence Tolerance"
                            command="SetConvergenceTolerance"
                            number_of_elements="1"
                            default_values="1e-4">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Stop when every vertex's Newton displacement is below this fraction of
        its desired size.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="QualityPatience"
                         label="Quality Patience"
                         command="SetQualityPatience"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Stopping rule on the measured quality (not in the paper): measure the
        mesh after every sweep (mean side size error + mean growth error in radians + mean
        shape error sqrt(Oddy/2)), keep the best iterate, and stop after this many sweeps
        without improvement. On graded meshes the size error is lowest after a few dozen
        sweeps and rises again as the springs settle. 0 sweeps to the convergence tolerance,
        as the paper does.</Documentation>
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
        factor among the vertices of its quads times its step. Ends the limit
        cycles the plain sweeps can fall into on graded unstructured meshes; convergence is
        still tested on the full step. Off gives the paper's iteration.</Documentation>
      </IntVectorProperty>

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
      </IntVectorProperty>

      <DoubleVectorProperty name="SideStiffnessC"
                            label="Side Stiffness C"
                            command="SetSideStiffnessC"
                            number_of_elements="1"
                            default_values="1.0"
                            panel_visibility="advanced">
        <Documentation>c in the side stiffness E = 1 + exp(c (|1 - L/l| - d)) (eq. 8): how
        fast a side stiffens as its length departs from the desired one.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SideStiffnessD"
                            label="Side Stiffness D"
                            command="SetSideStiffnessD"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <Documentation>d in the side stiffness E = 1 + exp(c (|1 - L/l| - d)) (eq. 8): the
        relative length error at which stiffening sets in.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DiagonalWeight"
                            label="Diagonal Weight"
                            command="SetDiagonalWeight"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>m_d in the diagonal stiffness E = m_d D_Oddy + 1 (eq. 14): weight of
        element shape against element size.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="DiagonalRescaling"
                         label="Diagonal Rescaling"
                         command="SetDiagonalRescaling"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Scale each ideal diagonal length by the ratio of the mean desired to
        the mean actual side length of its quad (Listing 1, line 21).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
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
        <Documentation>Generalized Jacobian of the diagonal springs in the per-vertex
        semi-smooth Newton: the gradient of the active (largest) corner distortion, or the
        paper's secant-like matrix g deltaD t^T (section 4).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNewtonIterations"
                         label="Maximum Newton Iterations"
                         command="SetMaximumNewtonIterations"
                         number_of_elements="1"
                         default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Iteration cap of each vertex's Newton solve.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="NewtonResidualTolerance"
                            label="Newton Residual Tolerance"
                            command="SetNewtonResidualTolerance"
                            number_of_elements="1"
                            default_values="1e-10"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A vertex's Newton solve stops when the (dimensionless) force sum |f|
        falls below this.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NewtonStepTolerance"
                            label="Newton Step Tolerance"
                            command="SetNewtonStepTolerance"
                            number_of_elements="1"
                            default_values="1e-8"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A vertex's Newton solve stops when its step is below this fraction of
        the local desired size.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DistortionBound"
                            label="Distortion Bound"
                            command="SetDistortionBound"
                            number_of_elements="1"
                            default_values="2.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distortion guard (not in the paper): a vertex move may not raise a
        quad's Oddy distortion above both the worst distortion among the vertex's quads before
        the move and this bound, so the
        worst output cell is never worse than max(worst input cell, bound). Without it, rough
        graded meshes drift towards slivers over many sweeps. Use a huge value to turn it
        off.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>Threads for the Jacobi sweep and the quality measures; 0 uses every
        core. The result is identical for any number of threads.</Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Quad Mesh" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
