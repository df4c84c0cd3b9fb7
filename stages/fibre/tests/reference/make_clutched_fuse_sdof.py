#!/usr/bin/env python3
"""Independent reference for a linear SDOF with a grounded, clutched inerter behind an EPP fuse.

Written from the equations (thesis eq 6.7-6.8, spec item 7, Table 7.9), not from the Rust:

  structure (relative displacement x, mass m, spring k, dashpot c to the ground):
      m x'' + c x' + k x + F = -m a_g(t)
  inerter terminal (relative displacement y, inertance m_r, grounded: not loaded by a_g):
      m_r y'' - F = 0                                   (eq 6.7: force = m_r x relative accel.)
  fuse in series (elastic-perfectly-plastic, stiffness k_f, yield F_y, plastic offset p):
      F = k_f (x - y - p) while |F| <= F_y, else F = +-F_y and p moves (return mapping).

Clutch (eq 6.8), applied on the structure's relative kinematics after every step:
engaged iff x'' x' >= 0.  While disengaged the terminal carries no force: the structure is the
bare SDOF, the fuse is frozen (its offset p is kept).  At every instant the clutch is (or stays)
disengaged, the terminal is put where the fuse is unstressed, moving with the structure:
      y = x - p,  y' = x',  and either
      y'' = x''          ("floor" mode, the default: spec item 7 -- the terminal's velocity and
                          acceleration are reset to floor 1's -- and the thesis' OpenSees model,
                          Listing 6.1, where the inerter DOF is tied to the floor and only its
                          mass is switched), or
      y'' = F / m_r = 0  ("equilibrium" mode: the terminal's own equation of motion with F = 0).
In particular this holds at the instant of re-engagement, so the fuse force is exactly 0 there.

Integration: Newmark average acceleration (gamma = 1/2, beta = 1/4) at constant step dt over the
record's duration; the ground acceleration is the linear interpolation of the samples; the last
step is shortened to end at the record's end.  Engaged steps (2 DOF, piecewise linear) are solved
exactly by cases: an elastic-fuse solve, and if that overstresses the fuse the solve with a
constant fuse force +-F_y (then the fuse offset follows from the new deformation).  Initial state:
at rest, engaged, a_x(0) = -a_g(0), y''(0) = 0.

Output (clutched_fuse_sdof.json next to this script): the parameters and record, switch times
(time at the end of the step after which the clutch changed, and the new state), counts,
peaks of |x|, |x'' + a_g| (absolute acceleration), |F|, the fuse force at every engagement, and
whether/how often the fuse yielded.  Pure Python 3 (no numpy).  Run:
    python3 make_clutched_fuse_sdof.py            # both modes:
      clutched_fuse_sdof.json (floor) and clutched_fuse_sdof_equilibrium.json
"""
import json
import math
import os

# --- parameters (units kN, m, s, t) ---------------------------------------------------------
M = 10.0  # structural mass (t)
K = 4000.0  # spring (kN/m): omega = 20 rad/s
XI = 0.02
C = 2.0 * XI * math.sqrt(K * M)  # dashpot (kN s/m)
MR = 5.0  # inertance (t), sigma = 0.5
KF = 3000.0  # fuse stiffness (kN/m)
FY = 6.0  # fuse yield force (kN)
DT = 1.0e-3  # Newmark step (s)
RDT = 0.01  # record sample interval (s)
N_SAMPLES = 801  # 8 s


def record():
    """A decaying two-frequency ground acceleration (m/s^2): many clutch switches, fuse yields."""
    out = []
    for i in range(N_SAMPLES):
        t = i * RDT
        env = math.exp(-0.25 * t)
        out.append(4.0 * math.sin(2.0 * math.pi * 1.7 * t) * env + 1.5 * math.sin(2.0 * math.pi * 5.3 * t + 0.4) * env)
    out[0] = 0.0
    return out


def ground_at(samples, t):
    """Linear interpolation of the samples at time t (clamped at both ends)."""
    x = t / RDT
    if x <= 0.0:
        return samples[0]
    i = int(math.floor(x))
    if i + 1 >= len(samples):
        return samples[-1]
    w = x - i
    return (1.0 - w) * samples[i] + w * samples[i + 1]


def step_bare(x, v, a, h, ag):
    """One Newmark step of m x'' + c x' + k x = -m ag (linear, exact)."""
    # x1 from: m (4/h^2 (x1-x) - 4/h v - a) + c (2/h (x1-x) - v) + k x1 = -m ag
    lhs = K + 2.0 * C / h + 4.0 * M / (h * h)
    rhs = -M * ag + M * (4.0 / (h * h) * x + 4.0 / h * v + a) + C * (2.0 / h * x + v)
    x1 = rhs / lhs
    v1 = 2.0 / h * (x1 - x) - v
    a1 = 4.0 / (h * h) * (x1 - x) - 4.0 / h * v - a
    return x1, v1, a1


