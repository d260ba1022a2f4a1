#pragma once
// The road: lane centre lines from a SUMO net (any net whose lanes are polylines), a road-aligned (Frenet)
// frame with arc length s and lateral offset d, the lane index at a point, and the road-boundary
// test Gamma(pX, pY) <= 0 of eq. (3).
//
// The road is a chain of edges in driving order (closed when the last one leads into the first). Edges may
// have different lane counts (lane drops, merges, ramps): the lanes of consecutive edges are lined up by
// where they meet, and numbered across the whole road from the rightmost lane that appears anywhere (road
// lane 0); a road lane exists on a stretch of edges and may end or appear at an edge boundary. The stretch
// of consecutive edges with the same lanes is a section; lane offsets, widths and the paved strip are
// constant over a section. The reference line of the frame is the centre line of the lowest road lane
// that exists on every edge (lane 0 on a road of one lane count), continued by a parallel offset of a
// neighbouring lane where it is missing, and with kinks too sharp for the paved strip rounded; d is
// positive to the left of it. Nothing here knows SUMO: src/sim fills EdgeShape from libsumo.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "geometry/box.hpp"
#include "road/road_lanes.hpp"

namespace pfdrive::road {

using geometry::Vec2;

struct LaneShape {
  double width_m = 3.5;
  std::vector<Vec2> centre;  // polyline in driving direction, >= 2 points
  int sim_index = -1;        // the simulator's index of this lane on its edge; -1: its index in EdgeShape::lanes
  // It leads into the next edge of the chain. False where the route turns off it at a junction (a straight-on
  // lane where the route turns left): the lane ends at the end of its edge like a dropped lane, even where
  // the next edge has a lane in line with it.
  bool continues = true;
  // The lanes of the next edge it links into, as indices into that edge's `lanes` (empty: unknown, the lanes
  // line up by their geometry alone).
  std::vector<int> next_lanes;
  double max_speed_mps = std::numeric_limits<double>::infinity();  // the lane's speed limit
};

struct EdgeShape {
  std::string id;
  double length_m = 0.0;         // the simulator's own edge length (positions along the edge use it)
  std::vector<LaneShape> lanes;  // the lanes the ego may use, rightmost first, adjacent
};

// The paved strip across the road: the offsets of its right and left edges [m].
struct Strip {
  double right_m = 0.0;
  double left_m = 0.0;
};

struct FrenetPoint {
  double s = 0.0;   // arc length along the reference line, in [0, length) on a closed road [m]
  double d = 0.0;   // signed lateral offset, left positive [m]
  double nx = 0.0;  // unit left normal of the reference line at the foot point; its tangent is (ny, -nx)
  double ny = 1.0;
};

struct Pose {
  Vec2 position = Vec2::Zero();
  double heading_rad = 0.0;
};

struct EdgePosition {
  int edge = 0;        // index into edges()
  double pos_m = 0.0;  // position along the edge in the simulator's units (EdgeShape::length_m)
};

class Road {
 public:
  // Throws std::invalid_argument when the chain is empty, an edge has no lane, a lane has fewer than two
  // points or a non-finite one, or the lanes of a circuit do not line up with themselves after a lap.
  Road(std::vector<EdgeShape> edges, bool closed);

  // Road lanes over the whole road (on a road of one lane count, that count).
  int laneCount() const;
  bool closed() const;
  double length() const;  // of the reference line [m]
  const std::vector<EdgeShape>& edges() const;
  // Every edge has the same lanes.
  bool uniform() const;

