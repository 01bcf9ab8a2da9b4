/**
 * @file    vtkRaystagePiecePasses.h
 * @brief   Pieces of one dataset on several ranks: the shared range, the partial and the combination.
 *
 * With more than one process (SetController), every rank normalises its piece
 * over one shared data range (ShareDataRanges, collective). Where the
 * compositing mode's pieces do not composite "over" (its record's
 * PieceCombine: MIP, MinIP, Average, Additive, MIDA), the frame draws the
 * piece's ray accumulator instead of its image (DrawPartial: the Partial
 * Output module, or PieceOrder first for an ordered combination), the ranks
 * combine them (vtkRaystagePieceCompositor) and Composite draws the
 * combination over the scene with the Resolve output, each pixel by one rank.
 */
#ifndef vtkRaystagePiecePasses_h
#define vtkRaystagePiecePasses_h

#include "vtkRaystageModules.h" // for vtkRaystagePieceCombine
#include "vtkRaystagePass.h"
#include "vtkRaystagePieceCompositor.h"
#include "vtkRaystageVolumeUpload.h" // for vtkRaystageSharedRanges

#include "vtkType.h" // for vtkMTimeType

#include <functional> // for std::function

class vtkDataArray;
class vtkMultiProcessController;

class vtkRaystagePiecePasses : public vtkRaystagePass
{
public:
  vtkRaystagePiecePasses();
  ~vtkRaystagePiecePasses() override;

  ///@{
  /// The ranks' controller (nullptr or one process: the image is the whole dataset).
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const;
  bool IsDistributed() const;
  ///@}

  /// Whether a compositing module's pieces are combined here (not "over" by ParaView).
  bool CombinesPieces(const vtkRaystageModule* compositing) const;

  /**
   * Collective: the ranges all ranks normalise with, the value's and each
   * component's (nullptr when not distributed, or no rank has a finite value).
   */
  const vtkRaystageSharedRanges* ShareDataRanges(vtkDataArray* scalars, int vectorMode,
    int vectorComponent, vtkRaystageSharedRanges& shared);

  /// Collective: the sum and the largest of a count over the ranks.
  void ShareBytes(vtkIdType local, vtkIdType& sum, vtkIdType& largest);

  /// The frame's modules with the accumulator (or the pieces' order) as output.
  vtkRaystageShaderConfiguration Configure(const vtkRaystageFramePlan& plan) const override;
  /// Draws this piece's partial (the frame, in place of its image).
  void Run(const vtkRaystageFrame& frame) override;
  /// Whether the frame draws its own image (not combined, or combined in float "over").
  bool DrawsImage(const vtkRaystageFramePlan& plan) const;
  /**
   * Collective: combines the ranks' partials and draws the combination over
   * the scene; `frame` is null where this rank drew nothing.
   */
  void Composite(const vtkRaystageFrame* frame, vtkOpenGLRenderWindow* window,
    const vtkRaystageModule* compositing, vtkRaystageMessages& messages);
  void Release(vtkWindow* window) override;

private:
  /// This piece's ranges for ShareDataRanges, from the cache unless the array changed.
  const double* FindLocalRanges(vtkDataArray* scalars, int vectorMode, int vectorComponent);
  /// One round of an ordered combination (MIDA), or nullptr when it cannot be built.
  std::function<void()> RoundDrawer(const vtkRaystageFrame& frame);
  void DrawResolved(const vtkRaystageFrame& frame);

  vtkRaystagePieceCompositor Compositor;
  // This piece's ranges for ShareDataRanges: the value's, then each of up to four
  // components' (NaN: none); found as the one-process texture finds them (one typed
  // pass) when the array, its MTime or the vector mode changes, not every frame.
  double LocalRanges[10] = {};
  const void* LocalRangesArray = nullptr;
  vtkMTimeType LocalRangesTime = 0;
  int LocalRangesMode[2] = { -1, -1 }; // vector mode, vector component
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystagePiecePasses.h
