// Compositing: maximum intensity difference accumulation (Bruckner and Groeller,
// "Instant Volume Visualization using Maximum Intensity Difference
// Accumulation", 2009). Like DVR, but where a sample exceeds the maximum so far
// by delta, what was accumulated in front is weighted down by beta = 1 - delta,
// so high values show through as in MIP while the structure keeps DVR's depth
// cues. Values are normalised to [0,1], so delta is in [0,1]. On several ranks
// the pieces continue one another's rays (mida_resumed.glsl).
//RAYSTAGE::Include(parts/mida_accumulation)

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_midaMaximum = 0.0;
  rs_previousValue = -1.0;
}
