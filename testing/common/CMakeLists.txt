# Scenes, analytic volumes and image comparison shared by the tests and the demo.
add_library(RaystageTestUtilities STATIC RaystageTestUtilities.cxx RaystageFloatFramebuffer.cxx)
target_include_directories(RaystageTestUtilities PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(RaystageTestUtilities PRIVATE
  "RAYSTAGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(RaystageTestUtilities
  PUBLIC RaystageCore Raystage::Rendering VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
         VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::IOImage VTK::IOXML VTK::IOLegacy
         VTK::CommonSystem VTK::CommonExecutionModel VTK::vtksys
  # RaystageFloatFramebuffer: vtkFramebufferPass and glGetTexImage.
  PRIVATE VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
