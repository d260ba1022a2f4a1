#!/usr/bin/python3
"""Plots of one pfdrive run directory, or of a bench directory (the tool behind `pfdrive plot DIR`).

    scripts/pfdrive_plot.py DIR [--out OUTDIR] [--times T1,T2,...] [--net FILE]

A run directory (written by `pfdrive run`) gives:
  snapshot_<t>.png  the road around the ego at time t, like the paper's Figs. 3/4: ego (red) and other
                    vehicles (blue) every 0.5 s over the preceding 3 s, older boxes lighter; the plan of the
                    latest planning cycle (red dashed) and that cycle's PF particles (green dots).
                    Times: --times, else the events (mode changes of the plan, OV stops), at most 8.
  profiles.png      like Fig. 5: steering angle and velocity over the run; planner reference, measured,
                    and NMPC prediction.
  timeline.png      speed, gap to the nearest OV and time-to-collision to the leader in the ego's lane,
                    with the ego's lane changes and the OVs' speed changes and stops marked.
A bench directory (results.csv and runs/) gives:
  bench_summary.png per scenario and planner: mean speed, min gap, collisions, lane changes, plan time p50.
  budget_curves.png of a budget sweep (bench --budgets): per scenario, success rate, cost C and min TTC
                    against the compute time per cycle, one line per planner through its budgets.

Inputs: trace.csv (required), fcd.xml (required), plans.csv and particles.csv (optional), scenario.yaml
(optional: vehicle size), the SUMO net (--net, a *.net.xml in DIR, the net named in fcd.xml's header, or
sumo_nets/circuit2.net.xml of this repository). A missing or malformed input exits with status 2 and a
message naming the file. Only the standard library, numpy and matplotlib are used.
"""
import argparse
import csv
import math
import os
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

SYSTEM_PYTHON = "/usr/bin/python3"
try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    from matplotlib.lines import Line2D
except ImportError:
    # A python3 earlier on PATH (pyenv, venv) may lack Debian's python3-matplotlib: use the system one.
    if os.path.exists(SYSTEM_PYTHON) and os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON):
        os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, os.path.abspath(__file__)] + sys.argv[1:])
    sys.stderr.write("pfdrive plot: error: needs numpy and matplotlib (Debian: python3-matplotlib)\n")
    sys.exit(2)

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_NET = REPO_ROOT / "sumo_nets" / "circuit2.net.xml"

# Figure look: readable without zooming.
FIG_WIDTH_IN = 11.0
DPI = 130
FONT_SIZE = 11

# Vehicle boxes (m). The ego's trace x,y is its rear axle; SUMO's x,y is the front-bumper centre.
EGO_LENGTH_M = 4.5
EGO_WIDTH_M = 1.8
EGO_REAR_OVERHANG_M = 0.9
OV_LENGTH_M = 4.5
OV_WIDTH_M = 1.8

# Snapshots.
ROAD_JOIN_M = 0.6  # lane strips reach this far past their ends
SNAPSHOT_WINDOW_M = (80.0, 40.0)  # width, height of the view [m] when driving mostly east/west
SNAPSHOT_WINDOW_PORTRAIT_M = (60.0, 80.0)  # ... and mostly north/south
SNAPSHOT_FIGSIZE_IN = (FIG_WIDTH_IN, 6.2)
SNAPSHOT_FIGSIZE_PORTRAIT_IN = (10.0, 12.4)
SNAPSHOT_LOOKAHEAD_M = 18.0  # without a plan, the view reaches this far ahead of the ego
SNAPSHOT_EGO_MARGIN_M = 8.0  # the ego stays at least this far inside the view
SNAPSHOT_HISTORY_S = 3.0
SNAPSHOT_EVERY_S = 0.5
MAX_SNAPSHOTS = 8
MIN_SNAPSHOT_SPACING_S = 3.0
STOP_BELOW_MPS = 0.5  # an OV "stops" when its speed drops below this ...
MOVING_ABOVE_MPS = 2.0  # ... after having been above this

# Timeline.
TTC_CAP_S = 10.0
OV_ACCEL_EVENT_MPS2 = 0.4  # onset of an OV speed change: |dv/dt| rises above this
OV_EVENT_MIN_GAP_S = 2.0

BENCH_METRICS = [
    ("mean_speed_mps", "mean speed [m/s]"),
    ("min_gap_m", "min gap [m]"),
    ("collisions", "collisions [-]"),
    ("lane_changes", "lane changes [-]"),
    ("plan_time_ms_p50", "plan time p50 [ms]"),
]

MODE_NAMES = {"S": "S (stop)", "SL": "SL (stay in lane)", "CLL": "CLL (change left)", "CLR": "CLR (change right)"}


class InputError(Exception):
    """A missing or malformed input file; the message names the file."""


# ---------------------------------------------------------------------------------------------- reading


