# RaystageCore: plain C++ (GLM) algorithms with no VTK or OpenGL inside.
add_library(RaystageCore STATIC
  AnalyticVolumes.cxx
  BlockClassification.cxx
  BlockMinMaxGrid.cxx
  BrickLayout.cxx
  ConvexProxy.cxx
  ExrImageIO.cxx
  ImageMetrics.cxx
  PreIntegration.cxx
  ReferenceComponents.cxx
  ReferenceRayTrace.cxx
  ReferenceRenderer.cxx
  ScreenRectangle.cxx
  StageView.cxx
  TightProxy.cxx)
target_include_directories(RaystageCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RaystageCore PUBLIC glm::glm)
# EXR float image I/O for the reference renderer; std::thread for its workers.
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(RaystageCore PRIVATE OpenEXR::OpenEXR PUBLIC Threads::Threads)
set_target_properties(RaystageCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
