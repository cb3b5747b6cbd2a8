// The feature map of the learned lifting: a GRNN's occupancy (vision/grnn.h)
// painted into the map's finer grid, so that proposals, D_A and grounding
// read it as they read a fused map; and the occupancy a GRNN learns from.
#pragma once

#include <span>
#include <vector>

#include "vision/feature_map.h"
#include "vision/grnn.h"

namespace els {

/// The occupancy over which a painted voxel is occupied. The GRNN's blobs
/// are wider than the objects, so that neighbours touch at 0.5; their cores
/// part them. Chosen for the shipped weights by the 3D proposals' AP
/// (vision/README.md).
inline constexpr float kLearnedOccupied = 0.96f;

/// Repaints `map` from `occupancy` (a GRNN's, of grid `o`, lifted from
/// `views`): each voxel's occupancy is interpolated trilinearly between the
/// GRNN's voxel centres. Where a view sees the voxel's centre in its picture,
/// over kLearnedOccupied it is occupied (a measurement's weight), coloured by
/// the first such view; over 0.5 inside (as a lifted shape's hidden inside:
/// unknown to proposals, occupied to the crops of a colour-alone map); else
/// free. Elsewhere it is unknown. The map then counts the views, as measured
/// when `o.depth_input` and as lifted from colour otherwise.
void PaintFromGrnn(FeatureMap& map, const GrnnOptions& o, std::span<const float> occupancy,
                   std::span<const GrnnView> views);

/// Which voxels of grid `o` have their centre inside one of `solids`, in
/// Grnn::Occupancy's order.
std::vector<bool> SolidVoxels(const GrnnOptions& o, std::span<const Solid> solids);

}  // namespace els