def read_csv_columns(path, numeric, text=()):
    """CSV at `path` as {column: numpy float array (empty cell = nan) or list of str}."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: missing")
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{path}: empty file")
            missing = [c for c in list(numeric) + list(text) if c not in header]
            if missing:
                raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
            rows = list(reader)
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: {e}") from None
    short = next((n for n, r in enumerate(rows, start=2) if len(r) < len(header)), None)
    if short is not None:
        raise InputError(f"{path}: line {short}: fewer cells than the header's {len(header)}")
    idx = {c: i for i, c in enumerate(header)}
    out = {}
    for c in numeric:
        i = idx[c]
        try:
            out[c] = np.array([float(r[i]) if r[i] != "" else math.nan for r in rows], dtype=float)
        except ValueError as e:
            raise InputError(f"{path}: column {c}: {e}") from None
    for c in text:
        i = idx[c]
        out[c] = [r[i] for r in rows]
    out["_rows"] = len(rows)
    return out


TRACE_COLUMNS = ["t_s", "x_m", "y_m", "psi_rad", "v_mps", "delta_rad", "lane", "gap_m",
                 "ref_delta_rad", "ref_v_mps", "nmpc_delta_rad", "nmpc_v_mps"]
PLAN_COLUMNS = ["cycle", "t_cycle_s", "k", "t_s", "x_m", "y_m", "psi_rad", "v_mps"]
PARTICLE_COLUMNS = ["cycle", "t_cycle_s", "x_m", "y_m"]


def read_trace(run_dir):
    trace = read_csv_columns(run_dir / "trace.csv", TRACE_COLUMNS)
    if trace["_rows"] < 2:
        raise InputError(f"{run_dir / 'trace.csv'}: fewer than two rows")
    return trace


def read_optional_csv(path, numeric, text=()):
    return read_csv_columns(path, numeric, text) if Path(path).is_file() else None


def read_fcd(path):
    """fcd.xml as {vehicle id: {'t','x','y','yaw','v','lane','pos': arrays, 'edge': list}}.

    x,y stay SUMO's front-bumper centre; yaw [rad] is mathematical (0 = east, counter-clockwise)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: missing")
    series = {}
    time = 0.0
    try:
        for event, elem in ET.iterparse(path, events=("start", "end")):
            if event == "start":
                if elem.tag == "timestep":
                    time = float(elem.get("time"))
                continue
            if elem.tag == "vehicle":
                lane_id = elem.get("lane", "")
                edge, _, index = lane_id.rpartition("_")
                s = series.setdefault(elem.get("id"), {k: [] for k in ("t", "x", "y", "yaw", "v", "lane", "pos", "edge")})
                s["t"].append(time)
                s["x"].append(float(elem.get("x")))
                s["y"].append(float(elem.get("y")))
                s["yaw"].append(math.radians(90.0 - float(elem.get("angle"))))
                s["v"].append(float(elem.get("speed")))
                s["lane"].append(int(index) if index.isdigit() else -1)
                s["pos"].append(float(elem.get("pos", "nan")))
                s["edge"].append(edge)
                elem.clear()
            elif elem.tag == "timestep":
                elem.clear()
    except (ET.ParseError, TypeError, ValueError, OSError) as e:
        raise InputError(f"{path}: {e}") from None
    if not series:
        raise InputError(f"{path}: no vehicles")
    return {vid: {k: (v if k == "edge" else np.array(v)) for k, v in s.items()} for vid, s in series.items()}


def fcd_net_file(fcd_path):
    """The net-file named in fcd.xml's configuration comment, or None."""
    try:
        with open(fcd_path, errors="replace") as f:
            head = f.read(8192)
    except OSError:
        return None
    m = re.search(r'<net-file value="([^"]+)"', head)
    return m.group(1) if m else None


def find_net(run_dir, net_arg):
    """The SUMO net to draw: --net, a *.net.xml in DIR, the net fcd.xml names, else the default circuit."""
    if net_arg:
        return Path(net_arg)
    in_dir = sorted(run_dir.glob("*.net.xml"))
    if in_dir:
        return in_dir[0]
    named = fcd_net_file(run_dir / "fcd.xml")
    if named:
        for base in (Path.cwd(), REPO_ROOT, run_dir):
            candidate = base / named
            if candidate.is_file():
                return candidate
    return DEFAULT_NET


def read_net(path):
    """The lanes of a SUMO net: list of {'id','edge','internal','index','width','shape' (n x 2)}, plus
    {edge id: (from, to, length)} for the non-internal edges."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: missing (the SUMO net; give one with --net)")
    lanes, edges = [], {}
    try:
        for _, elem in ET.iterparse(path, events=("end",)):
            if elem.tag != "edge":
                continue
            edge_id = elem.get("id", "")
            internal = edge_id.startswith(":") or elem.get("function") == "internal"
            for lane in elem.iter("lane"):
                pts = [tuple(map(float, p.split(",")[:2])) for p in lane.get("shape").split()]
                lanes.append({"id": lane.get("id"), "edge": edge_id, "internal": internal,
                              "index": int(lane.get("index", "0")), "width": float(lane.get("width", "3.2")),
                              "shape": np.array(pts)})
                if not internal:
                    edges[edge_id] = (elem.get("from"), elem.get("to"), float(lane.get("length")))
            elem.clear()
    except (ET.ParseError, TypeError, ValueError, AttributeError, OSError) as e:
        raise InputError(f"{path}: {e}") from None
    if not lanes:
        raise InputError(f"{path}: no lanes")
    return lanes, edges


def read_vehicle_size(run_dir):
    """Ego (length, width, rear overhang) [m] from DIR/scenario.yaml's ego.vehicle, else the defaults."""
    size = {"length_m": EGO_LENGTH_M, "width_m": EGO_WIDTH_M, "rear_overhang_m": EGO_REAR_OVERHANG_M}
    path = run_dir / "scenario.yaml"
    if path.is_file():
        text = path.read_text(errors="replace")
        for key in size:  # a flat look-up: the ego's vehicle block is the only one with these keys
            m = re.search(rf"^\s*{key}:\s*([0-9.eE+-]+)", text, re.MULTILINE)
            if m:
                size[key] = float(m.group(1))
    return size["length_m"], size["width_m"], size["rear_overhang_m"]


