#ifndef GG_TESTS_PLANNERS_GRID_WORLD_H_
#define GG_TESTS_PLANNERS_GRID_WORLD_H_

#include <cmath>
#include <string>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace gg::test {

/// A 2-D occupancy grid of unit cells in the style of OMPL's 2dmap tests ('#' = obstacle).
struct GridWorld {
  std::vector<std::string> rows;
  int width() const { return static_cast<int>(rows.front().size()); }
  int height() const { return static_cast<int>(rows.size()); }
  bool free(double x, double y) const {
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    if (i < 0 || j < 0 || i >= width() || j >= height()) return false;
    return rows[height() - 1 - j][i] != '#';
  }
};

/// The 15 x 15 world of the conformance tests: walls with gaps between start (0.5, 0.5) and
/// goal (14.5, 14.5).
inline GridWorld conformanceWorld() {
  return GridWorld{{
      "...............",
      "...............",
      "..#########....",
      "..........#....",
      "..........#....",
      "#######...#....",
      "......#...#....",
      "......#........",
      "......#####.###",
      "...............",
      "...###########.",
      "...............",
      ".....#.........",
      ".....#.........",
      ".....#.........",
  }};
}

/// Validity checker over a GridWorld for RealVectorStateSpace(2).
class GridChecker : public ompl::base::StateValidityChecker {
 public:
  GridChecker(const ompl::base::SpaceInformationPtr& si, GridWorld world)
      : ompl::base::StateValidityChecker(si), world_(std::move(world)) {}
  bool isValid(const ompl::base::State* s) const override {
    const double* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return world_.free(v[0], v[1]);
  }

 private:
  GridWorld world_;
};

}  // namespace gg::test

#endif  // GG_TESTS_PLANNERS_GRID_WORLD_H_
