#!/usr/bin/env python3
"""Writes stream.csv: a plausible 10 Hz DCA input stream for `dcabot dca`.

The robot dwells at a sequence of places; each place is one antigen type (a
300 mm grid square and 30 deg heading segment: id = square * 12 + segment,
square = row * 10 + column) and one kind of surroundings:
  danger  near the short pink cylinder: PAMP and sonar danger high, laser safe low
  tall    near the tall pink cylinder: PAMP and danger high, but safe high too
  wall    facing a wall: no PAMP, danger and safe moderate
  open    nothing in range: all signals about zero
Copies per cycle follow the paper's equation 2 for a random speed (slower near
obstacles). A small linear congruential generator keeps the output identical
on every machine and Python version. Usage: python3 make_stream.py > stream.csv
"""

STATE = [20070907]


def rand():
    """Uniform in [0, 1) from a 31-bit LCG (Park-Miller constants)."""
    STATE[0] = (STATE[0] * 48271) % 2147483647
    return STATE[0] / 2147483647.0


def between(lo, hi):
    return lo + (hi - lo) * rand()


# (kind, column, row, segment): the anomalous types are those of kind "danger".
PLACES = [
    ("open", 5, 1, 3), ("wall", 5, 0, 9), ("open", 4, 3, 3), ("danger", 3, 6, 4),
    ("danger", 3, 7, 7), ("open", 5, 5, 0), ("tall", 6, 3, 11), ("wall", 9, 3, 0),
    ("tall", 7, 2, 10), ("open", 5, 6, 4), ("danger", 2, 6, 2), ("wall", 0, 6, 6),
    ("open", 4, 4, 1), ("tall", 6, 3, 11), ("danger", 3, 6, 4), ("wall", 5, 9, 3),
]

SIGNALS = {  # kind: (pamp, danger, safe) ranges
    "danger": ((40, 80), (50, 90), (0, 8)),
    "tall": ((40, 80), (50, 90), (50, 90)),
    "wall": ((0, 0), (20, 60), (30, 70)),
    "open": ((0, 3), (0, 5), (0, 5)),
}


def copies(kind):
    """Equation 2: W = 75(1-|v/vmax|)+1 + 25(1-|w/wmax|)+1, slower near things."""
    v = between(0.0, 0.4) if kind in ("danger", "tall") else between(0.5, 1.0)
    w = between(0.0, 1.0)
    return round(75 * (1 - v) + 1 + 25 * (1 - w) + 1)


def main():
    print("t_s,pamp,danger,safe,antigen,copies")
    cycle = 0
    for _ in range(3):  # a short wait before dead reckoning starts: no antigen
        print(f"{cycle / 10:.1f},0.0,0.0,0.0,,")
        cycle += 1
    for kind, column, row, segment in PLACES:
        antigen = (row * 10 + column) * 12 + segment
        for _ in range(int(between(15, 40))):
            pamp, danger, safe = (round(between(*r), 1) for r in SIGNALS[kind])
            print(f"{cycle / 10:.1f},{pamp},{danger},{safe},{antigen},{copies(kind)}")
            cycle += 1


if __name__ == "__main__":
    main()
