/**
 * @file    vtkRaystageRayTrace.h
 * @brief   The GPU ray trace of vtkRaystageMapper: one pixel's ray, sample by sample.
 *
 * The trace variant of the frame's program (vtkRaystageShaderConfiguration::Trace,
 * shaders/output/trace.glsl) is drawn over one pixel (a 1x1 scissor, colour
 * writes off) with a shader storage buffer bound at binding 0; it writes a
 * header and one record per sample. Read turns that buffer into a vtkTable with
 * the columns Index, T, WorldDistance, TextureX/Y/Z, Scalar (normalised),
 * ScalarData (data units), GradientX/Y/Z (zero without a gradient module),
 * StepsSkippedBefore, Classified{R,G,B,A} and Accumulated{R,G,B,A}; its field
 * data holds EndReason, StepsSkipped, Pixel, FinalRGBA, the lattice
 * (FirstStep, LastStep, LatticeSteps, Origin, Step, StepWorld, Offset) and
 * SamplesSeen. The buffer exists only while a trace is requested.
 */
#ifndef vtkRaystageRayTrace_h
#define vtkRaystageRayTrace_h

#include "vtkSmartPointer.h"

#include <string>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTable;
class vtkWindow;

class vtkRaystageRayTrace
{
public:
  vtkRaystageRayTrace();
  ~vtkRaystageRayTrace();
  vtkRaystageRayTrace(const vtkRaystageRayTrace&) = delete;
  void operator=(const vtkRaystageRayTrace&) = delete;

  /// Samples the buffer holds (the mapper's step limit); later ones are counted only.
  static constexpr int Capacity = 16384;

  /// Whether the context can run the trace (shader storage buffers).
  static bool IsSupported(vtkOpenGLRenderWindow* window);

  /// A zeroed buffer bound at binding 0 and the trace uniforms of `program` (bound).
  bool Begin(vtkShaderProgram* program, int maxSteps, std::string& error);

  /**
   * Reads what the trace program wrote. `dataRange` turns normalised values into
   * data units; `compositingEnds` names reason 2 ("EarlyTermination", "Hit", ...).
   */
  vtkSmartPointer<vtkTable> Read(const double dataRange[2], const int pixel[2],
    const std::string& compositingEnds);

  void Release(vtkWindow* window);

private:
  unsigned int Buffer = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageRayTrace.h