# --------------------------------------------------------------------------------------------- geometry


def offset_polyline(shape, dist):
    """The polyline moved `dist` [m] along its left normal (per-vertex averaged normals)."""
    d = np.diff(shape, axis=0)
    seg_n = np.stack([-d[:, 1], d[:, 0]], axis=1) / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
    normals = np.vstack([seg_n[:1], seg_n[:-1] + seg_n[1:], seg_n[-1:]])
    normals /= np.maximum(np.hypot(normals[:, 0], normals[:, 1]), 1e-9)[:, None]
    return shape + dist * normals


def extend_polyline(shape, dist):
    """The polyline lengthened by `dist` [m] at both ends along its end tangents (closes the small gaps
    SUMO leaves at junctions of nets without internal links)."""
    if len(shape) < 2:
        return shape
    head = shape[0] - shape[1]
    tail = shape[-1] - shape[-2]
    head = shape[0] + dist * head / max(float(np.hypot(*head)), 1e-9)
    tail = shape[-1] + dist * tail / max(float(np.hypot(*tail)), 1e-9)
    return np.vstack([head, shape, tail])


def box_corners(cx, cy, yaw, length, width):
    """Corners (4 x 2) of a length x width rectangle centred at (cx, cy) and turned by yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2.0, width / 2.0
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    return local @ np.array([[c, s], [-s, c]]) + np.array([cx, cy])


# ------------------------------------------------------------------------------------------------ events


def mode_change_times(plans):
    """Times of the planning cycles whose mode differs from the previous cycle's."""
    if plans is None or plans["_rows"] == 0:
        return []
    times, last = [], None
    for cycle, t, mode in zip(plans["cycle"], plans["t_cycle_s"], plans["mode"]):
        if last is not None and cycle == last[0]:
            continue
        if last is not None and mode != last[1]:
            times.append((float(t), f"mode {last[1]} -> {mode}"))
        last = (cycle, mode)
    return times


def ov_stop_times(fcd):
    """(time, label) when an OV's speed drops below STOP_BELOW_MPS after being above MOVING_ABOVE_MPS."""
    events = []
    for vid, s in fcd.items():
        if vid == "ego":
            continue
        moving = False
        for t, v in zip(s["t"], s["v"]):
            if v > MOVING_ABOVE_MPS:
                moving = True
            elif moving and v < STOP_BELOW_MPS:
                events.append((float(t), f"{vid} stops"))
                moving = False
    return sorted(events)


def ov_speed_change_times(fcd):
    """(time, +1 speeds up / -1 slows down, vehicle id) at the onsets of the OVs' speed changes."""
    events = []
    for vid, s in fcd.items():
        if vid == "ego" or len(s["t"]) < 3:
            continue
        accel = np.gradient(s["v"], s["t"])
        active = np.abs(accel) > OV_ACCEL_EVENT_MPS2
        onsets = np.flatnonzero(active[1:] & ~active[:-1]) + 1
        last_t = -math.inf
        for i in onsets:
            if s["t"][i] - last_t >= OV_EVENT_MIN_GAP_S:
                events.append((float(s["t"][i]), 1 if accel[i] > 0 else -1, vid))
            last_t = s["t"][i]
    return sorted(events)


def pick_snapshot_times(events, t_end, max_count=MAX_SNAPSHOTS, spacing=MIN_SNAPSHOT_SPACING_S):
    """At most max_count event times, at least `spacing` apart; the snapshot is taken 1 s after the event
    so the reaction is visible. Spread over the run when there are more events than slots."""
    kept = []
    for t, label in sorted(events):
        t_snap = min(t + 1.0, t_end)
        if not kept or t_snap - kept[-1][0] >= spacing:
            kept.append((t_snap, label))
    if len(kept) > max_count:
        picks = np.linspace(0, len(kept) - 1, max_count).round().astype(int)
        kept = [kept[i] for i in sorted(set(picks))]
    return kept


# -------------------------------------------------------------------------------------------- snapshots


def draw_road(ax, lanes):
    """Grey lane strips (each lane's polyline widened to its width), white solid road borders and dashed
    white lane separators."""
    strips = []
    for lane in lanes:
        shape = extend_polyline(lane["shape"], ROAD_JOIN_M)
        left = offset_polyline(shape, lane["width"] / 2.0)
        right = offset_polyline(shape, -lane["width"] / 2.0)
        strips.append(np.vstack([left, right[::-1]]))
    ax.add_collection(PolyCollection(strips, facecolors="0.78", edgecolors="0.78", linewidths=0.5, zorder=0))
    by_edge = {}
    for lane in lanes:
        if not lane["internal"]:
            by_edge.setdefault(lane["edge"], []).append(lane)
    for edge_lanes in by_edge.values():
        edge_lanes.sort(key=lambda l: l["index"])
        for j, lane in enumerate(edge_lanes):
            # SUMO's lane 0 is the rightmost: its right border and the last lane's left border are edges.
            left = offset_polyline(lane["shape"], lane["width"] / 2.0)
            if j == 0:
                right = offset_polyline(lane["shape"], -lane["width"] / 2.0)
                ax.plot(right[:, 0], right[:, 1], color="white", lw=2.0, zorder=1)
            style = "-" if j == len(edge_lanes) - 1 else (0, (6, 6))
            ax.plot(left[:, 0], left[:, 1], color="white", lw=1.5 if style == "-" else 1.2, ls=style, zorder=1)


