# Core tests: plain C++ unit tests of libraries/Core and libraries/Images (no
# VTK, no GL), in one executable that runs the test named on its command line.
# CheckStageExports is the gui tests' checker of the inspector's exported files.
add_executable(RaystageCoreTests RaystageCoreTests.cxx TestConvexProxy.cxx
  TestReferenceRenderer.cxx TestImageMetricsAndExr.cxx TestBlockGrid.cxx TestPreIntegration.cxx
  TestBrickLayout.cxx TestReferenceRayTrace.cxx TestReferenceComponents.cxx TestStageView.cxx
  TestScreenRectangle.cxx TestErrorTargetSteps.cxx TestProxyTriangles.cxx CheckStageExports.cxx)
target_link_libraries(RaystageCoreTests PRIVATE RaystageCore RaystageChecks)

set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary}")
add_test(NAME core.TestConvexProxy COMMAND RaystageCoreTests TestConvexProxy)
add_test(NAME core.TestBlockGrid COMMAND RaystageCoreTests TestBlockGrid)
add_test(NAME core.TestPreIntegration COMMAND RaystageCoreTests TestPreIntegration)
add_test(NAME core.TestBrickLayout COMMAND RaystageCoreTests TestBrickLayout)
add_test(NAME core.TestReferenceRayTrace COMMAND RaystageCoreTests TestReferenceRayTrace)
add_test(NAME core.TestReferenceComponents COMMAND RaystageCoreTests TestReferenceComponents)
add_test(NAME core.TestStageView COMMAND RaystageCoreTests TestStageView)
add_test(NAME core.TestScreenRectangle COMMAND RaystageCoreTests TestScreenRectangle)
add_test(NAME core.TestErrorTargetSteps COMMAND RaystageCoreTests TestErrorTargetSteps)
add_test(NAME core.TestProxyTriangles COMMAND RaystageCoreTests TestProxyTriangles)
# The reference and image tests run in Testing/Temporary (the EXR round trip writes there).
foreach (test IN ITEMS TestReferenceAnalytic TestReferenceConvergence TestExrRoundTrip
    TestReferenceOpacityCrossing
    TestImageMetrics)
  add_test(NAME core.${test} COMMAND RaystageCoreTests ${test})
  set_tests_properties(core.${test} PROPERTIES WORKING_DIRECTORY "${temporary}")
endforeach ()
