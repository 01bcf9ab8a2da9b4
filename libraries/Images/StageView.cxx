#include "StageView.h"

#include <algorithm>
#include <cmath>

namespace raystage
{
bool StageChannelFromName(const std::string& name, StageChannel& channel)
{
  static const struct
  {
    const char* Name;
    StageChannel Channel;
  } names[] = { { "Auto", StageChannel::Auto }, { "RGB", StageChannel::RGB },
    { "R", StageChannel::R }, { "G", StageChannel::G }, { "B", StageChannel::B },
    { "A", StageChannel::A }, { "Depth", StageChannel::Depth } };
  for (const auto& entry : names)
  {
    if (name == entry.Name)
    {
      channel = entry.Channel;
      return true;
    }
  }
  return false;
}

ChannelRange FiniteChannelRange(const float* rgba, std::size_t pixels, int component)
{
  ChannelRange range;
  if (!rgba || component < 0 || component > 3)
  {
    return range;
  }
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const float* pixel = rgba + 4 * p;
    const double value = pixel[component];
    if ((component != 3 && !(pixel[3] > 0.0f)) || !std::isfinite(value))
    {
      continue;
    }
    range.Min = range.Valid ? std::min(range.Min, value) : value;
    range.Max = range.Valid ? std::max(range.Max, value) : value;
    range.Valid = true;
  }
  return range;
}

void PseudoColour(double t, unsigned char rgb[3])
{
  static const double ramp[5][3] = { { 0.05, 0.03, 0.25 }, { 0.10, 0.35, 0.85 },
    { 0.15, 0.75, 0.35 }, { 0.95, 0.85, 0.15 }, { 1.0, 1.0, 1.0 } };
  t = std::isfinite(t) ? std::min(1.0, std::max(0.0, t)) : 0.0;
  const double x = t * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  for (int c = 0; c < 3; ++c)
  {
    const double value = ramp[i][c] + f * (ramp[i + 1][c] - ramp[i][c]);
    rgb[c] = static_cast<unsigned char>(std::lround(255.0 * value));
  }
}

bool IsColourStage(const std::string& stageName)
{
  return stageName == "proxy_geometry" || stageName == "entry_points" ||
    stageName == "exit_points" || stageName == "final_colour";
}

StageChannel ResolveChannel(const std::string& stageName, StageChannel channel)
{
  if (channel != StageChannel::Auto)
  {
    return channel;
  }
  return IsColourStage(stageName) ? StageChannel::RGB : StageChannel::R;
}

ChannelRange DisplayRange(const float* rgba, std::size_t pixels, StageChannel resolved)
{
  switch (resolved)
  {
    case StageChannel::Depth:
      return ChannelRange{ 0.0, 1.0, true };
    case StageChannel::R:
      return FiniteChannelRange(rgba, pixels, 0);
    case StageChannel::G:
      return FiniteChannelRange(rgba, pixels, 1);
    case StageChannel::B:
      return FiniteChannelRange(rgba, pixels, 2);
    case StageChannel::A:
      return FiniteChannelRange(rgba, pixels, 3);
    default:
      return ChannelRange{};
  }
}

namespace
{
unsigned char ToByte(float value)
{
  const float clamped = std::isfinite(value) ? std::min(1.0f, std::max(0.0f, value)) : 0.0f;
  return static_cast<unsigned char>(std::lround(255.0f * clamped));
}

int ComponentOf(StageChannel resolved)
{
  switch (resolved)
  {
    case StageChannel::G:
      return 1;
    case StageChannel::B:
      return 2;
    case StageChannel::A:
      return 3;
    default:
      return 0;
  }
}

/// One display pixel of a stage pixel.
void DisplayPixel(const float* pixel, StageChannel resolved, const ChannelRange& range,
  unsigned char* out)
{
  out[3] = 255;
  const bool written = pixel[3] > 0.0f;
  if (!written && resolved != StageChannel::A)
  {
    out[0] = out[1] = out[2] = UnwrittenGrey;
    return;
  }
  if (resolved == StageChannel::RGB)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[c] = ToByte(pixel[c]);
    }
    return;
  }
  const double value = pixel[ComponentOf(resolved)];
  const double span = range.Valid ? range.Max - range.Min : 0.0;
  PseudoColour(span > 0.0 ? (value - range.Min) / span : 0.0, out);
}
} // namespace

void StageToDisplay(const float* rgba, int width, int height, StageChannel resolved,
  const ChannelRange& range, unsigned char* out)
{
  for (int y = 0; y < height; ++y)
  {
    const float* row = rgba + 4 * static_cast<std::size_t>(height - 1 - y) * width;
    unsigned char* target = out + 4 * static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x)
    {
      DisplayPixel(row + 4 * x, resolved, range, target + 4 * x);
    }
  }
}
} // namespace raystage
