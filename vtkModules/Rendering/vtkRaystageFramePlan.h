/**
 * @file    vtkRaystageFramePlan.h
 * @brief   What vtkRaystageMapper decided for one frame (vtkRaystageFramePlanner).
 *
 * The planner fills it, once per frame: the sampling rate (interactive or
 * still), the modules of every slot, whether empty space is skipped, which
 * proxy and which entry/exit provider are used, the frame's matrices and the
 * thresholds the ray traversal reads. The passes only read it; the statistics
 * only record it.
 */
#ifndef vtkRaystageFramePlan_h
#define vtkRaystageFramePlan_h

#include "vtkRaystageShaderComposer.h"

#include "vtkMatrix4x4.h"
#include "vtkNew.h"

class vtkPolyData;
class vtkRaystageEntryExitProvider;

struct vtkRaystageFramePlan
{
  bool Interactive = false;  ///< rendered at the interactive sampling rate
  double SamplingRate = 2.0; ///< samples per voxel this frame
  /// The error target this frame keeps (1/255; 4 x the mapper's while interacting), 0: fixed rate.
  double ErrorTarget = 0.0;
  double UnitDistance = 1.0; ///< the property's scalar opacity unit distance (1 if not positive)
  const char* GradientArrayName = nullptr; ///< the mapper's, for the precomputed gradient
  vtkRaystageShaderConfiguration Config;
  bool Classified = false; ///< the blocks were classified for this configuration
  bool Skipping = false;   ///< empty blocks are skipped
  bool TightProxy = false; ///< the default proxy is cut to the hull of the visible blocks
  vtkPolyData* Proxy = nullptr; ///< the connected proxy drawn (nullptr: the default one)
  double CropBox[6] = { 0, 1, 0, 1, 0, 1 }; ///< texture space
  vtkRaystageEntryExitProvider* EntryExit = nullptr;
  vtkNew<vtkMatrix4x4> TextureToWorld; ///< texture -> data -> world (the prop's matrix)
  vtkNew<vtkMatrix4x4> TextureToClip;
  bool Mirrored = false; ///< textureToView flips handedness
  /// The whole dataset's box in this image's texture space ([0,1]^3 for a whole image).
  double LatticeMin[3] = { 0, 0, 0 };
  double LatticeMax[3] = { 1, 1, 1 };
  /// The piece's own box (no ghost layers) in texture space: where rays are cast.
  double OwnedMin[3] = { 0, 0, 0 };
  double OwnedMax[3] = { 1, 1, 1 };
  /// A proxy whose points were moved is drawn (raystage::ProxyTriangles::Deformed):
  /// its rays lie in the projection of DrawnMin..DrawnMax (texture space), not the owned box's.
  bool DeformedProxy = false;
  double DrawnMin[3] = { 0, 0, 0 };
  double DrawnMax[3] = { 1, 1, 1 };
  /// 1 where the owned box's low / high face on an axis is shared with another piece.
  double InternalFacesLow[3] = { 0, 0, 0 };
  double InternalFacesHigh[3] = { 0, 0, 0 };
  int Size[2] = { 0, 0 };   ///< the renderer's tiled viewport
  int Origin[2] = { 0, 0 };
  double EarlyRayTermination = 0.99; ///< the mapper's, for modules that terminate early
  double DepthThreshold = 0.5;       ///< the mapper's, where the frame writes depth
  bool WritesDepth = false;          ///< the final image writes depth (WriteDepth, its compositing has one)
  /// Pieces on several ranks combine by a rule other than "over": the frame draws partials.
  bool CombinesPieces = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageFramePlan.h
