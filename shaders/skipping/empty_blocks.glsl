// Skipping: empty blocks. Where the sample's block is at distance d > 0 from
// the nearest block that can be visible, every block within d - 1 of it is
// empty: the ray jumps to its first sample past that box of blocks. Exact:
// block ranges include a one-voxel apron, so every sample in an empty block has
// zero opacity (and, pre-integrated, every segment touching it).
//RAYSTAGE::Include(parts/block_grid)
ivec3 rs_visibleBlock = ivec3(-1); // the last block found visible: no need to look again

int rs_emptySteps(vec3 t, rs_Ray ray)
{
  ivec3 block = rs_blockOf(t);
  if (block == rs_visibleBlock)
  {
    return 0;
  }
  int d = rs_blockDistance(block);
  if (d == 0)
  {
    rs_visibleBlock = block;
    return 0;
  }
  vec3 voxel = t * (in_volumeDimensions - 1.0);
  vec3 lo = vec3(block - (d - 1)) * in_blockSize;
  vec3 hi = vec3(block + d) * in_blockSize;
  vec3 perStep = ray.step * (in_volumeDimensions - 1.0);
  // Steps to the box's far side along each axis (huge where the ray is parallel to it).
  vec3 ahead = mix(voxel - lo, hi - voxel, step(0.0, perStep));
  vec3 steps = ahead / max(abs(perStep), vec3(1e-12));
  float toExit = min(steps.x, min(steps.y, steps.z));
  return max(1, int(ceil(toExit)));
}
