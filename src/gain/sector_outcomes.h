// The nearest-crossing outcome as a function of direction alone (internal).
#ifndef GG_SRC_GAIN_SECTOR_OUTCOMES_H_
#define GG_SRC_GAIN_SECTOR_OUTCOMES_H_

#include <array>
#include <cstdint>
#include <vector>

#include "angular_index.h"
#include "exact_geometry.h"
#include "inside_raster.h"
#include "lattice_polygon.h"

namespace gg::gain::detail {

/// For a viewpoint v strictly inside a simple hull and the `nearest` rule, whether an outside
/// cell counts depends only on its direction from v: the segment must leave the hull before
/// the cell, and the first edge the ray meets is the same for every direction strictly
/// between two consecutive vertex directions (no edge starts, ends or crosses another there).
///
/// build() decides every interval and every vertex direction exactly, from ray hits along the
/// vertex directions themselves: in an open interval the candidate edges keep their order, so
/// the nearest one is the edge nearest at both of its bounding directions. Consecutive pieces
/// with the same outcome are merged into sectors, usually a handful, so that classify() costs
/// two cross products per cell. A piece no edge reaches (no outside cell can lie in it) takes
/// any outcome. Anything not decided exactly is reported as -1 and the caller tests the cell.
class SectorOutcomes {
 public:
  /// @return false when the index has fewer than two vertex directions (classify() then
  /// answers -1 everywhere).
  bool build(const LatticePolygon& polygon, const AngularIndex& index, const LatticePoint& v);

  /// Whether every sector and sector boundary is decided, so that countRow() may be used.
  bool decided() const { return valid_ && decided_; }

  /// The number of counted cells among cells k0..k1 of grid row ky, at offset dy = y - v.y
  /// (the cell centres lie at dx = k * cell + off from v). Whole runs of cells between two
  /// sector boundaries are counted at once from the raster's outside counts; the boundary
  /// crossings are found exactly (an estimate in double, corrected with integer tests).
  /// @pre decided(); the row contains no cell at v itself.
  std::int64_t countRow(const InsideRaster& raster, std::int64_t ky, std::int64_t dy,
                        std::int64_t k0, std::int64_t k1, std::int64_t cell,
                        std::int64_t off) const;

  /// 1: the cell in direction (dx, dy) != 0 counts; 0: it does not; -1: undecided.
  /// `hint` carries the sector of the previous cell between calls (start with -1).
  int classify(std::int64_t dx, std::int64_t dy, int* hint) const;

 private:
  // The edges nearest to v along one direction, among some candidates.
  struct NearestSet {
    std::int64_t num = 0;  // hit parameter num / den along the direction vector
    std::int64_t den = 1;
    std::array<std::uint32_t, 3> ids{};
    std::uint8_t count = 0;
    bool any = false;
    bool pass = true;       // every edge of the set passable
    bool overflow = false;  // more ties than `ids` holds
  };
  enum Value : std::int8_t { kBlock = 0, kPass = 1, kUndecided = -1, kWild = 2 };
  struct Sector {
    std::int64_t lo_x, lo_y, hi_x, hi_y;  // bounding directions (counter-clockwise)
    std::int8_t kind;                     // see inSector()
    std::int8_t value;
  };

  static void offer(NearestSet* s, std::int64_t num, std::int64_t den, std::uint32_t e, bool pass);
  bool inSector(const Sector& s, std::int64_t dx, std::int64_t dy) const;
  int search(std::int64_t dx, std::int64_t dy, int* hint) const;

  std::vector<NearestSet> plus_;   // per direction k: nearest of interval k's candidates
  std::vector<NearestSet> minus_;  // per direction k: nearest of interval k - 1's candidates
  std::vector<std::int8_t> interval_value_;
  std::vector<std::int8_t> direction_value_;
  std::vector<int> starts_;          // scratch of build(): first direction of each run
  std::vector<std::int8_t> values_;  // scratch of build(): value of each run
  std::vector<Sector> sectors_;
  std::vector<std::int64_t> boundary_x_, boundary_y_;  // sector i starts at boundary i
  std::vector<std::int8_t> boundary_value_;
  std::vector<double> boundary_key_;
  std::int8_t constant_ = kUndecided;  // the value when there is no boundary at all
  bool valid_ = false;
  bool decided_ = false;
  int last_below_half_ = -1;     // last boundary with angle < 180 degrees
  int last_to_half_ = -1;        // last boundary with angle <= 180 degrees
  int first_positive_ = 0;       // first boundary with angle > 0 degrees
  std::int8_t value_west_ = -1;  // the outcome along (-1, 0)
  std::int8_t value_east_ = -1;  // the outcome along (+1, 0)
};

inline void SectorOutcomes::offer(NearestSet* s, std::int64_t num, std::int64_t den,
                                  std::uint32_t e, bool pass) {
  const int c = s->any ? compare(Fraction{num, den}, Fraction{s->num, s->den}) : -1;
  if (c < 0) {
    s->num = num;
    s->den = den;
    s->any = true;
    s->pass = pass;
    s->overflow = false;
    s->count = 1;
    s->ids[0] = e;
  } else if (c == 0) {
    s->pass = s->pass && pass;
    if (s->count < s->ids.size()) {
      s->ids[s->count++] = e;
    } else {
      s->overflow = true;
    }
  }
}

}  // namespace gg::gain::detail

#endif  // GG_SRC_GAIN_SECTOR_OUTCOMES_H_
