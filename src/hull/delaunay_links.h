#ifndef GG_HULL_DELAUNAY_LINKS_H_
#define GG_HULL_DELAUNAY_LINKS_H_

#include <cstddef>
#include <vector>

#include "gg/hull/delaunay_2d.h"

namespace gg::hull::detail {

/// Fills Triangle::nbr by pairing each directed edge (a, b) with its twin (b, a), in O(n).
void linkNeighbours(std::size_t num_sites, std::vector<Triangle>& triangles);

}  // namespace gg::hull::detail

#endif  // GG_HULL_DELAUNAY_LINKS_H_