def ego_box(trace, i, length, width, rear_overhang):
    """The ego's box at trace row i: the centre lies length/2 - rear_overhang ahead of the rear axle."""
    yaw = trace["psi_rad"][i]
    ahead = length / 2.0 - rear_overhang
    cx = trace["x_m"][i] + ahead * math.cos(yaw)
    cy = trace["y_m"][i] + ahead * math.sin(yaw)
    return box_corners(cx, cy, yaw, length, width)


def ov_box(s, i):
    """An OV's box at fcd row i: SUMO's x,y is the front bumper; the centre lies half a length behind."""
    yaw = s["yaw"][i]
    cx = s["x"][i] - OV_LENGTH_M / 2.0 * math.cos(yaw)
    cy = s["y"][i] - OV_LENGTH_M / 2.0 * math.sin(yaw)
    return box_corners(cx, cy, yaw, OV_LENGTH_M, OV_WIDTH_M)


def shade(cmap_name, age_fraction):
    """Older boxes (age_fraction -> 1) lighter, the current one darkest."""
    return plt.get_cmap(cmap_name)(0.95 - 0.65 * age_fraction)


def latest_cycle(table, t):
    """Rows of `table` (plans or particles) of the latest cycle at or before time t, or None."""
    if table is None or table["_rows"] == 0:
        return None
    started = table["t_cycle_s"] <= t + 1e-9
    if not started.any():
        return None
    cycle = table["cycle"][started].max()
    return table["cycle"] == cycle


def plan_mode_at(plans, t):
    rows = latest_cycle(plans, t)
    if rows is None:
        return None
    return plans["mode"][int(np.flatnonzero(rows)[0])]


def view_window(trace, i, plan_xy):
    """(xmin, xmax, ymin, ymax) of the snapshot: 80 m along the direction of travel x 40-60 m across
    (a portrait view when the ego drives mostly north/south), centred on the ego's last 3 s and its plan,
    with the ego itself always well inside."""
    yaw = trace["psi_rad"][i]
    ego = np.array([trace["x_m"][i], trace["y_m"][i]])
    portrait = abs(math.sin(yaw)) > abs(math.cos(yaw))
    w, h = SNAPSHOT_WINDOW_M if not portrait else SNAPSHOT_WINDOW_PORTRAIT_M
    i_old = int(np.searchsorted(trace["t_s"], trace["t_s"][i] - SNAPSHOT_HISTORY_S))
    pts = [ego, np.array([trace["x_m"][i_old], trace["y_m"][i_old]])]
    if plan_xy is not None and len(plan_xy):
        pts.append(plan_xy[-1])
    else:
        pts.append(ego + SNAPSHOT_LOOKAHEAD_M * np.array([math.cos(yaw), math.sin(yaw)]))
    pts = np.array(pts)
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2.0
    reach = np.array([w / 2.0, h / 2.0]) - SNAPSHOT_EGO_MARGIN_M
    centre = np.clip(centre, ego - reach, ego + reach)
    return (centre[0] - w / 2, centre[0] + w / 2, centre[1] - h / 2, centre[1] + h / 2), portrait


def plot_snapshot(path, t, label, trace, fcd, plans, particles, lanes, ego_size):
    """Fig. 3/4-style snapshot at time t: road, ego (red) and OVs (blue) every 0.5 s over the preceding
    3 s (older = lighter), the latest cycle's plan (red dashed) and its particles (green dots)."""
    i_now = int(np.clip(np.searchsorted(trace["t_s"], t - 1e-9), 0, trace["_rows"] - 1))
    t = float(trace["t_s"][i_now])
    plan_rows = latest_cycle(plans, t)
    plan_xy = None if plan_rows is None else np.stack([plans["x_m"][plan_rows], plans["y_m"][plan_rows]], axis=1)
    (xmin, xmax, ymin, ymax), portrait = view_window(trace, i_now, plan_xy)
    fig, ax = plt.subplots(figsize=SNAPSHOT_FIGSIZE_PORTRAIT_IN if portrait else SNAPSHOT_FIGSIZE_IN)
    draw_road(ax, lanes)

    ages = np.arange(SNAPSHOT_HISTORY_S, -1e-9, -SNAPSHOT_EVERY_S)  # oldest first, so the newest is on top
    ego_polys, ego_colors, ov_polys, ov_colors = [], [], [], []
    for age in ages:
        frac = age / SNAPSHOT_HISTORY_S
        i = int(np.searchsorted(trace["t_s"], t - age - 1e-9))
        if 0 <= i < trace["_rows"]:
            ego_polys.append(ego_box(trace, i, *ego_size))
            ego_colors.append(shade("Reds", frac))
        for vid, s in fcd.items():
            if vid == "ego":
                continue
            j = int(np.searchsorted(s["t"], t - age - 1e-9))
            if j < len(s["t"]) and abs(s["t"][j] - (t - age)) < 0.05:
                ov_polys.append(ov_box(s, j))
                ov_colors.append(shade("Blues", frac))
    ax.add_collection(PolyCollection(ov_polys, facecolors=ov_colors, edgecolors="navy", linewidths=0.6, zorder=3))
    ax.add_collection(PolyCollection(ego_polys, facecolors=ego_colors, edgecolors="darkred", linewidths=0.6, zorder=4))
    label_ovs(ax, fcd, t, (xmin, xmax, ymin, ymax))

    handles = [Line2D([], [], marker="s", ls="", color=shade("Reds", 0), ms=10, label="ego (EV)"),
               Line2D([], [], marker="s", ls="", color=shade("Blues", 0), ms=10, label="other vehicles (OV)")]
    rows = latest_cycle(particles, t)
    if rows is not None:
        ax.scatter(particles["x_m"][rows], particles["y_m"][rows], s=7, color="tab:green", alpha=0.45,
                   linewidths=0, zorder=5)
        handles.append(Line2D([], [], marker="o", ls="", color="tab:green", ms=5, label="PF particles (rear axle)"))
    if plan_xy is not None:
        ax.plot(plan_xy[:, 0], plan_xy[:, 1], color="red", ls="--", lw=2.0, marker=".", ms=5, zorder=6)
        handles.append(Line2D([], [], color="red", ls="--", lw=2.0, label="chosen plan (rear axle)"))

    mode = plan_mode_at(plans, t)
    title = f"t = {t:.1f} s"
    if mode:
        title += f"    mode {MODE_NAMES.get(mode, mode)}"
    if label:
        title += f"    ({label})"
    fig.suptitle(title, fontsize=FONT_SIZE + 1)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_facecolor("#e8efe0")
    ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(handles),
              fontsize=FONT_SIZE - 1, frameon=False)
    fig.text(0.99, 0.01, f"boxes every {SNAPSHOT_EVERY_S:g} s over the last {SNAPSHOT_HISTORY_S:g} s, older = lighter",
             ha="right", va="bottom", fontsize=FONT_SIZE - 2, color="0.25")
    save(fig, path)


