#!/usr/bin/env python3
"""Ride quality of runs, from their trace.csv: the figures of the ride-quality table in the README.

    scripts/ride_quality.py RUN_DIR [RUN_DIR ...]    # one row per run, as a Markdown table

From the executed motion, sampled every step: acceleration and jerk as centred differences of the speed
over 0.5 s windows (a over t +- 0.25 s, jerk over the same window of a), the lateral acceleration
v^2 tan(delta) / L (L = 2.7 m unless --wheelbase), and the sign changes per minute of the commanded
acceleration, counting only |a| > 0.1 m/s^2.

Emergencies (metrics.json's comfort.comfort_exceptions: brake fallbacks, cut-ins the ego could not avoid,
each with its recovery) may exceed the bounds: the acceleration, jerk and lateral figures leave out every
sample whose window reaches into one, as the comfort filter of metrics.json does; the sign changes are
counted over the whole run. --whole-run counts every sample.
"""
import argparse
import csv
import json
import math
import os
import sys


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 3:
        raise ValueError(f"{path}: fewer than 3 rows")
    return ([float(r["t_s"]) for r in rows], [float(r["v_mps"]) for r in rows],
            [float(r["delta_rad"]) for r in rows], [float(r["a_mps2"]) for r in rows])


def read_exceptions(run_dir):
    """The comfort exceptions of metrics.json as (start, end) times; none when it has none."""
    path = os.path.join(run_dir, "metrics.json")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        comfort = json.load(f).get("comfort", {})
    return [(e["t_start_s"], e["t_end_s"]) for e in comfort.get("comfort_exceptions", [])]


def outside(t, values, half_window_s, exceptions):
    """The values whose window [t - h, t + h] reaches into no exception."""
    return [v for ti, v in zip(t, values)
            if not any(ti - half_window_s <= end and ti + half_window_s >= start for start, end in exceptions)]


def centred_difference(t, x, half_window_s):
    """(x(t + h) - x(t - h)) / 2h at every sample with a whole window around it: (times, values)."""
    dt = (t[-1] - t[0]) / (len(t) - 1)
    k = max(1, round(half_window_s / dt))
    inner = range(k, len(x) - k)
    return [t[i] for i in inner], [(x[i + k] - x[i - k]) / (t[i + k] - t[i - k]) for i in inner]


def percentile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, max(0, math.ceil(q * len(s)) - 1))]


def sign_changes_per_min(t, a, dead_band):
    changes, last = 0, 0
    for v in a:
        sign = 1 if v > dead_band else (-1 if v < -dead_band else 0)
        if sign != 0:
            if last != 0 and sign != last:
                changes += 1
            last = sign
    return changes / ((t[-1] - t[0]) / 60.0)


def ride_quality(run_dir, wheelbase_m, whole_run=False):
    t, v, delta, a_cmd = read_trace(os.path.join(run_dir, "trace.csv"))
    exceptions = [] if whole_run else read_exceptions(run_dir)
    t_accel, accel = centred_difference(t, v, 0.25)
    t_jerk, jerk = centred_difference(t_accel, accel, 0.25)
    lat = [vi * vi * math.tan(di) / wheelbase_m for vi, di in zip(v, delta)]
    accel = outside(t_accel, accel, 0.25, exceptions)
    jerk = outside(t_jerk, jerk, 0.5, exceptions)
    lat = outside(t, lat, 0.0, exceptions)
    return {
        "max accel": max(accel),
        "min accel": min(accel),
        "max |jerk|": max(abs(j) for j in jerk),
        "p99 |jerk|": percentile([abs(j) for j in jerk], 0.99),
        "max |lat. accel|": max(abs(x) for x in lat),
        "accel sign changes/min": sign_changes_per_min(t, a_cmd, 0.1),
        "exceptions": float(len(exceptions)),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run directories holding trace.csv")
    parser.add_argument("--wheelbase", type=float, default=2.7, help="L [m] of v^2 tan(delta) / L")
    parser.add_argument("--whole-run", action="store_true", help="count the samples in comfort exceptions too")
    args = parser.parse_args()
    header = None
    for run in args.runs:
        try:
            q = ride_quality(run, args.wheelbase, args.whole_run)
        except (OSError, ValueError, KeyError) as e:
            print(f"ride_quality: {e}", file=sys.stderr)
            return 2
        if header is None:
            header = list(q)
            print("| run | " + " | ".join(header) + " |")
            print("|---" * (len(header) + 1) + "|")
        print(f"| {os.path.basename(os.path.normpath(run))} | " + " | ".join(f"{q[h]:.2f}" for h in header) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