  // Projection onto the reference line. `hint` (optional, in/out) is a segment index to start a local
  // search from; pass the value returned last time for a moving point. The hinted result equals the
  // unhinted one (unless two stretches of road lie within ~10 m of p); it costs a few neighbour steps
  // instead of a scan of every segment. Normals at the
  // vertices are the bisectors of the neighbouring segments' normals, blended linearly in between
  // (see road.cpp), so toWorld(toFrenet(p)) == p within |d| < the radius of curvature.
  FrenetPoint toFrenet(const Vec2& p, int* hint = nullptr) const;
  // toFrenet in two parts, for points solved many at a time (the PF kernel's particles, road/road_lanes.hpp):
  // the segment whose cell holds p, searched from *hint as toFrenet does (*hint becomes it), and its cell.
  int cellOf(const Vec2& p, int* hint) const;
  using CellFrame = CellFrameOf<double>;
  CellFrame cellFrame(int i) const;
  // (s, d) of p in the frame of segment i: toFrenet once cellOf has found i.
  FrenetPoint solveInCell(const Vec2& p, int i) const;
  // Every segment's cellFrame and what cellOf tests of it, field by field (road::cellTest).
  CellTable cellTable() const { return {cell_table_.data(), static_cast<int>(ref_.size())}; }
  // Inverse of toFrenet: the point at (s, d) and the heading of the reference line there. The heading
  // is continuous in s: the mean of the two segment headings at a vertex, interpolated in between.
  Pose toWorld(double s, double d) const;
  // Heading of the reference line at s [rad] and its curvature [1/m] (left turns positive; the heading
  // change over a 5 m window of s, so the 5-degree chords of an arc give a constant value).
  double headingAt(double s) const;
  double curvatureAt(double s) const;
  // The line at constant offset d from the reference: its length per metre of reference, 1 - kappa d
  // (a line left of the reference is shorter on a left turn), and its curvature kappa / (1 - kappa d).
  // Both keep 1 - kappa d >= 0.1, i.e. d at most 90 % of the way to the centre of curvature.
  double offsetScale(double s, double d) const;
  double curvatureAtOffset(double s, double d) const;
  // What curvatureAt interpolates (road/road_lanes.hpp: for look-ups of many points at once).
  CurvatureGrid curvatureGrid() const;
  // curvatureAtOffset at the centre of `lane` [1/m].
  double laneCurvature(double s, int lane) const;

  // The lanes at reference arc length s are firstLane(s) .. lastLane(s), road lane numbers.
  int firstLane(double s) const;
  int lastLane(double s) const;
  bool laneExists(double s, int lane) const;
  // How far ahead of s `lane` goes on [m]: to its last point before it ends (where the next edge has no
  // such lane, or where it does not continue into the next edge), 0 when it does not exist at s, +inf when
  // it runs to the end of an open road or round a closed one.
  double laneRunAhead(double s, int lane) const;

  // Lateral offset of the centre of `lane` from the reference line at s [m] (0 for the reference lane):
  // the mean d of the lane's centre-line points over its section. `lane` is clamped to the lanes at s
  // here and in laneWidth.
  double laneOffset(double s, int lane) const;
  double laneWidth(double s, int lane) const;
  // The speed limit of `lane` on the edge at s [m/s] (+inf: none); `lane` is clamped to the edge's lanes.
  double speedLimit(double s, int lane) const;
  // The narrowest width of `lane` wherever it exists [m].
  double narrowestLaneWidth(int lane) const;
  // The lane at s whose strip contains offset d, or -1 when d is off the road. Strips split the paved
  // strip without gaps: neighbouring ones meet halfway between the lane centres.
  int laneAt(double s, double d) const;
  // The lane at s whose centre is closest to d.
  int nearestLane(double s, double d) const;

