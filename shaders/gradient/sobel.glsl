// Gradient: the 3D Sobel operator (Sobel-Feldman, 27 taps). Central differences
// along each axis, smoothed with weights (1 2 1) x (1 2 1) across it; the
// weights of each difference sum to 16, hence the division by 16 * 2h.
// Smoother than central differences on noisy data, at 26 samples per gradient.
vec3 rs_gradient(vec3 t)
{
  vec3 h = 1.0 / (in_volumeDimensions - 1.0);
  vec3 g = vec3(0.0);
  for (int k = -1; k <= 1; ++k)
  {
    for (int j = -1; j <= 1; ++j)
    {
      for (int i = -1; i <= 1; ++i)
      {
        if (i == 0 && j == 0 && k == 0)
        {
          continue;
        }
        float f = rs_sampleVolume(t + vec3(i, j, k) * h);
        // Weight across the axis: 2 at the centre line, 1 off it, per direction.
        float wx = float((2 - abs(j)) * (2 - abs(k)));
        float wy = float((2 - abs(i)) * (2 - abs(k)));
        float wz = float((2 - abs(i)) * (2 - abs(j)));
        g += f * vec3(float(i) * wx, float(j) * wy, float(k) * wz);
      }
    }
  }
  return in_gradientToWorld * (g / (32.0 * h));
}
