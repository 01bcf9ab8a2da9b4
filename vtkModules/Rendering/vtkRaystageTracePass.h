/**
 * @file    vtkRaystageTracePass.h
 * @brief   The ray trace of one pixel (vtkRaystageMapper::TracePixel) as a pass after the frame.
 *
 * The trace variant of the frame's program (the same modules plus
 * shaders/parts/trace.glsl, vtkRaystageShaderConfiguration::Trace) is drawn
 * over the requested pixel alone (a 1x1 scissor, colour writes off, so the
 * image stays as drawn) and records every sample of its ray into a shader
 * storage buffer (vtkRaystageRayTrace), read back as a vtkTable. One request,
 * one trace.
 */
#ifndef vtkRaystageTracePass_h
#define vtkRaystageTracePass_h

#include "vtkRaystagePass.h"
#include "vtkRaystageRayTrace.h"

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkTable.h"        // for vtkSmartPointer<vtkTable>

#include <string> // for std::string

class vtkRaystageTracePass : public vtkRaystagePass
{
public:
  vtkRaystageTracePass();
  ~vtkRaystageTracePass() override;

  /// Traces window pixel (x, y) (origin bottom left) at the next frame.
  void Request(int x, int y);
  bool IsPending() const { return this->Pending; }
  /// The trace of the last request (nullptr before one).
  vtkTable* GetLastTrace() const { return this->LastTrace; }

  /// The frame's modules with the trace calls compiled in.
  vtkRaystageShaderConfiguration Configure(const vtkRaystageFramePlan& plan) const override;
  void Run(const vtkRaystageFrame& frame) override;
  void Release(vtkWindow* window) override;

private:
  /// Whether the pixel lies in the frame's viewport and the context can trace (else an error).
  bool CanTrace(const vtkRaystageFrame& frame) const;
  /// What a trace's EndReason says when the compositing, not the ray, ended it.
  static std::string CompositingEndReason(const vtkRaystageFramePlan& plan);

  vtkRaystageRayTrace Trace;
  bool Pending = false;
  int Pixel[2] = { 0, 0 };
  vtkSmartPointer<vtkTable> LastTrace;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageTracePass.h
