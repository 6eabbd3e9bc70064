#ifndef GG_GAIN_UNKNOWN_GAIN_H_
#define GG_GAIN_UNKNOWN_GAIN_H_

#include <cstdint>
#include <optional>
#include <vector>

#include <octomap/OcTree.h>

#include "gg/gain/gain_config.h"
#include "gg/gain/gain_evaluator.h"
#include "gg/map/occupancy_map.h"

namespace gg::gain {

/// DSVP's volumetric gain (`Drrt::gain`), the baseline: visible unknown voxels near a viewpoint.
///
/// @par Definition
/// Voxels of the map's key grid (centres (i + 1/2) r, r = map resolution) whose centre c
/// satisfies |c - v|^2 <= range^2 (3-D), lies in DSVP's z slab (slabLevels()) and in the
/// window [min, max), and passes the vertical field of view |c_z - v_z| < rho tan(fov / 2)
/// (rho = horizontal distance). Such a voxel counts when it is unknown (no OctoMap node) and
/// no *occupied* voxel lies on the ray: the keys of octomap's computeRayKeys(v, c) (the
/// viewpoint's voxel included, the target's excluded), exactly DSVP's
/// getVisibility(v, c, stop_at_unknown = false). Unknown voxels in between do not block.
/// Fewer than `min_effective_gain` voxels give 0; the gain is count x r^3 (m^3).
///
/// Deviations from DSVP's code, all deliberate: voxels are taken on the global key grid, not
/// stepped from v - range with floating-point accumulation (which samples drifting,
/// viewpoint-relative positions); the field of view is tested as intended, while DSVP's
/// `fabs(dz < rho * tan(fov / 2))` (the bracket closes after the comparison) accepts every
/// voxel below the viewpoint; `reproduce_dsvp_fov_bug` restores that behaviour.
///
/// @par Efficiency
/// Per viewpoint, the states of all voxels the rays can touch (the box spanned by the
/// candidates and the viewpoint's voxel) are read once, leaf by leaf with a key-bounded leaf
/// iterator, into a dense local array; each unknown candidate then costs one walk of
/// computeRayKeys' keys (map::walkRayKeys, OctoMap's DDA without a KeyRay) with array look-ups,
/// stopping at the first occupied voxel. Keys outside the box (rounding in the DDA) fall back to
/// OcTree::search.
class UnknownGain final : public GainEvaluator {
 public:
  using Config = GainConfig;

  /// The map must outlive the evaluator. @throws gg::ConfigError for an invalid config.
  UnknownGain(const map::OccupancyMap& map, const GainConfig& config);

  const char* name() const override { return "unknown"; }
  /// Takes the window; the hull is not used.
  void prepare(const GainContext& context) override;
  GainValue evaluate(const Vec3& viewpoint) override;

 private:
  // Box of key indices (signed: centre = (i + 1/2) r) cached for one viewpoint.
  struct Box {
    std::int64_t x0 = 0, y0 = 0, z0 = 0, nx = 0, ny = 0, nz = 0;
  };
  void fillStates(const Box& box);
  CellState stateAt(const octomap::OcTreeKey& key) const;

  const map::OccupancyMap& map_;
  GainConfig config_;
  std::optional<Aabb> window_;
  Box box_;
  std::vector<std::uint8_t> states_;  // CellState per box voxel, x fastest
  octomap::KeyRay ray_;
};

}  // namespace gg::gain

#endif  // GG_GAIN_UNKNOWN_GAIN_H_
