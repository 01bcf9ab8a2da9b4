<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RaystageProxyGeometry"
                 class="vtkRaystageProxyGeometry"
                 label="Raystage Proxy Geometry">
      <Documentation short_help="The closed mesh that bounds the rays through a volume.">
        Proxy geometry stage of Raystage: the box of the image, cut by a crop box
        (texture space, 0 to 1 per axis) and a clip plane, with capped cuts. Points
        carry "TextureCoordinates", the volume texture coordinate of each vertex;
        shown as a surface coloured by it (MapScalars off) it is a picture of the
        entry points. With Tight on, the box shrinks to a hull of the 8^3-voxel
        blocks that can be visible under OpacityFunction, so the rays start and
        end where something can be seen. Connect it to a Raystage
        representation's ProxyGeometry.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The volume the proxy bounds.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="CropBox"
                            command="SetCropBox"
                            number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <DoubleRangeDomain name="range" min="0 0 0 0 0 0" max="1 1 1 1 1 1" />
        <Documentation>Crop box in texture space: xmin xmax ymin ymax zmin zmax.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseClipPlane"
                         command="SetUseClipPlane"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Cut the proxy with the clip plane (the side its normal points to is kept).</Documentation>
      </IntVectorProperty>
      <ProxyProperty name="ClipPlane" command="SetClipPlane" label="Clip Plane">
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane" />
        </ProxyListDomain>
        <Documentation>The clip plane, in world coordinates.</Documentation>
        <Hints>
          <ProxyPropertyWidget />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseClipPlane" value="1" />
        </Hints>
      </ProxyProperty>
      <IntVectorProperty name="Tight"
                         command="SetTight"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Clip to the hull of the blocks whose values can have opacity under
          OpacityFunction (the input's point scalars, read with VectorMode and
          VectorComponent), as the Raystage representation's empty-space
          skipping classifies them.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VectorMode"
                         command="SetVectorMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="None" />
          <Entry value="0" text="Magnitude" />
          <Entry value="1" text="Component" />
        </EnumerationDomain>
        <Documentation>
          How Tight reads multi-component scalars: None (refuse them), their
          Magnitude, or one Component (VectorComponent). One-component scalars
          are read as they are.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Tight" value="1" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="VectorComponent"
                         command="SetVectorComponent"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>The component Tight reads when VectorMode is Component.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Tight" value="1" />
        </Hints>
      </IntVectorProperty>
      <ProxyProperty name="OpacityFunction" command="SetOpacityFunction" label="Opacity Function">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>
          The opacity transfer function the tight hull is made for, e.g.
          GetOpacityTransferFunction('RTData') in pvpython.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Tight" value="1" />
        </Hints>
      </ProxyProperty>
      <Hints>
        <!-- Its own display must not hide the volume it bounds: an outline. -->
        <RepresentationType view="RenderView" type="Outline" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
