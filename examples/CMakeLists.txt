# raystage-demo: what `./raystage demo` runs.
set(demo_modules
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
add_executable(raystage-demo raystage-demo.cxx)
target_link_libraries(raystage-demo PRIVATE
  RaystageToolkit Raystage::Rendering Raystage::ProxyGeometry Raystage::Volume ${demo_modules})
vtk_module_autoinit(TARGETS raystage-demo MODULES ${demo_modules} Raystage::Rendering)
