#include "road/road.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace pfdrive::road {

// The frame. The reference line is a polyline; a plain nearest-segment frame is not invertible on the
// outside of a bend (every point of the wedge beyond a vertex projects onto the vertex). Instead each
// vertex carries the bisector of its two segments' left normals, and the normal inside a segment is the
// normalised linear blend of its two vertex normals (a "miter" frame). Then:
//  - toWorld(s, d) = foot(s) + d n(s) is continuous in s and d, and toFrenet inverts it exactly in the
//    tube where the normals do not cross (|d| below the radius of curvature);
//  - the cell of segment i is the strip between the bisector lines at its two vertices, so s is
//    continuous across vertices and at a vertex it is the vertex's own s;
//  - the heading (the direction perpendicular to n) is interpolated between the vertex bisector
//    headings: equal to the mean of the two segment headings at a vertex, continuous along s.
// On a chord polygon of an arc, d is the true radial offset at the vertices and is short by
// r (1 - cos(half the vertex angle)) at mid-chord (6 cm for 5-degree chords at r = 62 m).

namespace {

constexpr double kMinSegment = 1e-6;      // points closer than this are merged [m]
constexpr int kHintWindow = 8;            // segments searched either side of a hint
constexpr int kMaxCellWalk = 8;           // neighbour steps from the nearest segment to the cell holding p
constexpr double kCurvatureWindow = 5.0;  // s window the curvature is averaged over [m]
constexpr double kCurvatureGrid = 0.5;    // spacing of the curvature samples [m]

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }
Vec2 leftOf(const Vec2& u) { return {-u.y(), u.x()}; }

// The shapes SUMO gave: at least one edge, a lane on each, every lane a polyline of two or more finite
// points with a finite positive width. Throws std::invalid_argument naming the edge and lane.
void checkShapes(const std::vector<EdgeShape>& edges) {
  if (edges.empty()) {
    throw std::invalid_argument("road: the edge chain is empty");
  }
  for (const EdgeShape& e : edges) {
    if (e.lanes.empty()) {
      throw std::invalid_argument("road: edge '" + e.id + "' has no lane the ego may use");
    }
    for (std::size_t l = 0; l < e.lanes.size(); ++l) {
      const LaneShape& lane = e.lanes[l];
      if (lane.centre.size() < 2) {
        throw std::invalid_argument("road: lane " + std::to_string(l) + " of edge '" + e.id +
                                    "' has fewer than two points");
      }
      // A NaN in a lane shape would reach SUMO's own geometry (moveToXY asserts on it) and every Frenet
      // projection of ours.
      for (std::size_t i = 0; i < lane.centre.size(); ++i) {
        if (!lane.centre[i].allFinite()) {
          throw std::invalid_argument("road: lane " + std::to_string(l) + " of edge '" + e.id + "': point " +
                                      std::to_string(i) + " of its shape is not finite");
        }
      }
      if (!(std::isfinite(lane.width_m) && lane.width_m > 0.0)) {
        throw std::invalid_argument("road: lane " + std::to_string(l) + " of edge '" + e.id +
                                    "' has no finite positive width");
      }
      if (!(lane.max_speed_mps > 0.0)) {
        throw std::invalid_argument("road: lane " + std::to_string(l) + " of edge '" + e.id +
                                    "' has no positive speed limit");
      }
    }
  }
}

// How far the lanes of `to` are shifted against those of `from` where the two meet: the k for which lane
// i of `from` continues as lane i + k of `to`, the one whose pairs' ends and starts lie closest on average
// (k = 0 first on a tie, then the smaller |k|), among the k that SUMO links a pair of where any is. Where another
// k's pairs lie within kLinkTieM of that, SUMO's links tell them apart: across a junction, the straight-on lane
// of three in the middle leads into the one lane beyond (k = -1), whose start lies about as near the end of the
// right-turn lane (k = 0). A partial left turn of 27 m from the right lane of two (netgenerate's random nets)
// ends 2.2 m nearer the left lane, which SUMO links nowhere on the route.
int laneShift(const EdgeShape& from, const EdgeShape& to) {
  constexpr double kLinkTieM = 1.0;
  const int n_from = static_cast<int>(from.lanes.size());
  const int n_to = static_cast<int>(to.lanes.size());
  struct Candidate {
    int k;
    double cost;
    int links;
  };
  std::vector<Candidate> candidates;
  // By |k|, the negative one first: 0, -1, 1, -2, 2, ...
  for (int c = 0; c < 2 * std::max(n_from, n_to) - 1; ++c) {
    const int k = c % 2 == 1 ? -(c + 1) / 2 : c / 2;
    double sum = 0.0;
    int pairs = 0;
    int links = 0;
    for (int i = 0; i < n_from; ++i) {
      const int j = i + k;
      if (j < 0 || j >= n_to) continue;
      sum += (from.lanes[i].centre.back() - to.lanes[j].centre.front()).norm();
      ++pairs;
      const std::vector<int>& next = from.lanes[i].next_lanes;
      links += static_cast<int>(std::count(next.begin(), next.end(), j));
    }
    if (pairs > 0) candidates.push_back({k, sum / pairs, links});
  }
  if (candidates.empty()) return 0;
  // A shift that SUMO links no lane of is no continuation where another one it links is.
  const bool linked = std::any_of(candidates.begin(), candidates.end(), [](const Candidate& c) { return c.links > 0; });
  const auto counts = [linked](const Candidate& c) { return !linked || c.links > 0; };
  const Candidate* nearest = nullptr;
  for (const Candidate& c : candidates) {
    if (counts(c) && (nearest == nullptr || c.cost < nearest->cost - 1e-9)) nearest = &c;
  }
  const Candidate* best = nearest;
  for (const Candidate& c : candidates) {
    if (counts(c) && c.cost <= nearest->cost + kLinkTieM && c.links > best->links) best = &c;
  }
  return best->k;
}

