<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="RaystageVolumeRepresentation"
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
          <Proxy group="internal_filters" name="PipelineConnection" />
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
      <IntVectorProperty name="Jittering"
                         command="SetJittering"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Random offset of each ray's first sample: noise instead of banding.</Documentation>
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
        </EnumerationDomain>
        <Documentation>The image to show: the volume, or an intermediate stage.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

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
            <Property name="SamplingRate" />
            <Property name="EarlyRayTermination" />
            <Property name="Jittering" />
            <Property name="DebugOutput" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Raystage" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
