#!/usr/bin/env python3
"""Independent reference for the clutched flexible rocking oscillator (thesis Ch. 5).

Written from the thesis equations, not from the crate:
  * full contact, eq 5.3:   (1 + s_e) u'' + 2 xi_fc w u' + w^2 u = -ag        (s_e = sigma if engaged)
  * uplift about side s (s = +1: the corner x = +B; the upper signs of the thesis) when BOTH
      eq 5.4 holds, i.e. the full-contact base moment exceeds the restoring moment,
          s H (2 xi_fc w u' + w^2 u) > g (B - s u)       (eq 5.4 with eq 5.3 substituted), and
      the rocking-phase equations (5.31-5.32, below) started at theta = theta' = 0 give
      s theta'' > 0 (the base really leaves the ground; with xi_up = 0 < xi_fc eq 5.4 alone starts
      rocking phases that fall straight back -- spec README);
  * rocking phase in the thesis' Lagrangian coordinates (R, beta), eq 5.31-5.32 as printed, with
    the upper/lower signs written as s (spec README: the final forms 5.31-5.32 are right);
    the column damping while uplifted is xi_up (thesis default 0, section 5.2.3);
  * (R, beta) <-> (theta, u) by eq 5.1, x by eq 5.2;
  * clutch, eq 5.43: the inertance acts while x'/x'' > 0 (x of eq 5.2); each sign change of x' or of
    x'' toggles it (both at once leave it unchanged); it is re-evaluated from x' x'' at every uplift
    and impact;
  * VVEL impact at theta = 0, eq 5.56-5.58: theta'_2 = 0, u'_2 = u'_1 + H theta'_1, then full contact
    (with an immediate uplift if the criterion already holds).
Integrator: scipy DOP853 (an 8th-order method, unlike the crate's 5(4)) on each sample interval of
the piecewise-linear record, rtol 1e-12; event functions are scanned on a sub-grid of every
accepted step of the dense output and their sign changes located by brentq to 1e-15 s; all
events within 1e-12 s of the earliest one are applied together (the defect this reference checks
is the loss of a clutch switch that coincides with another event). Peak theta, u and x are taken
at the located zeros of theta', u' and x'; peak |x'' + ag| on the sub-grid refined by a bounded
scalar search.

Cases: the Table 5.1 records shipped with rockfrag (Lucerne LCN260, Rinaldi RRS228, Holtville
Post Office HVP225 for Imperial Valley-06 -- El Centro Diff. Array is not shipped --, Parachute Test
Site PTS225; N. Palm Springs is not shipped), unscaled, first DURATION s, on the oscillator of
Fig 5.15: p = 1 rad/s (spec README reading of "p = 1 Hz"), alpha = 0.15, xi_fc = 0.02, xi_up = 0,
clutched pair sigma = 0.5, omega_n/p in OMEGAS.

Usage: python3 flexible_clutched_reference.py > flexible_table_5_1_clutched.json
(needs numpy and scipy; ~10-60 s per case, 12 cases; optional arguments select records by a
substring, REF_DURATION overrides the 20 s). The committed JSON is this script's output.
"""
import gzip
import json
import math
import os
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

G = 9.80665
HERE = os.path.dirname(os.path.abspath(__file__))
RECORDS = os.path.join(HERE, "..", "..", "..", "..", "catalogue", "data", "records")
CASES = ["RSN879_LANDERS_LCN260", "RSN1063_NORTHR_RRS228", "RSN185_IMPVALL.H_H-HVP225", "RSN723_SUPER.B_B-PTS225"]
OMEGAS = [5.0, 10.0, 20.0]
DURATION = float(os.environ.get("REF_DURATION", "20.0"))
RTOL, ATOL = 1e-12, 1e-15
SAME_INSTANT = 1e-12  # s
SUB = 6  # sub-grid points per accepted step


