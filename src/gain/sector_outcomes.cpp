#include "sector_outcomes.h"

#include <algorithm>

#include "exact_geometry.h"

namespace gg::gain::detail {
namespace {

inline std::int64_t cross(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
  return ax * by - ay * bx;
}

// Whether outcomes a and b can share a sector (kWild = 2 matches anything, -1 nothing).
inline bool compatible(std::int8_t a, std::int8_t b) {
  if (a < 0 || b < 0) return false;
  return a == 2 || b == 2 || a == b;
}
inline std::int8_t merged(std::int8_t a, std::int8_t b) { return a == 2 ? b : a; }

}  // namespace

bool SectorOutcomes::build(const LatticePolygon& polygon, const AngularIndex& index,
                           const LatticePoint& v) {
  valid_ = false;
  sectors_.clear();
  boundary_x_.clear();
  boundary_y_.clear();
  boundary_value_.clear();
  boundary_key_.clear();
  const int m = index.directionCount();
  if (m < 2) return false;
  const std::vector<LatticeEdge>& edges = polygon.edges();
  const auto mu = static_cast<std::size_t>(m);
  plus_.resize(mu);
  minus_.resize(mu);
  direction_value_.assign(mu, kWild);
  interval_value_.assign(mu, kWild);

  // Hits along each vertex direction u: ray v + t u meets edge e = a + s (b - a) at
  // t = ((a - v) x (b - a)) / (u x (b - a)); every candidate's span contains u, so t > 0.
  const auto hitsAlong = [&](std::int64_t ux, std::int64_t uy, const std::uint32_t* b,
                             const std::uint32_t* e, NearestSet* out) {
    out->any = false;
    for (; b != e; ++b) {
      const LatticeEdge& ed = edges[*b];
      const std::int64_t ex = ed.b.x - ed.a.x, ey = ed.b.y - ed.a.y;
      std::int64_t num = cross(ed.a.x - v.x, ed.a.y - v.y, ex, ey);
      std::int64_t den = cross(ux, uy, ex, ey);
      if (den < 0) {
        num = -num;
        den = -den;
      }
      offer(out, num, den, *b, ed.passable);
    }
  };
  const auto& lines = index.lineEdges();
  std::size_t li = 0;
  for (int k = 0; k < m; ++k) {
    const std::int64_t ux = index.directionX(k), uy = index.directionY(k);
    const int prev = k == 0 ? m - 1 : k - 1;
    NearestSet& before = minus_[static_cast<std::size_t>(k)];  // interval k - 1's candidates
    NearestSet& after = plus_[static_cast<std::size_t>(k)];    // interval k's candidates
    hitsAlong(ux, uy, index.begin(prev), index.end(prev), &before);
    hitsAlong(ux, uy, index.begin(k), index.end(k), &after);
    // The exact ray through direction k: the nearer of both sides (every tied edge must be
    // passable), and the edges lying on the ray, met first at their endpoint nearer v.
    bool any = before.any || after.any;
    bool pass = true;
    Fraction best;
    if (before.any && after.any) {
      const Fraction b{before.num, before.den}, a{after.num, after.den};
      const int c = compare(b, a);
      pass = c < 0 ? before.pass : c > 0 ? after.pass : (before.pass && after.pass);
      best = c <= 0 ? b : a;
    } else if (any) {
      const NearestSet& one = before.any ? before : after;
      pass = one.pass;
      best = Fraction{one.num, one.den};
    }
    const std::int64_t len2 = ux * ux + uy * uy;
    for (; li < lines.size() && lines[li].first == k; ++li) {
      const LatticeEdge& ed = edges[lines[li].second];
      const std::int64_t sa = (ed.a.x - v.x) * ux + (ed.a.y - v.y) * uy;
      const std::int64_t sb = (ed.b.x - v.x) * ux + (ed.b.y - v.y) * uy;
      const Fraction t{std::min(sa, sb), len2};
      const int c = any ? compare(t, best) : -1;
      if (c < 0) {
        best = t;
        pass = ed.passable;
        any = true;
      } else if (c == 0) {
        pass = pass && ed.passable;
      }
    }
    if (any) direction_value_[static_cast<std::size_t>(k)] = pass ? kPass : kBlock;
  }
  // Interval k: the unique edge nearest at both of its bounding directions.
  for (int k = 0; k < m; ++k) {
    if (index.begin(k) == index.end(k)) continue;  // no edge reaches it: wild
    const NearestSet& lo = plus_[k];
    const NearestSet& hi = minus_[k + 1 == m ? 0 : k + 1];
    if (lo.overflow || hi.overflow) {
      interval_value_[k] = kUndecided;
      continue;
    }
    int common = 0;
    std::uint32_t edge = 0;
    for (int i = 0; i < lo.count; ++i) {
      for (int j = 0; j < hi.count; ++j) {
        if (lo.ids[i] == hi.ids[j]) {
          ++common;
          edge = lo.ids[i];
        }
      }
    }
    interval_value_[k] = common != 1 ? kUndecided : (edges[edge].passable ? kPass : kBlock);
  }
  // Greedy merge around the circle, starting with a tentative boundary at direction 0.
  // An undecided interval never merges, so it becomes a sector of its own.
  std::vector<int>& starts = starts_;
  std::vector<std::int8_t>& values = values_;
  starts.assign(1, 0);
  values.assign(1, interval_value_[0]);
  for (int k = 1; k < m; ++k) {
    std::int8_t& run = values.back();
    if (compatible(run, direction_value_[k]) &&
        compatible(merged(run, direction_value_[k]), interval_value_[k])) {
      run = merged(merged(run, direction_value_[k]), interval_value_[k]);
    } else {
      starts.push_back(k);
      values.push_back(interval_value_[k]);
    }
  }
  // Close the circle through direction 0.
  if (compatible(values.back(), direction_value_[0]) &&
      compatible(merged(values.back(), direction_value_[0]), values.front())) {
    if (starts.size() == 1) {
      const std::int8_t c = merged(values[0], direction_value_[0]);
      constant_ = c == kPass ? kPass : kBlock;
      valid_ = true;
      decided_ = true;
      value_west_ = value_east_ = constant_;
      return true;
    }
    // The last run continues through direction 0 into the first one.
    const std::int8_t wrap = merged(merged(values.back(), direction_value_[0]), values.front());
    starts.erase(starts.begin());
    values.erase(values.begin());
    values.back() = wrap;
  }
  const std::size_t q = starts.size();
  for (std::size_t i = 0; i < q; ++i) {
    const int k = starts[i];
    boundary_x_.push_back(index.directionX(k));
    boundary_y_.push_back(index.directionY(k));
    const std::int8_t d = direction_value_[static_cast<std::size_t>(k)];
    boundary_value_.push_back(d == kWild ? static_cast<std::int8_t>(kBlock) : d);
    boundary_key_.push_back(directionKey(index.directionX(k), index.directionY(k)));
  }
  for (std::size_t i = 0; i < q; ++i) {
    Sector s;
    s.lo_x = boundary_x_[i];
    s.lo_y = boundary_y_[i];
    s.hi_x = boundary_x_[(i + 1) % q];
    s.hi_y = boundary_y_[(i + 1) % q];
    const std::int64_t c = cross(s.lo_x, s.lo_y, s.hi_x, s.hi_y);
    if (q == 1) {
      s.kind = 3;
    } else if (c > 0) {
      s.kind = 0;
    } else if (c < 0) {
      s.kind = 1;
    } else {
      s.kind = 2;  // exactly a half turn (the directions are distinct, so opposite)
    }
    s.value = values[i] == kWild ? static_cast<std::int8_t>(kBlock) : values[i];
    sectors_.push_back(s);
  }
  valid_ = true;
  decided_ = true;
  for (std::size_t i = 0; i < q; ++i) {
    decided_ = decided_ && sectors_[i].value >= 0 && boundary_value_[i] >= 0;
  }
  const auto qi = static_cast<int>(q);
  last_below_half_ = last_to_half_ = -1;
  first_positive_ = qi;
  for (int i = 0; i < qi; ++i) {
    const double k = boundary_key_[static_cast<std::size_t>(i)];
    if (k < 2.0) last_below_half_ = i;
    if (k <= 2.0) last_to_half_ = i;
    if (k > 0.0 && first_positive_ == qi) first_positive_ = i;
  }
  int h = -1;
  value_west_ = static_cast<std::int8_t>(classify(-1, 0, &h));
  value_east_ = static_cast<std::int8_t>(classify(1, 0, &h));
  return true;
}

std::int64_t SectorOutcomes::countRow(const InsideRaster& raster, std::int64_t ky, std::int64_t dy,
                                      std::int64_t k0, std::int64_t k1, std::int64_t cell,
                                      std::int64_t off) const {
  if (k1 < k0) return 0;
  if (sectors_.empty()) return constant_ == kPass ? raster.outsideCount(ky, k0, k1) : 0;
  if (dy == 0) {
    // West of v along (-1, 0), east along (+1, 0); the cell at v itself is excluded.
    const std::int64_t split = floorDiv(-off - 1, cell);  // last k with dx < 0
    std::int64_t n = 0;
    if (value_west_ == kPass) n += raster.outsideCount(ky, k0, std::min(k1, split));
    if (value_east_ == kPass) {
      const std::int64_t first_east = floorDiv(-off, cell) + 1;  // first k with dx > 0
      n += raster.outsideCount(ky, std::max(k0, first_east), k1);
    }
    return n;
  }
  // Walking east along the row the direction turns clockwise when dy > 0 (from 180 towards 0
  // degrees) and counter-clockwise when dy < 0 (from 180 towards 360 degrees).
  const int q = static_cast<int>(sectors_.size());
  const bool up = dy > 0;
  int sector = up ? last_below_half_ : last_to_half_;
  if (sector < 0) sector = q - 1;
  int b = up ? last_below_half_ : last_to_half_ + 1;
  std::int64_t k = k0;
  std::int64_t n = 0;
  while (k <= k1) {
    const bool more = up ? (b >= first_positive_ && b >= 0) : b < q;
    std::int64_t last = k1;  // last cell of the current run
    bool on_boundary = false;
    if (more) {
      // Cells west of boundary u satisfy dx * |u.y| < u.x * dy * sign(u.y).
      const std::int64_t ux = boundary_x_[static_cast<std::size_t>(b)];
      const std::int64_t uy = boundary_y_[static_cast<std::size_t>(b)];
      const std::int64_t ay = uy > 0 ? uy : -uy;
      const std::int64_t t = uy > 0 ? ux * dy : -(ux * dy);
      const auto west = [&](std::int64_t kk) { return (kk * cell + off) * ay < t; };
      const double est =
          std::floor((static_cast<double>(t) / static_cast<double>(ay) - static_cast<double>(off)) /
                     static_cast<double>(cell));
      std::int64_t s = est < static_cast<double>(k - 1) ? k - 1
                       : est > static_cast<double>(k1)  ? k1
                                                        : static_cast<std::int64_t>(est);
      while (s + 1 <= k1 && west(s + 1)) ++s;
      while (s >= k && !west(s)) --s;
      last = s;
      on_boundary = s + 1 <= k1 && ((s + 1) * cell + off) * ay == t;
    }
    if (sectors_[static_cast<std::size_t>(sector)].value == kPass) {
      n += raster.outsideCount(ky, k, last);
    }
    k = last + 1;
    if (!more) break;
    if (on_boundary) {
      if (boundary_value_[static_cast<std::size_t>(b)] == kPass) n += raster.outsideCount(ky, k, k);
      ++k;
    }
    if (up) {
      sector = b == 0 ? q - 1 : b - 1;
      --b;
    } else {
      sector = b;
      ++b;
    }
  }
  return n;
}

bool SectorOutcomes::inSector(const Sector& s, std::int64_t dx, std::int64_t dy) const {
  switch (s.kind) {
    case 0:  // narrower than a half turn: strictly between lo and hi
      return cross(s.lo_x, s.lo_y, dx, dy) > 0 && cross(dx, dy, s.hi_x, s.hi_y) > 0;
    case 1:  // wider: not in the closed narrow arc from hi to lo
      return !(cross(s.hi_x, s.hi_y, dx, dy) >= 0 && cross(dx, dy, s.lo_x, s.lo_y) >= 0);
    case 2:  // a half turn
      return cross(s.lo_x, s.lo_y, dx, dy) > 0;
    default:  // the whole circle but lo
      return !(cross(s.lo_x, s.lo_y, dx, dy) == 0 && s.lo_x * dx + s.lo_y * dy > 0);
  }
}

int SectorOutcomes::search(std::int64_t dx, std::int64_t dy, int* hint) const {
  const int q = static_cast<int>(sectors_.size());
  const double key = directionKey(dx, dy);
  int i = static_cast<int>(std::lower_bound(boundary_key_.begin(), boundary_key_.end(), key) -
                           boundary_key_.begin());
  while (i < q && boundary_key_[static_cast<std::size_t>(i)] == key) {
    const std::int64_t c = cross(boundary_x_[i], boundary_y_[i], dx, dy);
    if (c == 0) return boundary_value_[static_cast<std::size_t>(i)];
    if (c < 0) break;
    ++i;
  }
  const int s = i == 0 ? q - 1 : i - 1;
  *hint = s;
  return sectors_[static_cast<std::size_t>(s)].value;
}

int SectorOutcomes::classify(std::int64_t dx, std::int64_t dy, int* hint) const {
  if (!valid_) return -1;
  if (sectors_.empty()) return constant_;
  const int q = static_cast<int>(sectors_.size());
  const int h = *hint;
  if (h >= 0) {
    for (const int c : {h, h + 1 == q ? 0 : h + 1, h == 0 ? q - 1 : h - 1}) {
      const Sector& s = sectors_[static_cast<std::size_t>(c)];
      if (inSector(s, dx, dy)) {
        *hint = c;
        return s.value;
      }
    }
  }
  return search(dx, dy, hint);
}

}  // namespace gg::gain::detail