def solve2(a11, a12, a21, a22, b1, b2):
    det = a11 * a22 - a12 * a21
    return (b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det


def step_engaged(x, v, a, y, vy, ay, p, h, ag):
    """One Newmark step of the structure + terminal with the EPP fuse (offset p).

    Returns (x1, v1, a1, y1, vy1, ay1, F1, p1, yielded)."""
    c1, c2 = 4.0 / (h * h), 2.0 / h
    # Newmark: a1 = c1 (x1 - x) - 4/h v - a ; v1 = c2 (x1 - x) - v  (same for y)
    # structure:  M a1 + C v1 + K x1 + F = -M ag
    # terminal:   MR ay1 - F = 0
    bx = -M * ag + M * (c1 * x + 4.0 / h * v + a) + C * (c2 * x + v)
    by = MR * (c1 * y + 4.0 / h * vy + ay)
    kx = M * c1 + C * c2 + K
    ky = MR * c1
    # case 1: elastic fuse, F = KF (x1 - y1 - p)
    x1, y1 = solve2(kx + KF, -KF, -KF, ky + KF, bx + KF * p, by - KF * p)
    f = KF * (x1 - y1 - p)
    p1 = p
    yielded = False
    if abs(f) > FY:
        # case 2: the fuse flows at constant force s FY (s = sign of the elastic trial)
        s = 1.0 if f > 0.0 else -1.0
        f = s * FY
        x1 = (bx - f) / kx
        y1 = (by + f) / ky
        d = x1 - y1
        # consistency: the deformation must exceed the elastic range in the same direction
        assert s * (d - p) >= FY / KF, "inconsistent plastic step"
        p1 = d - s * FY / KF
        yielded = True
    v1 = c2 * (x1 - x) - v
    a1 = c1 * (x1 - x) - 4.0 / h * v - a
    vy1 = c2 * (y1 - y) - vy
    ay1 = c1 * (y1 - y) - 4.0 / h * vy - ay
    return x1, v1, a1, y1, vy1, ay1, f, p1, yielded


def main(mode, filename):
    samples = record()
    duration = RDT * (len(samples) - 1)
    n_steps = max(0, math.ceil(duration / DT - 1e-9))
    ag0 = ground_at(samples, 0.0)
    x, v, a = 0.0, 0.0, -ag0
    y, vy, ay = 0.0, 0.0, 0.0
    p = 0.0
    f = 0.0
    engaged = True
    peak_x, peak_abs_acc, peak_f = 0.0, abs(a + ag0), 0.0
    switches = []
    engagement_forces = []
    yield_steps = 0
    engaged_steps = 0
    for k in range(1, n_steps + 1):
        t0 = (k - 1) * DT
        h = duration - t0 if k == n_steps else DT
        t1 = t0 + h
        ag = ground_at(samples, t1)
        if engaged:
            x, v, a, y, vy, ay, f, p, yielded = step_engaged(x, v, a, y, vy, ay, p, h, ag)
            engaged_steps += 1
            if yielded:
                yield_steps += 1
        else:
            x, v, a = step_bare(x, v, a, h, ag)
        new = a * v >= 0.0  # eq 6.8
        switched = new != engaged
        if switched:
            switches.append({"step": k, "time": t1, "engaged": new})
        stepped_disengaged = not engaged
        engaged = new
        if stepped_disengaged or not engaged:
            # the terminal was free of force during the step (re-engaging now or not), or is
            # released now: it sits where the fuse is unstressed, moving with the structure
            y, vy, ay = x - p, v, (a if mode == "floor" else 0.0)
        # fuse force in the state after the clutch update (0 while disengaged)
        f = KF * (x - y - p) if engaged else 0.0
        if engaged and abs(f) > FY:
            f = math.copysign(FY, f)
        if switched and engaged:
            engagement_forces.append(f)
        peak_x = max(peak_x, abs(x))
        peak_abs_acc = max(peak_abs_acc, abs(a + ground_at(samples, t1)))
        peak_f = max(peak_f, abs(f))
    out = {
        "description": "linear SDOF + grounded clutched inerter behind an EPP fuse, Newmark average acceleration; generated by make_clutched_fuse_sdof.py",
        "terminal_reset": mode,
        "units": {"mass": "t", "stiffness": "kN/m", "damping": "kN s/m", "force": "kN", "length": "m", "time": "s", "acceleration": "m/s^2"},
        "mass": M,
        "stiffness": K,
        "damping": C,
        "inertance": MR,
        "fuse_stiffness": KF,
        "fuse_yield_force": FY,
        "dt": DT,
        "record_dt": RDT,
        "record": samples,
        "steps": n_steps,
        "switches": switches,
        "n_switches": len(switches),
        "n_engagements": sum(1 for s in switches if s["engaged"]),
        "n_disengagements": sum(1 for s in switches if not s["engaged"]),
        "engaged_steps": engaged_steps,
        "fuse_yield_steps": yield_steps,
        "final_fuse_offset": p,
        "max_abs_fuse_force_at_engagement": max((abs(x) for x in engagement_forces), default=0.0),
        "peak_displacement": peak_x,
        "peak_absolute_acceleration": peak_abs_acc,
        "peak_fuse_force": peak_f,
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), filename)
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    print(f"{mode}: steps {n_steps}, switches {len(switches)} ({out['n_engagements']} engagements), fuse yield steps {yield_steps}, "
          f"peaks |x| {peak_x:.6e} m, |a_abs| {peak_abs_acc:.6e} m/s2, |F| {peak_f:.6e} kN, max |F| at engagement {out['max_abs_fuse_force_at_engagement']:.3e}")


if __name__ == "__main__":
    main("floor", "clutched_fuse_sdof.json")
    main("equilibrium", "clutched_fuse_sdof_equilibrium.json")
