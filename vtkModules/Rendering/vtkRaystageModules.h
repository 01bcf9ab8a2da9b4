/**
 * @class   vtkRaystageModules
 * @brief   One record per ray-traversal module: its GLSL file, what it needs and what it allows.
 *
 * Every choice of every slot of shaders/raycast.glsl is described once, here
 * (built-in modules) or by vtkRaystageModules::Register (modules added at run
 * time, with their GLSL text). The mapper, the shader composer, the
 * empty-space code and the ParaView proxy ask the records; none of them knows a
 * module by its file name. Adding a module means: its GLSL file, its record,
 * and (for ParaView) its entry in the XML enumeration of its slot.
 */
#ifndef vtkRaystageModules_h
#define vtkRaystageModules_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkRaystageBlockRule.h"    // for vtkRaystageBlockRule
#include "vtkRaystageModes.h"        // for the modes of the records
#include "vtkRaystageResource.h"     // for vtkRaystageResourceFactory

#include <string> // for std::string
#include <vector> // for std::vector

/// The skeleton's slots, numbered as the source strings of their #line directives.
enum class vtkRaystageSlot
{
  RayStart = 1,
  Gradient,
  Classification,
  Shading,
  Compositing,
  Output,
  Skipping,
  Statistics,
  EntryExit
};

/// Source string 0 is the skeleton; slots are 1 to vtkRaystageSlotCount - 1.
constexpr int vtkRaystageSlotCount = 10;

/**
 * What a module reads from the scene or the frame beyond the volume and the 1D
 * table (bit flags). GPU tables and textures are not needs: the record lists
 * them as vtkRaystageModule::Resources.
 */
enum vtkRaystageNeeds : unsigned
{
  RS_NEEDS_NOTHING = 0,
  RS_NEEDS_GRADIENT = 1u << 0,             ///< a gradient module (rs_gradient)
  RS_NEEDS_TRANSFER_FUNCTION_2D = 1u << 1, ///< the property's 2D transfer function
  RS_NEEDS_SAMPLE_COUNTS = 1u << 4,        ///< the counting statistics module
  RS_NEEDS_ENTRY_EXIT_TEXTURES = 1u << 5   ///< rasterised entry and exit points
};

/**
 * What the mapper or one of its passes picks a module for where no mode the
 * user sets does: a flag on the record (vtkRaystageModules::Get), never its name.
 */
enum class vtkRaystageModuleRole
{
  Selectable,             ///< chosen by its slot's mode (the record's Mode)
  NoCounting,             ///< statistics: none
  Counting,               ///< statistics: ray and sample counters (statistics pass, capture)
  NoSkipping,             ///< skipping: every step sampled
  EmptyBlockSkipping,     ///< skipping: empty blocks leapt over
  StatisticsOutput,       ///< output of the statistics pass and the sample-count stage
  PartialOutput,          ///< output: a piece's ray accumulator (several ranks)
  ResolveOutput,          ///< output: the combined accumulators drawn as colour
  PieceOrderOutput,       ///< output: the pieces' order along each ray (ordered combination)
  PieceEntryOutput,       ///< output: the pieces' order along each ray, no volume read
  ResolvedImageOutput,    ///< output: the pieces' images composited in float, as they are
  SkippedFractionOutput,  ///< output: the skipped-fraction stage
  DepthOutput,            ///< output: the depth stage
  ResumedMIDA,            ///< compositing: MIDA continuing the pieces in front
  TexturesEntryExit,      ///< entry/exit: rasterised textures (vtkRaystageEntryExitPoints)
  BoxEntryExit,           ///< entry/exit: the cut box per ray (vtkRaystageBoxEntryExit)
  EverywhereEntryExit,    ///< entry/exit: every pixel (drawing combined pieces)
  DependentRGBA,          ///< classification: 4 dependent components
  LuminanceAlpha,         ///< classification: 2 dependent components
  IndependentComponents   ///< classification: 2-4 independent components
};

/**
 * How the ray accumulators of pieces of one dataset, ray cast on several ranks,
 * combine into the serial image (vtkRaystagePieceCompositor).
 */
enum class vtkRaystagePieceCombine
{
  Over,         ///< each piece's image composites front to back ("over"): ParaView does it
  MaximumValue, ///< acc.x is a value; the ranks' maximum
  MinimumValue, ///< acc.x is a value; the ranks' minimum
  ValueSum,     ///< acc.x is a sum of values over acc.y samples; both summed
  Sum,          ///< all four components summed (no values in them)
  Ordered,      ///< each piece continues the accumulator of the pieces in front (MIDA)
  OrderedOver   ///< each piece's image, composited front to back in float by the ranks
};

class vtkShaderProgram;
struct vtkRaystageUniformContext; // vtkRaystageModuleUniforms.h

/// Sets the uniforms a module declares (beyond the skeleton's and its resources').
using vtkRaystageUniformSetter = void (*)(vtkShaderProgram*, const vtkRaystageUniformContext&);