def read_at2(name):
    with gzip.open(os.path.join(RECORDS, name + ".AT2.gz"), "rt") as f:
        lines = f.read().splitlines()
    up = lines[3].upper()
    dt = float(up.split("DT=")[1].split()[0])
    acc = [float(v) * G for l in lines[4:] for v in l.split()]
    return np.array(acc), dt


class Oscillator:
    def __init__(self, alpha, p, wn, xi_fc, xi_up, sigma, clutched):
        self.r0 = G / p**2
        self.b = self.r0 * math.sin(alpha)
        self.h = self.r0 * math.cos(alpha)
        self.w, self.xi_fc, self.xi_up, self.sigma, self.clutched = wn, xi_fc, xi_up, sigma, clutched
        self.p, self.alpha = p, alpha

    # --- full contact -------------------------------------------------------------------------
    def fc_acc(self, u, ud, ag, se):
        return (-ag - 2 * self.xi_fc * self.w * ud - self.w**2 * u) / (1 + se)

    # --- rocking (R, beta), eq 5.31-5.32 ------------------------------------------------------
    def rock_acc(self, y, ag, s, se):
        r, rd, be, bd = y
        c, sn = math.cos(be), math.sin(be)
        q2 = r * r - self.h * self.h
        q = math.sqrt(q2)
        w = self.w
        # eq 5.31: R'' + se((R'' - R b'^2)c^2 - (2R'b' + R b'')c sn) = A
        A = w * w * r * (self.b / q - 1) - 2 * self.xi_up * w * r * r * rd / q2 + r * bd * bd + s * ag * c - s * G * sn
        # eq 5.32: b'' - (se/R)((R'' - R b'^2) c sn - (2R'b' + R b'') sn^2) = Bq
        Bq = -2 * rd * bd / r - s * G / r * c - s * ag / r * sn
        a11 = 1 + se * c * c
        a12 = -se * r * c * sn
        f1 = A + se * r * bd * bd * c * c + 2 * se * rd * bd * c * sn
        a21 = -se / r * c * sn
        a22 = 1 + se * sn * sn
        f2 = Bq - se * bd * bd * c * sn - 2 * se / r * rd * bd * sn * sn
        det = a11 * a22 - a12 * a21
        return (f1 * a22 - a12 * f2) / det, (a11 * f2 - a21 * f1) / det

    def to_phys(self, y, rdd, bdd, s):
        """(theta, theta', theta'', u, u', x, x', x'') from (R, beta) by eq 5.1-5.2."""
        r, rd, be, bd = y
        h = self.h
        q = math.sqrt(r * r - h * h)
        th = be - s * math.asin(h / r)
        thd = bd + s * h * rd / (r * q)
        thdd = bdd + s * h * (rdd / (r * q) - rd * rd * (q * q + r * r) / (r * r * q**3))
        u = s * (self.b - q)
        ud = -s * r * rd / q
        c, sn = math.cos(be), math.sin(be)
        x = s * (self.b - r * c)
        xd = s * (-rd * c + r * bd * sn)
        xdd = s * (-rdd * c + 2 * rd * bd * sn + r * bdd * sn + r * bd * bd * c)
        return th, thd, thdd, u, ud, x, xd, xdd

    def from_phys(self, th, thd, u, ud, s):
        h = self.h
        q = self.b - s * u
        r = math.sqrt(q * q + h * h)
        rd = -s * ud * q / r
        be = th + s * math.asin(h / r)
        bd = thd - s * h * rd / (r * q)
        return [r, rd, be, bd]

    def uplift_margin(self, u, ud, ag, s, se):
        """min of the two uplift conditions (positive: uplift about side s)."""
        g1 = (s * self.h * (2 * self.xi_fc * self.w * ud + self.w**2 * u) - G * (self.b - s * u)) / (G * self.b)
        y = self.from_phys(0.0, 0.0, u, ud, s)
        rdd, bdd = self.rock_acc(y, ag, s, se)
        thdd = self.to_phys(y, rdd, bdd, s)[2]
        g2 = s * thdd / self.p**2
        return min(g1, g2)


