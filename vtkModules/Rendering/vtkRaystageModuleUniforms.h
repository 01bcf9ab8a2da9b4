/**
 * @file    vtkRaystageModuleUniforms.h
 * @brief   The uniforms of the built-in modules that declare their own (vtkRaystageModule::SetUniforms).
 */
#ifndef vtkRaystageModuleUniforms_h
#define vtkRaystageModuleUniforms_h

#include "vtkRaystageModules.h"

namespace vtkRaystageModuleUniforms
{
/// Isosurfaces and lights the shaders take (their uniform arrays' sizes).
constexpr int MaxIsoValues = 8;
constexpr int MaxLights = 8;

/// The shading modules: in_ambient, in_diffuse, in_specular, in_specularPower and the lights.
void SetLighting(vtkShaderProgram* program, const vtkRaystageUniformContext& context);

/// compositing/iso: in_isoValues (normalised like the volume), in_numIsoValues.
void SetIsosurfaces(vtkShaderProgram* program, const vtkRaystageUniformContext& context);
} // namespace vtkRaystageModuleUniforms

#endif
// VTK-HeaderTest-Exclude: vtkRaystageModuleUniforms.h
