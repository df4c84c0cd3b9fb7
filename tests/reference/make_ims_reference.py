#!/usr/bin/env python3
"""Golden intensity-measure values for 4 shipped PEER records, computed independently of rockfrag.

Pure Python 3 standard library (no numpy), written from the definitions, sharing no code with
rockfrag-records / rockfrag-ims. Reads the gzip PEER .AT2 files in catalogue/data/records and
writes tests/reference/ims_reference.csv (one row per record, floats as Python repr(), i.e. the
shortest string that round-trips to the same IEEE-754 double).

    python3 tests/reference/make_ims_reference.py            # write ims_reference.csv
    python3 tests/reference/make_ims_reference.py --check    # also estimate the RK4 error

Definitions (a = ground acceleration in m/s^2, samples a_i at t_i = i*dt, a piecewise linear
between samples, everything starting from rest; g = 9.80665 m/s^2):
  pga_g      max |a_i| / g
  pgv_m_s    max |v_i|, v_{i+1} = v_i + (a_i + a_{i+1}) dt / 2             (trapezoid)
  pgd_m      max |d_i|, d_{i+1} = d_i + v_i dt + (2 a_i + a_{i+1}) dt^2 / 6  (exact for linear a)
  arias_m_s  pi/(2g) * sum dt (a_i^2 + a_i a_{i+1} + a_{i+1}^2) / 3           (exact integral of a^2)
  cav_m_s    integral of |a| dt, exact for piecewise-linear a (intervals split at sign changes)
  t_uni_*_s  total time |a(t)| > c, crossings located by linear interpolation, for
             c = g tan(10 deg)                    (rigid block, alpha = 10 deg; thesis eq 3.1)
             c = (5 + 1) g tan(10 deg) / 5        (PT wall, P0/W = 5, m_ratio = 5; thesis eq 4.21)
  sa_*_g     omega^2 * max_i |u(t_i)| / g for u'' + 2 xi omega u' + omega^2 u = -a(t), xi = 0.05,
             omega = 2 pi / T, T = 0.5 s and 1.0 s; u from rest at t = 0, peak over the sample
             instants t_i of the record (no free vibration after the record ends).
             Method: classical 4th-order Runge-Kutta with SUBSTEPS = 20 substeps per dt, the
             forcing linearly interpolated inside each dt (so the forcing is the same
             piecewise-linear signal Nigam-Jennings integrates exactly; the only error is RK4's
             truncation error, O((omega h)^4) per unit time, h = dt/20). `--check` reruns with 40
             substeps and prints the Richardson error estimate |S20 - S40| * 16/15.
"""
import gzip
import math
import re
import sys
from pathlib import Path

G = 9.80665  # standard gravity, m/s^2 (exact)
ROOT = Path(__file__).resolve().parents[2]
RECORDS_DIR = ROOT / "catalogue" / "data" / "records"
OUT_CSV = Path(__file__).resolve().parent / "ims_reference.csv"

RECORDS = [
    "RSN1063_NORTHR_RRS228.AT2.gz",
    "NST-N.AT2.gz",
    "RSN1106_KOBE_KJM000.AT2.gz",
    "RSN6928_DARFIELD_LPCCN80E.AT2.gz",
]
TAN10 = math.tan(math.radians(10.0))
THRESHOLDS = [  # (column, threshold in m/s^2)
    ("t_uni_block_alpha10_s", G * TAN10),
    ("t_uni_pt_wall_alpha10_s", (5.0 + 1.0) * G * TAN10 / 5.0),
]
PERIODS = [("sa_t0p5_g", 0.5), ("sa_t1p0_g", 1.0)]  # (column, period in s)
DAMPING = 0.05
SUBSTEPS = 20

NPTS_DT = re.compile(r"NPTS\s*=\s*(\d+)\s*,?\s*DT\s*=\s*([-+0-9.EeDd]+)", re.IGNORECASE)


def read_at2(path):
    """(record_id, dt [s], accelerations [m/s^2]) of a gzip PEER .AT2 file (4 header lines)."""
    with gzip.open(path, "rt", encoding="latin-1") as f:
        lines = f.read().splitlines()
    m = NPTS_DT.search(lines[3])
    if not m:
        raise SystemExit(f"{path}: line 4: no NPTS/DT: {lines[3]!r}")
    npts = int(m.group(1))
    dt = float(m.group(2).replace("D", "E").replace("d", "e"))
    values = [float(tok.replace("D", "E").replace("d", "e")) for line in lines[4:] for tok in line.split()]
    if len(values) != npts:
        raise SystemExit(f"{path}: {len(values)} values, NPTS = {npts}")
    if not dt > 0.0:
        raise SystemExit(f"{path}: DT = {dt}")
    name = path.name
    record_id = name[: -len(".AT2.gz")]
    return record_id, dt, [v * G for v in values]