def label_ovs(ax, fcd, t, window):
    """Each OV's id and speed beside its current box, when it is in view."""
    xmin, xmax, ymin, ymax = window
    for vid, s in fcd.items():
        if vid == "ego":
            continue
        j = int(np.searchsorted(s["t"], t - 1e-9))
        if j >= len(s["t"]) or abs(s["t"][j] - t) > 0.05:
            continue
        x, y = s["x"][j], s["y"][j]
        if xmin < x < xmax and ymin < y < ymax:
            ax.annotate(f"{vid} {s['v'][j]:.1f} m/s", (x, y), xytext=(4, 8), textcoords="offset points",
                        fontsize=FONT_SIZE - 1, color="navy", zorder=7,
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.75))


def snapshot_times(args, trace, fcd, plans):
    """(time, label) of the snapshots: --times, or the events (mode changes, OV stops)."""
    t_end = float(trace["t_s"][-1])
    if args.times:
        return [(t, "") for t in args.times]
    events = mode_change_times(plans) + ov_stop_times(fcd)
    picked = pick_snapshot_times(events, t_end)
    if not picked:  # nothing happened: one snapshot in the middle of the run
        picked = [(round(t_end / 2.0, 1), "")]
    return picked


# --------------------------------------------------------------------------------------------- profiles


def plot_profiles(path, trace):
    """Fig. 5-style profiles over the whole run: steering angle [deg] and velocity [m/s]; the planner's
    reference, the measured (applied) value and the NMPC's predicted value."""
    t = trace["t_s"]
    fig, (ax_d, ax_v) = plt.subplots(2, 1, figsize=(FIG_WIDTH_IN, 7.0), sharex=True)
    deg = np.degrees
    ax_d.plot(t, deg(trace["delta_rad"]), color="black", lw=1.2, label="measured")
    ax_v.plot(t, trace["v_mps"], color="black", lw=1.2, label="measured")
    if np.isfinite(trace["ref_delta_rad"]).any():
        ax_d.plot(t, deg(trace["ref_delta_rad"]), color="red", lw=1.2, ls="--", label="planner reference")
        ax_v.plot(t, trace["ref_v_mps"], color="red", lw=1.2, ls="--", label="planner reference")
    if np.isfinite(trace["nmpc_delta_rad"]).any():
        ax_d.plot(t, deg(trace["nmpc_delta_rad"]), color="tab:blue", lw=1.0, alpha=0.8, label="NMPC predicted")
        ax_v.plot(t, trace["nmpc_v_mps"], color="tab:blue", lw=1.0, alpha=0.8, label="NMPC predicted")
    ax_d.set_ylabel("steering angle [deg]")
    ax_v.set_ylabel("velocity [m/s]")
    ax_v.set_xlabel("time [s]")
    fig.suptitle("Steering and velocity: planner reference, measured, NMPC prediction", fontsize=FONT_SIZE + 1)
    for ax in (ax_d, ax_v):
        ax.grid(alpha=0.3)
    ax_d.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), fontsize=FONT_SIZE - 1, ncol=3, frameon=False)
    ax_v.set_xlim(t[0], t[-1])
    save(fig, path)


# --------------------------------------------------------------------------------------------- timeline


def route_chain(edges, first_edge):
    """{edge: offset [m]} along the route that starts at first_edge and follows from/to nodes, and the
    lap length (the total when the chain closes)."""
    offsets, s, edge = {}, 0.0, first_edge
    by_from = {}
    for e, (frm, _, _) in edges.items():
        by_from.setdefault(frm, []).append(e)
    while edge in edges and edge not in offsets:
        offsets[edge] = s
        s += edges[edge][2]
        nexts = by_from.get(edges[edge][1], [])
        edge = nexts[0] if nexts else None
    return offsets, s


