<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RaystageGradient"
                 class="vtkRaystageGradient"
                 label="Raystage Gradient">
      <Documentation short_help="Precompute the gradient of an image's point scalars for Raystage.">
        Gradient stage of Raystage: the input image passed through with one more
        point array (default name "Gradient"), a 3-component float gradient of the
        chosen point scalars in world axes and data units per world length:
        central differences in the interior, one-sided on the boundary, divided by
        the spacing and rotated by the image's direction matrix. A Raystage
        representation in Precomputed gradient mode reads this array instead of
        taking differences on the GPU. Optionally adds "GradientMagnitude".
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1" />
        <Documentation>The image whose point scalars are differentiated.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars"
                            command="SetInputArrayToProcess"
                            element_types="0 0 0 0 2"
                            number_of_elements="5">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"

                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The one-component numeric point array to take the gradient of.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ResultArrayName"
                            command="SetResultArrayName"
                            number_of_elements="1"
                            default_values="Gradient">
        <Documentation>
          Name of the 3-component gradient point array; the Raystage mapper's
          Precomputed gradient mode looks for this name.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeMagnitude"
                         command="SetComputeMagnitude"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also add a one-component "GradientMagnitude" point array (e.g. for 2D
          transfer functions).
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
