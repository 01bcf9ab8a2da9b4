// Statistics: count. What the statistics pass and the sample-count view read:
// samples taken, those in blocks that can be visible, and volume texture reads.
//RAYSTAGE::Include(parts/block_grid)
int rs_raySamples = 0;
int rs_occupiedSamples = 0;
int rs_textureSamples = 0;

void rs_countSample(vec3 t)
{
  rs_raySamples += 1;
  rs_occupiedSamples += rs_blockDistance(rs_blockOf(t)) == 0 ? 1 : 0;
}

void rs_countTextureSample()
{
  rs_textureSamples += 1;
}
