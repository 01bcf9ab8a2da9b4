// The block grid of the volume, included by skipping/empty_blocks and
// statistics/count (not a choice of its own; the composer includes a file once
// per program): one texel per block of in_blockSize voxels, holding the
// Chebyshev distance in blocks to the nearest block that can be visible under
// the current transfer function (0: this block may be visible), / 255.
uniform sampler3D in_blockDistance;
uniform vec3 in_blockGridDimensions;
uniform float in_blockSize;

ivec3 rs_blockOf(vec3 t)
{
  vec3 voxel = t * (in_volumeDimensions - 1.0);
  return clamp(ivec3(floor(voxel / in_blockSize)), ivec3(0), ivec3(in_blockGridDimensions) - 1);
}

int rs_blockDistance(ivec3 block)
{
  // texelFetch: blocks do not line up with the volume's texels.
  return int(texelFetch(in_blockDistance, block, 0).r * 255.0 + 0.5);
}