// The polyline at lateral offset d (left positive) from `pts`, each point moved along its vertex's
// bisector normal.
std::vector<Vec2> offsetPolyline(const std::vector<Vec2>& pts, double d) {
  const std::size_t n = pts.size();
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 normal = Vec2::Zero();
    if (i > 0) normal += leftOf((pts[i] - pts[i - 1]).normalized());
    if (i + 1 < n) normal += leftOf((pts[i + 1] - pts[i]).normalized());
    out[i] = pts[i] + (normal.norm() > 1e-9 ? Vec2(d * normal.normalized()) : Vec2::Zero());
  }
  return out;
}

constexpr double kKinkRad = 10.0 * M_PI / 180.0;      // a vertex turning more than this is rounded, and
constexpr double kSmallKinkRad = 1.0 * M_PI / 180.0;  // one turning more than this between long segments
constexpr double kLongSegmentM = 20.0;                // (a chord polygon of an arc has short ones)
constexpr double kKinkDeviationM = 0.25;              // how far the arc may pass from the vertex
constexpr double kMaxKinkRadiusM = 500.0;
constexpr double kArcStepRad = 5.0 * M_PI / 180.0;

// Rounds the kinks of `pts` (owner[k]: the edge of the segment from pts[k] to pts[k + 1]): an arc tangent to
// both segments replaces the vertex, with the largest radius that passes within kKinkDeviationM of it (up to
// kMaxKinkRadiusM), at least min_radius, and its tangent points within 45 % of either segment. SUMO's lane
// shapes turn at junctions and where OSM's do. At a sharp vertex the frame has no room across the road (the
// normals of its neighbours cross within the paved strip); at a small one between long segments its
// heading, blended over both, is off the lane's by half the turn along them.
void roundKinks(std::vector<Vec2>* pts, std::vector<int>* owner, double min_radius) {
  const std::size_t n = pts->size();
  if (n < 3) return;
  std::vector<Vec2> out = {pts->front()};
  std::vector<int> out_owner;
  for (std::size_t v = 1; v + 1 < n; ++v) {
    const Vec2 a = (*pts)[v - 1];
    const Vec2 p = (*pts)[v];
    const Vec2 b = (*pts)[v + 1];
    const double l1 = (p - a).norm();
    const double l2 = (b - p).norm();
    const Vec2 u1 = (p - a) / l1;
    const Vec2 u2 = (b - p) / l2;
    const double turn = std::atan2(cross(u1, u2), u1.dot(u2));
    const double half = 0.5 * std::abs(turn);
    const bool kink =
        std::abs(turn) > kKinkRad || (std::abs(turn) > kSmallKinkRad && std::min(l1, l2) >= kLongSegmentM);
    const double radius =
        std::clamp(kKinkDeviationM / std::max(1.0 / std::cos(half) - 1.0, 1e-12), min_radius, kMaxKinkRadiusM);
    const double t = std::min({radius * std::tan(half), 0.45 * l1, 0.45 * l2});
    if (!kink || t <= kMinSegment) {
      out.push_back(p);
      out_owner.push_back((*owner)[v - 1]);
      continue;
    }
    // The arc from p - t u1 to p + t u2, of radius t / tan(|turn| / 2).
    const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(turn) / kArcStepRad)));
    const double r = t / std::tan(half);
    const Vec2 start = p - t * u1;
    const Vec2 centre = start + std::copysign(r, turn) * leftOf(u1);
    out.push_back(start);
    out_owner.push_back((*owner)[v - 1]);
    for (int k = 1; k <= steps; ++k) {
      const double phi = turn * k / steps;
      const Vec2 rel = start - centre;
      const double c = std::cos(phi);
      const double s = std::sin(phi);
      out.emplace_back(centre + Vec2(c * rel.x() - s * rel.y(), s * rel.x() + c * rel.y()));
      out_owner.push_back((*owner)[v]);
    }
  }
  out.push_back(pts->back());
  out_owner.push_back(owner->back());
  *pts = std::move(out);
  *owner = std::move(out_owner);
}

constexpr double kJunctionTurnRad = 20.0 * M_PI / 180.0;  // a junction turning more than this is curved
constexpr int kJunctionCurvePoints = 12;
// A junction is paved beyond its lanes: across a turn the strip is this much wider on either side [m], and the
// extra width runs out linearly over kJunctionApronM before and after the junction (its rounded corners and the
// sweep of a car's body that leaves a turn with some heading left to take out).
constexpr double kJunctionSlackM = 1.5;
constexpr double kJunctionApronM = 4.0;
// The stretches of the road by which junctions are looked up, and the rounding of s they allow for [m].
constexpr double kJunctionBinM = 4.0;
constexpr double kJunctionBinSlackM = 1.0;