def sgn(v):
    return 1 if v > 0 else (-1 if v < 0 else 0)


def simulate(osc, acc, dt, duration):
    n = min(int(round(duration / dt)) + 1, len(acc))
    acc = acc[:n]
    t_end = (n - 1) * dt

    def ag_on(k):
        a0, a1, t0 = acc[k], acc[k + 1], k * dt
        return lambda t: a0 + (a1 - a0) * (t - t0) / dt

    pk = dict(rot=0.0, u=0.0, drift=0.0, absacc=0.0)
    impacts = switches = uplifts = 0
    rocking, s, engaged = False, 1.0, True
    fc = [0.0, 0.0]
    rb = None
    t, k = 0.0, 0
    refs = None  # reference signs of the event functions at the segment start (None: evaluate)
    guard = 0

    def se_of(e):
        return osc.sigma if e else 0.0

    def clutch_from_state(xd, xdd):
        p = xd * xdd
        return p > 0 or xd == 0 or xdd == 0

    while t < t_end - 1e-13:
        guard += 1
        if guard > 10_000_000:
            raise RuntimeError("stuck")
        while k + 1 < n and (k + 1) * dt <= t + 1e-13:
            k += 1
        if k + 1 >= n:
            break
        ag = ag_on(k)
        t1 = (k + 1) * dt
        se = se_of(engaged)
        if not rocking:
            # immediate uplift?
            a = ag(t)
            for side in (1.0, -1.0):
                if osc.uplift_margin(fc[0], fc[1], a, side, se) > 0:
                    rocking, s = True, side
                    break
            if rocking:
                uplifts += 1
                rb = osc.from_phys(0.0, 0.0, fc[0], fc[1], s)
                if osc.clutched:
                    rdd, bdd = osc.rock_acc(rb, a, s, osc.sigma)
                    ph = osc.to_phys(rb, rdd, bdd, s)
                    engaged = clutch_from_state(ph[6], ph[7])
                refs = None
                continue

            def f(tt, y):
                return [y[1], osc.fc_acc(y[0], y[1], ag(tt), se)]

            def ev(tt, y):
                u, ud = y
                a = ag(tt)
                udd = osc.fc_acc(u, ud, a, se)
                # terminal: uplift+, uplift-, clutch x', clutch x''; peaks: u' (u and x = u)
                return [osc.uplift_margin(u, ud, a, 1.0, se), osc.uplift_margin(u, ud, a, -1.0, se), ud, udd], [ud]

            y0 = list(fc)
        else:
            side = s

            def f(tt, y):
                rdd, bdd = osc.rock_acc(y, ag(tt), side, se)
                return [y[1], rdd, y[3], bdd]

            def ev(tt, y):
                a = ag(tt)
                rdd, bdd = osc.rock_acc(y, a, side, se)
                th, thd, _, u, ud, _, xd, xdd = osc.to_phys(y, rdd, bdd, side)
                # terminal: impact (s theta -> 0), overturning, clutch x', clutch x''; peaks: theta', u', x'
                return [side * th, math.pi / 2 - side * th, xd, xdd], [thd, ud, xd]

            y0 = list(rb)
        sol = solve_ivp(f, (t, t1), y0, method="DOP853", rtol=RTOL, atol=ATOL, dense_output=True)
        grid = []
        ts = sol.t
        for i in range(len(ts) - 1):
            for j in range(SUB):
                grid.append(ts[i] + (ts[i + 1] - ts[i]) * j / SUB)
        grid.append(ts[-1])
        nterm = 4 if osc.clutched else 2
        allowed = [(+1 if not rocking else -1), (+1 if not rocking else -1), 0, 0]  # +1 rising, -1 falling, 0 either

        def term_vals(tt):
            return ev(tt, sol.sol(tt))[0]

        v0, _ = ev(grid[0], sol.sol(grid[0]))
        if refs is None:
            refs = [sgn(v) for v in v0]
            if rocking:
                refs[0] = 1  # leaving theta = 0
        cur = list(refs)
        found = None
        prev_t = grid[0]
        prev_peak = ev(grid[0], sol.sol(grid[0]))[1]
        for tg in grid[1:]:
            yv = sol.sol(tg)
            vt, vp = ev(tg, yv)
            hits = []
            for i in range(nterm):
                ref, val = cur[i], vt[i]
                trig = (allowed[i] == 1 and ref < 0 and val >= 0) or (allowed[i] == -1 and ref > 0 and val <= 0) or (
                    allowed[i] == 0 and ref != 0 and val != 0 and sgn(val) != ref)
                if trig:
                    fi = lambda x, i=i: term_vals(x)[i]
                    lo = prev_t
                    if sgn(fi(lo)) != ref:
                        lo = prev_t  # starts on the surface (e.g. theta = 0 after uplift)
                        for m in range(1, 60):
                            tk = prev_t + (tg - prev_t) * 0.5**m
                            if sgn(fi(tk)) == ref:
                                lo = tk
                                break
                    if sgn(fi(lo)) == ref and sgn(fi(tg)) != ref:
                        r = brentq(fi, lo, tg, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=500)
                    else:
                        r = lo
                    hits.append((r, i, sgn(val) if val != 0 else -ref))
            # peaks (non-terminal): located zeros of theta', u', x'
            tstop = min(h[0] for h in hits) + SAME_INSTANT if hits else tg
            for j in range(len(vp)):
                if prev_peak[j] != 0 and sgn(vp[j]) != sgn(prev_peak[j]) or vp[j] == 0:
                    fj = lambda x, j=j: ev(x, sol.sol(x))[1][j]
                    try:
                        r = brentq(fj, prev_t, tg, xtol=1e-15, maxiter=500) if fj(prev_t) * fj(tg) < 0 else tg
                    except ValueError:
                        r = tg
                    if r <= tstop:
                        record_peaks(osc, pk, sol.sol(r), ag(r), rocking, s, se)
            # |x'' + ag| on the grid, refined around interior maxima
            record_peaks(osc, pk, yv, ag(tg), rocking, s, se)
            if hits:
                found = hits
                break
            for i in range(nterm):
                if vt[i] != 0:
                    cur[i] = sgn(vt[i])
            prev_t, prev_peak = tg, vp
        refine_absacc(osc, pk, sol, ag, grid, rocking, s, se, found)
        if not found:
            t = t1
            y1 = sol.y[:, -1]
            if rocking:
                rb = list(y1)
            else:
                fc = list(y1)
            refs = cur  # forcing continuous at the sample point: keep the reference signs
            continue
        t_first = min(h[0] for h in found)
        group = [h for h in found if h[0] <= t_first + SAME_INSTANT]
        t = max(h[0] for h in group)
        y = list(sol.sol(t))
        fired = {h[1] for h in group}
        # post-event reference signs for the events that fired
        refs = [sgn(v) for v in term_vals(t)]
        for h in group:
            refs[h[1]] = h[2]
        record_peaks(osc, pk, y, ag(t), rocking, s, se)
        if rocking and 1 in fired:
            return dict(pk, overturned=True, impacts=impacts, switches=switches, uplifts=uplifts)
        nsw = len(fired & {2, 3})
        if nsw % 2 == 1:
            engaged = not engaged
            switches += 1
        if rocking:
            rb = y
            if 0 in fired:
                rdd, bdd = osc.rock_acc(rb, ag(t), s, se_of(engaged))
                th, thd, _, u, ud, _, _, _ = osc.to_phys(rb, rdd, bdd, s)
                impacts += 1
                fc = [u, ud + osc.h * thd]  # VVEL, eq 5.58
                rocking = False
                if osc.clutched:
                    e_new = clutch_from_state(fc[1], osc.fc_acc(fc[0], fc[1], ag(t), osc.sigma))
                    switches += e_new != engaged
                    engaged = e_new
                refs = None
        else:
            fc = y
            up = [i for i in (0, 1) if i in fired]
            if up:
                s = 1.0 if up[0] == 0 else -1.0
                rocking = True
                uplifts += 1
                rb = osc.from_phys(0.0, 0.0, fc[0], fc[1], s)
                if osc.clutched:
                    rdd, bdd = osc.rock_acc(rb, ag(t), s, osc.sigma)
                    ph = osc.to_phys(rb, rdd, bdd, s)
                    e_new = clutch_from_state(ph[6], ph[7])
                    switches += e_new != engaged
                    engaged = e_new
                refs = None
    return dict(pk, overturned=False, impacts=impacts, switches=switches, uplifts=uplifts)


