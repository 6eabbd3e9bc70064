# The OMPL-free hull and gain modules. Included from src/CMakeLists.txt.

# hull: V_ch preparation, Delaunay (a sweep with exact predicates; Boost.Polygon's Voronoi dual,
# header-only, as its reference), chi-shape and the narrow-gap filter. Only hull/delaunay_2d.cpp includes Boost.Polygon.
gg_add_library(hull
  SOURCES hull/hull_config.cpp hull/hull_input.cpp hull/delaunay_2d.cpp hull/delaunay_sweep.cpp
          hull/chi_shape.cpp
          hull/narrow_gap_filter.cpp hull/hull_builder.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common Boost::headers)

# --- gain module below (owned by the gain engineer) ---

# gain: Graph Gain (exact, raster + angular sectors), DSVP's Unknown Gain, the exploration-gain
# ranker. OMPL-free.
gg_add_library(gain
  SOURCES gain/gain_config.cpp gain/point_in_polygon.cpp gain/slab.cpp gain/lattice_polygon.cpp
          gain/inside_raster.cpp gain/angular_index.cpp gain/sector_outcomes.cpp
          gain/graph_gain.cpp gain/unknown_gain.cpp gain/gain_factory.cpp gain/dtw.cpp
          gain/exploration_ranker.cpp gain/known_columns.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common gg::map gg::hull)