def peaks(a, dt):
    v = d = 0.0
    pgv = pgd = 0.0
    for i in range(len(a) - 1):
        a0, a1 = a[i], a[i + 1]
        d = d + v * dt + (2.0 * a0 + a1) * dt * dt / 6.0
        v = v + (a0 + a1) * dt / 2.0
        pgv = max(pgv, abs(v))
        pgd = max(pgd, abs(d))
    return max(abs(x) for x in a) / G, pgv, pgd


def arias(a, dt):
    s = math.fsum(dt * (a[i] * a[i] + a[i] * a[i + 1] + a[i + 1] * a[i + 1]) / 3.0 for i in range(len(a) - 1))
    return math.pi / (2.0 * G) * s


def abs_integral(a0, a1, dt):
    """Exact integral of |a| over one interval with a linear from a0 to a1."""
    if (a0 >= 0.0 and a1 >= 0.0) or (a0 <= 0.0 and a1 <= 0.0):
        return abs(a0 + a1) * dt / 2.0
    # one sign change at s = a0 / (a0 - a1) in (0, 1): two triangles
    s = a0 / (a0 - a1)
    return (abs(a0) * s + abs(a1) * (1.0 - s)) * dt / 2.0


def cav(a, dt):
    return math.fsum(abs_integral(a[i], a[i + 1], dt) for i in range(len(a) - 1))


def time_above(x0, x1, c):
    """Fraction of [0, 1] on which x0 + (x1 - x0) s > c."""
    up0, up1 = x0 > c, x1 > c
    if up0 and up1:
        return 1.0
    if not up0 and not up1:
        return 0.0
    cross = (c - x0) / (x1 - x0)  # s where the line equals c
    return 1.0 - cross if up1 else cross


def t_uni(a, dt, c):
    frac = math.fsum(
        time_above(a[i], a[i + 1], c) + time_above(-a[i], -a[i + 1], c) for i in range(len(a) - 1)
    )
    return frac * dt


def sa_rk4(a, dt, period, xi, substeps):
    """omega^2 max_i |u(t_i)| / g by classical RK4 on the SDOF (see the module docstring)."""
    w = 2.0 * math.pi / period
    w2 = w * w
    c = 2.0 * xi * w
    h = dt / substeps
    h2 = h / 2.0
    h6 = h / 6.0
    u = v = 0.0
    umax = 0.0
    for i in range(len(a) - 1):
        a0 = a[i]
        slope = (a[i + 1] - a0) / dt  # forcing is -(a0 + slope * tau), tau in [0, dt]
        for k in range(substeps):
            tau = k * h
            p0 = -(a0 + slope * tau)
            pm = -(a0 + slope * (tau + h2))
            p1 = -(a0 + slope * (tau + h))
            k1u = v
            k1v = p0 - c * v - w2 * u
            u2 = u + h2 * k1u
            v2 = v + h2 * k1v
            k2u = v2
            k2v = pm - c * v2 - w2 * u2
            u3 = u + h2 * k2u
            v3 = v + h2 * k2v
            k3u = v3
            k3v = pm - c * v3 - w2 * u3
            u4 = u + h * k3u
            v4 = v + h * k3v
            k4u = v4
            k4v = p1 - c * v4 - w2 * u4
            u = u + h6 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u)
            v = v + h6 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        if abs(u) > umax:
            umax = abs(u)
    return w2 * umax / G


def measures(path):
    record_id, dt, a = read_at2(path)
    pga_g, pgv, pgd = peaks(a, dt)
    row = {
        "record_id": record_id,
        "pga_g": pga_g,
        "pgv_m_s": pgv,
        "pgd_m": pgd,
        "arias_m_s": arias(a, dt),
        "cav_m_s": cav(a, dt),
    }
    for name, c in THRESHOLDS:
        row[name] = t_uni(a, dt, c)
    for name, period in PERIODS:
        row[name] = sa_rk4(a, dt, period, DAMPING, SUBSTEPS)
    return row, dt, a


def main():
    check = "--check" in sys.argv[1:]
    columns = ["record_id", "pga_g", "pgv_m_s", "pgd_m", "arias_m_s", "cav_m_s"]
    columns += [n for n, _ in THRESHOLDS] + [n for n, _ in PERIODS]
    rows = []
    for name in RECORDS:
        row, dt, a = measures(RECORDS_DIR / name)
        rows.append(row)
        if check:
            for col, period in PERIODS:
                fine = sa_rk4(a, dt, period, DAMPING, 2 * SUBSTEPS)
                est = abs(row[col] - fine) * 16.0 / 15.0
                print(f"{row['record_id']} {col}: {row[col]!r}  40 substeps {fine!r}  "
                      f"est. rel. error {est / fine:.2e}", file=sys.stderr)
    with open(OUT_CSV, "w", encoding="utf-8", newline="\n") as f:
        f.write(",".join(columns) + "\n")
        for row in rows:
            f.write(",".join(row[c] if c == "record_id" else repr(row[c]) for c in columns) + "\n")
    print(f"wrote {OUT_CSV.relative_to(ROOT)} ({len(rows)} records)", file=sys.stderr)


if __name__ == "__main__":
    main()