def route_position(s, offsets):
    """Front-bumper position [m] along the route of each fcd row (nan off the route)."""
    return np.array([offsets[e] + p if e in offsets else math.nan for e, p in zip(s["edge"], s["pos"])])


def leader_ttc(fcd, edges):
    """(t, ttc) of the ego to the nearest OV ahead in its lane: gap / closing speed when closing, else nan.

    Positions are along the route the ego starts on (fcd's edge + pos, front bumpers), modulo the lap."""
    ego = fcd.get("ego")
    if ego is None:
        return None
    offsets, lap = route_chain(edges, ego["edge"][0])
    s_ego = route_position(ego, offsets)
    best_gap = np.full(len(ego["t"]), math.inf)
    best_v = np.full(len(ego["t"]), math.nan)
    for vid, s in fcd.items():
        if vid == "ego":
            continue
        idx = np.searchsorted(ego["t"], s["t"] - 1e-6)
        ok = (idx < len(ego["t"]))
        idx, ov_s = idx[ok], route_position(s, offsets)[ok]
        same_time = np.abs(ego["t"][idx] - s["t"][ok]) < 1e-3
        same_lane = s["lane"][ok] == ego["lane"][idx]
        gap = ov_s - OV_LENGTH_M - s_ego[idx]
        if lap > 0:
            gap = np.mod(gap + OV_LENGTH_M, lap) - OV_LENGTH_M
        use = same_time & same_lane & np.isfinite(gap) & (gap > -OV_LENGTH_M)
        closer = use & (gap < best_gap[idx])
        best_gap[idx[closer]] = gap[closer]
        best_v[idx[closer]] = s["v"][ok][closer]
    closing = ego["v"] - best_v
    with np.errstate(invalid="ignore", divide="ignore"):
        ttc = np.where((closing > 0.05) & np.isfinite(best_gap), np.maximum(best_gap, 0.0) / closing, math.nan)
    return ego["t"], ttc


def lane_change_times(trace):
    lane = trace["lane"]
    changed = np.flatnonzero((lane[1:] != lane[:-1]) & np.isfinite(lane[1:]) & np.isfinite(lane[:-1])) + 1
    return [(float(trace["t_s"][i]), int(lane[i - 1]), int(lane[i])) for i in changed]


def mark_events(axes, lane_changes, ov_stops):
    """Vertical lines on every panel: ego lane changes (green), OV stops (black dotted)."""
    for ax in axes:
        for t, _, _ in lane_changes:
            ax.axvline(t, color="tab:green", lw=1.2, alpha=0.8)
        for t, _ in ov_stops:
            ax.axvline(t, color="black", lw=1.0, ls=":", alpha=0.8)


def plot_timeline(path, trace, fcd, edges):
    """Speed, gap to the nearest OV and time-to-collision to the leader in the ego's lane over time, with
    the ego's lane changes (green lines), OV stops (black dotted lines) and OV speed-up/slow-down onsets
    (triangles in the speed panel)."""
    t = trace["t_s"]
    fig, (ax_v, ax_g, ax_ttc) = plt.subplots(3, 1, figsize=(FIG_WIDTH_IN, 8.5), sharex=True)
    ax_v.plot(t, trace["v_mps"], color="tab:red", lw=1.4, label="ego")
    for vid, s in fcd.items():
        if vid != "ego":
            ax_v.plot(s["t"], s["v"], lw=1.0, alpha=0.7, label=vid)
    ax_v.set_ylabel("speed [m/s]")
    ax_g.plot(t, trace["gap_m"], color="tab:purple", lw=1.3, label="gap to nearest OV")
    ax_g.set_ylabel("gap [m]")
    ax_g.set_ylim(bottom=0)
    ttc = leader_ttc(fcd, edges)
    if ttc is not None:
        ax_ttc.plot(ttc[0], ttc[1], color="tab:orange", lw=1.3, label="TTC to leader (same lane)")
    ax_ttc.set_ylim(0, TTC_CAP_S)
    ax_ttc.set_ylabel(f"TTC [s] (cap {TTC_CAP_S:g})")
    ax_ttc.set_xlabel("time [s]")

    lane_changes = lane_change_times(trace)
    ov_changes = ov_speed_change_times(fcd)
    ov_stops = ov_stop_times(fcd)
    mark_events((ax_v, ax_g, ax_ttc), lane_changes, ov_stops)
    v_top = max(float(np.nanmax(trace["v_mps"])), max((float(np.max(s["v"])) for s in fcd.values()), default=0.0))
    ax_v.set_ylim(0, v_top * 1.18 + 0.5)
    for sign, marker, name in ((-1, "v", "OV slows down"), (1, "^", "OV speeds up")):
        ts = [e[0] for e in ov_changes if e[1] == sign]
        ax_v.plot(ts, [v_top * 1.1 + 0.3] * len(ts), ls="", marker=marker, color="tab:blue", ms=7, label=name)
    extra = [Line2D([], [], color="tab:green", lw=1.2, label="ego lane change"),
             Line2D([], [], color="black", lw=1.0, ls=":", label="OV stops")]
    ax_v.legend(handles=ax_v.get_legend_handles_labels()[0] + extra, loc="lower center", bbox_to_anchor=(0.5, 1.0),
                fontsize=FONT_SIZE - 1, ncol=4, frameon=False)
    ax_g.legend(loc="upper right", fontsize=FONT_SIZE - 1)
    ax_ttc.legend(loc="upper right", fontsize=FONT_SIZE - 1)
    fig.suptitle(f"Timeline: speed, gap, TTC ({plural(len(lane_changes), 'lane change')}, {plural(len(ov_stops), 'OV stop')})", fontsize=FONT_SIZE + 1)
    for ax in (ax_v, ax_g, ax_ttc):
        ax.grid(alpha=0.3)
    ax_ttc.set_xlim(t[0], t[-1])
    save(fig, path)


