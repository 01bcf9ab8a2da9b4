<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="RaystageRayTrace"
                 class="vtkRaystageRayTraceTable"
                 label="Raystage Ray Trace">
      <Documentation short_help="The GPU ray trace of one pixel of a Raystage display, as a table.">
        One pixel's GPU ray, sample by sample, as a table for the SpreadSheet and
        Line Chart views: set a Raystage display's TracePixel, render, and copy
        its LastRayTrace information property into TraceText (the Raystage
        Inspector's "Trace pixel" does this). Columns: Index, T, WorldDistance,
        TextureX/Y/Z, Scalar, ScalarData, GradientX/Y/Z, StepsSkippedBefore,
        Classified and Accumulated RGBA; field data: EndReason, StepsSkipped,
        Pixel, FinalRGBA and the lattice.
      </Documentation>
      <StringVectorProperty name="TraceText"
                            command="SetTraceText"
                            number_of_elements="1"
                            default_values="">
        <Hints>
          <Widget type="multi_line" />
        </Hints>
        <Documentation>
          The ray trace as CSV: a header row of column names, one row per
          sample, then "# name=value" field lines (a Raystage display's
          LastRayTrace). Empty: an empty table.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Raystage" />
        <View type="SpreadSheetView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
