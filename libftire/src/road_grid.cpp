// The grid road of ftire/road.h and its CSV reader (docs/roads.md, "Grid").
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/road.h"
#include "ftire/units.h"

namespace ftire {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string in_quotes(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

std::string index_key(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

// one cell of a CSV line: its text without surrounding blanks and its 1-based column
struct Cell {
  std::string_view text;
  int column = 1;
};

std::vector<Cell> split_cells(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    cells.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

// the grid's shape rules; the first break as (key, expected, found)
std::optional<RoadSpecIssue> check_grid(const RoadGrid& g) {
  auto axis = [](const std::vector<double>& v, const char* name) -> std::optional<RoadSpecIssue> {
    if (v.size() < 2)
      return RoadSpecIssue{name, "at least two grid lines", std::to_string(v.size())};
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) return RoadSpecIssue{index_key(name, i), "a finite coordinate [m]", format_number(v[i])};
      if (i > 0 && !(v[i] > v[i - 1]))
        return RoadSpecIssue{index_key(name, i), "a value greater than the previous one (" + format_number(v[i - 1]) + ")",
                             format_number(v[i])};
    }
    return std::nullopt;
  };
  if (auto i = axis(g.x_m, "x")) return i;
  if (auto i = axis(g.y_m, "y")) return i;
  if (g.z_m.size() != g.x_m.size() * g.y_m.size())
    return RoadSpecIssue{"z", std::to_string(g.x_m.size() * g.y_m.size()) + " heights (one per node)",
                         std::to_string(g.z_m.size())};
  for (std::size_t k = 0; k < g.z_m.size(); ++k)
    if (!std::isfinite(g.z_m[k]))
      return RoadSpecIssue{"z[" + std::to_string(k / g.y_m.size()) + "][" + std::to_string(k % g.y_m.size()) + "]",
                           "a finite height [m]", format_number(g.z_m[k])};
  return std::nullopt;
}

}  // namespace

RoadGrid parse_road_grid_csv(const std::string& text, const std::string& label) {
  RoadGrid g;
  auto fail = [&](int line, int column, const std::string& key, const std::string& expected, const std::string& found) {
    throw InputError(SourceLocation{label, line, column}, key, expected, found);
  };
  // a finite plain number in metres, or an error at the cell
  auto number = [&](const Cell& c, int line, const std::string& key, const char* what) {
    if (c.text.empty()) fail(line, c.column, key, std::string("a plain number in metres (") + what + ")", "nothing");
    const auto v = parse_number(c.text);
    if (!v || !std::isfinite(*v))
      fail(line, c.column, key, std::string("a finite plain number in metres (") + what + ")", in_quotes(c.text));
    return *v;
  };

  std::size_t header_cells = 0;
  int header_line = 0, line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;  // blank or comment
    const std::vector<Cell> cells = split_cells(line);
    if (header_cells == 0) {
      // the header: a label, then the y values
      header_line = line_no;
      header_cells = cells.size();
      if (cells.size() < 3)
        fail(line_no, 1, "y", "a header 'x\\y, y_0, y_1, ...' with at least two y values",
             std::to_string(cells.size() - 1) + " y values");
      for (std::size_t j = 1; j < cells.size(); ++j) {
        const std::string key = index_key("y", j - 1);
        const double y = number(cells[j], line_no, key, "a y coordinate");
        if (!g.y_m.empty() && !(y > g.y_m.back()))
          fail(line_no, cells[j].column, key, "a y greater than the one before (" + format_number(g.y_m.back()) + ")",
               in_quotes(cells[j].text));
        g.y_m.push_back(y);
      }
      continue;
    }
    const std::size_t i = g.x_m.size();
    if (cells.size() != header_cells)
      fail(line_no, cells.size() > header_cells ? cells[header_cells].column : static_cast<int>(line.size()) + 1,
           index_key("x", i),
           std::to_string(header_cells) + " cells, as in the header (x and " + std::to_string(header_cells - 1) +
               " heights)",
           std::to_string(cells.size()) + " cells");
    const double x = number(cells[0], line_no, index_key("x", i), "an x coordinate");
    if (!g.x_m.empty() && !(x > g.x_m.back()))
      fail(line_no, cells[0].column, index_key("x", i),
           "an x greater than the previous row's (" + format_number(g.x_m.back()) + ")", in_quotes(cells[0].text));
    g.x_m.push_back(x);
    for (std::size_t j = 1; j < cells.size(); ++j)
      g.z_m.push_back(number(cells[j], line_no, "z[" + std::to_string(i) + "][" + std::to_string(j - 1) + "]", "a height"));
  }
  if (header_cells == 0) fail(1, 1, "y", "a header 'x\\y, y_0, y_1, ...'", "an empty file");
  if (g.x_m.size() < 2)
    fail(header_line, 1, "x", "at least two rows 'x_i, z_i0, z_i1, ...' after the header",
         std::to_string(g.x_m.size()) + " rows");
  return g;
}

