"""Where to start: fig03's frequency response, swept both ways and
continued, drawn as the S-curve of the paper with matplotlib.

    python examples/s_curve.py [out.png]

The sweeps show what a run-up and a run-down find; continuation adds the
unstable orbits between them, and the folds where the response jumps.
"""

import sys

import matplotlib

matplotlib.use("Agg")  # a file, not a window: this runs over SSH too
import matplotlib.pyplot as plt
import numpy as np

import hypoid


def main(out: str) -> None:
    case = hypoid.load("fig03")
    sweep = case.sweep().to_numpy()  # both sweeps over the preset's grid
    found = case.branches()  # every branch of periodic orbits, stable or not
    branch = found.to_numpy()
    events = found.events.to_numpy()

    fig, ax = plt.subplots(figsize=(8, 5.6))
    for k in np.unique(branch["branch"]):
        on = branch["branch"] == k
        omega, f = branch["omega"][on], branch["f_rms"][on]
        stable = np.array([s is True for s in branch["stable"][on]])
        # solid where stable, dotted where not; a dotted run takes the
        # stable points at its ends, so that the curve has no gaps
        unstable = ~stable
        dotted = unstable | np.append(unstable[1:], False) | np.insert(unstable[:-1], 0, False)
        ax.plot(omega, np.where(stable, f, np.nan), "-", color="k", lw=1.2)
        ax.plot(omega, np.where(dotted, f, np.nan), ":", color="k", lw=1.2)
    for direction, marker in (("up", "^"), ("down", "v")):
        on = sweep["direction"] == direction
        ax.plot(sweep["omega"][on], sweep["f_rms"][on], marker, ms=3, label=f"{direction} sweep")
    folds = events["kind"] == "fold"
    for omega in events["omega"][folds]:
        print(f"fold at omega = {float(omega)!r}")
    ax.set_xlabel("ω (mesh frequency / natural frequency)")
    ax.set_ylabel("F RMS (mesh force)")
    ax.set_title(case.title)
    ax.legend()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "s_curve.png")
