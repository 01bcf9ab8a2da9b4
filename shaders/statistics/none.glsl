// Statistics: none. Nothing is counted (every program but the counting views).
void rs_countSample(vec3 t)
{
}

void rs_countTextureSample()
{
}
