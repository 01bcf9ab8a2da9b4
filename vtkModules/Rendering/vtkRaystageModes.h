/**
 * @class   vtkRaystageModes
 * @brief   The one list of the ray traversal's selectable modes.
 *
 * vtkRaystageMapper's GradientMode, ClassificationMode, ShadingMode,
 * CompositingMode, DebugOutput and VectorMode take these values (the mapper
 * derives from this class, so they read vtkRaystageMapper::CENTRAL_DIFFERENCE
 * and so on), the module records of vtkRaystageModules carry them as their
 * Mode, and the ParaView XML enumerations use the same numbers. Modules the
 * mapper chooses itself have no mode (-1) and a vtkRaystageModuleRole instead.
 */
#ifndef vtkRaystageModes_h
#define vtkRaystageModes_h

class vtkRaystageModes
{
public:
  enum DebugOutputType
  {
    FINAL = 0,
    ENTRY_POINTS = 1,
    EXIT_POINTS = 2,
    RAY_LENGTH = 3,
    SAMPLE_COUNT = 4 ///< samples taken per ray, as a heat map
  };

  enum RayStartType
  {
    MIDPOINT = 0, ///< the first sample half a step in
    JITTERED = 1  ///< a random per-pixel offset of the first sample (Jittering)
  };

  enum GradientModeType
  {
    GRADIENT_NONE = 0,       ///< no gradient: shading and 2D classification fall back to central
    FORWARD_DIFFERENCE = 1,  ///< one-sided, 3 extra samples
    BACKWARD_DIFFERENCE = 2, ///< one-sided, 3 extra samples
    CENTRAL_DIFFERENCE = 3,  ///< 6 extra samples (default)
    SOBEL = 4,               ///< 3D Sobel operator, 26 extra samples, smoother
    PRECOMPUTED = 5          ///< the GradientArrayName point array (RaystageGradient)
  };

  enum ClassificationModeType
  {
    INTENSITY = 0,            ///< no transfer function: grey level and opacity = value
    TRANSFER_FUNCTION_1D = 1, ///< colour and scalar opacity of the value (default)
    TRANSFER_FUNCTION_2D = 2, ///< value x gradient magnitude, the property's 2D function
    PRE_INTEGRATED = 3        ///< 1D, integrated between samples
  };

  enum ShadingModeType
  {
    SHADING_NONE = 0, ///< emission only (default); the property's Shade chooses STOCK
    LAMBERT = 1,
    PHONG = 2,
    BLINN_PHONG = 3,
    STOCK = 4 ///< VTK's stock lighting model, as vtkOpenGLGPUVolumeRayCastMapper's (shading/stock)
  };

  enum CompositingModeType
  {
    DVR = 0, ///< emission-absorption, front to back (default)
    MIP = 1,
    MINIP = 2,
    AVERAGE = 3,
    ADDITIVE = 4,
    ISO = 5,              ///< the property's isosurface values, bisection-refined, shaded
    FIRST_HIT_POINT = 6,  ///< texture coordinate of the first non-transparent sample
    FIRST_HIT_NORMAL = 7, ///< normal there
    MIDA = 8,             ///< maximum intensity difference accumulation
    AVERAGE_STOCK = 9,    ///< VTK's AVERAGE_INTENSITY_BLEND: mean of opacity x value, grey
    ADDITIVE_STOCK = 10   ///< VTK's ADDITIVE_BLEND: sum of opacity x value, grey
  };

  /// The intermediate images of vtkRaystageMapper::CaptureStages (the inspector's thumbnails).
  enum StageType
  {
    STAGE_PROXY_GEOMETRY = 0,   ///< proxy front faces coloured by texture coordinate (RGB), A = 1 where covered
    STAGE_ENTRY_POINTS = 1,     ///< texture-space entry point (RGB), A = 1 where a ray starts
    STAGE_EXIT_POINTS = 2,      ///< texture-space exit point (RGB), A = 1 where a ray starts
    STAGE_RAY_LENGTH = 3,       ///< R = ray length in texture space (G = B = R), A = 1 where a ray starts
    STAGE_SAMPLE_COUNT = 4,     ///< R = samples taken on the ray, G = samples in visible blocks, B = texture reads, A = 1 ray cast
    STAGE_SKIPPED_FRACTION = 5, ///< R = fraction of the ray's lattice steps skipped as empty (G = B = R), A = 1 where a ray starts
    STAGE_ACCUMULATED_OPACITY = 6, ///< R = G = B = A = the ray's accumulated opacity
    STAGE_DEPTH = 7,            ///< R = window depth [0,1] written (threshold crossing / hit), G = B = R, A = 1 where written, else 0
    STAGE_FINAL_COLOUR = 8,     ///< the pixel's float RGBA as the frame composites it (premultiplied)
    NUMBER_OF_STAGES = 9
  };

  enum VectorModeType
  {
    NO_VECTOR_MODE = -1, ///< one component, or 2-4 independent ones drawn together
    MAGNITUDE = 0,       ///< same values as vtkScalarsToColors::MAGNITUDE
    COMPONENT = 1        ///< same values as vtkScalarsToColors::COMPONENT
  };
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageModes.h
