/**
 * @file StageView.h
 * @brief How the Raystage Inspector shows a captured stage image: a channel of a
 *        float RGBA image as 8-bit RGBA, scalar channels through a pseudo-colour
 *        ramp over their finite range.
 *
 * Plain C++: no VTK, no Qt, no OpenGL. Stage images are float RGBA with row 0
 * at the bottom (vtkRaystageMapper::GetStageImage); the display image has row
 * 0 at the top. Pixels whose alpha is 0 were not written by the stage (no ray
 * there) and show dark grey in every scalar channel but A.
 */
#ifndef RaystageStageView_h
#define RaystageStageView_h

#include <cstddef>
#include <string>

namespace raystage
{
/// What of a stage image is shown.
enum class StageChannel
{
  Auto,  ///< the stage's natural view: RGB for colour stages, R ramped over its range for scalar ones
  RGB,   ///< R, G, B clamped to [0, 1]; unwritten pixels dark grey
  R,     ///< one component through the ramp over its finite range (written pixels)
  G,
  B,
  A,     ///< alpha through the ramp over its finite range (every pixel)
  Depth  ///< R as window depth through the ramp over the fixed range [0, 1]
};

/// The channel named "Auto", "RGB", "R", "G", "B", "A" or "Depth"; false for another name.
bool StageChannelFromName(const std::string& name, StageChannel& channel);

/// The finite range of one channel, or Valid = false when no pixel has a finite value.
struct ChannelRange
{
  double Min = 0.0;
  double Max = 0.0;
  bool Valid = false;
};

/**
 * The finite minimum and maximum of `component` (0..3) of `pixels` RGBA
 * pixels, over the written pixels (alpha > 0) unless `component` is alpha.
 */
ChannelRange FiniteChannelRange(const float* rgba, std::size_t pixels, int component);

/// The ramp (dark blue, blue, green, yellow, white) at t in [0, 1] (clamped) as 8-bit RGB.
void PseudoColour(double t, unsigned char rgb[3]);

/// Dark grey of the pixels a stage did not write.
constexpr unsigned char UnwrittenGrey = 48;

/// Whether a stage (by its short name, vtkRaystageMapper::GetStageName) holds colours, not a scalar.
bool IsColourStage(const std::string& stageName);

/// The channel Auto resolves to for a stage: RGB (colour stages) or R (scalar ones, depth too).
StageChannel ResolveChannel(const std::string& stageName, StageChannel channel);

/**
 * The range a channel is ramped over: [0, 1] for Depth, the finite range of
 * the component for R, G, B, A; Valid = false for RGB (no ramp).
 */
ChannelRange DisplayRange(const float* rgba, std::size_t pixels, StageChannel resolved);

/**
 * Writes `width` x `height` RGBA8 pixels (row 0 at the top, alpha 255) of the
 * resolved channel (not Auto) of `rgba` (row 0 at the bottom) into `out`;
 * `range` from DisplayRange. An invalid range shows written pixels at the
 * ramp's start.
 */
void StageToDisplay(const float* rgba, int width, int height, StageChannel resolved,
  const ChannelRange& range, unsigned char* out);
} // namespace raystage

#endif
