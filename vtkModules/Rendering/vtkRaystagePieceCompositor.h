/**
 * @class   vtkRaystagePieceCompositor
 * @brief   Makes pieces of one dataset, ray cast on several ranks, add up to the serial image.
 *
 * ParaView (IceT) composites the ranks' images front to back with "over". That
 * is exact for compositing whose partial images are themselves "over" layers
 * (DVR, ISO, first hit), but not for maxima, minima or sums. For those
 * (vtkRaystageModule::PieceCombine) each rank draws its ray accumulators
 * (shaders/output/partial.glsl) into a float target; the ranks combine them with
 * one reduction (maximum, minimum or sum), and each pixel's combined
 * accumulator is finished (shaders/output/resolve.glsl) by exactly one rank,
 * the lowest with a ray there, while the others draw nothing there; so "over"
 * leaves the result unchanged. MIDA (rule Ordered) cannot be reduced: its
 * pieces continue one another's rays in order (CombineOrdered).
 * All ranks also share one data range, so the values they compare are
 * normalised alike.
 *
 * Every call marked "collective" must be made by every rank of the controller
 * in the same order, once per frame, whether the rank has data or not
 * (vtkRaystageMapper does so in Render). ParaView must then not skip a rank's
 * render: vtkRaystageVolumeRepresentation asks for RENDER_EMPTY_IMAGES.
 */
#ifndef vtkRaystagePieceCompositor_h
#define vtkRaystagePieceCompositor_h

#include "vtkNew.h"
#include "vtkRaystageFloatTarget.h"
#include "vtkRaystageModules.h" // for vtkRaystagePieceCombine
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkRaystagePieceCompositor
{
public:
  vtkRaystagePieceCompositor();
  ~vtkRaystagePieceCompositor();
  vtkRaystagePieceCompositor(const vtkRaystagePieceCompositor&) = delete;
  void operator=(const vtkRaystagePieceCompositor&) = delete;

  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController() const;

  /// True with a controller of more than one process: this image is one piece.
  bool IsDistributed() const;

  /**
   * Collective: `count` ranges {lo, hi} at once, each the union of the ranks'
   * `local` ones (nullptr for a rank without scalars; a pair that is not
   * finite adds nothing). usable[i] is false when no rank has range i.
   * Every rank must pass the same count.
   */
  void ShareRanges(const double* local, int count, double* shared, bool* usable);

  /// Collective: the sum and the largest of the ranks' `local` byte counts.
  void ShareBytes(vtkIdType local, vtkIdType& sum, vtkIdType& largest);

  /**
   * Runs `draw` (a program with the partial output) into a float target of
   * `size` cleared to the combination's neutral value, and reads it back.
   */
  void DrawPartial(vtkOpenGLRenderWindow* window, const int size[2], vtkRaystagePieceCombine rule,
    const std::function<void()>& draw);

  /**
   * Collective: combines the ranks' partial accumulators (those of DrawPartial
   * this frame, or none when `hasPartial` is false). True when this rank
   * draws some pixels of the resolve pass (those where it is the lowest rank
   * with a ray); its combined texture, neutral elsewhere, is then ready.
   * `error` is set (on every rank) when the ranks' viewports differ.
   */
  bool Combine(vtkOpenGLRenderWindow* window, vtkRaystagePieceCombine rule, bool hasPartial,
    std::string& error);

  /**
   * Collective, for rule Ordered: this frame's partial holds the piece-order
   * pass (shaders/output/piece_order.glsl). The ranks order their pieces per
   * pixel along the ray; in as many rounds as there are ranks, each rank runs
   * `drawRound` (nullptr for a rank without data) for the pixels where its
   * piece is next, continuing the accumulator of the pieces in front (bound
   * by BindIncoming); the rounds' results are summed. Then as Combine.
   */
  bool CombineOrdered(vtkOpenGLRenderWindow* window, bool hasPartial,
    const std::function<void()>& drawRound, std::string& error);

  /**
   * For rule OrderedOver: the partial drawn last (shaders/output/piece_entry.glsl)
   * becomes the pieces' order along each ray; the next DrawPartial draws the image.
   */
  void KeepEntries();

  /**
   * Collective, for rule OrderedOver: the ranks' images (premultiplied RGBA in
   * float, the frame's own output) composited front to back per pixel in the
   * order of their entries (KeepEntries), in float: no 8-bit rounding of each
   * piece's image as ParaView's compositing gives. Then as Combine.
   */
  bool CombineOver(vtkOpenGLRenderWindow* window, bool hasPartial, std::string& error);

  /// in_incomingAccumulator, in_incomingMaximum (the current round).
  void BindIncoming(vtkShaderProgram* program);
  void UnbindIncoming();

  /// in_combined.
  void BindCombined(vtkShaderProgram* program);
  void UnbindCombined();

  void Release(vtkWindow* window);

  /// The value a rank without a ray contributes (and the reduction's neutral element).
  static float Neutral(vtkRaystagePieceCombine rule);
  /// The reduction of the rule (vtkCommunicator::MAX_OP, MIN_OP or SUM_OP).
  static int Operation(vtkRaystagePieceCombine rule);
  /// Whether a partial accumulator (4 floats) holds a ray's result, not the neutral value.
  static bool HasRay(vtkRaystagePieceCombine rule, const float* acc);

private:
  /// Collective: the viewport all ranks with a partial share; false if none has or they differ.
  bool AgreeOnSize(bool hasPartial, int size[2], std::string& error);
  /// Collective: neutral where another rank is the lowest with a ray; uploads; whether this rank draws.
  bool KeepOwnedPixels(vtkOpenGLRenderWindow* window, vtkRaystagePieceCombine rule,
    const int size[2], const std::vector<char>& hasRay, std::vector<float>& combined);
  /// Each rank's place along each pixel's ray (-1: no ray), from the gathered piece-order passes.
  std::vector<int> RankPlaces(const std::vector<float>& gathered, size_t pixels) const;
  void UploadIncoming(vtkOpenGLRenderWindow* window, const int size[2],
    const std::vector<float>& accumulator, const std::vector<float>& maximum);
  vtkSmartPointer<vtkMultiProcessController> Controller;
  vtkRaystageFloatTarget Target;
  vtkNew<vtkTextureObject> CombinedTexture;
  vtkNew<vtkTextureObject> IncomingAccumulator;
  vtkNew<vtkTextureObject> IncomingMaximum;
  std::vector<float> Values; // this frame's partial, then the combination
  std::vector<float> Entries; // rule OrderedOver: each pixel's first lattice step, has ray
  int Size[2] = { 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystagePieceCompositor.h
