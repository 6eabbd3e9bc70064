#ifndef GG_IO_TOP_VIEW_H_
#define GG_IO_TOP_VIEW_H_

#include "gg/io/png_writer.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"

namespace gg::io {

/// Renders a ground truth seen from above: reachable floor (green), other floor (light grey),
/// obstacles at the robot's height (dark grey), no floor (black), and the start pose (red disc
/// with a heading tick). Each grid column becomes `scale` x `scale` pixels, with scale chosen so
/// that the longer side has at least `min_pixels` pixels (and at most 4096). North (+y) is up.
/// A world of several storeys gets one panel per storey, left to right from the lowest, each
/// labelled with its mean ground and drawn at that storey's level (FloorAnalysis::
/// storey_columns); the start is drawn in its storey's panel.
RgbImage renderTopView(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       int min_pixels = 600);

}  // namespace gg::io

#endif  // GG_IO_TOP_VIEW_H_
