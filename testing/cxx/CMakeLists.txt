# C++ VTK tests (GL): regression-image tests against committed baselines
# (testing/baselines/<Test>.png) and plain checks that print their figures.
set(regression_tests
  TestRaystageBox
  TestRaystageBoxStockDefaults
  TestRaystageClippedProxy
  TestRaystageCameraInside
  TestRaystageEntryPoints
  TestRaystageOpaqueSurface)
set(plain_tests
  TestRaystageMatchesStock
  TestRaystageInputTypes
  TestRaystageNativeTextures
  TestRaystageShaderReplacement
  TestRaystageShaderDirectory
  TestRaystageModules
  TestRaystageShaderOverrides
  TestRaystageProgramCache
  TestRaystageEmptySpaceSkipping
  TestRaystageLazyPasses
  TestRaystageTightProxy
  TestRaystageTransferFunction2DUnits
  TestRaystageTransferFunction2DStock
  TestRaystageMatchesReference
  TestReferenceRendererInputs
  TestRaystageRealData
  TestRaystageGradient
  TestRaystageScalars
  TestRaystageRegisteredModule
  TestRaystageEntryExitProviders
  TestRaystageProgramCacheBound
  TestRaystageResize
  TestRaystageTightProxyGuard
  TestRaystageBadProperties
  TestRaystageIsoSurfaces
  TestRaystageCropping)
# Issue 4: float framebuffer, numerical stability, convergence, real-data accuracy.
list(APPEND plain_tests
  TestRaystageFloatFramebuffer
  TestRaystageStability
  TestRaystageConvergence
  TestRaystageRealDataAccuracy)
# Issue 9: pre-integration at least as accurate as TF1D at every bench rate.
list(APPEND plain_tests TestRaystagePreIntegrationAccuracy)
# Issue 23: error-targeted sampling: RMSE within the target, fewer samples, off = fixed rate.
list(APPEND plain_tests TestRaystageErrorTarget)
# Issue 11: bricking past the texture limit and the memory budget.
list(APPEND plain_tests TestRaystageBricking)
# Issue 12: the GPU ray trace of one pixel against the pixel and the reference.
list(APPEND plain_tests TestRaystageRayTrace)
# Issue 12: the volume writes depth (threshold crossing) for geometry drawn after it.
list(APPEND plain_tests TestRaystageDepth)
# Issue 9: multi-component volumes (dependent RGBA, luminance-alpha, independent) against stock.
list(APPEND plain_tests TestRaystageMultiComponent)
# Issue 12: the stage capture behind the Raystage Inspector (CaptureStages).
list(APPEND plain_tests TestRaystageStages)
# Issue 12: the stage images carried to a client (vtkPVRaystageStageInformation, WriteStageImages).
list(APPEND plain_tests TestRaystageStageInformation)
# Issue 21: a different picture than asked for (64-bit offsets, extreme spacings, no numeric
# array, a 2D function read past its edges).
list(APPEND plain_tests TestRaystageUnrenderableInput TestRaystageIntegerShift
  TestRaystageExtremeSpacing TestRaystageTransferFunction2DEdges)
# Issue 24: a 2D transfer function's box as stock Volume reads its opacity, settled with the reference.
list(APPEND plain_tests TestRaystageTransferFunction2DOpacity)
# Issue 21: the property's Shade lights the volume with VTK's stock model, as the stock mapper.
list(APPEND plain_tests TestRaystageStockShading TestRaystageStockShadingRealData)
# Issue 21: translucent surfaces in the volume under VTK's dual depth peeling, against stock.
list(APPEND plain_tests TestRaystageTranslucentSurfaces)
# Issue 24: no wood-grain rings at the defaults (a sharp opacity spike, the camera inside).
list(APPEND plain_tests TestRaystageRings)
# Issue 20: the volume property's gradient opacity against stock and the reference.
list(APPEND plain_tests TestRaystageGradientOpacity)
# Issue 20: masks and label maps (SetMaskInput) against stock and the reference.
list(APPEND plain_tests TestRaystageMasks)
# Issue 24: a broken override said once, by slot and line, no errors of derived programs.
list(APPEND plain_tests TestRaystageCompileMessages)
# Issue 20: the factory's mapper through VTK's API (blend modes, cropping, vtkSmartVolumeMapper) against stock.
list(APPEND plain_tests TestRaystageDropIn)
# Issue 21: a proxy whose points are moved (translated, scaled, bent) draws the volume moved.
list(APPEND plain_tests TestRaystageDeformedProxy)

