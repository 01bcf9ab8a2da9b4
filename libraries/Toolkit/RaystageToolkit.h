/**
 * @file RaystageToolkit.h
 * @brief RaystageToolkit: what the bench, the demo and the tests share, in
 * namespace raystage_toolkit.
 *
 * - RaystageVolumes.h: generated volumes (Marschner-Lobb, analytic, sparse,
 *   Wavelet) and volume files (.vti, .mhd, .vtk; the shared data folder);
 * - RaystageProperties.h: transfer functions (the tests', the sparse volume's,
 *   ParaView's default);
 * - RaystagePreset.h: ParaView's preset JSON (colour map and opacity) as a property;
 * - RaystageScene.h: windows, volume props, cameras, the stock mapper beside Raystage;
 * - RaystageCapture.h: 8-bit captures, PNG, image differences, frame timing;
 * - RaystageFloatFramebuffer.h: unquantised float RGBA renderings.
 */
#ifndef RaystageToolkit_h
#define RaystageToolkit_h

#include "RaystageCapture.h"
#include "RaystageFloatFramebuffer.h"
#include "RaystagePreset.h"
#include "RaystageProperties.h"
#include "RaystageScene.h"
#include "RaystageVolumes.h"

#endif
