#include "plan_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "gg/io/bitmap_font.h"
#include "gg/io/canvas.h"

namespace gg::tools {

namespace {

// The picture's colours, shared by the drawing and its legend.
constexpr io::Rgb kUnknownCell{150, 150, 165};
constexpr io::Rgb kFreeCell{238, 238, 238};
constexpr io::Rgb kOccupiedCell{45, 45, 45};
constexpr io::Rgb kEdge{120, 150, 220};
constexpr io::Rgb kNode{40, 80, 200};
constexpr io::Rgb kOccupiedFailure{220, 50, 50};
constexpr io::Rgb kUnknownFailure{240, 160, 0};
constexpr io::Rgb kBeyondFailure{150, 60, 200};
constexpr io::Rgb kHull{0, 160, 0};
constexpr io::Rgb kBlocked{0, 0, 0};
constexpr io::Rgb kPath{220, 0, 200};
constexpr io::Rgb kInk{20, 20, 20};
constexpr io::Rgb kPaper{255, 255, 255};

// Long side of the map part at least this many pixels (small windows are upscaled), at most
// kMaxMapPixels (the canvas' limit is 8192).
constexpr double kMinMapPixels = 800.0;
constexpr double kMaxMapPixels = 4096.0;

void fillRect(io::RgbImage* img, int x0, int y0, int x1, int y1, const io::Rgb& c) {
  for (int y = std::max(0, y0); y < std::min(img->height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(img->width, x1); ++x)
      img->set(x, y, c[0], c[1], c[2]);
  }
}

void fillDisc(io::RgbImage* img, double cx, double cy, double r, const io::Rgb& c) {
  for (int y = static_cast<int>(cy - r); y <= static_cast<int>(cy + r) + 1; ++y) {
    for (int x = static_cast<int>(cx - r); x <= static_cast<int>(cx + r) + 1; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r && x >= 0 && y >= 0 && x < img->width && y < img->height) {
        img->set(x, y, c[0], c[1], c[2]);
      }
    }
  }
}

// A round length near `target` metres: 1, 2 or 5 times a power of ten.
double niceLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target) return m * p;
  }
  return p;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 1.0 ? "%.0f m" : "%.2g m", v);
  return buf;
}

// A scale bar of a round length that fits `max_width` pixels, its label above it, from the
// top-left corner (x, y); it is drawn in the legend, where it never hides the map.
void drawScaleBar(io::RgbImage* img, double pixels_per_m, const io::BitmapFont& font, int x, int y,
                  int max_width) {
  const double length = niceLength(max_width / pixels_per_m);
  const int bar = static_cast<int>(std::lround(length * pixels_per_m));
  const int s = font.scale();
  const std::string label = "scale: " + metres(length);
  font.draw(img, x, y, label, kInk);
  const int base = y + font.height() + 4 * s;
  fillRect(img, x, base - s, x + bar, base + s, kInk);
  fillRect(img, x, base - 3 * s, x + s, base + 3 * s, kInk);
  fillRect(img, x + bar - s, base - 3 * s, x + bar, base + 3 * s, kInk);
}

enum class Mark { kSwatch, kDot, kLine, kRing };

struct Entry {
  Mark mark;
  io::Rgb color;
  std::string label;
};

// The legend: one line per colour, drawn right of the map.
io::RgbImage withLegend(const io::RgbImage& map, const io::BitmapFont& font,
                        const std::string& title, double pixels_per_m) {
  const std::vector<Entry> entries = {
      {Mark::kSwatch, kFreeCell, "free (at sensor height)"},
      {Mark::kSwatch, kOccupiedCell, "occupied"},
      {Mark::kSwatch, kUnknownCell, "unknown"},
      {Mark::kLine, kEdge, "graph edge"},
      {Mark::kDot, kNode, "graph node"},
      {Mark::kDot, kOccupiedFailure, "failure: occupied"},
      {Mark::kDot, kUnknownFailure, "failure: unknown"},
      {Mark::kDot, kBeyondFailure, "failure: beyond window"},
      {Mark::kLine, kHull, "hull"},
      {Mark::kDot, kBlocked, "blocked hull vertex"},
      {Mark::kLine, kPath, "chosen path"},
      {Mark::kDot, kPath, "chosen viewpoint"},
      {Mark::kRing, kInk, "root (sensor)"},
  };
  const int s = font.scale(), line = font.height() + 5 * s, mark = 5 * s, pad = 6 * s;
  int text = font.width(title);
  for (const Entry& e : entries) text = std::max(text, mark + 3 * s + font.width(e.label));
  const int panel = text + 2 * pad;
  io::RgbImage out;
  out.width = map.width + panel;
  // The title, the entries and the two lines of the scale bar.
  out.height = std::max(map.height, pad * 2 + line * static_cast<int>(entries.size() + 3));
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  for (int y = 0; y < map.height; ++y) {
    std::copy_n(map.rgb.begin() + static_cast<std::ptrdiff_t>(y) * map.width * 3, map.width * 3,
                out.rgb.begin() + static_cast<std::ptrdiff_t>(y) * out.width * 3);
  }
  const int x0 = map.width + pad;
  int y = pad;
  font.draw(&out, x0, y, title, kInk);
  y += line;
  for (const Entry& e : entries) {
    const int cy = y + font.height() / 2;
    switch (e.mark) {
      case Mark::kSwatch:
        fillRect(&out, x0 - 1, cy - mark / 2 - 1, x0 + mark + 1, cy + mark / 2 + 1, kInk);
        fillRect(&out, x0, cy - mark / 2, x0 + mark, cy + mark / 2, e.color);
        break;
      case Mark::kDot:
        fillDisc(&out, x0 + 0.5 * mark, cy, 0.35 * mark, e.color);
        break;
      case Mark::kLine:
        fillRect(&out, x0, cy - s, x0 + mark, cy + s, e.color);
        break;
      case Mark::kRing:
        fillDisc(&out, x0 + 0.5 * mark, cy, 0.45 * mark, e.color);
        fillDisc(&out, x0 + 0.5 * mark, cy, 0.2 * mark, kPaper);
        break;
    }
    font.draw(&out, x0 + mark + 3 * s, y, e.label, kInk);
    y += line;
  }
  drawScaleBar(&out, pixels_per_m, font, x0, y, text);
  return out;
}

