#ifndef GG_GAIN_KNOWN_COLUMNS_H_
#define GG_GAIN_KNOWN_COLUMNS_H_

#include "gg/common/types.h"
#include "gg/gain/gain_evaluator.h"
#include "gg/map/occupancy_map.h"

namespace gg::gain {

/// Reads the map's columns over `window` (map frame) at height `z` into `out` (KnownColumns:
/// 0 unknown, 1 free, 2 occupied, per map cell), from OctoMap's leaves in the box: a pruned leaf
/// covering many columns is visited once, so the cost grows with the leaves, not the columns.
/// Equal to OccupancyMap::cellState() of every column's voxel at `z` (tested).
void readKnownColumns(const map::OccupancyMap& map, double z, const Aabb& window,
                      KnownColumns* out);

}  // namespace gg::gain

#endif  // GG_GAIN_KNOWN_COLUMNS_H_
