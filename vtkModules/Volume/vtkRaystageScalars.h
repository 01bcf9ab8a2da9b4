/**
 * @class   vtkRaystageScalars
 * @brief   The one path from an image's point scalars to the values Raystage renders.
 *
 * Static helpers, no OpenGL, shared by vtkRaystageMapper, vtkRaystageProxyGeometry
 * (Tight), vtkRaystageReferenceRenderer and the bench:
 *
 * 1. Select() picks the array with vtkAbstractMapper's selection parameters
 *    (ScalarMode, ArrayAccessMode, ArrayId, ArrayName) and refuses what cannot
 *    be rendered (empty or 2D images, cell data, bit arrays, several components
 *    without a vector mode, a missing component). CheckImage() and CheckArray()
 *    are its two halves, for callers that find the array another way (an
 *    algorithm's input array to process). Errors are returned as text for the
 *    caller's vtkErrorMacro.
 * 2. Read() gives one double (or float) per tuple: a component, or the
 *    magnitude (VectorMode), typed (vtkArrayDispatch) and threaded (vtkSMPTools).
 * 3. FiniteRange() is the range with NaN and +-Inf left out; Normalise() maps
 *    that range to [0,1] and NaN/Inf to 0. ReadNormalised() does 2 and 3 as
 *    vtkRaystageMapper uploads its volume texture (float values, range of the
 *    floats), bit for bit.
 *
 * A single-component array is always read as its component 0, whatever the
 * vector mode; a multi-component one as its magnitude for MAGNITUDE and as
 * `vectorComponent` otherwise.
 */
#ifndef vtkRaystageScalars_h
#define vtkRaystageScalars_h

#include "RaystageVolumeModule.h" // for export macro

// Plain C++ API (no vtkObject): hidden from VTK's wrapping tools.
#ifndef __VTK_WRAP__

#include "vtkType.h" // for vtkIdType

#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;

class RAYSTAGEVOLUME_EXPORT vtkRaystageScalars
{
public:
  /**
   * How values are mapped to [0,1] over a range: (v - Range[0]) / (Range[1] -
   * Range[0]) in double, except for 64-bit integers past 2^53, which double
   * cannot hold (2e18 + [0, 1000] is 2e18 + {0, 256, ..., 1024} as doubles):
   * those are subtracted as integers first, (v - Low) / (High - Low) with the
   * difference exact, Low and High the array's exact minimum and maximum where
   * Range names them (FindFiniteRange) and Range's own integers otherwise (a
   * range shared by the pieces of a dataset). FindNormalisation() makes it.
   */
  struct Normalisation
  {
    double Range[2] = { 0.0, 1.0 };
    bool ExactIntegers = false; ///< 64-bit integers subtracted as integers
    bool Unsigned = false;      ///< which pair below holds Low and High
    vtkTypeInt64 Low = 0;
    vtkTypeInt64 High = 0;
    vtkTypeUInt64 UnsignedLow = 0;
    vtkTypeUInt64 UnsignedHigh = 0;

    /// High - Low (exactly as double as it can be): the width the values are divided by.
    double Width() const;
  };

  /// How multi-component scalars become one value (vtkRaystageMapper's values).
  enum VectorModeType
  {
    NO_VECTOR_MODE = -1, ///< the scalars must have one component
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  /**
   * The scalars to render: vtkAbstractMapper::GetScalars(image, scalarMode,
   * arrayAccessMode, arrayId, arrayName), then CheckImage() and CheckArray().
   * Null with `error` set when they cannot be rendered.
   */
  static vtkDataArray* Select(vtkImageData* image, int scalarMode, int arrayAccessMode,
    int arrayId, const char* arrayName, int vectorMode, int vectorComponent, std::string& error);

  /**
   * "" for a non-empty 3D image (at least 2 points per axis) whose box a VTK
   * camera can show and the GPU hold (at least 1e-19 world units across,
   * each axis 1e-32 to 1e36 and more than 1e-12 of its origin), else why not.
   */
  static std::string CheckImage(vtkImageData* image);

  /**
   * "" when the image's box can be seen through a VTK camera and drawn on the
   * GPU: at least 1e-19 world units across (vtkCamera keeps its near plane at
   * 1e-20 or further, so a smaller box lies in front of it and is culled), each
   * axis 1e-32 to 1e36 (the shader's float matrices and step lengths) and more
   * than 1e-12 of its origin (fewer doubles across it cannot place samples);
   * else why not, naming the spacing or origin and what to do. Zero, NaN and
   * Inf spacings and origins pass (the mapper reports them).
   */
  static std::string CheckGeometry(vtkImageData* image);

