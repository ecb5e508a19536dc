<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DevelopabilityFlow" class="vtkDevelopabilityFlowFilter" label="Developability Flow">
      <Documentation
        short_help="Evolve a triangle mesh toward a piecewise developable surface."
        long_help="Minimizes a developability energy (Stein, Grinspun, Crane: Developability of Triangle Meshes, SIGGRAPH 2018) over the vertex positions, so that the mesh becomes made of flattenable pieces joined along seams.">
        Developability Flow minimizes one of the six developability energies of the paper (see
        EnergyType), each a sum of per-vertex terms, with L-BFGS (or another Optimizer) on
        coordinates normalized to a unit bounding-box diagonal; it flips or collapses triangles whose
        angles become tiny (Remesh) and, with SubdivisionLevels, refines the mesh coarse to fine. Polygons and strips are triangulated; lines and
        vertices are ignored with a warning. The mesh must be manifold, consistently oriented,
        finite and free of zero-area triangles; otherwise the filter reports the problem and its
        count. Output point data: DevelopabilityEnergy (the per-vertex term of the energy; zero at boundary
        vertices and at vertices with fewer than four faces, the paper's triple points),
        GaussianCurvature (angle defect 2 pi minus the angle sum, radians; zero on the boundary),
        RulingDirection (unit eigenvector of the smallest eigenvalue of A_i, sign arbitrary; the
        ruling line at hinge vertices). Field data: TotalEnergy, EnergyHistory (initial energy,
        then one value per accepted iteration), Iterations. The output is coloured by
        DevelopabilityEnergy (its active scalars; in the GUI on a log scale from 1e-6 to 0.1): the
        seams, where the energy gathers, glow on the flat pieces. With
        SnapshotInterval, the evolution is recorded and exposed as time steps (time = iteration),
        to be scrubbed with the animation controls without running the flow again. The input is
        never modified; interrupting the filter returns the best mesh reached so far.

        EnergyType: each energy is a sum over vertices of a term E_i that is zero exactly when the
        vertex star is a hinge or flat. Boundary vertices and vertices with fewer than four faces
        (triple points) have no term of their own. Covariance: lambda_i, the smallest eigenvalue of
        A_i = sum of theta N N^T over the star (paper eq. 3-4). CovarianceMax: min over unit u of
        the max over the star of (u.N)^2 (eq. 6), evaluated at the spherical circumcentres of
        triples of the normals and their antipodes (App. B.4). Combinatorial: the minimum over the
        bipartitions of the cyclic star into two contiguous arcs of the normals' deviation from
        their arc means (eq. 1-2, first line of eq. 1). CombinatorialMax: the same bipartitions with
        the largest squared distance of two normals within an arc (eq. 5). IntrinsicCovariance: the
        smallest eigenvalue of the 2x2 matrix of the normals log-mapped at the area-weighted vertex
        normal (App. B.5). IntrinsicMaxWidth: the squared minimum width of the convex hull of those
        log-mapped normals (App. B.5.1). The max and combinatorial energies are only piecewise
        smooth; the flow then follows a subgradient. The default, Covariance, was chosen by
        measurement: after 200 iterations on the bunny, spot and hand meshes it leaves the largest
        share of vertices with an angle defect below 1e-3 rad of all six energies.

        Optimizer: LBFGS is limited-memory BFGS (memory 8) with the Lewis-Overton weak-Wolfe line
        search, which the paper recommends for these nonsmooth energies; a failed line search
        returns to the best point and resets the memory. GradientDescent: steepest descent with
        Armijo backtracking. FixedStep: steepest descent with the step StepSize.

        MaximumIterations: 0 evaluates only: no iteration, no remeshing, no subdivision; the output
        points are the input points (triangulated and merged), with the energy arrays computed.

        SubdivisionLevels: 0: no subdivision. L greater than 0: the coarse-to-fine schedule of the
        paper (sections 4.2, 5.2): optimize until the gradient tolerance, stagnation or
        MaximumIterations, apply regular 4-1 subdivision, continue, L times. Each level multiplies
        the triangle count by 4. The default 2 was measured (see the README): two levels leave
        83-94 % of the interior vertices of the test meshes flat and lower their energy 13-68 times;
        one level 61-82 % and 6.6-43 times, the torus below tenfold, in about a fifth of the time.

        Remesh: flips the longest edge of triangles with two small angles and collapses the short
        edge of triangles with one (paper section 4.3) whenever a corner falls below
        SmallAngleThreshold. Boundaries stay boundaries and fixed points stay.

        SmallAngleThreshold: the optimizer stops for a repair when a corner falls below half of it,
        and each repair (and the one at the end of every level) fixes every corner below it.

        FidelityWeight: the penalty measures lengths in units of the bounding-box diagonal, weights
        each vertex by its area relative to the mean and is summed over vertices like the energy.

        MaximumDisplacement: a stiff penalty beyond the limit keeps the result within about this
        distance of the input surface (the pure flow grows needle-like SPIKE vertices at horns, fins
        and fingertips, 4-7 % of the diagonal away on real meshes). A point that remeshing removes
        hands its start position to the point it merged into, so the input's tips and corners too
        stay within the limit of the result. 0 turns the limit off (the paper's pure flow).

        SnapshotInterval: the iterations are counted across the whole schedule (time 0 is the input,
        then N, 2N, ... up to MaximumIterations x (SubdivisionLevels + 1)). A time gets the latest
        record at or before it, times after the last iteration get the result (the animation starts
        at time 0, the input: Last Frame shows the result). Changing only the time never runs the
        flow again; the time is not passed on to the input. Each record keeps a copy of the mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="fixed_points_arrays" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A surface mesh (vtkPolyData with triangles, polygons or strips).</Documentation>
      </InputProperty>
      <IntVectorProperty name="EnergyType" command="SetEnergyType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Covariance"/>
          <Entry value="1" text="CovarianceMax"/>
          <Entry value="2" text="Combinatorial"/>
          <Entry value="3" text="CombinatorialMax"/>
          <Entry value="4" text="IntrinsicCovariance"/>
          <Entry value="5" text="IntrinsicMaxWidth"/>
        </EnumerationDomain>
        <Documentation>
          The developability energy to minimize: Covariance (eq. 3-4), CovarianceMax (eq. 6),
          Combinatorial (eq. 1-2), CombinatorialMax (eq. 5), IntrinsicCovariance (App. B.5),
          IntrinsicMaxWidth (App. B.5.1). Default Covariance. Values: the six entries (0 to 5).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Optimizer" command="SetOptimizer" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LBFGS"/>
          <Entry value="1" text="GradientDescent"/>
          <Entry value="2" text="FixedStep"/>
        </EnumerationDomain>
        <Documentation>
          The descent method: LBFGS (limited-memory BFGS, which the paper recommends),
          GradientDescent (steepest descent with backtracking) or FixedStep (steepest descent with
          the step StepSize). Default LBFGS; values: the three entries (0 to 2).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Number of accepted steps per resolution level, at most: a level after the first also ends
          when its energy falls by less than 1 % over 10 steps (0: evaluate the energy only).
          Default 200; range [0, 100000].
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GradientTolerance" command="SetGradientTolerance" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Stop a level when the norm of the energy gradient falls below this fraction of its
          value at the start of the level. Default 0.001; range [0, 1].
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepSize" command="SetStepSize" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-06"/>
        <Documentation>
          FixedStep only (shown when Optimizer is FixedStep): how far the fastest-moving vertex
          coordinate moves per step, as a fraction of the bounding-box diagonal. Default 0.001;
          range [1e-06, 0.1].
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="SubdivisionLevels" command="SetSubdivisionLevels" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="4"/>
        <Documentation>
          Number of coarse-to-fine levels (paper §4.2, §5.2): optimize, apply regular 4-1
          subdivision (4 times the triangles) and continue, L times; 0: no subdivision. Default 2;
          range [0, 4].
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Remesh" command="SetRemesh" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Flip or collapse triangles whenever a corner falls below SmallAngleThreshold (paper §4.3).
          Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmallAngleThreshold" command="SetSmallAngleThreshold" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01"/>
        <Documentation>
          The corner angle, in degrees, below which Remesh flips or collapses triangles. Default 2;
          range [0.01, 20].
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Remesh" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FidelityWeight" command="SetFidelityWeight" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of a penalty on the squared distance of each vertex to its start position, to trade
          developability for fidelity to the design. Default 0 (the paper's pure flow);
          range [0, 1e9]; about 10-100 visibly holds the shape.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumDisplacement" command="SetMaximumDisplacement" number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Largest distance a point may move from its start position, as a fraction of the input's
          bounding-box diagonal (0: no limit). Default 0.02; range [0, 1].
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FixedPointsArray" command="SetFixedPointsArray" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="fixed_points_arrays" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <NoDefault/>
        </Hints>
        <Documentation>
          Name of an input point-data array whose non-zero entries mark points that must not move
          (a boundary, a mounting face). Default empty (no fixed points); any numeric point-data
          array of the input.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MergeCoincidentPoints" command="SetMergeCoincidentPoints" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Merge points with identical coordinates before building the connectivity (readers such
          as OBJ split points at texture seams, which would leave cracks). Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SnapshotInterval" command="SetSnapshotInterval" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Record the mesh every N accepted iterations and expose the records as time steps
          (time = iteration), so that the animation controls scrub through the evolution. Default 0
          (off: no time steps); range [0, 100000].
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time steps (iterations) the output offers when SnapshotInterval is on.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfFlowRuns" command="GetNumberOfFlowRuns" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many times the flow has run (updates served from the cache do not count).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Energy">
        <Property name="EnergyType"/>
      </PropertyGroup>
      <PropertyGroup label="Optimization">
        <Property name="Optimizer"/>
        <Property name="MaximumIterations"/>
        <Property name="GradientTolerance"/>
        <Property name="StepSize"/>
      </PropertyGroup>
      <PropertyGroup label="Refinement">
        <Property name="SubdivisionLevels"/>
        <Property name="Remesh"/>
        <Property name="SmallAngleThreshold"/>
      </PropertyGroup>
      <PropertyGroup label="Constraints">
        <Property name="FidelityWeight"/>
        <Property name="MaximumDisplacement"/>
        <Property name="FixedPointsArray"/>
      </PropertyGroup>
      <PropertyGroup label="Input/output">
        <Property name="MergeCoincidentPoints"/>
        <Property name="SnapshotInterval"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Developability"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="DevelopabilitySubdivide" class="vtkDevelopabilitySubdivideFilter" label="Developability Subdivide">
      <Documentation
        short_help="Regular 4-1 (midpoint) subdivision of a triangle mesh, without smoothing."
        long_help="Splits every triangle into four by its edge midpoints (Stein, Grinspun, Crane: Developability of Triangle Meshes, SIGGRAPH 2018, section 4.2), so that a following Developability Flow can refine its seams.">
        Developability Subdivide splits every triangle into four by its edge midpoints,
        NumberOfSubdivisions times; the shape is unchanged (no smoothing). Each level multiplies the
        number of triangles by 4 and adds one point per edge. Polygons and strips are triangulated;
        lines and vertices are ignored with a warning. The mesh must be manifold, consistently
        oriented and finite (zero-area triangles are allowed); otherwise the filter reports the
        problem and its count. The output keeps the original (triangulated, merged) points first,
        unchanged and in order, followed by the new midpoints. Point data are interpolated at the
        new points (the mean of the two end points of the split edge), cell data are copied to the
        four children of each triangle, field data are passed, and point and cell normals are
        dropped. The input is never modified; interrupting the filter returns the last completed
        level.

        NumberOfSubdivisions: the output has 4^n times as many triangles as the triangulated input;
        0 returns the triangulated, merged input.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface mesh (vtkPolyData with triangles, polygons or strips).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSubdivisions" command="SetNumberOfSubdivisions" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>
          Number of regular 4-1 subdivisions, each multiplying the triangle count by 4 (0 returns
          the triangulated, merged input). Default 1; range [0, 8].
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MergeCoincidentPoints" command="SetMergeCoincidentPoints" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Merge points with identical coordinates before building the connectivity (readers such
          as OBJ split points at texture seams, which would leave cracks). Default on.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Subdivision">
        <Property name="NumberOfSubdivisions"/>
      </PropertyGroup>
      <PropertyGroup label="Input">
        <Property name="MergeCoincidentPoints"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Developability"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="DevelopabilitySeamCut" class="vtkDevelopabilitySeamCutFilter" label="Developability Seam Cut">
      <Documentation
        short_help="Cut a piecewise developable surface open along its seams into disk-like pieces."
        long_help="Cuts the mesh along a cut graph through every vertex whose developability energy exceeds EnergyThreshold (Stein, Grinspun, Crane: Developability of Triangle Meshes, SIGGRAPH 2018, section 4.4), through every boundary loop and, on surfaces with handles, around them, so that every piece is a topological disk ready for flattening.">
        Developability Seam Cut makes every interior vertex whose energy exceeds EnergyThreshold (the
        paper's epsilon) a puncture and joins all punctures and boundary loops by shortest paths
        (plus a system of loops around the handles of a surface of genus g greater than 0), so that
        every resulting piece is a topological disk. Paths minimize the edge weight |e| (LengthWeight
        + RulingWeight (1 - a_e)), a_e in [0, 1] the alignment of the edge with the ruling directions
        at its ends, so that seams follow the rulings. A closed component without a puncture is cut
        from its vertex of largest energy. The energy is the input's point array
        DevelopabilityEnergy (the output of Developability Flow) when present, otherwise it is
        computed with EnergyType (as Developability Flow with MaximumIterations 0 computes it); the
        rulings are the input's RulingDirection when present, otherwise computed the same way.
        Polygons and strips are triangulated; lines and vertices are ignored with a warning. The
        mesh must be manifold, consistently oriented and finite (and free of zero-area triangles
        when the energy has to be computed); otherwise the filter reports the problem and its
        count. Output port 0 (Cut Mesh): the same triangles and positions with the points on the
        cut duplicated once per wedge; point data: the input's, copied from the point each copy
        comes from, and vtkOriginalPointIds (that input point id); cell data: the input's and
        PatchId (the piece); field data: NumberOfPieces, SeamLength (total length of the cut
        edges), NumberOfPunctures. Output port 1 (Seams): one polyline per cut path between branch
        points, end points and boundary points (every cut edge exactly once), at the input
        positions, with point data vtkOriginalPointIds and cell data Length. The input is never
        modified.

        CutMode: Seams (default): the closed seam curves through the curved points (angle defect
        above AngleDefectThreshold), where the flow has gathered the curvature, are cut first and in
        full, thinned to one edge wide (regions under 1 % of their component's area join their
        largest neighbour), so that every piece is one developable patch, and so is every edge
        across which the surface folds back onto itself (neighbouring normals N·N below -0.9: a fold
        no sheet can make inside a piece); the remaining punctures, boundaries and handles are then
        joined as in Punctures. Punctures: one cut graph through the punctures alone (a Steiner tree
        on a sphere).

        EnergyThreshold: boundary points are never punctures. The paper's Fig. 20 uses 0.01 to
        0.001.

        AngleDefectThreshold: a point with nonzero angle defect left inside a piece forces scale
        distortion into its flattening, and the covariance energy misses spike-like vertices (paper
        section 4.1, Fig. 9). The default 0.003 was measured: mean |log scale| of the flattened
        bunny 0.0043 against 0.021 at 0.05.

        LengthWeight: LengthWeight and RulingWeight may not both be 0.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface mesh (vtkPolyData with triangles, polygons or strips), typically the output of Developability Flow.</Documentation>
      </InputProperty>
      <OutputPort name="Cut Mesh" index="0"/>
      <OutputPort name="Seams" index="1"/>
      <IntVectorProperty name="CutMode" command="SetCutMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Seams"/>
          <Entry value="1" text="Punctures"/>
        </EnumerationDomain>
        <Documentation>
          How the cut is made: Seams cuts the closed seam curves through the curved points (and the
          folds) first, then joins the rest; Punctures makes one cut graph through the punctures
          alone. Default Seams.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EnergyThreshold" command="SetEnergyThreshold" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The paper's epsilon (§4.4): interior points whose DevelopabilityEnergy exceeds it are
          punctures that the cut passes through. Default 0.001; range [0, 1e9].
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleDefectThreshold" command="SetAngleDefectThreshold" number_of_elements="1" default_values="0.003">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Interior points whose angle defect |GaussianCurvature| (radians) exceeds it are punctures
          too (in Seams mode: the curved points the seam curves run through). Default 0.003;
          range [0, 1e9] (a large value disables the test).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EnergyType" command="SetEnergyType" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Covariance"/>
          <Entry value="1" text="CovarianceMax"/>
          <Entry value="2" text="Combinatorial"/>
          <Entry value="3" text="CombinatorialMax"/>
          <Entry value="4" text="IntrinsicCovariance"/>
          <Entry value="5" text="IntrinsicMaxWidth"/>
        </EnumerationDomain>
        <Documentation>
          The developability energy computed when the input has no point array
          DevelopabilityEnergy (ignored otherwise), with the same entries and definitions as the
          EnergyType of Developability Flow. Default Covariance; values: the six entries (0 to 5).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LengthWeight" command="SetLengthWeight" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the edge length in the cut's edge weight |e| (LengthWeight + RulingWeight
          (1 - a_e)). Default 1; range [0, 1e9].
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RulingWeight" command="SetRulingWeight" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Weight of the misalignment 1 - a_e of an edge with the ruling directions at its two ends
          (times its length) in the cut's edge weight: larger values make the seams follow the
          rulings. Default 1; range [0, 1e9].
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MergeCoincidentPoints" command="SetMergeCoincidentPoints" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Merge points with identical coordinates before building the connectivity (readers such
          as OBJ split points at texture seams, which would leave cracks). Default on.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Cut">
        <Property name="CutMode"/>
        <Property name="EnergyThreshold"/>
        <Property name="AngleDefectThreshold"/>
        <Property name="EnergyType"/>
      </PropertyGroup>
      <PropertyGroup label="Cut weights">
        <Property name="LengthWeight"/>
        <Property name="RulingWeight"/>
      </PropertyGroup>
      <PropertyGroup label="Input">
        <Property name="MergeCoincidentPoints"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Developability"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="DevelopabilityFlatten" class="vtkDevelopabilityFlattenFilter" label="Developability Flatten">
      <Documentation
        short_help="Flatten disk-shaped pieces into a true-scale layout: texture coordinates and a flat mesh."
        long_help="Flattens every piece of a cut, piecewise developable surface (Stein, Grinspun, Crane: Developability of Triangle Meshes, SIGGRAPH 2018, section 4.4) by boundary first flattening (Sawhney, Crane 2017) with zero scale factor on the boundary, at true scale, and lays the pieces out side by side.">
        Developability Flatten flattens every connected component (piece) of its input by boundary
        first flattening with zero log scale factor on the boundary: the map is conformal, keeps the
        boundary lengths and is an isometry on exactly developable pieces. The layout is at true
        scale (the input's length units, not normalized); the pieces are laid out side by side
        without touching, each turned so that its principal axis is horizontal. With
        ResolveOverlaps, a piece whose layout overlaps itself is split between the crossing
        boundary segments and flattened again, until no piece overlaps. The input is
        typically the Cut Mesh of Developability Seam Cut, or any mesh whose components are
        topological disks. Coincident points are never merged blindly: the duplicated points along
        the seams are the cut; only crack gluing and MergePieces join copies, where the layout
        shows that the seam is not needed. Polygons and strips are triangulated; lines and vertices are ignored with
        a warning. The mesh must be manifold, consistently oriented, finite and free of zero-area
        triangles, and every piece must be a disk; otherwise the filter reports the problem (a
        piece that is not a disk by its number, Euler characteristic and boundary loops). Output
        port 0 (Flattened Mesh): the input points and triangles with the input's arrays, the active
        texture coordinates "Texture Coordinates" (2 components, the layout position), point data
        LogConformalFactor (half the log of the layout-to-3D area ratio around the point), cell
        data QuasiConformalDistortion (sigma_max/sigma_min of the map, 1 = conformal),
        AreaDistortion (signed area ratio, negative when flipped) and PatchId (the piece), field
        data MeanAbsLogConformalFactor, MaxAbsLogConformalFactor, MaxQuasiConformalDistortion,
        FlippedTriangles, NumberOfPieces, OverlappingPieces, OverlapSplits, DistortionSlits,
        MergedPieces, GluedCrackEdges and GluedCrackLength. With GlueCracks, the two copies of a
        glued seam point become one point (the smaller id); with MergePieces, the copies of each
        point of a joined seam become one point (the larger piece's). Points on the paths
        that split overlapping pieces are duplicated (with vtkOriginalPointIds, the input point of
        each point, when the input has none). Output port 1 (Layout): the same triangles and
        arrays with the points at (u, v, 0); normals are dropped. The input is never modified.

        ResolveOverlaps: a piece whose layout overlaps itself (two boundary segments cross) is split
        along a short interior path between the crossing segments (every crossing of a piece in one
        pass) and the parts are flattened again, until none overlaps (the paper split such layouts
        by hand). Off: such pieces stay whole and
        are counted in OverlappingPieces, with a warning.

        GlueCracks: seam branches that end inside a piece (paper section 4.4) are zipped closed from
        their end while their two sides lie within CrackTolerance of each other in the layout, and
        the piece is flattened again, round after round; a gluing that would flip a triangle, add an
        overlap or break the disk is not done. The two sides are found by vtkOriginalPointIds (Seam
        Cut's output has it) or by equal coordinates; a glued point becomes one point. Counted in
        GluedCrackEdges and GluedCrackLength.

        DistortionTolerance: while a piece flattens with a mean |log scale| (over its points) above
        this, it is slit from its interior point of largest |log scale| to its boundary along the
        most curved path (the curvature below Seam Cut's threshold left inside it) and flattened
        again, in rounds of 1, 3, 9, ... slits per flattening, at most 20 slits per piece; a slit
        that does not lower the mean is undone. 0 turns slitting off.

        MergePieces: two neighbouring pieces are joined along their common seam when their layouts
        already fit together there: smallest pieces first, the smaller piece is moved rigidly onto
        the larger one along the longest stretch of their seam whose layout angles add up to a full
        turn, the seam points there become one point, and the merge is kept when no triangle beside
        the seam flips or distorts beyond the worse of the two pieces (or DistortionTolerance) and
        the merged piece does not overlap itself. Then a piece that found no such fit (smallest
        first) is welded to a neighbour along their whole seam and the union flattened again, kept
        when its mean |log scale| stays within 0.003 (max 0.03) without overlap or flip. Counted in
        MergedPieces.

        BoundaryMode: the two boundary problems of boundary first flattening. BoundaryLengths
        (default): zero log scale factor on the boundary, every boundary edge keeps its 3D length
        and the boundary curvature follows (the paper's choice: the least area distortion, isometric
        on developable pieces). BoundaryAngles: the layout's boundary turns by the 3D geodesic
        curvature at every boundary point (plus the piece's interior angle defect spread by length,
        so that the curve closes) and the lengths follow.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A surface mesh whose connected components are topological disks, typically the Cut Mesh of Developability Seam Cut.</Documentation>
      </InputProperty>
      <OutputPort name="Flattened Mesh" index="0"/>
      <OutputPort name="Layout" index="1"/>
      <DoubleVectorProperty name="PieceMargin" command="SetPieceMargin" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Gap between neighbouring pieces in the layout, as a fraction of the largest piece's
          extent. Default 0.05; range [0, 10].
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ResolveOverlaps" command="SetResolveOverlaps" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Split pieces whose layout overlaps itself and flatten the parts again, until none overlaps
          (off: such pieces stay whole, with a warning). Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GlueCracks" command="SetGlueCracks" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Zip closed the seam branches that end inside a piece while their two sides lie within
          CrackTolerance in the layout (paper §4.4): fewer, larger pieces. Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CrackTolerance" command="SetCrackTolerance" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How close the two sides of a crack must lie in the layout to be glued, as a fraction of
          the length of the seam edge they end (0: only exactly coinciding sides).
          Default 0.02; range [0, 1].
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DistortionTolerance" command="SetDistortionTolerance" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Slit a piece whose mean |log scale| exceeds this along its most curved path and flatten it
          again (0: no slitting). Default 0.001; range [0, 1].
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MergePieces" command="SetMergePieces" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Join neighbouring pieces along their common seam where their layouts fit together, or
          where their union flattens again with little distortion: fewer pieces, shorter seams.
          Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryMode" command="SetBoundaryMode" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="BoundaryLengths"/>
          <Entry value="1" text="BoundaryAngles"/>
        </EnumerationDomain>
        <Documentation>
          What the boundary of each piece keeps in boundary first flattening: BoundaryLengths (its
          3D edge lengths, the paper's choice) or BoundaryAngles (its 3D geodesic curvature).
          Default BoundaryLengths; values: the two entries (0, 1).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Flattening">
        <Property name="BoundaryMode"/>
      </PropertyGroup>
      <PropertyGroup label="Pieces">
        <Property name="ResolveOverlaps"/>
        <Property name="GlueCracks"/>
        <Property name="CrackTolerance"/>
        <Property name="DistortionTolerance"/>
        <Property name="MergePieces"/>
      </PropertyGroup>
      <PropertyGroup label="Layout">
        <Property name="PieceMargin"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Developability"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="DevelopabilityRulings" class="vtkDevelopabilityRulingsFilter" label="Developability Rulings">
      <Documentation
        short_help="The rulings of a developable result as straight 3D lines."
        long_help="Traces the rulings (the straight lines along which a developable piece does not bend) across the flat regions of Developability Flow's result.">
        A developable piece is swept by straight lines, its rulings, along which the surface does
        not bend (section 4.1 of the paper: the ruling direction is the eigenvector of the
        smallest eigenvalue of the normal covariance). This filter traces them across the flat
        regions of Developability Flow's output, or of Seam Cut's or Flatten's after it: straight
        segments along the point data RulingDirection, seeded every Spacing, ended at the
        boundary (the seams of a cut mesh), at points whose DevelopabilityEnergy exceeds
        EnergyThreshold (the seams of an uncut result), where the rulings of a triangle disagree
        or turn, and half a spacing from another line. Output: one polyline per ruling, cell data
        Length and, for a cut or flattened input, PatchId. The input is never modified.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>
          The output of Developability Flow (or of Seam Cut or Flatten after it), with the point
          data RulingDirection and DevelopabilityEnergy.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1" default_values="0.02">
        <DoubleRangeDomain name="range" min="0.0001"/>
        <Documentation>
          Distance between neighbouring ruling lines, as a fraction of the bounding-box diagonal.
          Default 0.02; range [1e-4, 1].
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EnergyThreshold" command="SetEnergyThreshold" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          A line ends at points whose DevelopabilityEnergy exceeds this: the seams of the flow's
          result (as Seam Cut's EnergyThreshold). Default 0.001; range [0, 1e9].
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Developability"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="DevelopabilityMetrics" class="vtkDevelopabilityMetricsFilter" label="Developability Metrics">
      <Documentation
        short_help="The quality metrics of a design as a table."
        long_help="The metrics of developability metrics (angle defects, flat share, energy, distances to the reference, pieces, seams, folds, flattening distortion) as a table for the spreadsheet view.">
        Measures a design (the output of Developability Flow, Seam Cut or Flatten) and, when a
        Reference is given (the mesh the design was made from), its distance to it. Output: a
        table with one row per metric, columns Metric (label and unit), Value (as metrics.json
        has it) and Key (the JSON key of the command line's developability metrics): the angle
        defects and flat share of the interior vertices, the covariance energy, the smallest
        angle, the one-sided, mean and symmetric (Hausdorff) distances to the reference, the
        pieces, seam edges and length, folds inside pieces and pieces under 1 % of the largest,
        and Flatten's distortion figures where the design carries them. Shown in a spreadsheet
        view. The inputs are never modified.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The design to measure.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>
          Optional: the surface the design was made from, for the distances.
        </Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Developability"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="DevelopabilityPatternWriter" class="vtkDevelopabilityPatternWriter" label="Developability cutting pattern">
      <Documentation
        short_help="Write the cutting pattern of Developability Flatten's output as SVG or DXF."
        long_help="The flat pieces of Developability Flatten as a pattern to cut: SVG for printing, DXF for laser cutters and CNC software.">
        Writes the cutting pattern of the first output of Developability Flatten: one closed
        outline per boundary loop of every piece, a label P&lt;k&gt; per piece and the same label
        a&lt;n&gt; on the two sides of every seam, optionally glue tabs and score lines along the
        rulings of the bent parts. The extension chooses the format: .svg (SVG 1.1) or .dxf
        (ASCII DXF R2000, layers CUT, SCORE, TAB, LABEL). The drawing is in Units; with Scale
        0 it is sized so that the longest side of the pieces is TargetSize units (300 mm when
        TargetSize is 0). The file is written in full beside its name and then renamed, so a
        failed write leaves an existing file untouched.

        ScoreLines: the score lines are the lines of Developability Rulings on the same mesh, mapped
        into the layout.

        Labels: every label lies inside its piece, off the outline and off the other labels (shrunk
        to fit; a seam whose labels fit nowhere is left without).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write: .svg or .dxf.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Units" command="SetUnits" number_of_elements="1" default_values="mm">
        <StringListDomain name="list">
          <String value="mm"/>
          <String value="cm"/>
          <String value="m"/>
          <String value="in"/>
          <String value="px"/>
        </StringListDomain>
        <Documentation>
          The length unit of the drawing (px: 1/96 inch), in which the SVG's width and height and
          the DXF's coordinates are given.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Drawing units per input length unit (1: one input unit as one unit, true scale; 0: size
          the pattern by TargetSize instead).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetSize" command="SetTargetSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          With Scale 0, the longest side of the pattern's pieces in Units (0: 300 mm, a sheet of
          paper or plywood, whatever the Units).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GlueTabs" command="SetGlueTabs" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          A glue tab along one side of every seam, outside its piece; a tab that would cover a piece
          or another tab is halved, then left out.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TabWidth" command="SetTabWidth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Width of the glue tabs in input length units; 0: 2 % of the largest piece's extent.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScoreLines" command="SetScoreLines" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Score lines along the rulings of the bent parts (to bend, not fold, the sheet along);
          needs the point data RulingDirection of Developability Flow.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Labels" command="SetLabels" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          The piece labels P&lt;k&gt;, the matching seam labels a&lt;n&gt; and the legend with a
          scale bar.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="svg dxf" file_description="Developability cutting pattern"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