// The inner points of the curve through a junction from the end of lane shape `from` to the start of `to`,
// where the two turn by more than kJunctionTurnRad (none elsewhere: the straight bridge). Where the lanes'
// directions meet ahead of both, the cubic Bezier curve with its handles along them at the lengths that make
// it a circular arc when the two legs to the meeting point are equal, (4/3) tan(turn/4) / tan(turn/2) of
// each leg (like SUMO's junction lanes, tangent to both lanes); else the one with handles a third of the gap.
std::vector<Vec2> junctionCurve(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  const Vec2 a = from.back();
  const Vec2 b = to.front();
  const Vec2 d1 = a - from[from.size() - 2];
  const Vec2 d2 = to[1] - b;
  const double gap = (b - a).norm();
  if (gap < 0.5 || d1.norm() <= kMinSegment || d2.norm() <= kMinSegment) return {};
  const Vec2 u1 = d1.normalized();
  const Vec2 u2 = d2.normalized();
  const double turn = std::abs(std::atan2(cross(u1, u2), u1.dot(u2)));
  if (turn <= kJunctionTurnRad) return {};
  // The meeting point a + l1 u1 = b - l2 u2.
  const double det = cross(u1, u2);
  const Vec2 ab = b - a;
  const double l1 = cross(ab, u2) / det;
  const double l2 = cross(u1, ab) / det;
  double h1 = gap / 3.0;
  double h2 = gap / 3.0;
  if (l1 > 0.0 && l2 > 0.0 && l1 < 2.0 * gap && l2 < 2.0 * gap && turn < 0.95 * M_PI) {
    const double k = 4.0 / 3.0 * std::tan(0.25 * turn) / std::tan(0.5 * turn);
    h1 = k * l1;
    h2 = k * l2;
  }
  const Vec2 c1 = a + h1 * u1;
  const Vec2 c2 = b - h2 * u2;
  std::vector<Vec2> out;
  for (int i = 1; i < kJunctionCurvePoints; ++i) {
    const double t = static_cast<double>(i) / kJunctionCurvePoints;
    const double r = 1.0 - t;
    out.emplace_back(r * r * r * a + 3.0 * r * r * t * c1 + 3.0 * r * t * t * c2 + t * t * t * b);
  }
  return out;
}

}  // namespace

Road::Road(std::vector<EdgeShape> edges, bool closed) : edges_(std::move(edges)), closed_(closed) {
  checkShapes(edges_);
  lineUpLanes();

  // The reference lane: the lowest road lane on every edge, else the one on the most edges.
  const int n_edges = static_cast<int>(edges_.size());
  ref_lane_ = 0;
  int ref_edges = -1;
  for (int lane = 0; lane < lane_count_; ++lane) {
    int on = 0;
    for (int e = 0; e < n_edges; ++e) on += edgeHas(e, lane) ? 1 : 0;
    if (on > ref_edges) {
      ref_lane_ = lane;
      ref_edges = on;
    }
    if (on == n_edges) break;
  }

  // Reference polyline: the reference lane of every edge in order. Each edge's range opens with the
  // straight bridge from the previous edge's last point (SUMO leaves the junction gap between lane
  // shapes); on a closed road edge 0 bridges from the last edge, so s = 0 sits at the end of the last
  // edge's lane shape.
  std::vector<Vec2> pts;
  std::vector<int> owner;  // owner[k]: the edge of the segment from pts[k] to pts[k + 1]
  if (closed_) {
    pts.push_back(referencePoints(ref_lane_, n_edges - 1).back());
  }
  for (int e = 0; e < n_edges; ++e) {
    const std::vector<Vec2> lane_pts = referencePoints(ref_lane_, e);
    if (!pts.empty() && (e > 0 || closed_)) {
      const std::vector<Vec2> before = referencePoints(ref_lane_, e == 0 ? n_edges - 1 : e - 1);
      for (const Vec2& q : junctionCurve(before, lane_pts)) {
        pts.push_back(q);
        owner.push_back(e);
      }
    }
    for (const Vec2& q : lane_pts) {
      if (pts.empty()) {
        pts.push_back(q);
        continue;
      }
      if ((q - pts.back()).norm() > kMinSegment) {
        pts.push_back(q);
        owner.push_back(e);
      }
    }
  }
  if (closed_ && pts.size() >= 2) {
    pts.back() = pts.front();  // the closing point is the start point, bit for bit
  }
  // Kinks are rounded with at least the radius that keeps the frame invertible across the road: the width
  // of its widest edge, plus a metre.
  double reach = 0.0;
  for (const EdgeShape& e : edges_) {
    double width = 0.0;
    for (const LaneShape& l : e.lanes) width += l.width_m;
    reach = std::max(reach, width);
  }
  roundKinks(&pts, &owner, reach + 1.0);
  double s = 0.0;
  edge_s0_.assign(n_edges + 1, -1.0);
  for (std::size_t k = 0; k < owner.size(); ++k) {
    if (edge_s0_[owner[k]] < 0.0) edge_s0_[owner[k]] = s;
    s += (pts[k + 1] - pts[k]).norm();
  }
  if (owner.empty() || s <= 0.0) {
    throw std::invalid_argument("road: the reference line has zero length");
  }
  length_ = s;
  edge_s0_[n_edges] = length_;
  for (int e = n_edges - 1; e >= 0; --e) {
    if (edge_s0_[e] < 0.0) edge_s0_[e] = edge_s0_[e + 1];  // an edge shorter than kMinSegment
  }

  const int n = static_cast<int>(owner.size());
  ref_.resize(n);
  double s0 = 0.0;
  for (int i = 0; i < n; ++i) {
    Segment& g = ref_[i];
    g.a = pts[i];
    g.b = pts[i + 1];
    g.len = (g.b - g.a).norm();
    g.dir = (g.b - g.a) / g.len;
    g.heading = std::atan2(g.dir.y(), g.dir.x());
    g.s0 = s0;
    g.edge = owner[i];
    s0 += g.len;
  }

  // Vertex v joins segment v-1 and segment v; on an open road the end vertices have a single segment.
  std::vector<Vec2> vnormal(n + 1);
  for (int v = 0; v <= n; ++v) {
    const int before = v > 0 ? v - 1 : (closed_ ? n - 1 : -1);
    const int after = v < n ? v : (closed_ ? 0 : -1);
    if (before >= 0 && after >= 0) {
      const Vec2 sum = leftOf(ref_[before].dir) + leftOf(ref_[after].dir);
      vnormal[v] = sum.norm() > 1e-9 ? Vec2(sum.normalized()) : leftOf(ref_[after].dir);
    } else {
      vnormal[v] = leftOf(ref_[before >= 0 ? before : after].dir);
    }
  }
  if (closed_) {
    vnormal[n] = vnormal[0];
  }
  for (int i = 0; i < n; ++i) {
    ref_[i].na = vnormal[i];
    ref_[i].nb = vnormal[i + 1];
  }

  // Curvature: the change of the (continuous) frame heading across a window of kCurvatureWindow of s,
  // divided by the window, sampled on a grid and interpolated. The raw derivative of the frame heading
  // spikes on short segments (a 0.2 m junction bridge carries half a vertex's turn); the window spreads
  // it over a car length. On a regular chord polygon it is the turn per chord length (to 1e-4
  // relative), on a straight farther than half a window plus a grid step from a bend exactly 0.
  const int n_grid = std::max(1, static_cast<int>(std::ceil(length_ / kCurvatureGrid)));
  kappa_ds_ = length_ / n_grid;
  kappa_grid_.assign(n_grid + 1, 0.0);
  for (int j = 0; j <= n_grid; ++j) {
    const double sj = j * kappa_ds_;
    double lo = sj - 0.5 * kCurvatureWindow;
    double hi = sj + 0.5 * kCurvatureWindow;
    if (!closed_) {
      lo = std::max(lo, 0.0);
      hi = std::min(hi, length_);
    }
    kappa_grid_[j] = hi > lo ? geometry::wrapAngle(headingAt(hi) - headingAt(lo)) / (hi - lo) : 0.0;
  }
  if (closed_) {
    kappa_grid_[n_grid] = kappa_grid_[0];
  }

  buildSections();
  buildLaneRuns();
  // The turns through junctions: from the end of one edge's reference lane to the start of the next one's.
  for (int e = closed_ ? 0 : 1; e < n_edges; ++e) {
    const std::vector<Vec2> before = referencePoints(ref_lane_, e == 0 ? n_edges - 1 : e - 1);
    const std::vector<Vec2> after = referencePoints(ref_lane_, e);
    if (junctionCurve(before, after).empty()) continue;
    junctions_.emplace_back(toFrenet(before.back()).s, toFrenet(after.front()).s);
  }
  buildJunctionBins();
  buildCellTable();
}