RoadGrid read_road_grid_csv(const std::string& path) { return parse_road_grid_csv(read_text_file(path), path); }

GridRoad::GridRoad(RoadGrid grid, GridOutside outside, double friction_scale)
    : grid_(std::move(grid)), outside_(outside), friction_scale_(friction_scale) {
  if (auto i = check_grid(grid_)) throw InputError(SourceLocation{}, "grid." + i->field, i->expected, i->found);
  if (!std::isfinite(friction_scale) || !(friction_scale >= 0.0))
    throw InputError(SourceLocation{}, "grid.friction_scale", "a friction scale >= 0", format_number(friction_scale));
  // the max-pyramid: each level halves both sizes (rounding up), holding the maxima of 2 x 2 blocks
  pyramid_.push_back(Level{grid_.x_m.size(), grid_.y_m.size(), grid_.z_m});
  while (pyramid_.back().nx > 1 || pyramid_.back().ny > 1) {
    const Level& f = pyramid_.back();
    Level c{(f.nx + 1) / 2, (f.ny + 1) / 2, {}};
    c.z.assign(c.nx * c.ny, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < f.nx; ++i)
      for (std::size_t j = 0; j < f.ny; ++j) {
        double& m = c.z[(i / 2) * c.ny + j / 2];
        m = std::max(m, f.z[i * f.ny + j]);
      }
    pyramid_.push_back(std::move(c));
  }
  double z_abs = 0.0;
  for (double z : grid_.z_m) z_abs = std::max(z_abs, std::abs(z));
  // a bilinear value is a convex combination of four nodes; evaluated in floating point it may
  // exceed their maximum by a few ulps
  guard_m_ = 8.0 * kEps * z_abs;
}

std::size_t GridRoad::cell(const std::vector<double>& axis, double v) {
  // the cell [v_i, v_i+1) holding v; the last cell also holds the far edge
  const auto above = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v) - axis.begin());
  return std::clamp<std::size_t>(above, 1, axis.size() - 1) - 1;
}

double GridRoad::bilinear_in(std::size_t i, std::size_t j, double x, double y, double* zx, double* zy) const {
  const auto& xs = grid_.x_m;
  const auto& ys = grid_.y_m;
  const std::size_t ny = ys.size();
  const double hx = xs[i + 1] - xs[i], hy = ys[j + 1] - ys[j];
  const double s = (x - xs[i]) / hx, r = (y - ys[j]) / hy;
  const double z00 = grid_.z_m[i * ny + j], z01 = grid_.z_m[i * ny + j + 1];
  const double z10 = grid_.z_m[(i + 1) * ny + j], z11 = grid_.z_m[(i + 1) * ny + j + 1];
  if (zx) *zx = ((1.0 - r) * (z10 - z00) + r * (z11 - z01)) / hx;
  if (zy) *zy = ((1.0 - s) * (z01 - z00) + s * (z11 - z10)) / hy;
  return (1.0 - s) * (1.0 - r) * z00 + s * (1.0 - r) * z10 + (1.0 - s) * r * z01 + s * r * z11;
}

double GridRoad::bilinear(double x, double y, double* zx, double* zy) const {
  return bilinear_in(cell(grid_.x_m, x), cell(grid_.y_m, y), x, y, zx, zy);
}

RoadSample GridRoad::sample(double x, double y, double) const {
  RoadSample r;
  r.friction_scale = friction_scale_;
  const double cx = std::clamp(x, grid_.x_m.front(), grid_.x_m.back());
  const double cy = std::clamp(y, grid_.y_m.front(), grid_.y_m.back());
  if ((cx != x || cy != y) && outside_ == GridOutside::kZero) return r;
  double zx = 0.0, zy = 0.0;
  r.height_m = bilinear(cx, cy, &zx, &zy);
  // clamped outwards, the surface is flat in that direction
  if (cx != x) zx = 0.0;
  if (cy != y) zy = 0.0;
  r.normal = Eigen::Vector3d(-zx, -zy, 1.0).normalized();
  return r;
}