def phys(osc, y, a, rocking, s, se):
    if rocking:
        rdd, bdd = osc.rock_acc(y, a, s, se)
        th, thd, thdd, u, ud, x, xd, xdd = osc.to_phys(y, rdd, bdd, s)
        return th, u, x, xdd + a
    u, ud = y
    return 0.0, u, u, osc.fc_acc(u, ud, a, se) + a


def record_peaks(osc, pk, y, a, rocking, s, se):
    th, u, x, aa = phys(osc, y, a, rocking, s, se)
    pk["rot"] = max(pk["rot"], abs(th))
    pk["u"] = max(pk["u"], abs(u))
    pk["drift"] = max(pk["drift"], abs(x) / osc.h)
    pk["absacc"] = max(pk["absacc"], abs(aa) / G)


def refine_absacc(osc, pk, sol, ag, grid, rocking, s, se, found):
    t_stop = min(h[0] for h in found) if found else grid[-1]
    pts = [tg for tg in grid if tg <= t_stop] + [t_stop]
    vals = [abs(phys(osc, sol.sol(tt), ag(tt), rocking, s, se)[3]) for tt in pts]
    for i in range(1, len(pts) - 1):
        if vals[i] >= vals[i - 1] and vals[i] >= vals[i + 1] and vals[i] / G > pk["absacc"] * (1 - 1e-6):
            r = minimize_scalar(lambda tt: -abs(phys(osc, sol.sol(tt), ag(tt), rocking, s, se)[3]), bounds=(pts[i - 1], pts[i + 1]),
                                method="bounded", options=dict(xatol=1e-13))
            pk["absacc"] = max(pk["absacc"], -r.fun / G)
    for v in vals:
        pk["absacc"] = max(pk["absacc"], v / G)


