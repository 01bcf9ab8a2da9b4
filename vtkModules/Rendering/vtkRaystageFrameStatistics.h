/**
 * @file    vtkRaystageFrameStatistics.h
 * @brief   What vtkRaystageMapper's last frame cost (vtkRaystageMapper::GetLastFrameStatistics).
 */
#ifndef vtkRaystageFrameStatistics_h
#define vtkRaystageFrameStatistics_h

#include "vtkType.h" // for vtkIdType

/**
 * @brief What the last frame cost, and what the lazy passes saved
 * (vtkRaystageMapper::GetLastFrameStatistics).
 *
 * Ray and sample counts come from a separate statistics pass, run only while
 * CollectStatistics is on; the GPU times from timer queries of the frame
 * before (they are read without waiting). Counters are totals since the
 * mapper was made.
 */
struct vtkRaystageFrameStatistics
{
  vtkIdType RaysCast = 0;                ///< pixels whose ray met the volume
  vtkIdType SamplesTaken = 0;            ///< ray samples composited
  vtkIdType SamplesInNonEmptyBlocks = 0; ///< of those, in blocks that can be visible
  vtkIdType TextureSamples = 0;          ///< volume texture reads, gradients included
  double EntryExitMilliseconds = -1;     ///< GPU time of the entry/exit passes (-1: not known)
  double RayTraversalMilliseconds = -1;  ///< GPU time of the ray-traversal pass
  double SamplingRate = 0;               ///< samples per voxel used (interactive or still)
  bool Interactive = false;              ///< the frame was rendered at InteractiveSamplingRate
  double ErrorTarget = 0;                ///< the error target the frame kept (1/255; 0: fixed rate)
  bool EntryExitRedrawn = false;         ///< this frame redrew the entry/exit textures
  bool EmptySpaceSkipped = false;        ///< this frame skipped empty blocks
  double EmptyBlockFraction = 0;         ///< blocks empty under the current classification
  vtkIdType ResidentTextureBytes = 0;    ///< volume texture bytes held (atlas + page table when bricked; this rank's piece)
  int Bricks = 0;                        ///< bricks the volume is cut into (1: one texture)
  int ResidentBricks = 0;                ///< of those, held as texture
  vtkIdType TextureBytesAllRanks = 0;    ///< ResidentTextureBytes summed over the ranks
  vtkIdType TextureBytesLargestRank = 0; ///< the largest rank's ResidentTextureBytes
  int EntryExitRenders = 0;              ///< totals since construction
  int VolumeUploads = 0;
  int TransferFunctionUploads = 0;
  int OccupancyUpdates = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageFrameStatistics.h