// What is drawn: the box around the graph, its failures, the hull and the path, grown by
// kMarginM, within the window root +- half_extent (a graph in a small room fills the picture,
// not the window's unknown surroundings).
std::pair<Vec2, Vec2> drawnBox(const ExplorationTree& tree, const hull::LabeledPolygon& hull,
                               const Vec2& frame, const std::vector<Vec3>& path, const Vec2& root,
                               double half_extent) {
  constexpr double kMarginM = 2.0;
  Vec2 lo = root, hi = root;
  const auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const TreeNode& n : tree.nodes) grow(n.position.head<2>());
  for (const ExpansionFailure& f : tree.failures) grow(f.position.head<2>());
  for (const Vec2& v : hull.vertices) grow(v + frame);
  for (const Vec3& p : path) grow(p.head<2>());
  const Vec2 wlo = root - Vec2::Constant(half_extent), whi = root + Vec2::Constant(half_extent);
  lo = (lo - Vec2::Constant(kMarginM)).cwiseMax(wlo);
  hi = (hi + Vec2::Constant(kMarginM)).cwiseMin(whi);
  return {lo, hi};
}

}  // namespace

io::RgbImage drawPlan(const map::OccupancyMap& map, const ExplorationTree& tree,
                      const hull::LabeledPolygon& hull, const std::vector<Vec3>& path,
                      double half_extent_m, double pixels_per_m) {
  const Vec3 root = tree.nodes.empty() ? Vec3::Zero() : tree.nodes[tree.root].position;
  const Vec2 frame = map.frameOrigin().head<2>();  // the hull is in the map frame
  const auto [lo, hi] = drawnBox(tree, hull, frame, path, root.head<2>(), half_extent_m);
  // A small area is upscaled to a readable size, a large one kept within the canvas' limit.
  const double side = (hi - lo).maxCoeff();
  const double scale = std::clamp(pixels_per_m, kMinMapPixels / side, kMaxMapPixels / side);
  io::Canvas canvas(lo, hi, scale, kUnknownCell);
  // Markers grow with the picture (an 800 px one uses the base sizes).
  const double k = std::max(1.0, canvas.image().width / kMinMapPixels);
  // Cell centres by index from the window's corner: no drift from summing the resolution, also
  // far from the map's origin.
  const double res = map.resolution();
  const long ix0 = static_cast<long>(std::floor(lo.x() / res));
  const long iy0 = static_cast<long>(std::floor(lo.y() / res));
  const long nx = static_cast<long>(std::ceil(hi.x() / res)) - ix0;
  const long ny = static_cast<long>(std::ceil(hi.y() / res)) - iy0;
  for (long i = 0; i < nx; ++i) {
    for (long j = 0; j < ny; ++j) {
      const Vec2 c((ix0 + i + 0.5) * res, (iy0 + j + 0.5) * res);
      const CellState s = map.cellState(Vec3(c.x(), c.y(), root.z()));
      if (s == CellState::kUnknown) continue;
      canvas.fillSquare(c, res, s == CellState::kFree ? kFreeCell : kOccupiedCell);
    }
  }
  for (const auto& [a, b] : tree.edges) {
    canvas.line(tree.nodes[a].position.head<2>(), tree.nodes[b].position.head<2>(), kEdge, k);
  }
  for (const ExpansionFailure& f : tree.failures) {
    const io::Rgb c = f.label == PointLabel::kOccupied  ? kOccupiedFailure
                      : f.label == PointLabel::kUnknown ? kUnknownFailure
                                                        : kBeyondFailure;
    canvas.dot(f.position.head<2>(), 2.5 * k, c);
  }
  for (const TreeNode& n : tree.nodes) canvas.dot(n.position.head<2>(), 2.5 * k, kNode);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const std::size_t j = (i + 1) % hull.size();
    if (hull.size() > 1)
      canvas.line(hull.vertices[i] + frame, hull.vertices[j] + frame, kHull, 2 * k);
  }
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (hull.blocked[i]) canvas.dot(hull.vertices[i] + frame, 3.5 * k, kBlocked);
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    canvas.line(path[i].head<2>(), path[i + 1].head<2>(), kPath, 3.5 * k);
  }
  if (!path.empty()) canvas.dot(path.back().head<2>(), 6.0 * k, kPath);
  if (!tree.nodes.empty()) {
    canvas.dot(root.head<2>(), 6.0 * k, kInk);
    canvas.dot(root.head<2>(), 2.5 * k, kPaper);
  }
  const io::RgbImage& picture = canvas.image();
  const io::BitmapFont font(picture.width >= 1600 ? 3 : 2);
  char title[96];
  std::snprintf(title, sizeof title, "top view at z = %.2f m", root.z());
  return withLegend(picture, font, title, scale);
}

}  // namespace gg::tools
