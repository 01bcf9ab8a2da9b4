// The inspector's stage display core without VTK, Qt or GL: channel names, the
// finite range over written pixels (NaN, Inf and unwritten pixels left out), the
// ramp's ends, Auto resolved per stage, rows flipped to top-down, unwritten
// pixels dark grey and scalar channels ramped over their range.
#include "RaystageChecks.h"
#include "StageView.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
using namespace raystage;

using raystage_checks::Check;

// A 2 x 2 image: bottom row written (R = 2 and 6), top row one NaN and one unwritten pixel.
std::vector<float> SmallImage()
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return { 2, 0.5f, 0, 1, 6, 0.25f, 1, 1, nan, 0, 0, 1, 100, 0, 0, 0 };
}

int CheckRangesAndNames()
{
  int failures = 0;
  const std::vector<float> image = SmallImage();
  const ChannelRange r = FiniteChannelRange(image.data(), 4, 0);
  failures += Check(r.Valid && r.Min == 2 && r.Max == 6, "R range skips NaN and unwritten");
  const ChannelRange a = FiniteChannelRange(image.data(), 4, 3);
  failures += Check(a.Valid && a.Min == 0 && a.Max == 1, "A range over every pixel");
  failures += Check(!FiniteChannelRange(image.data(), 4, 7).Valid, "component 7 refused");
  const std::vector<float> empty(16, 0.0f);
  failures += Check(!FiniteChannelRange(empty.data(), 4, 0).Valid, "nothing written: no range");
  StageChannel channel = StageChannel::RGB;
  failures += Check(StageChannelFromName("Depth", channel) && channel == StageChannel::Depth &&
      !StageChannelFromName("depth?", channel), "channel names");
  failures += Check(ResolveChannel("final_colour", StageChannel::Auto) == StageChannel::RGB &&
      ResolveChannel("ray_length", StageChannel::Auto) == StageChannel::R &&
      ResolveChannel("depth", StageChannel::Auto) == StageChannel::R &&
      ResolveChannel("depth", StageChannel::G) == StageChannel::G, "Auto per stage");
  const ChannelRange depth = DisplayRange(image.data(), 4, StageChannel::Depth);
  failures += Check(depth.Valid && depth.Min == 0 && depth.Max == 1, "Depth range is [0, 1]");
  return failures;
}

int CheckDisplay()
{
  int failures = 0;
  unsigned char low[3], high[3];
  PseudoColour(-1.0, low);
  PseudoColour(2.0, high);
  failures += Check(high[0] == 255 && high[1] == 255 && high[2] == 255 && low[2] > low[0],
    "ramp ends: dark blue to white, clamped");
  const std::vector<float> image = SmallImage();
  std::vector<unsigned char> out(16);
  const ChannelRange r = DisplayRange(image.data(), 4, StageChannel::R);
  StageToDisplay(image.data(), 2, 2, StageChannel::R, r, out.data());
  // Display row 0 is the image's top row: pixel 1 there is unwritten.
  failures += Check(out[4] == UnwrittenGrey && out[5] == UnwrittenGrey && out[7] == 255,
    "unwritten pixel dark grey, rows flipped");
  failures += Check(out[8] == low[0] && out[9] == low[1] && out[10] == low[2] &&
      out[12] == 255 && out[13] == 255 && out[14] == 255, "R ramped from min to max");
  StageToDisplay(image.data(), 2, 2, StageChannel::RGB, ChannelRange{}, out.data());
  failures += Check(out[8] == 255 && out[9] == 128 && out[10] == 0, "RGB clamped to [0, 1]");
  return failures;
}
} // namespace

int TestStageView(int, char*[])
{
  const int failures = CheckRangesAndNames() + CheckDisplay();
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
