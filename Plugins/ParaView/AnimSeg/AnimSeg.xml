<!--
  Server-manager proxies of the AnimSeg ParaView plugin (menu Filters > AnimSeg, Sources > AnimSeg).
  Every filter takes a pose series: a vtkMultiBlockDataSet or vtkPartitionedDataSetCollection whose
  leaves are the poses (vtkPolyData, one triangle mesh). A temporal data set (a .pvd, a file series)
  becomes one with "Group Time Steps"; "AnimSeg Series To Time Steps" makes the result temporal again:

    reader (.pvd) -> Group Time Steps -> AnimSeg Segmentation -> AnimSeg Color Propagation
                  -> AnimSeg Series To Time Steps   (colour by SegmentColor, Map Scalars off)

  Defaults and ranges are those of the C++ classes (see their headers); a range domain with both a
  min and a max shows as a slider. Filters whose output is a whole series show it as an outline by
  default (every pose overlaid); Series To Time Steps shows one pose.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <!-- ================================================================ composite pipeline -->
    <SourceProxy name="AnimSegSegmentation" class="vtkAnimSegSegmentation"
                 label="AnimSeg Segmentation">
      <Documentation
        short_help="Segments a mesh animation into near-rigid parts (the whole AnimSeg pipeline)."
        long_help="Segments a mesh animation (a pose series) into near-rigid parts and writes the point array SegmentId (shared by all poses) and the per-pose PoseClusterId.">
        The whole AnimSeg pipeline as one filter. Method Default (motion merge + boundary
        refinement, best skinning error) always reaches NumberOfSegments exactly. Method Faithful
        is the paper's method (Vasilakis and Fudos 2014): per-pose clustering, over-segmentation
        and p2p-cleaning with h, or with NumberOfSegments when it is above 0. Changing
        NumberOfSegments or H re-executes only the last stages. Input: a pose series (apply
        Group Time Steps to a temporal reader first); optional second input: the rest pose.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>The animation: a pose series whose leaves, in order, are the poses (vtkPolyData, same triangles).</Documentation>
      </InputProperty>
      <InputProperty name="RestPose" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional rest (reference) pose of the same mesh; without it, the pose RestPoseIndex of the series.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Default"/>
          <Entry value="1" text="Faithful"/>
        </EnumerationDomain>
        <Documentation>Default: motion merge with boundary refinement (reaches NumberOfSegments exactly). Faithful: the paper's p2p-cleaning with H (or NumberOfSegments when above 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="18">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>The number of segments (default 18). Default method: at least 1, always reached. Faithful method: 0 uses H; above 0 solves for an h giving that count (or the nearest reachable one, with a warning).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="H" command="SetH" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The p2p-cleaning parameter h of the Faithful method, used when NumberOfSegments is 0 (default 0.5). Larger h merges more.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfClusters" command="SetNumberOfClusters" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Clusters per pose of the per-pose clustering; 0 (default) chooses by method: 20 for Default, 10 for Faithful.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Feature" command="SetFeature" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="By method"/>
          <Entry value="1" text="Rotation angle"/>
          <Entry value="2" text="Rotation vector"/>
          <Entry value="3" text="Stretch"/>
          <Entry value="4" text="Displacement"/>
        </EnumerationDomain>
        <Documentation>The per-pose feature the clustering works on. By method (default): rotation vector for Default, rotation angle for Faithful.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClusteringMethod" command="SetClusteringMethod" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TopDown"/>
          <Entry value="1" text="RegionGrowing"/>
        </EnumerationDomain>
        <Documentation>Per-pose clustering: TopDown (default, the paper's choice) or RegionGrowing (its real-time choice).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OverSegmentationMode" command="SetOverSegmentationMode" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Offline"/>
          <Entry value="1" text="RealTime"/>
          <Entry value="2" text="Variable"/>
        </EnumerationDomain>
        <Documentation>Over-segmentation mode (default Offline). RealTime gives the same result pose by pose; Variable (Faithful only) gives one segmentation per pose, not cleaned.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UsePoseStage" command="SetUsePoseStage" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Default method: run the per-pose stages (on, default) or merge from single vertices (off; small meshes only). The Faithful method always runs them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRefinementIterations" command="SetNumberOfRefinementIterations" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Default method: rounds of boundary refinement (default 10; 0: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VertexTreeMemoryLimit" command="SetVertexTreeMemoryLimit" number_of_elements="1" default_values="64" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Default method with refinement: also merge from single vertices when one such merge tree's statistics take at most this many MiB (default 64: meshes up to about 13k vertices at 48 poses; 0: never, faster on small meshes).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AlternativeGroupings" command="SetAlternativeGroupings" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Default method: also try the regrouped last merge and the spectral grouping of the one-stage cut, keeping the lowest error, and run the multi-level cuts for the rigid-cost trees only (default on; off runs the multi-level cuts for every tree, without the alternatives, a little faster at fine counts).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestPoseIndex" command="SetRestPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose used as the rest pose when no RestPose input is given (default 0, the first pose).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads of the kernels; 0 (default) uses all cores. Results are the same for any count.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReachedSegments" command="GetReachedSegments" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Segments of the last result.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UsedH" command="GetUsedH" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>h used by the Faithful method's cleaning in the last execution (-1 for the Default method).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UsedNumberOfClusters" command="GetUsedNumberOfClusters" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Clusters per pose used in the last execution.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfOverSegments" command="GetNumberOfOverSegments" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Segments of the over-segmentation of the last execution (-1 without the per-pose stage).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExecutionCount" command="GetExecutionCount" information_only="1" panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>Number of completed executions (tests check that a time change does not re-run the filter).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ colours -->
    <SourceProxy name="AnimSegColorPropagation" class="vtkAnimSegColorPropagation"
                 label="AnimSeg Color Propagation">
      <Documentation
        short_help="Temporally coherent segment colours (SegmentColor, RGB)."
        long_help="Adds SegmentColor (RGB, unsigned char) and SegmentColorIndex (palette index) to every pose.">
        Colours the segments of a pose series (the point array SegmentArrayName) from a 12-hue
        palette so that adjacent segments never share a colour, and carries the colours from pose
        to pose by overlap when the segmentation differs per pose. Colour the result by
        SegmentColor with Map Scalars off to see the palette colours.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A segmented pose series.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName" number_of_elements="1" default_values="SegmentId">
        <Documentation>Name of the input segmentation point array (default SegmentId).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ColorArrayName" command="SetColorArrayName" number_of_elements="1" default_values="SegmentColor" panel_visibility="advanced">
        <Documentation>Name of the output RGB array (default SegmentColor).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ColorIndexArrayName" command="SetColorIndexArrayName" number_of_elements="1" default_values="SegmentColorIndex" panel_visibility="advanced">
        <Documentation>Name of the output palette-index array (default SegmentColorIndex).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PropagateColors" command="SetPropagateColors" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Carry colours from pose to pose by overlap (default on); off colours every distinct segmentation on its own.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AvoidSecondRing" command="SetAvoidSecondRing" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also avoid the colours of the neighbours' neighbours where the palette allows (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfColors" command="GetNumberOfColors" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Palette entries used by the last execution.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ evaluation -->
    <SourceProxy name="AnimSegSkinningError" class="vtkAnimSegSkinningError"
                 label="AnimSeg Skinning Error">
      <Documentation
        short_help="Scores a segmentation by its skinning error E_RMS (Kavan et al. 2010)."
        long_help="Per-vertex skinning error (SkinningError) and tables of E_RMS overall, per frame and per segment.">
        Fits one transform per segment from the rest pose to every frame (affine or rigid; or a
        smooth linear-blend skin with Smooth on) and reports the reconstruction error:
        E_RMS = 1000 ||A - A'||_F / sqrt(3 n k), and its scale-free variant. Outputs: the series
        with the point array SkinningError; a one-row table of the totals; a table per frame; a
        table per segment.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A segmented pose series (the first pose carries SegmentArrayName).</Documentation>
      </InputProperty>
      <InputProperty name="RestPose" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional rest pose; without it, the pose RestPoseIndex of the series.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Fit" command="SetFit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Affine"/>
          <Entry value="1" text="Rigid"/>
        </EnumerationDomain>
        <Documentation>Per-segment transform: a general affine 3x4 map (default) or a rotation + translation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smooth" command="SetSmooth" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Fit a smooth linear-blend skin (weights over the own and adjacent segments' bones) instead of the rigid assignment (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxInfluences" command="SetMaxInfluences" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Smooth: bones per vertex at most (default 4).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smooth" value="1"/>
        </Hints>
      </IntVectorProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName" number_of_elements="1" default_values="SegmentId">
        <Documentation>Name of the segmentation point array read from the first pose (default SegmentId).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ErrorArrayName" command="SetErrorArrayName" number_of_elements="1" default_values="SkinningError" panel_visibility="advanced">
        <Documentation>Name of the per-vertex error array (default SkinningError).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RestPoseIndex" command="SetRestPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose used as the rest pose when no RestPose input is given (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads of the kernels; 0 (default) uses all cores.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Series" index="0"/>
      <OutputPort name="Summary" index="1"/>
      <OutputPort name="PerFrame" index="2"/>
      <OutputPort name="PerSegment" index="3"/>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ time series -->
    <SourceProxy name="AnimSegSeriesToTimeSteps" class="vtkAnimSegPoseSeriesToTimeSteps"
                 label="AnimSeg Series To Time Steps">
      <Documentation
        short_help="Shows a pose series as a time series again: one pose per time step."
        long_help="The inverse of Group Time Steps: a temporal vtkPolyData, the pose of the current time, with all its arrays.">
        Reports one time step per pose (the poses' TimeValue field data when present and
        increasing, else 0, 1, 2, ...; Group Time Steps keeps the order of the time steps, not
        their values) and gives the pose of the requested time, so that the animation controls
        play the segmented animation. Changing the time does not re-execute the stages upstream.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A pose series (e.g. the output of an AnimSeg filter).</Documentation>
      </InputProperty>
      <IntVectorProperty name="DefaultPoseIndex" command="SetDefaultPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose given when the request has no time (default 0).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time steps (one per pose).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PoseIndex" command="GetPoseIndex" information_only="1" panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>Index of the pose given by the last execution.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ the stages -->
    <SourceProxy name="AnimSegPoseFeature" class="vtkAnimSegPoseFeature" label="AnimSeg Pose Feature">
      <Documentation
        short_help="Per-pose deformation features against a rest pose (rotation angle, ...)."
        long_help="Stage 1: per-vertex RotationAngle / RotationVector / Stretch / Displacement arrays on every pose.">
        For every pose and triangle, the deformation gradient against the rest pose and its polar
        decomposition Q = R S give the features; each selected one is written as a point array
        (area-weighted mean over the incident triangles). Unchanged poses are not recomputed.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>The animation (a pose series).</Documentation>
      </InputProperty>
      <InputProperty name="RestPose" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional rest pose; without it, the pose RestPoseIndex of the series.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="ComputeRotationAngle" command="SetComputeRotationAngle" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Rotation angle of R in radians, [0, pi] (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeRotationVector" command="SetComputeRotationVector" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Axis-angle vector of R, 3 components (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeStretch" command="SetComputeStretch" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Stretch ||S - I||_F (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeDisplacement" command="SetComputeDisplacement" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Displacement from the rest pose, 3 components (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeCellFeatures" command="SetComputeCellFeatures" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also write per-triangle (cell) arrays of angle, vector and stretch (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestPoseIndex" command="SetRestPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose used as the rest pose when no RestPose input is given (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads of the kernels; 0 (default) uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AnimSegPoseClustering" class="vtkAnimSegPoseClustering" label="AnimSeg Pose Clustering">
      <Documentation
        short_help="Per-pose connected clusters of similar feature (PoseClusterId)."
        long_help="Stage 2: partitions every pose's vertices into NumberOfClusters connected clusters of similar feature.">
        Partitions the vertices of every pose into connected clusters of similar feature
        (FeatureArrayName, 1 or 3 components), area-weighted. TopDown splits the most spread
        cluster by 2-means on its principal direction; RegionGrowing grows from farthest-point
        seeds. Writes the point array PoseClusterId and the field data NumberOfClusters.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A pose series with a per-vertex feature array on every pose (AnimSeg Pose Feature).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TopDown"/>
          <Entry value="1" text="RegionGrowing"/>
        </EnumerationDomain>
        <Documentation>TopDown (default, the paper's choice) or RegionGrowing (its real-time choice).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfClusters" command="SetNumberOfClusters" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>Requested clusters per pose (default 10).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>RegionGrowing: re-centring passes; TopDown: 2-means iterations per split (default 5).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the region-growing seeding (default 0).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FeatureArrayName" command="SetFeatureArrayName" number_of_elements="1" default_values="RotationAngle">
        <Documentation>Name of the per-vertex feature array (default RotationAngle).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClusterIdArrayName" command="SetClusterIdArrayName" number_of_elements="1" default_values="PoseClusterId" panel_visibility="advanced">
        <Documentation>Name of the output cluster-id array (default PoseClusterId).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads of the kernels; 0 (default) uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AnimSegOverSegmentation" class="vtkAnimSegOverSegmentation" label="AnimSeg Over-Segmentation">
      <Documentation
        short_help="Over-segmentation from the per-pose clusters (SegmentId)."
        long_help="Stage 3: the segments are the connected pieces whose vertices share their cluster in every pose.">
        The segments are the connected components of the mesh graph that keeps only the edges
        whose two vertices share their cluster in every pose. Offline and RealTime give one
        SegmentId array shared by all poses (RealTime maintains it incrementally); Variable gives
        one segmentation per pose (pose j with pose j+1).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A pose series with per-pose clusters (AnimSeg Pose Clustering).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Offline"/>
          <Entry value="1" text="RealTime"/>
          <Entry value="2" text="Variable"/>
        </EnumerationDomain>
        <Documentation>Offline (default), RealTime (same result, incremental) or Variable (one segmentation per pose).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ClusterArrayName" command="SetClusterArrayName" number_of_elements="1" default_values="PoseClusterId" panel_visibility="advanced">
        <Documentation>Name of the per-pose cluster array (default PoseClusterId).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName" number_of_elements="1" default_values="SegmentId" panel_visibility="advanced">
        <Documentation>Name of the output segment array (default SegmentId).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfSegments" command="GetNumberOfSegments" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Segments of the last result.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AnimSegCleaning" class="vtkAnimSegCleaning" label="AnimSeg Cleaning">
      <Documentation
        short_help="p2p-cleaning of an over-segmentation with h or a target segment count."
        long_help="Stage 4 (Faithful): merges small segments into their neighbours, from the last pose to the first (the paper's p2p-cleaning).">
        Applies the paper's p2p-cleaning to a shared over-segmentation: with
        TargetNumberOfSegments above 0 it finds an h giving that many segments (or the nearest
        reachable count, with a warning), else it uses H. The segment graph is cached, so moving
        the H slider only re-runs the cleaning.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A pose series with per-pose clusters and a shared over-segmentation.</Documentation>
      </InputProperty>
      <InputProperty name="RestPose" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional rest pose whose vertex areas are used; without it, the pose RestPoseIndex.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="H" command="SetH" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The cleaning parameter h, used when TargetNumberOfSegments is 0 (default 0.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetNumberOfSegments" command="SetTargetNumberOfSegments" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Above 0: solve for an h giving this many segments (default 0: use H).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ClusterArrayName" command="SetClusterArrayName" number_of_elements="1" default_values="PoseClusterId" panel_visibility="advanced">
        <Documentation>Name of the per-pose cluster array (default PoseClusterId).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName" number_of_elements="1" default_values="SegmentId" panel_visibility="advanced">
        <Documentation>Name of the over-segmentation array, replaced by the result (default SegmentId).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RestPoseIndex" command="SetRestPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose whose areas are used when no RestPose input is given (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReachedSegments" command="GetReachedSegments" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Segments of the last result.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UsedH" command="GetUsedH" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>h used by the last execution.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AnimSegMotionMerge" class="vtkAnimSegMotionMerge" label="AnimSeg Motion Merge">
      <Documentation
        short_help="The Default method's last stage: motion merge to exactly NumberOfSegments, boundary-refined."
        long_help="Stage 4 (Default): greedy merging of adjacent segments whose union fits one motion best, then boundary refinement.">
        Merges adjacent segments greedily by the increase of the least-squares fit residual of
        their vertex trajectories (rest pose to every pose) until NumberOfSegments remain, with the
        Default method's trees, cuts and boundary refinement (the same settings and defaults as
        AnimSeg Segmentation). The merge trees are cached: changing NumberOfSegments only cuts
        and refines them again.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>A pose series whose first pose carries the initial segmentation (or none, with StartFromVertices).</Documentation>
      </InputProperty>
      <InputProperty name="RestPose" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional rest pose; without it, the pose RestPoseIndex of the series.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="NumberOfSegments" command="SetNumberOfSegments" number_of_elements="1" default_values="18">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>The number of segments of the output (default 18).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StartFromVertices" command="SetStartFromVertices" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Start from single vertices instead of the input segmentation (default off; small meshes only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRefinementIterations" command="SetNumberOfRefinementIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Rounds of each boundary refinement (default 10; 0: the merge tree's cut, unrefined).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VertexTreeMemoryLimit" command="SetVertexTreeMemoryLimit" number_of_elements="1" default_values="64" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>With refinement: also merge from single vertices when one such merge tree's statistics take at most this many MiB (default 64: meshes up to about 13k vertices at 48 poses; 0: never, faster on small meshes). Ignored with StartFromVertices.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AlternativeGroupings" command="SetAlternativeGroupings" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With refinement: also try the regrouped last merge and the spectral grouping of the one-stage cut, keeping the lowest error, and run the multi-level cuts for the rigid-cost trees only (default on; off runs the multi-level cuts for every tree, without the alternatives, a little faster at fine counts).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="InputArrayName" command="SetInputArrayName" number_of_elements="1" default_values="SegmentId" panel_visibility="advanced">
        <Documentation>Name of the initial segmentation array (default SegmentId).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SegmentArrayName" command="SetSegmentArrayName" number_of_elements="1" default_values="SegmentId" panel_visibility="advanced">
        <Documentation>Name of the output segment array (default SegmentId).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RestPoseIndex" command="SetRestPoseIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The pose used as the rest pose when no RestPose input is given (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Threads of the kernels; 0 (default) uses all cores.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="AnimSegSequenceReader" class="vtkAnimSegSequenceReader"
                 label="AnimSeg Sequence Reader">
      <Documentation
        short_help="Reads a mesh animation (a folder of frames or a .pvd) as one pose series, with its rest pose."
        long_help="Output 0: the frames (a pose series, no Group Time Steps needed); output 1: the rest pose.">
        Reads a folder of frame files (.obj, .ply, .stl, .vtp, .vtk, in natural numeric order) or
        a .pvd collection as one pose series, each pose with its time value, and the rest pose:
        RestPoseFileName, else the first frame with UseFirstFrameAsRest, else a file named
        rest.ext beside the frames, else the first frame. The AnimSeg filters take output 0
        directly; connect output 1 to their RestPose input.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The folder of frames or the .pvd file.</Documentation>
        <Hints>
          <AcceptAnyFile/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="RestPoseFileName" command="SetRestPoseFileName" number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>A file to read as the rest pose (default empty: the rest.ext convention).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseFirstFrameAsRest" command="SetUseFirstFrameAsRest" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Use the first frame read as the rest pose even when a rest.ext file exists (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FirstFrame" command="SetFirstFrame" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>First frame to read (default 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastFrame" command="SetLastFrame" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Last frame to read, inclusive (default -1: the last).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Stride" command="SetStride" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Read every Stride-th frame (default 1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TriangulatePolygons" command="SetTriangulatePolygons" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Split polygons into triangle fans, the same in every frame (default off).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Frames" index="0"/>
      <OutputPort name="RestPose" index="1"/>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
        <RepresentationType view="RenderView" type="Outline"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="AnimSegSyntheticAnimation" class="vtkAnimSegSyntheticAnimationSource"
                 label="AnimSeg Synthetic Animation">
      <Documentation
        short_help="A generated articulated animation with known parts (TruePartId)."
        long_help="Output 0: the frames (a pose series); output 1: the rest pose.">
        A tube-limbed articulated figure (a quadruped or a chain of limbs) moving its joints,
        with the point array TruePartId giving the known rigid parts. For trying the filters
        without data.
      </Documentation>
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Quadruped"/>
          <Entry value="1" text="Chain"/>
        </EnumerationDomain>
        <Documentation>Quadruped (default) or a chain of limbs.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfParts" command="SetNumberOfParts" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="2" max="64"/>
        <Documentation>Rigid parts (default 10).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfPoses" command="SetNumberOfPoses" number_of_elements="1" default_values="24">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Frames (default 24).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="6" max="1024"/>
        <Documentation>Tube resolution; the vertex count grows as its square (default 16).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoiseAmplitude" command="SetNoiseAmplitude" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Noise added to the vertices (default 0).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Frames" index="0"/>
      <OutputPort name="RestPose" index="1"/>
      <Hints>
        <ShowInMenu category="AnimSeg"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
