# raystage-bench: what `./raystage bench` runs (run time against error, Raystage
# beside the stock GPU ray caster, against the CPU reference).
set(bench_modules
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
  VTK::RenderingContextOpenGL2 VTK::ChartsCore VTK::ViewsContext2D VTK::ImagingCore
  VTK::IOXML VTK::IOLegacy VTK::IOImage)
add_executable(raystage-bench
  raystage-bench.cxx BenchDatasets.cxx BenchOptions.cxx BenchReports.cxx BenchRun.cxx
  BenchSizes.cxx BenchSizeRow.cxx)
target_link_libraries(raystage-bench PRIVATE
  RaystageToolkit Raystage::Rendering Raystage::ProxyGeometry Raystage::Volume Raystage::Reference
  VTK::CommonSystem VTK::vtksys ${bench_modules})
vtk_module_autoinit(TARGETS raystage-bench MODULES ${bench_modules} Raystage::Rendering)

# Its smoke test (bench.Smoke) is added in testing/CMakeLists.txt, after enable_testing().

# raystage-first-render: host memory and time of the first render of a large volume,
# and the time of its block grids (issue 11's figures).
add_executable(raystage-first-render raystage-first-render.cxx)
target_link_libraries(raystage-first-render PRIVATE
  RaystageToolkit Raystage::Rendering Raystage::ProxyGeometry Raystage::Volume ${bench_modules})
vtk_module_autoinit(TARGETS raystage-first-render MODULES ${bench_modules} Raystage::Rendering)

# raystage-block-timings: the empty-space skipping core's times on a 256^3 volume
# (block grids, classification, distance field, tight proxy); plain C++, no VTK or GL.
add_executable(raystage-block-timings raystage-block-timings.cxx)
target_link_libraries(raystage-block-timings PRIVATE RaystageCore)