void Road::buildCellTable() {
  const std::size_t n = ref_.size();
  cell_table_.assign(static_cast<std::size_t>(CellTable::kFieldCount) * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const CellOf<double> c = cellFields(static_cast<int>(i));
    const CellFrame& f = c.frame;
    const double row[CellTable::kFieldCount] = {f.ax, f.ay,  f.ex, f.ey, f.nax, f.nay, f.dnx,  f.dny,
                                                f.s0, f.len, c.bx, c.by, c.nbx, c.nby, c.dirx, c.diry};
    for (int k = 0; k < CellTable::kFieldCount; ++k) cell_table_[static_cast<std::size_t>(k) * n + i] = row[k];
  }
}

void Road::lineUpLanes() {
  const int n_edges = static_cast<int>(edges_.size());
  edge_lane0_.assign(n_edges, 0);
  for (int e = 1; e < n_edges; ++e) {
    edge_lane0_[e] = edge_lane0_[e - 1] - laneShift(edges_[e - 1], edges_[e]);
  }
  if (closed_ && n_edges > 1 && edge_lane0_.back() - laneShift(edges_.back(), edges_.front()) != edge_lane0_.front()) {
    throw std::invalid_argument("road: the lanes of edge '" + edges_.front().id +
                                "' do not line up with themselves after a lap of the circuit");
  }
  const int lowest = *std::min_element(edge_lane0_.begin(), edge_lane0_.end());
  lane_count_ = 0;
  for (int e = 0; e < n_edges; ++e) {
    edge_lane0_[e] -= lowest;
    lane_count_ = std::max(lane_count_, edge_lane0_[e] + static_cast<int>(edges_[e].lanes.size()));
  }
}

std::vector<Vec2> Road::referencePoints(int ref_lane, int edge) const {
  const std::vector<LaneShape>& lanes = edges_[edge].lanes;
  const int count = static_cast<int>(lanes.size());
  const int local = ref_lane - edge_lane0_[edge];
  if (local >= 0 && local < count) return lanes[local].centre;
  // Missing here: parallel to the nearest lane, as many of its widths away as lanes lie between.
  const int nearest = std::clamp(local, 0, count - 1);
  return offsetPolyline(lanes[nearest].centre, (local - nearest) * lanes[nearest].width_m);
}