set(test_sources)
foreach (test IN LISTS regression_tests plain_tests)
  list(APPEND test_sources ${test}.cxx)
endforeach ()
create_test_sourcelist(driver_sources RaystageCxxTests.cxx ${test_sources})

set(test_modules
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::TestingRendering VTK::FiltersSources VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersModeling
  VTK::IOXML VTK::IOLegacy VTK::IOImage VTK::InteractionStyle VTK::RenderingFreeType)
add_executable(RaystageCxxTests ${driver_sources})
target_link_libraries(RaystageCxxTests PRIVATE
  RaystageTestUtilities Raystage::Rendering Raystage::ProxyGeometry Raystage::Volume Raystage::Filters
  VTK::ImagingCore ParaView::RemotingViews ${test_modules})
# The CPU reference renderer and its VTK helpers (mapper-vs-reference tests).
target_link_libraries(RaystageCxxTests PRIVATE Raystage::Reference)
# The ParaView-side information object the inspector gathers in client/server.
target_link_libraries(RaystageCxxTests PRIVATE Raystage::ParaView)
vtk_module_autoinit(TARGETS RaystageCxxTests MODULES ${test_modules} Raystage::Rendering)

set(baselines "${PROJECT_SOURCE_DIR}/testing/baselines")
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}")
foreach (test IN LISTS regression_tests)
  add_test(NAME cxx.${test}
    COMMAND RaystageCxxTests ${test} -V "${baselines}/${test}.png" -T "${temporary}")
endforeach ()
foreach (test IN LISTS plain_tests)
  add_test(NAME cxx.${test} COMMAND RaystageCxxTests ${test})
  set_tests_properties(cxx.${test} PROPERTIES WORKING_DIRECTORY "${temporary}")
endforeach ()
set_tests_properties(cxx.TestRaystageRealData PROPERTIES SKIP_RETURN_CODE 125)
set_tests_properties(cxx.TestRaystageRealDataAccuracy PROPERTIES SKIP_RETURN_CODE 125)
set_tests_properties(cxx.TestRaystageStockShadingRealData PROPERTIES SKIP_RETURN_CODE 125)

# Issue 20: the object-factory override. RaystageFactoryProbe is a VTK application with
# no Raystage code linked: with VTK_AUTOLOAD_PATH at the RaystageFactory library's folder
# vtkGPUVolumeRayCastMapper::New() (and vtkSmartVolumeMapper's GPU mapper) is a
# vtkRaystageMapper, without it the stock mapper; each image against stock within 2/255.
set(probe_modules VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::ImagingCore
  VTK::RenderingCore VTK::CommonCore)
add_executable(RaystageFactoryProbe RaystageFactoryProbe.cxx)
target_link_libraries(RaystageFactoryProbe PRIVATE ${probe_modules})
vtk_module_autoinit(TARGETS RaystageFactoryProbe MODULES ${probe_modules})
add_test(NAME cxx.TestRaystageFactoryAutoload
  COMMAND RaystageFactoryProbe vtkRaystageMapper)
set_tests_properties(cxx.TestRaystageFactoryAutoload PROPERTIES
  ENVIRONMENT "VTK_AUTOLOAD_PATH=$<TARGET_FILE_DIR:RaystageFactory>"
  WORKING_DIRECTORY "${temporary}")
add_test(NAME cxx.TestRaystageFactoryAutoloadUnset
  COMMAND RaystageFactoryProbe vtkOpenGLGPUVolumeRayCastMapper)
set_tests_properties(cxx.TestRaystageFactoryAutoloadUnset PROPERTIES
  ENVIRONMENT "VTK_AUTOLOAD_PATH=" WORKING_DIRECTORY "${temporary}")
