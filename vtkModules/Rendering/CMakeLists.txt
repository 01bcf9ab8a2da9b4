# Every GLSL file under shaders/ is embedded as a C string (vtk_encode_string) and
# registered by its path without extension ("compositing/dvr"), so the mapper picks
# files by name and the shaders stay real files.
file(GLOB_RECURSE shader_files RELATIVE "${RAYSTAGE_SHADER_DIR}"
  CONFIGURE_DEPENDS "${RAYSTAGE_SHADER_DIR}/*.glsl")
list(SORT shader_files)

set(shader_sources)
set(shader_includes "")
set(shader_entries "")
foreach (shader IN LISTS shader_files)
  string(REGEX REPLACE "\\.glsl$" "" shader_key "${shader}")
  string(MAKE_C_IDENTIFIER "raystage_${shader_key}" shader_symbol)
  vtk_encode_string(
    INPUT "${RAYSTAGE_SHADER_DIR}/${shader}"
    NAME "${shader_symbol}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  string(APPEND shader_includes "#include \"${shader_symbol}.h\"\n")
  string(APPEND shader_entries "  { \"${shader_key}\", ${shader_symbol} },\n")
endforeach ()
configure_file(vtkRaystageShaderLibrary.cxx.in
  "${CMAKE_CURRENT_BINARY_DIR}/vtkRaystageShaderLibrary.cxx" @ONLY)

vtk_module_add_module(Raystage::Rendering
  CLASSES
    vtkRaystageBoxEntryExit
    vtkRaystageEntryExitPoints
    vtkRaystageEntryExitProvider
    vtkRaystageMapper
    vtkRaystageObjectFactory
  NOWRAP_CLASSES
    vtkRaystageModules
    vtkRaystageResource
  PRIVATE_CLASSES
    vtkRaystageBrickedVolume
    vtkRaystageComponentTables
    vtkRaystageEmptySpace
    vtkRaystageFloatTarget
    vtkRaystageFramePlanner
    vtkRaystageMapperInternals
    vtkRaystageMapperSettings
    vtkRaystageMessages
    vtkRaystageModuleChoice
    vtkRaystageModuleUniforms
    vtkRaystagePass
    vtkRaystagePieceCompositor
    vtkRaystagePiecePasses
    vtkRaystageProgramCache
    vtkRaystageProxySource
    vtkRaystageRayCaster
    vtkRaystageRayTrace
    vtkRaystageResources
    vtkRaystageShaderComposer
    vtkRaystageShaderFolder
    vtkRaystageStageCapture
    vtkRaystageStageCapturePass
    vtkRaystageStatisticsPass
    vtkRaystageStockLighting
    vtkRaystageTracePass
    vtkRaystageVolumeTexture
    vtkRaystageVolumeUpload
  NOWRAP_HEADERS
    vtkRaystageFrameStatistics.h
    vtkRaystageModes.h
    vtkRaystageStageFiles.h
  PRIVATE_HEADERS
    vtkRaystageFramePlan.h
    vtkRaystageMatrixUtilities.h
    vtkRaystageRasterState.h
    vtkRaystageSettingsTranslator.h
    vtkRaystageShaderLibrary.h
  SOURCES
    vtkRaystageStageFiles.cxx
    "${CMAKE_CURRENT_BINARY_DIR}/vtkRaystageShaderLibrary.cxx"
    ${shader_sources})
vtk_module_include(Raystage::Rendering PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
# Pre-integration tables come from the plain C++ core.
vtk_module_link(Raystage::Rendering PRIVATE RaystageCore)