# ------------------------------------------------------------------------------------------------ bench


def read_bench_results(path):
    """results.csv rows that did not fail, as dicts."""
    if not path.is_file():
        raise InputError(f"{path}: missing")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: {e}") from None
    need = ["run_scenario", "run_planner", "outcome"] + [m for m, _ in BENCH_METRICS]
    if rows and any(c not in rows[0] for c in need):
        raise InputError(f"{path}: missing column(s) {', '.join(c for c in need if c not in rows[0])}")
    return [r for r in rows if r.get("outcome") != "failed"], len(rows)


def bench_value(row, metric, path):
    cell = row.get(metric) or ""
    if cell == "":
        return math.nan
    try:
        return float(cell)
    except ValueError:
        raise InputError(f"{path}: run {row.get('run_id', '?')}: {metric} = {cell!r} is not a number") from None


def plot_bench(path, results_path):
    """Bench summary: for each metric one panel; per scenario a group of bars, one per planner (bar = mean
    over seeds, whisker = min..max, dots = the single runs). Failed runs are left out."""
    rows, total = read_bench_results(results_path)
    if not rows:
        raise InputError(f"{results_path}: no finished runs")
    for r in rows:  # a budget sweep: each budget a planner of its own here
        if r.get("run_budget"):
            r["run_planner"] = f"{r['run_planner']} @ {r['run_budget']}"
    scenarios = sorted({r["run_scenario"] for r in rows})
    planners = sorted({r["run_planner"] for r in rows})
    colors = plt.get_cmap("tab10")
    fig, axes = plt.subplots(3, 2, figsize=(FIG_WIDTH_IN, 10.5))
    axes = axes.ravel()
    width = 0.8 / len(planners)
    for ax, (metric, label) in zip(axes, BENCH_METRICS):
        for p_i, planner in enumerate(planners):
            for s_i, scenario in enumerate(scenarios):
                vals = np.array([bench_value(r, metric, results_path) for r in rows
                                 if r["run_scenario"] == scenario and r["run_planner"] == planner])
                vals = vals[np.isfinite(vals)]
                x = s_i + (p_i - (len(planners) - 1) / 2.0) * width
                if len(vals) == 0:
                    ax.text(x, 0, "n/a", ha="center", va="bottom", fontsize=FONT_SIZE - 2, color="0.3")
                    continue
                ax.bar(x, vals.mean(), width * 0.9, color=colors(p_i), alpha=0.75,
                       yerr=[[vals.mean() - vals.min()], [vals.max() - vals.mean()]], capsize=3)
                ax.plot(np.full(len(vals), x), vals, "o", color="black", ms=3, alpha=0.6)
                ax.annotate(f"{vals.mean():.3g}", (x, vals.max()), xytext=(0, 4), textcoords="offset points",
                            ha="center", fontsize=FONT_SIZE - 2)
        ax.set_xlim(-0.5, len(scenarios) - 0.5)
        ax.set_ylim(0, max(ax.get_ylim()[1] * 1.08, 1.0))
        ax.set_xticks(range(len(scenarios)))
        ax.set_xticklabels(scenarios, fontsize=FONT_SIZE - 1)
        ax.set_ylabel(label)
        ax.set_title(label.split(" [")[0])
        ax.grid(axis="y", alpha=0.3)
    legend_ax = axes[-1]
    legend_ax.axis("off")
    handles = [Line2D([], [], marker="s", ls="", ms=12, color=colors(i), label=p) for i, p in enumerate(planners)]
    handles.append(Line2D([], [], marker="o", ls="", ms=4, color="black", label="one run (seed)"))
    legend_ax.legend(handles=handles, loc="center", title="planner", fontsize=FONT_SIZE, title_fontsize=FONT_SIZE)
    legend_ax.text(0.5, 0.08, f"{len(rows)} runs plotted, {total - len(rows)} failed runs left out\n"
                   "bar = mean, whisker = min..max", ha="center", transform=legend_ax.transAxes)
    fig.suptitle(f"Bench summary: {results_path.parent.name}", fontsize=FONT_SIZE + 2)
    save(fig, path)


def run_success(row):
    """As summary.md counts it: expectations met (exit 0), no collision, no road departure."""
    return row.get("outcome") == "ok" and row.get("collisions") in ("0", "0.0") and \
        row.get("road_departures") in ("0", "0.0")


def has_budget_sweep(results_path):
    rows, _ = read_bench_results(results_path)
    return any(r.get("run_budget") for r in rows)