void Road::buildSections() {
  const int n_edges = static_cast<int>(edges_.size());
  edge_section_.assign(n_edges, 0);
  sections_.clear();
  for (int e = 0; e < n_edges; ++e) {
    const bool same = !sections_.empty() && sections_.back().first_lane == edge_lane0_[e] &&
                      sections_.back().offset.size() == edges_[e].lanes.size();
    if (!same) {
      Section sec;
      sec.first_edge = e;
      sec.first_lane = edge_lane0_[e];
      sec.offset.assign(edges_[e].lanes.size(), 0.0);
      sec.width.assign(edges_[e].lanes.size(), 0.0);
      sections_.push_back(std::move(sec));
    }
    sections_.back().end_edge = e + 1;
    edge_section_[e] = static_cast<int>(sections_.size()) - 1;
  }
  // Each lane's offset is the mean d of its centre points over the section (lanes are parallel); widths
  // averaged. The reference lane's offset is 0 by definition.
  for (Section& sec : sections_) {
    const int lanes = static_cast<int>(sec.offset.size());
    const int n_sec = sec.end_edge - sec.first_edge;
    for (int l = 0; l < lanes; ++l) {
      double sum_d = 0.0;
      int count = 0;
      for (int e = sec.first_edge; e < sec.end_edge; ++e) {
        const LaneShape& lane = edges_[e].lanes[l];
        sec.width[l] += lane.width_m / static_cast<double>(n_sec);
        if (sec.first_lane + l == ref_lane_) continue;
        for (const Vec2& q : lane.centre) {
          sum_d += toFrenet(q).d;
          ++count;
        }
      }
      sec.offset[l] = count > 0 ? sum_d / count : 0.0;
    }
    sec.paved = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int l = 0; l < lanes; ++l) {
      sec.paved.right_m = std::min(sec.paved.right_m, sec.offset[l] - 0.5 * sec.width[l]);
      sec.paved.left_m = std::max(sec.paved.left_m, sec.offset[l] + 0.5 * sec.width[l]);
    }
  }
}

int Road::laneCount() const { return lane_count_; }
bool Road::closed() const { return closed_; }
double Road::length() const { return length_; }
bool Road::uniform() const { return uniform_; }
const std::vector<EdgeShape>& Road::edges() const { return edges_; }

