/**
 * @file    vtkRaystageMapperInternals.h
 * @brief   vtkRaystageMapper's private implementation (its vtkInternals): what a frame is drawn with, and how.
 *
 * The mapper's public header shows its API; this holds its parts and the
 * frame's order: plan (vtkRaystageFramePlanner: uploads, modules, resources,
 * entry/exit points), draw the frame's ray traversal over the scene (or, under
 * VTK's dual depth peeling, the stage's segments: vtkRaystagePeelPass), run the
 * passes derived from it (statistics, ray trace, stage capture) and, on
 * several ranks, the piece passes; then record the statistics.
 */
#ifndef vtkRaystageMapperInternals_h
#define vtkRaystageMapperInternals_h

#include "vtkRaystageBoxEntryExit.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageFrameStatistics.h"
#include "vtkRaystageFramePlanner.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystagePeelPass.h"
#include "vtkRaystagePiecePasses.h"
#include "vtkRaystageRayCaster.h"
#include "vtkRaystageStageCapturePass.h"
#include "vtkRaystageStatisticsPass.h"
#include "vtkRaystageTracePass.h"

#include "vtkNew.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkSmartPointer.h"

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkVolume;
struct vtkRaystageFrame;
struct vtkRaystageFramePlan;

class vtkRaystageMapperInternals
{
public:
  /// `mapper`: whose errors and warnings these are.
  explicit vtkRaystageMapperInternals(vtkObject* mapper);
  vtkRaystageMapperInternals(const vtkRaystageMapperInternals&) = delete;
  void operator=(const vtkRaystageMapperInternals&) = delete;

  /// One frame of this rank's piece (collective on several ranks: every rank, every frame).
  void Render(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol, vtkImageData* image,
    vtkDataArray* scalars, const vtkRaystageFrameSettings& settings);
  void Release(vtkWindow* window);

  vtkRaystageMessages Messages;
  vtkRaystageRayCaster RayCaster;
  vtkNew<vtkRaystageEntryExitPoints> EntryExitPoints;
  vtkNew<vtkRaystageBoxEntryExit> BoxEntryExit;
  vtkSmartPointer<vtkRaystageEntryExitProvider> UserProvider;
  vtkRaystageEntryExitProvider* LastEntryExitProvider = nullptr;
  vtkOpenGLRenderTimer EntryExitTimer;
  vtkOpenGLRenderTimer RayTraversalTimer;
  vtkRaystageFramePlanner Planner;
  vtkRaystageStatisticsPass StatisticsPass;
  vtkRaystageTracePass TracePass;
  vtkRaystageStageCapturePass StageCapturePass;
  vtkRaystagePeelPass PeelPass; ///< the image under VTK's dual depth peeling
  vtkRaystagePiecePasses PiecePasses;
  vtkRaystageFrameStatistics Statistics;
  int DrawnComponents = 1; ///< of the last SelectScalars

private:
  /// Plans and draws this rank's image (or its partial); false if nothing was drawn.
  bool DrawPiece(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkDataArray* scalars, const vtkRaystageSharedRanges* shared, vtkRaystageFramePlan& plan);
  /// The frame's own ray traversal over the scene, and the passes after it.
  void DrawFrame(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings);
  void DrawFinalImage(const vtkRaystageFrame& frame);
  void RecordStatistics(const vtkRaystageFramePlan& plan);
  void ReadTimers();
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageMapperInternals.h