def plot_budgets(path, results_path):
    """The anytime curves of a budget sweep (`pfdrive bench --budgets`): per scenario (a row) the success
    rate, the mean cost C of the chosen plans and the min TTC against the mean compute time per planning
    cycle, one line per planner through its budgets (mean over seeds; the budget written at each point)."""
    rows, total = read_bench_results(results_path)
    rows = [r for r in rows if r.get("run_budget") and r.get("plan_time_ms_mean")]
    if not rows:
        raise InputError(f"{results_path}: no finished run of a budget sweep")
    scenarios = sorted({r["run_scenario"] for r in rows})
    planners = sorted({r["run_planner"] for r in rows})
    colors = plt.get_cmap("tab10")
    panels = [("success rate [%]", None), ("cost C of the plans (mean)", "plan_cost_mean"),
              ("min TTC [s]", "ttc_min_s")]
    fig, axes = plt.subplots(len(scenarios), 3, figsize=(FIG_WIDTH_IN * 1.3, 3.6 * len(scenarios)), squeeze=False)
    for s_i, scenario in enumerate(scenarios):
        for p_i, planner in enumerate(planners):
            mine = [r for r in rows if r["run_scenario"] == scenario and r["run_planner"] == planner]
            budgets = sorted({float(r["run_budget"]) for r in mine})
            if not budgets:
                continue
            points = []
            for b in budgets:
                runs = [r for r in mine if float(r["run_budget"]) == b]
                t = np.nanmean([bench_value(r, "plan_time_ms_mean", results_path) for r in runs])
                success = 100.0 * sum(run_success(r) for r in runs) / len(runs)
                cost = np.array([bench_value(r, "plan_cost_mean", results_path) for r in runs])
                ttc = np.array([bench_value(r, "ttc_min_s", results_path) for r in runs])
                points.append((b, t, success, np.nanmean(cost) if np.isfinite(cost).any() else math.nan,
                               np.nanmin(ttc) if np.isfinite(ttc).any() else math.nan))
            pts = np.array(points)
            for c_i, (label, _) in enumerate(panels):
                ax = axes[s_i][c_i]
                ax.plot(pts[:, 1], pts[:, 2 + c_i], "o-", color=colors(p_i), label=planner)
                for b, t, v in zip(pts[:, 0], pts[:, 1], pts[:, 2 + c_i]):
                    if np.isfinite(v):
                        ax.annotate(f"{b:g}", (t, v), xytext=(3, 3), textcoords="offset points",
                                    fontsize=FONT_SIZE - 3, color=colors(p_i))
        for c_i, (label, _) in enumerate(panels):
            ax = axes[s_i][c_i]
            ax.set_xscale("log")
            ax.set_xlabel("compute time per cycle [ms] (mean)")
            ax.set_ylabel(label)
            ax.set_title(f"{scenario}: {label.split(' [')[0]}", fontsize=FONT_SIZE)
            ax.grid(alpha=0.3, which="both")
        axes[s_i][0].set_ylim(-5, 105)
        axes[s_i][0].legend(fontsize=FONT_SIZE - 2, title="planner (budget at each point)",
                            title_fontsize=FONT_SIZE - 2)
    fig.suptitle(f"Planners across compute budgets: {results_path.parent.name} ({len(rows)} runs, "
                 f"{total - len(rows)} left out: failed or not budgeted)", fontsize=FONT_SIZE + 1)
    save(fig, path)


# ------------------------------------------------------------------------------------------------- main


def plural(n, noun):
    return f"{n} {noun}" + ("" if n == 1 else "s")


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"wrote {path}")


def parse_times(text):
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of seconds: {text!r}") from None


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="pfdrive plot", description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path, help="run directory (trace.csv, fcd.xml, ...) or bench directory")
    ap.add_argument("--out", type=Path, help="output directory (default: DIR/plots)")
    ap.add_argument("--times", type=parse_times, help="snapshot times [s], comma-separated (default: events)")
    ap.add_argument("--net", help="SUMO net to draw the road from")
    return ap.parse_args(argv)


def plot_run(args, out):
    run_dir = args.dir
    trace = read_trace(run_dir)
    if not (run_dir / "fcd.xml").is_file():
        raise InputError(f"{run_dir / 'fcd.xml'}: missing (runs made with --no-fcd, and a sweep's, have none: "
                         "run the scenario again without it, or the sweep with --fcd)")
    fcd = read_fcd(run_dir / "fcd.xml")
    plans = read_optional_csv(run_dir / "plans.csv", PLAN_COLUMNS, ("mode",))
    particles = read_optional_csv(run_dir / "particles.csv", PARTICLE_COLUMNS)
    lanes, edges = read_net(find_net(run_dir, args.net))
    ego_size = read_vehicle_size(run_dir)
    plot_profiles(out / "profiles.png", trace)
    plot_timeline(out / "timeline.png", trace, fcd, edges)
    for t, label in snapshot_times(args, trace, fcd, plans):
        plot_snapshot(out / f"snapshot_{t:07.2f}.png", t, label, trace, fcd, plans, particles, lanes, ego_size)


def main(argv=None):
    args = parse_args(argv)
    plt.rcParams.update({"font.size": FONT_SIZE})
    try:
        if not args.dir.is_dir():
            raise InputError(f"{args.dir}: not a directory")
        out = args.out or args.dir / "plots"
        out.mkdir(parents=True, exist_ok=True)
        if (args.dir / "results.csv").is_file() and (args.dir / "runs").is_dir():
            plot_bench(out / "bench_summary.png", args.dir / "results.csv")
            if has_budget_sweep(args.dir / "results.csv"):
                plot_budgets(out / "budget_curves.png", args.dir / "results.csv")
        else:
            plot_run(args, out)
    except InputError as e:
        sys.stderr.write(f"pfdrive plot: error: {e}\n")
        return 2
    except OSError as e:
        sys.stderr.write(f"pfdrive plot: error: {e.filename or ''}: {e.strerror}\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