  /// "" if `bounds` (the image's) are finite, else why not, naming the origin and spacing.
  static std::string CheckBounds(vtkImageData* image, const double bounds[6]);

  /**
   * "" if `scalars` (cell data when `cellData`) can be rendered as point
   * scalars of `image` with the vector mode and component, else why not.
   */
  static std::string CheckArray(vtkImageData* image, vtkDataArray* scalars, bool cellData,
    int vectorMode, int vectorComponent);

  ///@{
  /// How Read() takes one value per tuple of `scalars` (see the class notes).
  static bool ReadsMagnitude(vtkDataArray* scalars, int vectorMode);
  static int ReadComponent(vtkDataArray* scalars, int vectorMode, int vectorComponent);
  ///@}

  ///@{
  /// One value per tuple, as double (exact) or float (the double rounded).
  static std::vector<double> Read(vtkDataArray* scalars, int vectorMode, int vectorComponent);
  static std::vector<float> ReadFloat(vtkDataArray* scalars, int vectorMode, int vectorComponent);
  ///@}

  ///@{
  /// [min, max] of the finite values; (0, 0) when there is none.
  static void FiniteRange(const std::vector<float>& values, double range[2]);
  static void FiniteRange(const std::vector<double>& values, double range[2]);
  ///@}

  /**
   * In place: v -> (v - range[0]) / (range[1] - range[0]) as float, 0 for a
   * flat range and for NaN/Inf (the lowest value: nothing NaN reaches the GPU).
   */
  static void Normalise(std::vector<float>& values, const double range[2]);

  /**
   * ReadFloat(), FiniteRange() of those floats into `range`, Normalise(): the
   * values vtkRaystageMapper uploads. For the types of NeedsDoublePrecision the
   * values are read, ranged and normalised in double, and only the normalised
   * values become float. With `rangeGiven`, `range` is not found but used as
   * it is (pieces of one dataset normalise over their shared range).
   */
  static std::vector<float> ReadNormalised(vtkDataArray* scalars, int vectorMode,
    int vectorComponent, double range[2], bool rangeGiven = false);

  /**
   * The finite range of the values ReadNormalised() reads, without a copy of
   * the array: one typed pass (integers) or the finite range (floats) for one
   * component, the magnitudes read a chunk at a time otherwise. (0, 0) when
   * there is no finite value. 64-bit integers are named by the nearest
   * doubles, the upper one moved up a step where both round to one double
   * (the 1001 values below 2^64 all round to 2^64).
   */
  static void FindFiniteRange(
    vtkDataArray* scalars, int vectorMode, int vectorComponent, double range[2]);

  /**
   * How ReadNormalisedTuples() maps the values read (vector mode, component)
   * over `range`: for 64-bit integers past 2^53 one typed pass finds the exact
   * minimum and maximum (see Normalisation); for every other array nothing is read.
   */
  static Normalisation FindNormalisation(
    vtkDataArray* scalars, int vectorMode, int vectorComponent, const double range[2]);

  ///@{
  /**
   * Tuples [first, first + count) normalised into `out`, bit for bit as
   * ReadNormalised() gives them: a slab of the volume at a time. The range
   * form finds the normalisation first (a pass over 64-bit integers past
   * 2^53): readers of many slabs find it once and pass it.
   */
  static void ReadNormalisedTuples(vtkDataArray* scalars, int vectorMode, int vectorComponent,
    const double range[2], vtkIdType first, vtkIdType count, float* out);
  static void ReadNormalisedTuples(vtkDataArray* scalars, int vectorMode, int vectorComponent,
    const Normalisation& normalisation, vtkIdType first, vtkIdType count, float* out);
  ///@}

  /**
   * One double per tuple relative to range[0] of the normalisation: (v -
   * range[0]) in data units, n * (Range[1] - Range[0]) for the normalised n of
   * exact integers (what the reference renderer samples, its functions shifted
   * by range[0], so that 2e18 + [0, 1000] keeps its steps of 1).
   */
  static std::vector<double> ReadRelative(vtkDataArray* scalars, int vectorMode,
    int vectorComponent, const Normalisation& normalisation);

  /// Whether any value read (as Read()) is finite: false for all-NaN/Inf scalars.
  static bool HasFiniteValue(vtkDataArray* scalars, int vectorMode, int vectorComponent);

  /// Whether float cannot hold the type's values (double, 32- and 64-bit integers).
  static bool NeedsDoublePrecision(vtkDataArray* scalars);

  /// Whether the values are 64-bit integers, which double cannot hold past 2^53.
  static bool IsInteger64(vtkDataArray* scalars);

  vtkRaystageScalars() = delete;
};

#endif // __VTK_WRAP__
#endif
// VTK-HeaderTest-Exclude: vtkRaystageScalars.h
