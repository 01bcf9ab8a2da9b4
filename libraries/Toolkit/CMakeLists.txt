# RaystageToolkit: what the bench, the demo and the tests share (generated and
# read volumes, transfer functions, scenes, captures, float framebuffer
# readback, frame timing). Always built; the test-only helpers are in
# testing/common (RaystageTestUtilities, only with BUILD_TESTING).
add_library(RaystageToolkit STATIC
  RaystageCapture.cxx
  RaystageFloatFramebuffer.cxx
  RaystagePreset.cxx
  RaystageProperties.cxx
  RaystageScene.cxx
  RaystageVolumes.cxx)
target_include_directories(RaystageToolkit PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# SharedDataDirectory: ../shared/data next to the checkout.
target_compile_definitions(RaystageToolkit PRIVATE
  "RAYSTAGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_link_libraries(RaystageToolkit
  PUBLIC RaystageCore Raystage::Rendering VTK::CommonCore VTK::CommonDataModel
         VTK::RenderingCore VTK::RenderingVolume VTK::vtksys
  PRIVATE VTK::CommonExecutionModel VTK::CommonSystem VTK::ImagingCore VTK::IOImage VTK::IOXML
          VTK::IOLegacy VTK::RenderingVolumeOpenGL2 VTK::jsoncpp
          # RaystageFloatFramebuffer: vtkFramebufferPass and glGetTexImage.
          VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