/// One module: a GLSL file for one slot and what the C++ side must do for it.
struct vtkRaystageModule
{
  vtkRaystageSlot Slot = vtkRaystageSlot::RayStart;
  int Mode = -1;    ///< its value of vtkRaystageModes in its slot (-1: chosen by Role)
  vtkRaystageModuleRole Role = vtkRaystageModuleRole::Selectable;
  std::string Name; ///< as ParaView's enumeration shows it ("TransferFunction2D")
  std::string File; ///< below shaders/, without ".glsl" ("classification/transfer_function_2d")
  unsigned Needs = RS_NEEDS_NOTHING;
  /// The GPU resources it reads (made, prepared and bound by the resource set).
  std::vector<vtkRaystageResourceFactory> Resources;
  /// Its own uniforms (material and lights, isosurfaces...), or nullptr for none.
  vtkRaystageUniformSetter SetUniforms = nullptr;
  /// Compositing: the shading slot is compiled in (otherwise it is "none").
  bool Shades = false;
  /**
   * Compositing: the volume property's Shade lights it with VTK's stock model
   * (the STOCK shading module) where ShadingMode is SHADING_NONE, as the stock
   * mapper lights its composite and isosurface blends.
   */
  bool LitByPropertyShade = false;
  /// Compositing: the image is unchanged when invisible samples are skipped.
  bool ExactWithoutInvisibleSamples = false;
  /// Compositing: ends rays at in_earlyRayTermination.
  bool TerminatesEarly = false;
  /**
   * Compositing: the pixel has a depth (vtkRaystageMapper::WriteDepth): the
   * accumulator's alpha is the opacity along the ray, or the module marks its
   * hit with rs_depthAt (shaders/depth/write.glsl).
   */
  bool HasDepth = false;
  /**
   * Classification and compositing: the error-targeted step lengths
   * (vtkRaystageMapper::ErrorTarget, raystage::ChooseStepLengths) bound its
   * error: emission-absorption of the 1D table, per sample or pre-integrated.
   */
  bool AdaptsSteps = false;
  /// Compositing: a ray ends where it finds its surface (a trace's EndReason "Hit").
  bool EndsAtHit = false;
  /// Compositing: how the pieces' accumulators combine across ranks.
  vtkRaystagePieceCombine PieceCombine = vtkRaystagePieceCombine::Over;
  /**
   * Classification: a step's colour and opacity cover the segment from the
   * sample before to this one (pre-integration), not the step centred on the
   * sample (per-sample classification): where parts/depth/write places a crossing.
   */
  bool StepsEndAtSamples = false;
  /// Classification: how empty blocks are found (NotSkippable: never skip).
  vtkRaystageBlockRule BlockRule = vtkRaystageBlockRule::NotSkippable;
  /**
   * Classification: it also reads the volume at the ray's entry and exit points
   * (pre-integration's first and last segments), which may lie in any brick:
   * bricks far from visible blocks must stay resident.
   */
  bool ReadsRayEnds = false;
  /**
   * Gradient: the magnitudes it returns are bounded by the block grid's
   * gradient ranges (central differences of the normalised values times the
   * mapper's difference-to-gradient matrix), so a 2D function can skip with it.
   */
  bool BoundedByBlockGradients = false;

  /// Whether it reads the resource of that kind.
  bool Reads(vtkRaystageResourceFactory kind) const;
};

class RAYSTAGERENDERING_EXPORT vtkRaystageModules
{
public:
  /// The selectable module of a slot with that mode (vtkRaystageModes), or nullptr.
  static const vtkRaystageModule* Find(vtkRaystageSlot slot, int mode);

  /// The built-in module with that role (never nullptr for a role other than Selectable).
  static const vtkRaystageModule* Get(vtkRaystageModuleRole role);

  /// The modules of a slot, in the order of their modes.
  static std::vector<const vtkRaystageModule*> InSlot(vtkRaystageSlot slot);

  /**
   * Adds a module and its GLSL text (it must define what its slot's contract in
   * shaders/raycast.glsl says). False, with the reason in `why`, when the slot
   * already has a module of that mode, name or file.
   */
  static bool Register(const vtkRaystageModule& module, const std::string& glsl, std::string* why);

  /**
   * The GLSL of a file: a registered module's text, else the file of the live
   * shader folder (SetShaderDirectory), else the embedded shaders/ file; or nullptr.
   */
  static const char* GetSource(const std::string& file);

  ///@{
  /**
   * Live module files (vtkRaystageShaderFolder): a folder laid out as
   * shaders/ ("compositing/dvr.glsl", "raycast.glsl"); its files replace the
   * embedded ones, and an edit is compiled at the next render (with the usual
   * slot/line errors and the last good program kept). "" (the default unless
   * RAYSTAGE_SHADER_DIR is set at start-up): the embedded files only. One
   * folder for the process.
   */
  static void SetShaderDirectory(const std::string& folder);
  static std::string GetShaderDirectory();
  /// Looks for edited files (the mapper calls it once per frame); returns the version.
  static unsigned long RefreshShaderDirectory();
  /// Changes whenever a file of the folder was added, changed or removed.
  static unsigned long GetShaderDirectoryVersion();
  ///@}

  /// The slot's name as used in messages and property names ("Compositing").
  static const char* SlotName(vtkRaystageSlot slot);

  /// The folder of shaders/ that holds a slot's choices ("compositing").
  static const char* SlotFolder(vtkRaystageSlot slot);
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageModules.h
