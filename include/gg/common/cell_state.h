#ifndef GG_COMMON_CELL_STATE_H_
#define GG_COMMON_CELL_STATE_H_

#include <cstdint>

namespace gg {

/// Occupancy state of one voxel, shared by the robot's map and the ground truth.
enum class CellState : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

/// Human-readable name of a cell state ("free", "occupied", "unknown").
inline const char* toString(CellState s) {
  switch (s) {
    case CellState::kFree:
      return "free";
    case CellState::kOccupied:
      return "occupied";
    case CellState::kUnknown:
      return "unknown";
  }
  return "invalid";
}

}  // namespace gg

#endif  // GG_COMMON_CELL_STATE_H_