  // Eq. (3): Gamma <= 0 on the road; Gamma is the signed lateral distance outside the paved strip [m]. `hint`
  // (optional, in/out) as for toFrenet: for a point that moves, a corner of a car from step to step.
  double boundary(const Vec2& p, int* hint = nullptr) const;
  double boundaryAt(double s, double d) const;
  // The paved strip at s, and the narrowest one over [s_from, s_to] (a body's length along the road); wider
  // than the lanes across a turn through a junction.
  Strip paved(double s) const;
  Strip pavedOver(double s_from, double s_to) const;
  // True, and the strip in *paved, where pavedOver is one strip all along the road (one section, no junction).
  bool pavedEverywhere(Strip* paved) const;
  // [s_from, s_to] cut where the lane layout changes, in order: each piece's stretch (in the caller's s, unwrapped
  // from s_from) and its strip, narrowed by the least junction slack over the whole span like pavedOver. At most
  // `capacity` pieces: the last one returned covers the rest with the narrowest strip there. Their narrowest
  // strip is pavedOver(s_from, s_to).
  struct PavedPiece {
    double s_from = 0.0;
    double s_to = 0.0;
    Strip paved;
  };
  int pavedPieces(double s_from, double s_to, PavedPiece* out, int capacity) const;
  // The extra width either side at s: kJunctionSlackM inside a turn through a junction, running out over its
  // apron before and after it (road.cpp), else 0.
  double junctionSlackAt(double s) const;

  // The simulator's index of road lane `lane` on edge `edge` (-1 when the edge does not have it), and
  // the road lane of the simulator's lane `sim_index` on `edge` (-1 when the road does not have it).
  int simLaneIndex(int edge, int lane) const;
  int laneOfSimIndex(int edge, int sim_index) const;
  // The road lanes of edge `edge`: firstLaneOfEdge(edge) upwards, as many as the edge has.
  int firstLaneOfEdge(int edge) const;

  // s wrapped into [0, length) on a closed road (clamped on an open one).
  double wrap(double s) const;
  // Signed s_to - s_from, taking the shortest way round on a closed road.
  double deltaS(double s_to, double s_from) const;

  // The simulator's (edge, position) of reference arc length s, and back.
  EdgePosition edgePositionAt(double s) const;
  double sAt(const EdgePosition& ep) const;
  // The edge index holding s.
  int edgeAt(double s) const;

 private:
  struct Segment {
    Vec2 a, b;
    double s0 = 0.0;  // arc length at a
    double len = 0.0;
    double heading = 0.0;
    int edge = 0;
    // Added: the frame between the vertices. na/nb are the unit normals at a and b (bisectors of the
    // neighbouring segments' left normals); the normal at fraction t is normalise((1-t) na + t nb).
    Vec2 dir = Vec2::UnitX();  // unit (b - a)
    Vec2 na = Vec2::UnitY();
    Vec2 nb = Vec2::UnitY();
  };
  // Consecutive edges with the same road lanes.
  struct Section {
    int first_edge = 0;
    int end_edge = 0;  // one past the last
    int first_lane = 0;
    std::vector<double> offset;  // per lane of the section, first_lane upwards
    std::vector<double> width;
    Strip paved;
    int lastLane() const { return first_lane + static_cast<int>(offset.size()) - 1; }
    bool has(int lane) const { return lane >= first_lane && lane <= lastLane(); }
  };
  std::vector<EdgeShape> edges_;
  bool closed_ = false;
  std::vector<Segment> ref_;     // reference polyline segments
  std::vector<double> edge_s0_;  // reference s where each edge starts (size edges+1)
  std::vector<int> edge_lane0_;  // road lane of each edge's lanes[0]
  std::vector<int> edge_section_;
  std::vector<Section> sections_;
  bool uniform_ = true;
  // lane_run_[e * lane_count_ + l]: how far road lane l runs on from the start of edge e's range (0 where e
  // has no lane l, +inf where it never ends).
  std::vector<double> lane_run_;
  // The s ranges of the turns through junctions (curved, see junctionCurve in road.cpp), where the paved strip
  // is wider than the lanes.
  std::vector<std::pair<double, double>> junctions_;
  // The junctions by stretch of the road: stretch i (kJunctionBinM of s from i kJunctionBinM on) lists in
  // junction_bin_items_[junction_bin_start_[i], junction_bin_start_[i + 1]) every junction whose slack reaches
  // into it or whose points junctionSlack looks at lie in it (road.cpp), so that both read a few junctions
  // instead of all of them.
  std::vector<int> junction_bin_start_;
  std::vector<int> junction_bin_items_;
  int lane_count_ = 0;
  int ref_lane_ = 0;  // the road lane the reference line follows
  double length_ = 0.0;
  std::vector<double> cell_table_;  // cellTable()'s fields
  std::vector<double> kappa_grid_;  // added: smoothed curvature sampled every kappa_ds_ of s [1/m]
  double kappa_ds_ = 1.0;