double GridRoad::height(double x, double y, double) const {
  const double cx = std::clamp(x, grid_.x_m.front(), grid_.x_m.back());
  const double cy = std::clamp(y, grid_.y_m.front(), grid_.y_m.back());
  if ((cx != x || cy != y) && outside_ == GridOutside::kZero) return 0.0;
  return bilinear(cx, cy, nullptr, nullptr);
}

void GridRoad::node_max_visit(std::size_t level, std::size_t a, std::size_t b, std::size_t i0, std::size_t i1,
                              std::size_t j0, std::size_t j1, double* best) const {
  const Level& l = pyramid_[level];
  const double v = l.z[a * l.ny + b];
  if (v <= *best) return;  // nothing in this block can raise the maximum
  const std::size_t size = std::size_t{1} << level;
  const std::size_t ia = a * size, ib = std::min(ia + size, grid_.x_m.size()) - 1;
  const std::size_t ja = b * size, jb = std::min(ja + size, grid_.y_m.size()) - 1;
  if (ib < i0 || ia > i1 || jb < j0 || ja > j1) return;
  if (ia >= i0 && ib <= i1 && ja >= j0 && jb <= j1) {
    *best = v;
    return;
  }
  assert(level > 0);  // a single node is either inside or outside
  const Level& f = pyramid_[level - 1];
  for (std::size_t ca = 2 * a; ca < std::min(2 * a + 2, f.nx); ++ca)
    for (std::size_t cb = 2 * b; cb < std::min(2 * b + 2, f.ny); ++cb) node_max_visit(level - 1, ca, cb, i0, i1, j0, j1, best);
}

double GridRoad::node_max(std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) const {
  double best = -std::numeric_limits<double>::infinity();
  node_max_visit(pyramid_.size() - 1, 0, 0, i0, i1, j0, j1, &best);
  return best;
}

double GridRoad::max_height(double x0, double x1, double y0, double y1, double) const {
  const auto& xs = grid_.x_m;
  const auto& ys = grid_.y_m;
  double best = -std::numeric_limits<double>::infinity();
  // the part of the box over the grid; outside it the road is 0 (zero) or the heights of the
  // clamped points, which lie in the clamped box (edge)
  double bx0 = std::max(x0, xs.front()), bx1 = std::min(x1, xs.back());
  double by0 = std::max(y0, ys.front()), by1 = std::min(y1, ys.back());
  if (outside_ == GridOutside::kZero) {
    if (x0 < xs.front() || x1 > xs.back() || y0 < ys.front() || y1 > ys.back()) best = 0.0;
    if (bx0 > bx1 || by0 > by1) return best;
  } else {
    bx0 = std::clamp(x0, xs.front(), xs.back()), bx1 = std::clamp(x1, xs.front(), xs.back());
    by0 = std::clamp(y0, ys.front(), ys.back()), by1 = std::clamp(y1, ys.front(), ys.back());
  }
  // a bilinear function is linear along each axis, so over the box's part of one cell it peaks
  // at a corner of that part: a grid node inside the box, a crossing of a box edge with a grid
  // line, or a box corner
  const auto i_lo = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), bx0) - xs.begin());
  const auto i_hi = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), bx1) - xs.begin());
  const auto j_lo = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), by0) - ys.begin());
  const auto j_hi = static_cast<std::size_t>(std::upper_bound(ys.begin(), ys.end(), by1) - ys.begin());
  if (i_lo < i_hi && j_lo < j_hi) best = std::max(best, node_max(i_lo, i_hi - 1, j_lo, j_hi - 1));
  for (double x : {bx0, bx1})
    for (double y : {by0, by1}) best = std::max(best, bilinear(x, y, nullptr, nullptr));
  // along a box edge the cell across it stays the same; a grid line x_i starts cell i (the last
  // line ends the last cell), as bilinear() would choose
  const std::size_t jb0 = cell(ys, by0), jb1 = cell(ys, by1), ib0 = cell(xs, bx0), ib1 = cell(xs, bx1);
  for (std::size_t i = i_lo; i < i_hi; ++i) {
    const std::size_t ci = std::min(i, xs.size() - 2);
    best = std::max({best, bilinear_in(ci, jb0, xs[i], by0, nullptr, nullptr),
                     bilinear_in(ci, jb1, xs[i], by1, nullptr, nullptr)});
  }
  for (std::size_t j = j_lo; j < j_hi; ++j) {
    const std::size_t cj = std::min(j, ys.size() - 2);
    best = std::max({best, bilinear_in(ib0, cj, bx0, ys[j], nullptr, nullptr),
                     bilinear_in(ib1, cj, bx1, ys[j], nullptr, nullptr)});
  }
  return best + guard_m_;
}

}  // namespace ftire
