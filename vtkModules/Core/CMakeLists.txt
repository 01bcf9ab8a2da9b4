# RaystageCore: plain C++ (GLM) algorithms with no VTK or OpenGL inside.
add_library(RaystageCore STATIC
  AnalyticVolumes.cxx
  ConvexProxy.cxx)
target_include_directories(RaystageCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(RaystageCore PUBLIC glm::glm)
set_target_properties(RaystageCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
