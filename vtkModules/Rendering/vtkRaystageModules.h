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

/// What a module reads beyond the volume and the 1D table (bit flags).
enum vtkRaystageNeeds : unsigned
{
  RS_NEEDS_NOTHING = 0,
  RS_NEEDS_GRADIENT = 1u << 0,             ///< a gradient module (rs_gradient)
  RS_NEEDS_TRANSFER_FUNCTION_2D = 1u << 1, ///< the property's 2D transfer function
  RS_NEEDS_PRE_INTEGRATION = 1u << 2,      ///< the pre-integration table of the 1D function
  RS_NEEDS_GRADIENT_VOLUME = 1u << 3,      ///< the GradientArrayName point array
  RS_NEEDS_SAMPLE_COUNTS = 1u << 4,        ///< the counting statistics module
  RS_NEEDS_ENTRY_EXIT_TEXTURES = 1u << 5,  ///< rasterised entry and exit points
  RS_NEEDS_ISO_VALUES = 1u << 6,           ///< the property's isosurface values, sorted (a texture)
  /// every component of the scalars in one texture (parts/volume/components) and their
  /// functions, one row per component (vtkRaystageComponentTables)
  RS_NEEDS_COMPONENT_TABLES = 1u << 7
};

/// How empty-space skipping tells empty blocks under a classification module.
enum class vtkRaystageBlockRule
{
  NotSkippable, ///< no rule: blocks are never skipped
  Table1D,      ///< opacity of the 1D table over the block's value range
  PreIntegrated,///< the same, dilated to the segments that touch the block
  Intensity,    ///< opacity = value: the block's maximum
  Table2D       ///< the 2D function over the block's value and gradient ranges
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
  Ordered       ///< each piece continues the accumulator of the pieces in front (MIDA)
};

class vtkShaderProgram;
struct vtkRaystageUniformContext; // vtkRaystageModuleUniforms.h

/// Sets the uniforms a module declares (beyond the skeleton's and its resources').
using vtkRaystageUniformSetter = void (*)(vtkShaderProgram*, const vtkRaystageUniformContext&);

/// One module: a GLSL file for one slot and what the C++ side must do for it.
struct vtkRaystageModule
{
  vtkRaystageSlot Slot = vtkRaystageSlot::RayStart;
  int Mode = -1;    ///< the mapper's enum value in its slot (-1: chosen internally)
  std::string Name; ///< as ParaView's enumeration shows it ("TransferFunction2D")
  std::string File; ///< below shaders/, without ".glsl" ("classification/transfer_function_2d")
  unsigned Needs = RS_NEEDS_NOTHING;
  /// Its own uniforms (material and lights, isosurfaces...), or nullptr for none.
  vtkRaystageUniformSetter SetUniforms = nullptr;
  /// Compositing: the shading slot is compiled in (otherwise it is "none").
  bool Shades = false;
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
   * Gradient: the magnitudes it returns are bounded by the block grid's
   * gradient ranges (central differences of the normalised values times the
   * mapper's difference-to-gradient matrix), so a 2D function can skip with it.
   */
  bool BoundedByBlockGradients = false;
};

class RAYSTAGERENDERING_EXPORT vtkRaystageModules
{
public:
  /// The module of a slot with the mapper's mode value, or nullptr.
  static const vtkRaystageModule* Find(vtkRaystageSlot slot, int mode);

  /// The module of a slot with the given name, or nullptr.
  static const vtkRaystageModule* FindByName(vtkRaystageSlot slot, const std::string& name);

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
