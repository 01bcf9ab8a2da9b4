// Skipping: none. Every step is sampled.
int rs_emptySteps(vec3 t, rs_Ray ray)
{
  return 0;
}
