// Skipping: none. Every step is sampled.
//RAYSTAGE::Include(skipping/block_grid)
int rs_emptySteps(vec3 t, rs_Ray ray)
{
  return 0;
}

void rs_countSample(vec3 t)
{
#ifdef RS_STATISTICS
  rs_raySamples += 1;
  rs_occupiedSamples += rs_blockDistance(rs_blockOf(t)) == 0 ? 1 : 0;
#endif
}
