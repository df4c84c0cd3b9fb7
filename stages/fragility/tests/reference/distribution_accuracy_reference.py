#!/usr/bin/env python3
"""50-digit mpmath reference values for the accuracy test of the standard
normal functions of rockfrag-fragility against statrs
(tests/test_distribution_accuracy_vs_statrs.rs), computed independently of
the crate (mpmath 1.3, mp.dps = 50).

Run:  python3 distribution_accuracy_reference.py > distribution_accuracy_reference.json

Every value is printed with 25 significant digits, so that parsing it as an
f64 gives the correctly rounded double of the exact value.

* cdf:       Phi(z) = erfc(-z/sqrt 2)/2 on z = -37.5 .. 8 (step 0.125) plus
             the switch points +-1.5 and -1.96.
* ln_cdf:    ln Phi(z) on z = -1000 .. 8 (a log-spaced lower tail and the
             cdf grid).
* mills:     inverse Mills ratio phi(z)/Phi(z) on the ln_cdf grid.
* pdf:       phi(z) and ln phi(z) on z = -37.5 .. 37.5 (step 0.125).
* quantile:  Phi^-1(p) for p = 10^-k, k = 1..300 (and 2.5*10^-k), and
             p = 0.01 .. 0.99 (step 0.01), by mpmath findroot on ln Phi(x) = ln p.
* binomial:  ln of the binomial pmf C(n,z) p^z (1-p)^(n-z), p = Phi(u),
             for (n, z, u) cases including far-tail u.
"""
import json

import mpmath as mp

mp.mp.dps = 50


def s(x):
    """25 significant digits (enough for a correctly rounded f64)."""
    return mp.nstr(x, 25)


def phi_cdf(z):
    return mp.erfc(-z / mp.sqrt(2)) / 2


def phi_pdf(z):
    return mp.exp(-z * z / 2) / mp.sqrt(2 * mp.pi)


def grid(a, b, h):
    out, k = [], 0
    while True:
        z = mp.mpf(a) + k * mp.mpf(h)
        if z > b:
            return out
        out.append(z)
        k += 1


cdf_z = grid(-37.5, 8, 0.125) + [mp.mpf("-1.96"), mp.mpf("1.96")]
# Every argument is the exact value of an f64 (the test evaluates at the same double).
cdf_z = [mp.mpf(z) for z in sorted(set(float(z) for z in cdf_z))]
tail_z = [-mp.mpf(10) ** (mp.mpf(k) / 4) for k in range(6, 13)]  # -31.6 .. -1000
ln_z = [mp.mpf(z) for z in sorted(set(float(z) for z in tail_z + cdf_z))]
pdf_z = grid(-37.5, 37.5, 0.125)

ps = []
for k in range(1, 301):
    ps.append(mp.mpf(10) ** -k)
    ps.append(mp.mpf("2.5") * mp.mpf(10) ** -k)
ps += [mp.mpf(j) / 100 for j in range(1, 100)]
ps = sorted(set(float(p) for p in ps))


def quantile(p):
    p = mp.mpf(p)  # the exact value of the f64 p
    if p == mp.mpf("0.5"):
        return mp.mpf(0)
    x0 = mp.sqrt(-2 * mp.log(p)) * (-1 if p < 0.5 else 1) if abs(p - 0.5) > 0.1 else (p - 0.5) * mp.sqrt(2 * mp.pi)
    # On ln Phi, so that the stopping test is relative however small p is.
    return mp.findroot(lambda x: mp.log(phi_cdf(x)) - mp.log(p), x0, tol=mp.mpf(10) ** -45)


binom_cases = [
    (10, 3, "0.3"), (10, 0, "-1.2"), (10, 10, "2.1"), (40, 17, "-0.05"),
    (7, 2, "-6"), (7, 5, "6"), (5, 1, "-20"), (5, 4, "9"), (12, 6, "-40"),
]


def binom_ln_pmf(n, z, u):
    u = mp.mpf(float(u))  # the f64 the test uses
    p = phi_cdf(u)
    q = phi_cdf(-u)
    return mp.log(mp.binomial(n, z)) + z * mp.log(p) + (n - z) * mp.log(q)


out = {
    "cdf": {"z": [float(z) for z in cdf_z], "value": [s(phi_cdf(z)) for z in cdf_z]},
    "ln_cdf": {
        "z": [float(z) for z in ln_z],
        "value": [s(mp.log(phi_cdf(z))) for z in ln_z],
    },
    "mills": {
        "z": [float(z) for z in ln_z],
        "value": [s(phi_pdf(z) / phi_cdf(z)) for z in ln_z],
    },
    "pdf": {
        "z": [float(z) for z in pdf_z],
        "value": [s(phi_pdf(z)) for z in pdf_z],
        "ln_value": [s(-z * z / 2 - mp.log(mp.sqrt(2 * mp.pi))) for z in pdf_z],
    },
    "quantile": {"p": [repr(p) for p in ps], "value": [s(quantile(p)) for p in ps]},
    "binomial": {
        "n": [c[0] for c in binom_cases],
        "z": [c[1] for c in binom_cases],
        "u": [float(c[2]) for c in binom_cases],
        "ln_pmf": [s(binom_ln_pmf(*c)) for c in binom_cases],
    },
}
print(json.dumps(out, separators=(",", ":")))
