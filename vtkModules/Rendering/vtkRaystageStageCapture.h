/**
 * @class   vtkRaystageStageCapture
 * @brief   The stage images of vtkRaystageMapper::CaptureStages: float targets read back.
 *
 * Holds one vtkImageData per stage (vtkRaystageMapper::StageType), the same
 * object from capture to capture (updated and Modified), with the point array
 * "RGBA" (float, 4 components, row 0 at the bottom). The mapper draws the
 * ray-traversal stages through DrawStage; DrawProxy rasterises the proxy's
 * nearest front faces (shaders/passes/proxy_front_faces.glsl); Finish derives the
 * stages computed on the CPU (ray length from the entry and exit points,
 * accumulated opacity from the final colour) and publishes the capture.
 */
#ifndef vtkRaystageStageCapture_h
#define vtkRaystageStageCapture_h

#include "vtkNew.h"
#include "vtkRaystageFloatTarget.h"
#include "vtkRaystageModes.h" // for the stages
#include "vtkSmartPointer.h"

#include <array>
#include <functional>
#include <vector>

class vtkImageData;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkTextureObject;
class vtkWindow;

class vtkRaystageStageCapture
{
public:
  static constexpr int NumberOfStages = vtkRaystageModes::NUMBER_OF_STAGES;

  vtkRaystageStageCapture();
  ~vtkRaystageStageCapture();
  vtkRaystageStageCapture(const vtkRaystageStageCapture&) = delete;
  void operator=(const vtkRaystageStageCapture&) = delete;

  /// The stage's stable short name ("entry_points", ...); nullptr out of range.
  static const char* Name(int stage);

  /// Starts a capture of a size[0] x size[1] viewport.
  void Begin(const int size[2]);

  /// Clears a float target to 0, runs `draw` into it (no blending) and keeps it as `stage`.
  void DrawStage(vtkOpenGLRenderWindow* window, int stage, const std::function<void()>& draw);

  /**
   * Rasterises `triangles` (vtkRaystageEntryExitProvider::SetProxyTriangles'
   * corners: position and texture coordinate, counter-clockwise from outside;
   * `mirrored` flips that) with
   * textureToClip (column-major): each pixel gets the texture coordinate of
   * its nearest front face, A = 1 (stage 0). False if the program failed.
   */
  bool DrawProxy(vtkOpenGLRenderWindow* window, const std::vector<float>& triangles,
    const float textureToClip[16], bool mirrored);

  /// Stage `stage` as zeros, except A copied from stage `alphaFrom` (-1: A = 0 too).
  void FillEmpty(int stage, int alphaFrom);

  /**
   * Derives ray length and accumulated opacity and publishes the images; the
   * count grows. The readbacks are freed (the images hold the texels).
   */
  void Finish();

  /// The last captured image of a stage; nullptr before any capture or out of range.
  vtkImageData* Get(int stage) const;

  /// Completed captures.
  int GetCount() const { return this->Count; }

  /// Frees the GPU targets and buffers (after each capture: nothing stays on the GPU).
  void Release(vtkWindow* window);

private:
  void AllocateProxyTargets(vtkOpenGLRenderWindow* window);
  void DeriveRayLength();
  void DeriveAccumulatedOpacity();

  int Size[2] = { 0, 0 };
  int Count = 0;
  std::array<std::vector<float>, NumberOfStages> Texels;
  std::array<vtkSmartPointer<vtkImageData>, NumberOfStages> Images;
  vtkRaystageFloatTarget Target;
  // The proxy pass: colour and depth targets, the triangles.
  int ProxyTargetSize[2] = { 0, 0 };
  vtkNew<vtkOpenGLFramebufferObject> ProxyFramebuffer;
  vtkNew<vtkTextureObject> ProxyColour;
  vtkNew<vtkTextureObject> ProxyDepth;
  vtkNew<vtkOpenGLBufferObject> ProxyTriangles;
  vtkNew<vtkOpenGLVertexArrayObject> ProxyVAO;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStageCapture.h