int Road::nearestSegment(const Vec2& p, int first, int count, double* dist2) const {
  const int n = static_cast<int>(ref_.size());
  int best = first;
  double best_d2 = std::numeric_limits<double>::infinity();
  int i = first;
  for (int k = 0; k < count; ++k, ++i) {
    if (i >= n) {
      i -= n;
    }
    const Segment& g = ref_[i];
    const Vec2 q = p - g.a;
    const double t = std::clamp(q.dot(g.dir), 0.0, g.len);
    const double d2 = (q - t * g.dir).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  *dist2 = best_d2;
  return best;
}

int Road::walkToCell(const Vec2& p, int i, CellTestOf<double>* last) const {
  const int n = static_cast<int>(ref_.size());
  // The cell of segment i is where cross(p - a, na) >= 0 (ahead of the normal line at a) and
  // cross(p - b, nb) <= 0 (behind the one at b): road::cellTest, the PF kernel's too. Walk one way only, so it
  // cannot cycle.
  int walked = 0;
  for (int iter = 0; iter <= kMaxCellWalk; ++iter) {
    *last = cellTest(p.x(), p.y(), cellFields(i));
    if (!last->behind && !last->ahead) return i;
    if (iter == kMaxCellWalk) {
      break;
    }
    if (last->behind && walked <= 0 && (closed_ || i > 0)) {
      i = i > 0 ? i - 1 : n - 1;
      walked = -1;
    } else if (last->ahead && walked >= 0 && (closed_ || i < n - 1)) {
      i = i < n - 1 ? i + 1 : 0;
      walked = 1;
    } else {
      break;
    }
  }
  return i;
}

Road::CellFrame Road::cellFrame(int i) const {
  const Segment& g = ref_[i];
  const Vec2 e = g.b - g.a;
  const Vec2 dn = g.nb - g.na;
  return {g.a.x(), g.a.y(), e.x(), e.y(), g.na.x(), g.na.y(), dn.x(), dn.y(), g.s0, g.len};
}

CellOf<double> Road::cellFields(int i) const {
  const Segment& g = ref_[i];
  return {cellFrame(i), g.b.x(), g.b.y(), g.nb.x(), g.nb.y(), g.dir.x(), g.dir.y()};
}

FrenetPoint Road::solveInCell(const Vec2& p, int i) const {
  const FrenetOf<double> f = solveInCellFrame<double>(p.x(), p.y(), cellFrame(i), closed_, length_);
  return {f.s, f.d, f.nx, f.ny};
}

FrenetPoint Road::toFrenet(const Vec2& p, int* hint) const {
  int cell = hint != nullptr ? *hint : -1;
  const int i = cellOf(p, &cell);
  if (hint != nullptr) *hint = i;
  return solveInCell(p, i);
}

int Road::cellOf(const Vec2& p, int* hint) const {
  const int n = static_cast<int>(ref_.size());
  CellTestOf<double> test{};
  int i = -1;
  if (hint != nullptr && *hint >= 0 && *hint < n) {
    // Fast path for a moving point: walk from the hinted segment to the cell holding p. The cell is a
    // strip, unbounded across the road, so accept it only when p is within kCellHintFarSq of the segment.
    i = walkToCell(p, *hint, &test);
    if (!test.holds()) {
      // Local search either side of the hint, then the global one if the local best is far.
      int first = 0;
      int count = n;
      if (closed_) {
        if (2 * kHintWindow + 1 < n) {
          first = *hint - kHintWindow;
          first = first < 0 ? first + n : first;
          count = 2 * kHintWindow + 1;
        }
      } else {
        first = std::max(0, *hint - kHintWindow);
        count = std::min(n, *hint + kHintWindow + 1) - first;
      }
      double d2 = 0.0;
      i = nearestSegment(p, first, count, &d2);
      i = d2 > kCellHintFarSq && count < n ? -1 : walkToCell(p, i, &test);
    }
  }
  if (i < 0) {
    double d2 = 0.0;
    i = walkToCell(p, nearestSegment(p, 0, n, &d2), &test);
  }
  *hint = i;
  return i;
}

void Road::frameAt(int i, double s, Vec2* point, Vec2* normal) const {
  const Segment& g = ref_[i];
  const double t = std::clamp((s - g.s0) / g.len, 0.0, 1.0);
  *point = g.a + t * (g.b - g.a);
  *normal = ((1.0 - t) * g.na + t * g.nb).normalized();
}

Pose Road::toWorld(double s, double d) const {
  const double sw = wrap(s);
  Vec2 foot;
  Vec2 normal;
  frameAt(segmentAt(sw), sw, &foot, &normal);
  Pose pose;
  pose.position = foot + d * normal;
  pose.heading_rad = std::atan2(-normal.x(), normal.y());  // the tangent is the normal turned right
  return pose;
}

double Road::headingAt(double s) const { return toWorld(s, 0.0).heading_rad; }

double Road::laneCurvature(double s, int lane) const { return curvatureAtOffset(s, laneOffset(s, lane)); }

const Road::Section& Road::sectionAt(double s) const {
  return sections_.size() == 1 ? sections_.front() : sections_[edge_section_[edgeAt(s)]];
}

int Road::firstLane(double s) const { return sectionAt(s).first_lane; }

int Road::lastLane(double s) const { return sectionAt(s).lastLane(); }

bool Road::laneExists(double s, int lane) const { return sectionAt(s).has(lane); }

double Road::laneRunAhead(double s, int lane) const {
  const double sw = wrap(s);
  if (!laneExists(sw, lane)) return 0.0;
  if (uniform_) return std::numeric_limits<double>::infinity();
  const int e = edgeAt(sw);
  return lane_run_[static_cast<std::size_t>(e) * lane_count_ + lane] - (sw - edge_s0_[e]);
}

void Road::buildLaneRuns() {
  constexpr double kForever = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(edges_.size());
  bool all_continue = true;
  for (int e = 0; e < n; ++e) {
    // The last edge of an open road leads nowhere; its lanes run to the road's end.
    if (!closed_ && e == n - 1) break;
    for (const LaneShape& l : edges_[e].lanes) all_continue = all_continue && l.continues;
  }
  uniform_ = sections_.size() == 1 && all_continue;
  lane_run_.assign(static_cast<std::size_t>(n) * lane_count_, 0.0);
  if (uniform_) return;
  const auto continues = [&](int e, int lane) {
    return edges_[e].lanes[static_cast<std::size_t>(lane - edge_lane0_[e])].continues;
  };
  // Lane l ends after edge e: e has it and does not lead it on, or the next edge does not have it.
  const auto ends_after = [&](int e, int lane) {
    if (!closed_ && e == n - 1) return false;
    return !continues(e, lane) || !edgeHas((e + 1) % n, lane);
  };
  for (int lane = 0; lane < lane_count_; ++lane) {
    // Backwards from where the lane ends (on a closed road, from any edge it ends after; one where it ends
    // nowhere runs round for ever), each edge adding its length to the next one's run.
    int last = n - 1;
    if (closed_) {
      last = -1;
      for (int e = 0; e < n && last < 0; ++e) {
        if (edgeHas(e, lane) && ends_after(e, lane)) last = e;
      }
      if (last < 0) {
        for (int e = 0; e < n; ++e)
          lane_run_[static_cast<std::size_t>(e) * lane_count_ + lane] = edgeHas(e, lane) ? kForever : 0.0;
        continue;
      }
    }
    double run_next = 0.0;  // the run from the start of the edge after e
    for (int i = 0; i < n; ++i) {
      const int e = ((last - i) % n + n) % n;
      double run = 0.0;
      if (edgeHas(e, lane)) {
        const double beyond = !closed_ && e == n - 1 ? kForever : (ends_after(e, lane) ? 0.0 : run_next);
        run = edge_s0_[e + 1] - edge_s0_[e] + beyond;
      }
      lane_run_[static_cast<std::size_t>(e) * lane_count_ + lane] = run;
      run_next = run;
    }
  }
}

double Road::laneOffset(double s, int lane) const {
  const Section& sec = sectionAt(s);
  return sec.offset[std::clamp(lane - sec.first_lane, 0, static_cast<int>(sec.offset.size()) - 1)];
}

double Road::laneWidth(double s, int lane) const {
  const Section& sec = sectionAt(s);
  return sec.width[std::clamp(lane - sec.first_lane, 0, static_cast<int>(sec.width.size()) - 1)];
}

double Road::speedLimit(double s, int lane) const {
  const int e = edgeAt(s);
  const std::vector<LaneShape>& lanes = edges_[e].lanes;
  return lanes[std::clamp(lane - edge_lane0_[e], 0, static_cast<int>(lanes.size()) - 1)].max_speed_mps;
}

double Road::narrowestLaneWidth(int lane) const {
  double narrowest = std::numeric_limits<double>::infinity();
  for (const Section& sec : sections_) {
    if (sec.has(lane)) narrowest = std::min(narrowest, sec.width[lane - sec.first_lane]);
  }
  return narrowest;
}

int Road::laneAt(double s, double d) const {
  const Section& sec = sectionAt(s);
  if (d < sec.paved.right_m || d > sec.paved.left_m) return -1;
  // Neighbouring strips meet halfway between the lane centres. The centres are mean offsets, not exactly
  // a lane width apart (the chords of a curved lane), and strips of centre +- width/2 would leave slivers
  // between lanes that belong to none. On a shared edge the lower (right) lane wins.
  const int lanes = static_cast<int>(sec.offset.size());
  for (int l = 0; l + 1 < lanes; ++l) {
    if (d <= 0.5 * (sec.offset[l] + sec.offset[l + 1])) return sec.first_lane + l;
  }
  return sec.first_lane + lanes - 1;
}

int Road::nearestLane(double s, double d) const {
  const Section& sec = sectionAt(s);
  int best = 0;
  for (int l = 1; l < static_cast<int>(sec.offset.size()); ++l) {
    if (std::abs(d - sec.offset[l]) < std::abs(d - sec.offset[best])) {
      best = l;
    }
  }
  return sec.first_lane + best;
}

double Road::boundary(const Vec2& p, int* hint) const {
  const FrenetPoint f = toFrenet(p, hint);
  return boundaryAt(f.s, f.d);
}

double Road::boundaryAt(double s, double d) const {
  const Strip strip = paved(s);
  return std::max(strip.right_m - d, d - strip.left_m);
}

std::array<double, 3> Road::junctionSlackPoints(std::size_t j) const {
  const auto& [a, b] = junctions_[j];
  const double next_a = junctions_[(j + 1) % junctions_.size()].first;
  return {a - kJunctionApronM, b + kJunctionApronM, b + 0.5 * (closed_ ? deltaS(next_a, b) : next_a - b)};
}

int Road::junctionBinOf(double s) const {
  const int n = static_cast<int>(junction_bin_start_.size()) - 1;
  const double x = std::floor((closed_ ? wrap(s) : s) / kJunctionBinM);
  return static_cast<int>(std::clamp(x, 0.0, static_cast<double>(n - 1)));
}

void Road::buildJunctionBins() {
  junction_bin_start_.clear();
  junction_bin_items_.clear();
  if (junctions_.empty() || !(length_ > 0.0)) return;
  const int n = std::max(1, static_cast<int>(std::ceil(length_ / kJunctionBinM)));
  // junctionBinOf reads the count of stretches from here.
  junction_bin_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::vector<int>> bins(static_cast<std::size_t>(n));
  // Junction j goes into every stretch that [lo, hi] (of s, beyond the ends of a closed road round it) touches,
  // with kJunctionBinSlackM to spare either side for the rounding of s.
  auto mark = [&](int j, double lo, double hi) {
    lo -= kJunctionBinSlackM;
    hi += kJunctionBinSlackM;
    if (closed_ && hi - lo >= length_) {
      for (auto& bin : bins) bin.push_back(j);
      return;
    }
    auto range = [&](int first, int last) {
      for (int i = first; i <= last; ++i) bins[static_cast<std::size_t>(i)].push_back(j);
    };
    if (!closed_) {
      range(junctionBinOf(lo), junctionBinOf(hi));
      return;
    }
    const double from = wrap(lo);
    const double to = from + (hi - lo);
    if (to < length_) {
      range(junctionBinOf(from), junctionBinOf(to));
    } else {
      range(junctionBinOf(from), n - 1);
      range(0, junctionBinOf(to - length_));
    }
  };
  for (std::size_t j = 0; j < junctions_.size(); ++j) {
    const auto& [a, b] = junctions_[j];
    // Where its slack is above 0: within kJunctionApronM of [a, b].
    const double ab = std::max(0.0, closed_ ? deltaS(b, a) : b - a);
    mark(static_cast<int>(j), a - kJunctionApronM, a + ab + kJunctionApronM);
    for (const double p : junctionSlackPoints(j)) mark(static_cast<int>(j), p, p);
  }
  for (int i = 0; i < n; ++i) {
    auto& bin = bins[static_cast<std::size_t>(i)];
    std::sort(bin.begin(), bin.end());
    bin.erase(std::unique(bin.begin(), bin.end()), bin.end());
    junction_bin_start_[static_cast<std::size_t>(i) + 1] =
        junction_bin_start_[static_cast<std::size_t>(i)] + static_cast<int>(bin.size());
    junction_bin_items_.insert(junction_bin_items_.end(), bin.begin(), bin.end());
  }
}

double Road::junctionSlackAt(double s) const {
  double slack = 0.0;
  auto add = [&](std::size_t j) {
    const auto& [a, b] = junctions_[j];
    // How far s lies outside [a, b] (round a closed road), and the slack that is left there.
    const double to_a = closed_ ? deltaS(a, s) : a - s;
    const double from_b = closed_ ? deltaS(s, b) : s - b;
    const double outside = std::max({0.0, to_a, from_b});
    slack = std::max(slack, kJunctionSlackM * std::clamp(1.0 - outside / kJunctionApronM, 0.0, 1.0));
  };
  if (junctions_.empty()) return slack;
  if (!std::isfinite(s)) {
    for (std::size_t j = 0; j < junctions_.size(); ++j) add(j);
    return slack;
  }
  // The junctions of other stretches are more than their apron away: their slack is 0 here.
  const int bin = junctionBinOf(s);
  for (int i = junction_bin_start_[bin]; i < junction_bin_start_[bin + 1]; ++i) {
    add(static_cast<std::size_t>(junction_bin_items_[i]));
  }
  return slack;
}

double Road::junctionSlack(double s_from, double s_to) const {
  if (junctions_.empty()) return 0.0;
  const double span = std::max(0.0, s_to - s_from);
  // The slack is piecewise linear in s: its least over the span is at an end, where an apron runs out, or where
  // the aprons of two junctions cross.
  double least = std::min(junctionSlackAt(s_from), junctionSlackAt(s_from + span));
  auto consider = [&](std::size_t j) {
    for (const double s : junctionSlackPoints(j)) {
      const double into = closed_ ? deltaS(s, s_from) : s - s_from;
      if (into > 0.0 && into < span) least = std::min(least, junctionSlackAt(s));
    }
  };
  const int n = static_cast<int>(junction_bin_start_.size()) - 1;
  const double stretches = (span + 2.0 * kJunctionBinSlackM) / kJunctionBinM + 2.0;
  if (!std::isfinite(s_from) || !(stretches < n)) {
    for (std::size_t j = 0; j < junctions_.size(); ++j) consider(j);
    return least;
  }
  // The points in the span are in the stretches it covers (the same junction twice changes no least).
  const int first = junctionBinOf(s_from - kJunctionBinSlackM);
  const int count = static_cast<int>(stretches);
  for (int k = 0; k < count; ++k) {
    const int bin = closed_ ? (first + k) % n : std::min(first + k, n - 1);
    for (int i = junction_bin_start_[bin]; i < junction_bin_start_[bin + 1]; ++i) {
      consider(static_cast<std::size_t>(junction_bin_items_[i]));
    }
  }
  return least;
}

Strip Road::paved(double s) const {
  Strip strip = sectionAt(s).paved;
  const double slack = junctionSlackAt(s);
  return {strip.right_m - slack, strip.left_m + slack};
}

Strip Road::pavedOverJunctions(double s_from, double s_to) const {
  PavedPiece whole;
  pavedPieces(s_from, s_to, &whole, 1);
  return whole.paved;
}

int Road::pavedPieces(double s_from, double s_to, PavedPiece* out, int capacity) const {
  if (capacity <= 0) return 0;
  const double slack = junctionSlack(s_from, s_to);
  auto narrowed = [slack](const Strip& strip) { return Strip{strip.right_m - slack, strip.left_m + slack}; };
  const int n = static_cast<int>(sections_.size());
  if (n == 1) {
    out[0] = {s_from, s_to, narrowed(sections_.front().paved)};
    return 1;
  }
  // The sections from the one that holds s_from, for as long as they cover the span.
  const double from = wrap(s_from);
  const double span = closed_ ? std::min(std::max(0.0, s_to - s_from), length_) : std::max(0.0, wrap(s_to) - from);
  int k = edge_section_[edgeAt(from)];
  double covered = edge_s0_[sections_[k].end_edge] - from;
  int count = 1;
  out[0] = {s_from, s_from + std::min(covered, span), narrowed(sections_[k].paved)};
  for (int visited = 1; visited < n && covered < span; ++visited) {
    if (k + 1 == n && !closed_) break;
    k = (k + 1) % n;
    const Section& next = sections_[k];
    const double begin = covered;
    covered += edge_s0_[next.end_edge] - edge_s0_[next.first_edge];
    const Strip strip = narrowed(next.paved);
    if (count == capacity) {
      PavedPiece& last = out[count - 1];
      last.paved = {std::max(last.paved.right_m, strip.right_m), std::min(last.paved.left_m, strip.left_m)};
      last.s_to = s_from + std::min(covered, span);
      continue;
    }
    out[count++] = {s_from + begin, s_from + std::min(covered, span), strip};
  }
  out[count - 1].s_to = std::max(out[count - 1].s_to, s_to);
  return count;
}

namespace {

// The simulator's index of lanes[local].
int simIndexOf(const std::vector<LaneShape>& lanes, int local) {
  return lanes[local].sim_index >= 0 ? lanes[local].sim_index : local;
}

}  // namespace

bool Road::edgeHas(int edge, int lane) const {
  if (edge < 0 || edge >= static_cast<int>(edges_.size())) return false;
  const int local = lane - edge_lane0_[edge];
  return local >= 0 && local < static_cast<int>(edges_[edge].lanes.size());
}

int Road::simLaneIndex(int edge, int lane) const {
  return edgeHas(edge, lane) ? simIndexOf(edges_[edge].lanes, lane - edge_lane0_[edge]) : -1;
}

int Road::laneOfSimIndex(int edge, int sim_index) const {
  if (edge < 0 || edge >= static_cast<int>(edges_.size())) return -1;
  const std::vector<LaneShape>& lanes = edges_[edge].lanes;
  for (int local = 0; local < static_cast<int>(lanes.size()); ++local) {
    if (simIndexOf(lanes, local) == sim_index) return edge_lane0_[edge] + local;
  }
  return -1;
}

int Road::firstLaneOfEdge(int edge) const {
  return edge_lane0_[std::clamp(edge, 0, static_cast<int>(edges_.size()) - 1)];
}

int Road::segmentAt(double s) const {
  // Last segment starting at or before s.
  const auto it = std::upper_bound(ref_.begin(), ref_.end(), s, [](double v, const Segment& g) { return v < g.s0; });
  const int i = static_cast<int>(it - ref_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(ref_.size()) - 1);
}

int Road::edgeAt(double s) const {
  const double sw = wrap(s);
  const auto it = std::upper_bound(edge_s0_.begin(), edge_s0_.end() - 1, sw);
  const int e = static_cast<int>(it - edge_s0_.begin()) - 1;
  return std::clamp(e, 0, static_cast<int>(edges_.size()) - 1);
}

EdgePosition Road::edgePositionAt(double s) const {
  const double sw = wrap(s);
  EdgePosition ep;
  ep.edge = edgeAt(sw);
  const double range = edge_s0_[ep.edge + 1] - edge_s0_[ep.edge];
  const double sim_len = edges_[ep.edge].length_m > 0.0 ? edges_[ep.edge].length_m : range;
  ep.pos_m = range > 0.0 ? (sw - edge_s0_[ep.edge]) / range * sim_len : 0.0;
  return ep;
}

double Road::sAt(const EdgePosition& ep) const {
  const int e = std::clamp(ep.edge, 0, static_cast<int>(edges_.size()) - 1);
  const double range = edge_s0_[e + 1] - edge_s0_[e];
  const double sim_len = edges_[e].length_m > 0.0 ? edges_[e].length_m : range;
  return wrap(edge_s0_[e] + (sim_len > 0.0 ? ep.pos_m / sim_len * range : 0.0));
}

}  // namespace pfdrive::road
