#pragma once
// A synthetic stadium circuit shaped like our SUMO circuit, for tests and benchmarks.
//
// Road centre line, driven counter-clockwise (left = inside):
//   edge 0 "bottom": straight from (0, 0) east to (straight, 0)
//   edge 1 "east":   half circle of `radius` centred (straight, radius), from -90 deg to +90 deg
//   edge 2 "top":    straight from (straight, 2 radius) west to (0, 2 radius)
//   edge 3 "west":   half circle centred (0, radius), from 90 deg to 270 deg
// Lane i (0 = rightmost = outer) has its centre at offset (i - (lanes - 1) / 2) * lane_width left of the
// road centre, so on the arcs its radius is radius - offset. Arc polylines have a point every 5 degrees
// (36 chords per half circle). Like SUMO, the lane shapes stop short of the junctions: each straight lane
// is trimmed by `gap` at both ends, leaving a `gap` (collinear) hole at every edge transition.
// EdgeShape::length_m is the road centre's nominal length (straight, or pi * radius).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "road/road.hpp"

namespace pfdrive::test {

inline road::Road stadiumRoad(int lanes = 2, double straight = 200, double radius = 60, double lane_width = 3.5,
                              double gap = 0.2) {
  using road::Vec2;
  constexpr double kStepDeg = 5.0;
  auto offset = [&](int i) { return (i - 0.5 * (lanes - 1)) * lane_width; };
  auto arc = [&](const Vec2& c, double r, double from_deg) {
    std::vector<Vec2> pts;
    for (int k = 0; k <= static_cast<int>(180.0 / kStepDeg); ++k) {
      const double a = (from_deg + k * kStepDeg) * M_PI / 180.0;
      pts.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    return pts;
  };
  std::vector<road::EdgeShape> edges(4);
  const char* ids[] = {"bottom", "east", "top", "west"};
  for (int e = 0; e < 4; ++e) {
    edges[e].id = ids[e];
    edges[e].length_m = (e % 2 == 0) ? straight : M_PI * radius;
  }
  for (int i = 0; i < lanes; ++i) {
    const double off = offset(i);
    const double r = radius - off;
    road::LaneShape bottom{lane_width, {Vec2(gap, off), Vec2(straight - gap, off)}};
    road::LaneShape east{lane_width, arc(Vec2(straight, radius), r, -90.0)};
    road::LaneShape top{lane_width, {Vec2(straight - gap, 2 * radius - off), Vec2(gap, 2 * radius - off)}};
    road::LaneShape west{lane_width, arc(Vec2(0.0, radius), r, 90.0)};
    edges[0].lanes.push_back(bottom);
    edges[1].lanes.push_back(east);
    edges[2].lanes.push_back(top);
    edges[3].lanes.push_back(west);
  }
  return road::Road(std::move(edges), /*closed=*/true);
}

// A straight edge along x from x0 to x1, its lanes lane_width wide with their centres at the given y (rightmost
// first).
inline road::EdgeShape straightEdge(const std::string& id, double x0, double x1, const std::vector<double>& ys,
                                    double lane_width = 3.5) {
  road::EdgeShape e{id, x1 - x0, {}};
  for (const double y : ys) e.lanes.push_back(road::LaneShape{lane_width, {road::Vec2(x0, y), road::Vec2(x1, y)}});
  return e;
}

}  // namespace pfdrive::test