def main():
    out = dict(
        source="stages/rocking/tests/reference/flexible_clutched_reference.py (scipy DOP853, rtol 1e-12, thesis eq 5.1-5.5, 5.31-5.32, 5.43, 5.58)",
        oscillator=dict(frequency_parameter_rad_s=1.0, alpha_rad=0.15, full_contact_damping=0.02, uplifted_damping=0.0,
                        inerter="clutched", sigma=0.5, impact_model="vvel"),
        duration_s=DURATION,
        cases=[],
    )
    only = sys.argv[1:]
    for name in CASES:
        if only and not any(o in name for o in only):
            continue
        acc, dt = read_at2(name)
        for wn in OMEGAS:
            osc = Oscillator(0.15, 1.0, wn, 0.02, 0.0, 0.5, True)
            r = simulate(osc, acc, dt, DURATION)
            case = dict(record=name, omega_n_over_p=wn, peak_rotation_rad=float(r["rot"]), peak_deformation_m=float(r["u"]),
                        peak_drift=float(r["drift"]), peak_abs_acceleration_g=float(r["absacc"]), impacts=int(r["impacts"]),
                        uplifts=int(r["uplifts"]), clutch_switches=int(r["switches"]), overturned=bool(r["overturned"]))
            print(json.dumps(case), file=sys.stderr)
            out["cases"].append(case)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
