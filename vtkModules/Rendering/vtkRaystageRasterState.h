/**
 * @file    vtkRaystageRasterState.h
 * @brief   The OpenGL state an off-screen rasterising pass changes, put back when it ends.
 *
 * The entry/exit passes (vtkRaystageEntryExitPoints) and the stage capture's
 * proxy pass (vtkRaystageStageCapture) draw triangles with their own
 * viewport, depth test, culling and clear colour into their own targets.
 */
#ifndef vtkRaystageRasterState_h
#define vtkRaystageRasterState_h

#include "vtkOpenGLState.h"
#include "vtk_glew.h"

struct vtkRaystageSavedRasterState
{
  explicit vtkRaystageSavedRasterState(vtkOpenGLState* state)
    : Viewport(state)
    , DepthFunc(state)
    , ClearColor(state)
    , DepthTest(state, GL_DEPTH_TEST)
    , Blend(state, GL_BLEND)
    , Cull(state, GL_CULL_FACE)
    , Scissor(state, GL_SCISSOR_TEST)
    , DepthMask(state)
  {
  }

  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglClearColor ClearColor;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Cull;
  vtkOpenGLState::ScopedglEnableDisable Scissor;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageRasterState.h
