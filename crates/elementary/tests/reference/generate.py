"""Correctly rounded reference values of sin, cos and tanh for tests/reference.rs.

Run with the Python of the test venv, which has mpmath 1.3.0 (tests/python/requirements.txt):
    "$(scripts/venv.sh)" crates/elementary/tests/reference/generate.py
It rewrites sin_cos.txt and tanh.txt: one point a line, the argument and then, for each
function, its value at 300 bits as a double-double (hi = the value rounded once to the
nearest double, lo = the rest rounded to the nearest double), all as f64 bit patterns in hex.
The points: the arguments |x| <= 2^20 closest to a multiple of pi/2 (relative to the
multiple, where the reduction loses most), both sides of the branch points, and
seeded pseudo-random arguments in every range.
"""
import os
import random
import struct
from mpmath import mp, mpf, sin, cos, tanh, pi, ldexp

mp.prec = 300
HERE = os.path.dirname(os.path.abspath(__file__))


def bits(v):
    return struct.unpack("<Q", struct.pack("<d", v))[0]


def f64(b):
    return struct.unpack("<d", struct.pack("<Q", b))[0]


def rnd(v):
    """v rounded once to the nearest double (at 53 bits explicitly; no value here is
    subnormal but some arguments, which are exact)."""
    with mp.workprec(53):
        return float(+v)


def hard_reduction_cases(limit=2**20, keep=64):
    """Doubles nearest k pi/2 for 1 <= k <= limit 2/pi: the `keep` with the smallest
    |x - k pi/2| and the `keep` with the largest k / |x - k pi/2|."""
    scale = 250
    h = int(pi / 2 * 2**scale)
    rows = []
    for k in range(1, int(limit * 2 / float(pi)) + 1):
        v = k * h
        e = v.bit_length() - 1 - scale
        u = 1 << (e - 52 + scale)
        q, rem = divmod(v, u)
        d = min(rem, u - rem)
        m = q if 2 * rem < u else q + 1
        rows.append((d, k, float(ldexp(mpf(m), e - 52))))
    by_abs = sorted(rows)[:keep]
    by_rel = sorted(rows, key=lambda t: -t[1] / t[0])[:keep]
    return sorted({x for _, _, x in by_abs + by_rel})


def dd(v):
    hi = rnd(v)
    return "%016x %016x" % (bits(hi), bits(rnd(v - mpf(hi))))


def main():
    rng = random.Random(20261213)
    xs = hard_reduction_cases()
    xs += [-x for x in xs]
    # quadrant boundaries (odd multiples of pi/4) and their neighbours
    for j in range(1, 16, 2):
        c = float(j * pi / 4)
        b = bits(c)
        xs += [f64(b - 1), c, f64(b + 1)]
    xs += [2.0**-27, f64(bits(2.0**-27) - 1), 1e-300, 5e-324, 2.0**20, f64(bits(2.0**20) - 1)]
    for lo, hi, n in [(0.0, 0.79, 600), (0.79, 4.0, 600), (4.0, 1e3, 400), (1e3, 2.0**20, 400)]:
        xs += [rng.uniform(lo, hi) for _ in range(n)]
    with open(os.path.join(HERE, "sin_cos.txt"), "w") as f:
        for x in xs:
            f.write("%016x %s %s\n" % (bits(x), dd(sin(mpf(x))), dd(cos(mpf(x)))))

    ts = [2.0**-27, f64(bits(2.0**-27) - 1), 0.75, f64(bits(0.75) - 1), 19.0625, f64(bits(19.0625) - 1),
          19.061547465398498, 19.0615, 1e-300, 5e-324]
    for lo, hi, n in [(0.0, 0.75, 1000), (0.75, 2.0, 800), (2.0, 19.0625, 800), (19.0625, 25.0, 100)]:
        ts += [rng.uniform(lo, hi) for _ in range(n)]
    ts += [-t for t in ts[::7]]
    with open(os.path.join(HERE, "tanh.txt"), "w") as f:
        for x in ts:
            f.write("%016x %s\n" % (bits(x), dd(tanh(mpf(x)))))


if __name__ == "__main__":
    main()