  int segmentAt(double s) const;
  const Section& sectionAt(double s) const;
  // Edge `edge` has road lane `lane`.
  bool edgeHas(int edge, int lane) const;
  // Road lane numbers for every edge's lanes, and the reference lane (see the top of this file).
  void lineUpLanes();
  std::vector<Vec2> referencePoints(int ref_lane, int edge) const;
  void buildSections();
  void buildLaneRuns();
  void buildJunctionBins();
  void buildCellTable();
  // The stretch of junction_bin_start_ that holds s (wrapped on a closed road, clamped on an open one).
  int junctionBinOf(double s) const;
  // The points at which junctionSlack looks for junction j's least slack: its apron's ends and the middle of
  // the gap to the next junction.
  std::array<double, 3> junctionSlackPoints(std::size_t j) const;
  // The least of junctionSlackAt over [s_from, s_to]: the body over that span has that much everywhere.
  double junctionSlack(double s_from, double s_to) const;
  // pavedOver where the road has several sections or a junction: pavedPieces' one piece.
  Strip pavedOverJunctions(double s_from, double s_to) const;
  // Added helpers. Index of the segment nearest to p (plain point-segment distance) among `count`
  // segments starting at `first` (wrapping on a closed road); squared distance in *dist2.
  int nearestSegment(const Vec2& p, int first, int count, double* dist2) const;
  // From segment i, walk to the neighbour whose cell (the strip between its vertex normals) holds p; *last is
  // the cell test of the one it ended in (whether it holds p, and whether p is far from it).
  int walkToCell(const Vec2& p, int i, CellTestOf<double>* last) const;
  // Segment i's fields of cellTable().
  CellOf<double> cellFields(int i) const;
  // Point on the reference and unit left normal of segment i at arc length s (clamped to the segment).
  void frameAt(int i, double s, Vec2* point, Vec2* normal) const;
};

// The hot ones inline: every particle of the PF kernel asks them at every step.
inline double Road::wrap(double s) const { return wrapOf(s, closed_, length_); }

inline double Road::deltaS(double s_to, double s_from) const { return deltaSOf(s_to, s_from, closed_, length_); }

inline CurvatureGrid Road::curvatureGrid() const {
  return {kappa_grid_.data(), static_cast<int>(kappa_grid_.size()), kappa_ds_, closed_, length_};
}

// One paved strip all along the road, without junctions: the same as the general case, without its calls (the PF
// kernel asks for every particle at every step).
inline bool Road::pavedEverywhere(Strip* paved) const {
  if (sections_.size() != 1 || !junctions_.empty()) return false;
  const Strip& strip = sections_.front().paved;
  *paved = {strip.right_m - 0.0, strip.left_m + 0.0};
  return true;
}
inline Strip Road::pavedOver(double s_from, double s_to) const {
  Strip paved;
  return pavedEverywhere(&paved) ? paved : pavedOverJunctions(s_from, s_to);
}

inline double Road::curvatureAt(double s) const { return curvatureAtOf(s, curvatureGrid()); }

inline double Road::offsetScale(double s, double d) const { return offsetScaleOf(curvatureAt(s), d); }

inline double Road::curvatureAtOffset(double s, double d) const { return curvatureAtOffsetOf(s, d, curvatureGrid()); }

}  // namespace pfdrive::road
