# RaystageImages: float RGBA images apart from the maths: the image type, EXR
# I/O, image metrics (RMSE, error maps) and the inspector's view of a stage.
# Plain C++, no VTK or OpenGL.
add_library(RaystageImages STATIC
  ExrImageIO.cxx
  ImageMetrics.cxx
  StageView.cxx)
target_include_directories(RaystageImages PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(OpenEXR 3 CONFIG REQUIRED)
target_link_libraries(RaystageImages PRIVATE OpenEXR::OpenEXR)
set_target_properties(RaystageImages PROPERTIES POSITION_INDEPENDENT_CODE ON)
