<ServerManagerConfiguration>
  <ProxyGroup name="internal_filters">
    <!-- What the ProxyGeometry property's panel offers: ParaView's pipeline
         connection, restricted to polydata (a RaystageProxyGeometry output), so
         the image itself and other data sets are not listed. -->
    <SourceProxy name="RaystageProxyGeometryConnection"
                 class="vtkPassThrough"
                 label="Pipeline Connection"
                 base_proxygroup="internal_filters"
                 base_proxyname="PipelineConnection">
      <InputProperty command="SetInputConnection"
                     name="Input"
                     panel_widget="input_selector"
                     null_on_empty="1"
                     panel_visibility="default"
                     override="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A polydata output from the pipeline: the proxy geometry.</Documentation>
      </InputProperty>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <!-- The tag makes the client-side proxy a vtkSMRaystageVolumeRepresentationProxy,
         which keeps UseTransfer2D / ClassificationMode and IsosurfaceValues /
         RaystageIsosurfaceValues in agreement (see that class). -->
    <RaystageVolumeRepresentationProxy name="RaystageVolumeRepresentation"
                         class="vtkRaystageVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        ParaView's volume representation rendered by Raystage's staged ray caster
        (proxy geometry, entry/exit points, ray traversal). Colour and opacity come
        from the display's LookupTable, ScalarOpacityFunction and
        ScalarOpacityUnitDistance.
      </Documentation>
      <InputProperty name="ProxyGeometry"
                     command="SetInputConnection"
                     port_index="1"
                     label="Proxy Geometry">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="internal_filters" name="RaystageProxyGeometryConnection" />
        </ProxyListDomain>
        <Documentation>
          Optional proxy geometry: the output of a RaystageProxyGeometry filter.
          Without one the rays span the box of the volume.
        </Documentation>
        <Hints>
          <ProxyPropertyWidget />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="SamplingRate"
                            command="SetSamplingRate"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0.01" max="64" />
        <Documentation>Samples per voxel along each ray.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EarlyRayTermination"
                            command="SetEarlyRayTermination"
                            number_of_elements="1"
                            default_values="0.99">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A ray stops once its opacity reaches this value; 1 disables it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WriteDepth"
                         command="SetWriteDepth"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Write the volume's depth where its accumulated opacity reaches the
        depth threshold (DVR; first-hit and ISO modes at the hit), so that geometry and
        annotations drawn after the volume are hidden behind it. MIP, MinIP, Average,
        Additive and MIDA write none.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DepthThreshold"
                            command="SetDepthThreshold"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The accumulated opacity at which the volume writes its depth
        (Write Depth).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Jittering"
                         command="SetJittering"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Random per-pixel offset of each ray's samples (on by default): fine
        noise instead of wood-grain bands and rings where a sharp opacity feature or a
        camera inside the volume would show them. Off: every sample at the middle of its
        step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DebugOutput"
                         command="SetDebugOutput"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Final" />
          <Entry value="1" text="EntryPoints" />
          <Entry value="2" text="ExitPoints" />
          <Entry value="3" text="RayLength" />
          <Entry value="4" text="SampleCount" />
        </EnumerationDomain>
        <Documentation>The image to show: the volume, or an intermediate stage.</Documentation>
      </IntVectorProperty>
      <InputProperty name="Input"
                     command="SetInputConnection"
                     override="1">
        <DataTypeDomain composite_data_supported="0"
                        name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="any"
                          name="input_array_any">
        </InputArrayDomain>
        <InputArrayDomain attribute_type="point"
                          name="input_array_gradient"
                          number_of_components="3"
                          optional="1">
        </InputArrayDomain>
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>
      <IntVectorProperty name="GradientMode"
                         command="SetGradientMode"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="ForwardDifference" />
          <Entry value="2" text="BackwardDifference" />
          <Entry value="3" text="CentralDifference" />
          <Entry value="4" text="Sobel" />
          <Entry value="5" text="Precomputed" />
        </EnumerationDomain>
        <Documentation>
          How the gradient is estimated where a module needs one (shading, 2D
          classification, FirstHitNormal); without such a module no gradient code
          is compiled in. Precomputed reads the GradientArrayName point array (the
          RaystageGradient filter makes one).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="GradientArrayName"
                            command="SetGradientArrayName"
                            number_of_elements="1"
                            default_values="Gradient">
        <ArrayListDomain name="array_list"
                         attribute_type="Vectors"
                         input_domain_name="input_array_gradient">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The 3-component point array the Precomputed gradient reads.
        </Documentation>
        <Hints>
          <NoDefault />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GradientMode" value="5" />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="ClassificationMode"
                         command="SetClassificationMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Intensity" />
          <Entry value="1" text="TransferFunction1D" />
          <Entry value="2" text="TransferFunction2D" />
          <Entry value="3" text="PreIntegrated" />
        </EnumerationDomain>
        <Documentation>
          How a sample's value becomes colour and opacity: the value itself
          (Intensity), the colour map and opacity function (TransferFunction1D),
          the display's TransferFunction2D over value x gradient magnitude
          (TransferFunction2D), or the 1D functions integrated between samples
          (PreIntegrated). TransferFunction2D is the same setting as the colour
          map editor's "Use 2D transfer function" (UseTransfer2D): changing one
          changes the other.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadingMode"
                         command="SetShadingMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Lambert" />
          <Entry value="2" text="Phong" />
          <Entry value="3" text="BlinnPhong" />
          <Entry value="4" text="Stock" />
        </EnumerationDomain>
        <Documentation>
          Local illumination with the display's Ambient, Diffuse, Specular,
          SpecularPower and the view's lights, in the compositing modes that shade
          (DVR, ISO, MIDA). Stock is VTK's stock lighting model, as the Volume
          representation draws it (its own gradient: GradientMode does not apply).
          With None, the display's Shade lights DVR and ISO with Stock, as Shade
          lights the Volume representation; another choice lights the volume in
          Shade's place (and says so once).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompositingMode"
                         command="SetCompositingMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="DVR" />
          <Entry value="1" text="MIP" />
          <Entry value="2" text="MinIP" />
          <Entry value="3" text="Average" />
          <Entry value="4" text="Additive" />
          <Entry value="5" text="ISO" />
          <Entry value="6" text="FirstHitPoint" />
          <Entry value="7" text="FirstHitNormal" />
          <Entry value="8" text="MIDA" />
          <Entry value="9" text="AverageStock" />
          <Entry value="10" text="AdditiveStock" />
        </EnumerationDomain>
        <Documentation>
          How the samples along a ray are combined. ISO shows the first hit of each
          of the Isosurfaces (IsosurfaceValues). This is Raystage's only compositing
          switch: the Volume representation's BlendMode does not apply.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RaystageIsosurfaceValues"
                            label="Isosurfaces"
                            number_of_elements="0"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            animateable="1">
        <ArrayRangeDomain name="scalar_range">
          <RequiredProperties>
            <Property function="Input" name="Input" />
            <Property function="ArraySelection" name="ColorArrayName" />
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>
          The isosurface values of CompositingMode ISO. Not a second copy: it is
          the display's IsosurfaceValues (shared with the Volume representation,
          whose panel hides it for Raystage), kept equal both ways by the client
          proxy; the mapper reads IsosurfaceValues only.
        </Documentation>
        <Hints>
          <NoDefault />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CompositingMode" value="5" />
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="GradientShader"
                            command="SetGradientShader"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          GLSL in place of the gradient module (empty: the built-in one). It must
          define what the gradient slot of shaders/raycast.glsl says. Recompiled at
          the next render; a compile error is reported with the line, and the last
          program that compiled keeps rendering.
        </Documentation>
        <Hints>
          <Widget type="multi_line" syntax="glsl" />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="ClassificationShader"
                            command="SetClassificationShader"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          GLSL in place of the classification module (empty: the built-in one);
          see GradientShader.
        </Documentation>
        <Hints>
          <Widget type="multi_line" syntax="glsl" />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="ShadingShader"
                            command="SetShadingShader"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          GLSL in place of the shading module (empty: the built-in one); used only
          by the compositing modes that shade. See GradientShader.
        </Documentation>
        <Hints>
          <Widget type="multi_line" syntax="glsl" />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="CompositingShader"
                            command="SetCompositingShader"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          GLSL in place of the compositing module (empty: the built-in one); see
          GradientShader.
        </Documentation>
        <Hints>
          <Widget type="multi_line" syntax="glsl" />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="EmptySpaceSkipping"
                         command="SetEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Skip blocks of 8^3 voxels that cannot be visible under the transfer
          function (along the rays, and with a tight proxy when none is connected).
          Exact: the image is the same with it off. Applies to DVR, Additive and the
          first-hit modes.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ErrorTarget"
                            command="SetErrorTarget"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="255" />
        <Documentation>
          Error-targeted sampling: the largest error (in 1/255 of colour and
          opacity) the step lengths may add against the converged image. Each
          8^3 block takes the longest steps its bound allows (more samples at
          sharp transfer-function features, fewer where it is flat). 0: off, the
          fixed Sampling Rate. While the view is dragged the target is 4 x this.
          DVR with TransferFunction1D or PreIntegrated.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InteractiveSamplingRate"
                            command="SetInteractiveSamplingRate"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="64" />
        <Documentation>
          Samples per voxel while the view is being interacted with; SamplingRate
          for still renders.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CollectStatistics"
                         command="SetCollectStatistics"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Count rays and samples of each frame in a second pass (FrameStatistics).
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FrameStatistics"
                            command="GetFrameStatistics"
                            number_of_elements="1"
                            information_only="1">
        <SimpleStringInformationHelper />
        <Documentation>
          The last frame's statistics as "key=value" lines: rays cast, samples
          taken, samples in non-empty blocks, texture samples (with
          CollectStatistics), GPU ms of the entry/exit and ray-traversal passes,
          the sampling rate used, and counters of entry/exit redraws and uploads.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TracePixel"
                         command="TracePixel"
                         number_of_elements="2"
                         default_values="-1 -1"
                         panel_visibility="never">
        <Documentation>
          Pixel (x, y) of the view (origin bottom left) whose GPU ray is traced at
          the next render, sample by sample (LastRayTrace); negative: none. Set a
          new value (or -1 -1 first) to trace again.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastRayTrace"
                            command="GetLastRayTrace"
                            number_of_elements="1"
                            information_only="1">
        <SimpleStringInformationHelper />
        <Documentation>
          The last ray trace as CSV (one row per sample: Index, T, WorldDistance,
          TextureX/Y/Z, Scalar, ScalarData, GradientX/Y/Z, StepsSkippedBefore,
          Classified and Accumulated RGBA) followed by "# name=value" lines
          (EndReason, StepsSkipped, FinalRGBA, the lattice). Written to a .csv
          file it opens as a table for the SpreadSheet and Line Chart views.
        </Documentation>
      </StringVectorProperty>
      <Property name="CaptureStages"
                command="CaptureStages"
                panel_widget="command_button">
        <Documentation>
          Captures every stage of the next frame as float images (proxy geometry,
          entry and exit points, ray length, sample count, skipped fraction,
          accumulated opacity, depth, final colour), drawn off screen by separate
          programs; the frame itself is unchanged. With StageExportDirectory set,
          each stage is then written as an EXR (float RGBA) and a PNG file.
        </Documentation>
      </Property>
      <StringVectorProperty name="StageExportDirectory"
                            command="SetStageExportDirectory"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files" />
        <Documentation>
          Folder (on the rendering server) into which each capture writes
          &lt;name&gt;.exr and &lt;name&gt;.png per stage; empty: nothing is written.
        </Documentation>
        <Hints>
          <UseDirectoryName />
          <AcceptAnyFile />
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="StageCaptureCount"
                         command="GetStageCaptureCount"
                         number_of_elements="1"
                         default_values="0"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Completed stage captures (grows with each one).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FragmentShaderSource"
                            command="GetFragmentShaderSource"
                            number_of_elements="1"
                            information_only="1">
        <SimpleStringInformationHelper />
        <Documentation>
          The ray-traversal fragment shader of the last render, as compiled (after
          overrides and shader replacements). Empty before the first render.
        </Documentation>
      </StringVectorProperty>
    </RaystageVolumeRepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the "Raystage" representation type for image data.</Documentation>
      <RepresentationType subproxy="RaystageVolumeRepresentation" text="Raystage" />
      <SubProxy>
        <Proxy name="RaystageVolumeRepresentation"
               proxygroup="representations"
               proxyname="RaystageVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Raystage">
            <Property name="ProxyGeometry" />
            <!-- Read by Raystage as by Volume, whose group ParaView shows for
                 Volume only: this sub-proxy's copies, written back to the
                 display's properties by vtkSMRaystageVolumeRepresentationProxy. -->
            <Property name="ScalarOpacityUnitDistance"
                      exposed_name="RaystageScalarOpacityUnitDistance"
                      label="Scalar Opacity Unit Distance" />
            <!-- Likewise the separate opacity array (as Volume: colour from the
                 colour array, opacity from this array's component or magnitude),
                 shown by default (advanced in Volume's group). -->
            <Property name="UseSeparateOpacityArray"
                      exposed_name="RaystageUseSeparateOpacityArray"
                      label="Use Separate Opacity Array"
                      panel_visibility="default" />
            <Property name="OpacityArrayName"
                      exposed_name="RaystageOpacityArrayName"
                      label="Volume Opacity Array"
                      panel_visibility="default" />
            <Property name="OpacityComponent"
                      exposed_name="RaystageOpacityComponent"
                      label="Opacity Component"
                      panel_visibility="default" />
            <Property name="UseCropping"
                      exposed_name="RaystageUseCropping"
                      label="Use Cropping" />
            <Property name="SamplingRate" />
            <Property name="EarlyRayTermination" />
            <Property name="WriteDepth"
                      exposed_name="RaystageWriteDepth"
                      label="Write Depth" />
            <Property name="DepthThreshold"
                      exposed_name="RaystageDepthThreshold"
                      label="Depth Threshold" />
            <Property name="Jittering" />
            <Property name="DebugOutput" />
            <Property name="GradientMode" />
            <Property name="GradientArrayName" />
            <Property name="ClassificationMode" />
            <Property name="ShadingMode" />
            <Property name="CompositingMode" />
            <Property name="RaystageIsosurfaceValues" />
            <Property name="GradientShader" panel_visibility="advanced" />
            <Property name="ClassificationShader" panel_visibility="advanced" />
            <Property name="ShadingShader" panel_visibility="advanced" />
            <Property name="CompositingShader" panel_visibility="advanced" />
            <Property name="FragmentShaderSource" panel_visibility="advanced" />
            <Property name="EmptySpaceSkipping" />
            <Property name="ErrorTarget" />
            <Property name="InteractiveSamplingRate" />
            <Property name="CollectStatistics" panel_visibility="advanced" />
            <Property name="FrameStatistics" panel_visibility="advanced" />
            <Property name="TracePixel" panel_visibility="never" />
            <Property name="LastRayTrace" panel_visibility="never" />
            <Property name="CaptureStages" panel_visibility="advanced" />
            <Property name="StageExportDirectory" panel_visibility="advanced" />
            <Property name="StageCaptureCount" panel_visibility="never" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Raystage" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Raystage Cropping" panel_widget="InteractiveBox">
            <Property function="Position" name="CroppingOrigin"
                      exposed_name="RaystageCroppingOrigin" />
            <Property function="Scale" name="CroppingScale"
                      exposed_name="RaystageCroppingScale" />
            <Property function="Input" name="DummyInput"
                      exposed_name="RaystageDummyInput" />
            <Hints>
              <PropertyWidgetDecorator type="CompositeDecorator">
                <Expression type="and">
                  <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                           property="Representation" value="Raystage" />
                  <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                           property="RaystageUseCropping" value="1" />
                </Expression>
              </PropertyWidgetDecorator>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
        <LinkProperties>
          <Property name="DummyInput" with_property="Input" />
        </LinkProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
