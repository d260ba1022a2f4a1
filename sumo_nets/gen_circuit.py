#!/usr/bin/env python3
"""Writes the plain-XML sources (.nod.xml, .edg.xml) of a stadium-shaped closed circuit.

Counter-clockwise, right-hand traffic: lane 0 is the outer (right) lane, the highest index the inner one.
Two straights joined by two half-circle curves; the edge shape is the road centre (spreadType="center").

    python3 gen_circuit.py NAME --lanes 2 --straight 200 --radius 60
"""
import argparse
import math
from pathlib import Path


def arc(cx, cy, r, a0_deg, a1_deg, step_deg=5.0):
    n = max(2, int(round(abs(a1_deg - a0_deg) / step_deg)))
    pts = []
    for i in range(n + 1):
        a = math.radians(a0_deg + (a1_deg - a0_deg) * i / n)
        pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return pts


def fmt(pts):
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("name")
    ap.add_argument("--lanes", type=int, default=2)
    ap.add_argument("--straight", type=float, default=200.0, help="length of each straight [m]")
    ap.add_argument("--radius", type=float, default=60.0, help="curve radius of the road centre [m]")
    ap.add_argument("--lane-width", type=float, default=3.5)
    ap.add_argument("--speed", type=float, default=20.0, help="speed limit [m/s]")
    a = ap.parse_args()

    L, R = a.straight, a.radius
    nodes = [("n0", 0.0, 0.0), ("n1", L, 0.0), ("n2", L, 2 * R), ("n3", 0.0, 2 * R)]
    edges = [
        ("bottom", "n0", "n1", [(0.0, 0.0), (L, 0.0)]),
        ("east", "n1", "n2", arc(L, R, R, -90.0, 90.0)),
        ("top", "n2", "n3", [(L, 2 * R), (0.0, 2 * R)]),
        ("west", "n3", "n0", arc(0.0, R, R, 90.0, 270.0)),
    ]
    out = Path(__file__).resolve().parent
    with open(out / f"{a.name}.nod.xml", "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<nodes>\n')
        for nid, x, y in nodes:
            f.write(f'    <node id="{nid}" x="{x:.3f}" y="{y:.3f}" type="priority"/>\n')
        f.write("</nodes>\n")
    with open(out / f"{a.name}.edg.xml", "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n<edges>\n')
        for eid, fr, to, pts in edges:
            f.write(f'    <edge id="{eid}" from="{fr}" to="{to}" numLanes="{a.lanes}" width="{a.lane_width}" '
                    f'speed="{a.speed}" spreadType="center" shape="{fmt(pts)}"/>\n')
        f.write("</edges>\n")


if __name__ == "__main__":
    main()
