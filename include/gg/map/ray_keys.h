#ifndef GG_MAP_RAY_KEYS_H_
#define GG_MAP_RAY_KEYS_H_

#include <cmath>
#include <limits>

#include <octomap/OcTree.h>

namespace gg::map {

/// How walkRayKeys() ended.
enum class RayWalk {
  kEnded,      ///< Every key of the ray was visited.
  kStopped,    ///< The visitor returned false.
  kOutOfRange  ///< An end lies outside the tree's key range; nothing was visited.
};

/// Calls visit(x, y, z) for the keys of OcTreeBaseImpl::computeRayKeys(origin, end), in its
/// order and with its arithmetic (OctoMap 1.9.7's Amanatides-Woo DDA: the origin's key first,
/// the end's key excluded), without storing them in a KeyRay, until `visit` returns false. Where
/// computeRayKeys returns false (an end outside the key range) nothing is visited and the walk
/// reports kOutOfRange; the caller may call computeRayKeys itself for OctoMap's warning.
///
/// OctoMap keeps the DDA state in arrays indexed by the axis it steps along; here it lives in
/// registers and every axis is advanced by a selected amount (zero for all but the stepped axis),
/// about twice as fast. Adding +0.0 leaves a border distance unchanged (at most -0.0 becomes
/// +0.0, which compares the same), so every comparison, and hence every key, is OctoMap's
/// (tested against computeRayKeys on random rays).
template <typename Visit>
RayWalk walkRayKeys(const octomap::OcTree& tree, const octomap::point3d& origin,
                    const octomap::point3d& end, Visit&& visit) {
  octomap::OcTreeKey key_origin, key_end;
  if (!tree.coordToKeyChecked(origin, key_origin) || !tree.coordToKeyChecked(end, key_end)) {
    return RayWalk::kOutOfRange;
  }
  if (key_origin == key_end) return RayWalk::kEnded;
  if (!visit(key_origin[0], key_origin[1], key_origin[2])) return RayWalk::kStopped;
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double res = tree.getResolution();
  unsigned step[3];  // +1, -1 (as unsigned, wrapping like OctoMap's 16-bit keys) or 0
  double t_max[3], t_delta[3];
  for (unsigned i = 0; i < 3; ++i) {
    const int s = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    step[i] = static_cast<unsigned>(s);
    if (s != 0) {
      double border = tree.keyToCoord(key_origin[i]);
      border += static_cast<float>(s * res * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = res / std::fabs(direction(i));
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  double t0 = t_max[0], t1 = t_max[1], t2 = t_max[2];
  unsigned k0 = key_origin[0], k1 = key_origin[1], k2 = key_origin[2];
  const unsigned e0 = key_end[0], e1 = key_end[1], e2 = key_end[2];
  const double len = length;
  while (true) {
    // OctoMap's choice: the smallest border distance, ties going to the highest axis.
    const bool c01 = t0 < t1, c02 = t0 < t2, c12 = t1 < t2;
    const bool m0 = c01 && c02, m1 = !c01 && c12, m2 = !(m0 || m1);
    k0 = (k0 + (m0 ? step[0] : 0U)) & 0xFFFFU;
    k1 = (k1 + (m1 ? step[1] : 0U)) & 0xFFFFU;
    k2 = (k2 + (m2 ? step[2] : 0U)) & 0xFFFFU;
    t0 += m0 ? t_delta[0] : 0.0;
    t1 += m1 ? t_delta[1] : 0.0;
    t2 += m2 ? t_delta[2] : 0.0;
    if (((k0 ^ e0) | (k1 ^ e1) | (k2 ^ e2)) == 0) return RayWalk::kEnded;
    // OctoMap stops once the next border lies beyond the end, against accumulated rounding.
    // (std::min's comparisons, on values so that the distances need not live in memory.)
    const double t01 = t1 < t0 ? t1 : t0;
    if ((t2 < t01 ? t2 : t01) > len) return RayWalk::kEnded;
    if (!visit(k0, k1, k2)) return RayWalk::kStopped;
  }
}

}  // namespace gg::map

#endif  // GG_MAP_RAY_KEYS_H_
