# RaystageCore: plain C++ (GLM) algorithms with no VTK or OpenGL inside: block
# grids and classification, brick layout, convex and tight proxies,
# pre-integration, the reference renderer and its ray trace.
add_library(RaystageCore STATIC
  AnalyticVolumes.cxx
  BlockClassification.cxx
  BlockMinMaxGrid.cxx
  BrickLayout.cxx
  ConvexProxy.cxx
  ErrorTargetSteps.cxx
  PreIntegration.cxx
  ProxyTriangles.cxx
  ReferenceComponents.cxx
  ReferenceGradientOpacity.cxx
  ReferenceMask.cxx
  ReferenceRayTrace.cxx
  ReferenceRenderer.cxx
  ReferenceTransferFunction2D.cxx
  ScreenRectangle.cxx
  TightProxy.cxx)
target_include_directories(RaystageCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The reference renderer's images are raystage::FloatImage (RaystageImages);
# std::thread for its workers.
find_package(Threads REQUIRED)
target_link_libraries(RaystageCore PUBLIC glm::glm RaystageImages Threads::Threads)
set_target_properties(RaystageCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
