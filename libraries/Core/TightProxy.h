/**
 * @file TightProxy.h
 * @brief A convex proxy (26-DOP) around the occupied blocks, for rays that start and end
 *        near the visible data instead of at the volume's box.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. The 26 planes are the supporting planes of the
 * occupied blocks' corners for 13 directions and both signs: the 3 axes, the 6 face
 * diagonals and the 4 space diagonals. The directions are taken in voxel (point index)
 * space, so that for isotropic spacing a round object gets a round-ish bound even when the
 * volume is not cubic; the planes are returned in texture space [0,1]^3.
 */
#ifndef RaystageTightProxy_h
#define RaystageTightProxy_h

#include "BlockClassification.h"
#include "ConvexProxy.h"

#include <array>
#include <vector>

namespace raystage
{

/// The 13 directions of the 26-DOP (each is used with both signs), not normalised.
const std::array<glm::dvec3, 13>& KDopDirections();

/**
 * @brief The 26 half-spaces (Plane keeps n.x + d >= 0) that bound every occupied block.
 *
 * Each plane is pushed outwards by 1e-9 texture units so that the blocks' corners stay
 * inside despite rounding. Empty if no block is occupied.
 */
std::vector<Plane> ComputeTightProxyPlanes(const BlockOccupancy& occupancy);

/**
 * @brief The unit cube clipped by ComputeTightProxyPlanes(): a closed convex proxy that
 *        contains every occupied block entirely. Planes that would cut off less than 1e-7
 *        are left out (they would only add sliver faces; leaving one out is conservative). IsEmpty() if no block is occupied.
 */
ConvexProxy ComputeTightProxy(const BlockOccupancy& occupancy);

} // namespace raystage

#endif
