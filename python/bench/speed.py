"""The Python package's speed targets (BENCHMARKS.md), measured in one run:

    python python/bench/speed.py [--rounds 5] [--hypoid target/release/hypoid]

1. `import hypoid` in a fresh interpreter.
2. The 722-point table1-heavy sweep to numpy in a warm interpreter, against
   `hypoid bench`'s in-process sweep of the same grid, the two interleaved
   round by round so that a change in the host's speed falls on both.
3. Two sweeps on two Python threads against one (each `direction="up"`, one
   thread's worth of work).
Each figure is the best of its round's repeats; the rounds' spread shows the
host's noise.
"""

import argparse
import re
import statistics
import subprocess
import sys
import threading
import time

import hypoid

GRID = (0.2, 2.0, 0.005)


def best(f, n):
    out = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return min(out)


def rust_sweep(exe, n):
    text = subprocess.run(
        [exe, "bench", "--preset", "table1-heavy", "--step", "0.005", "--repeat", str(n)],
        capture_output=True, text=True, check=True,
    ).stdout
    return float(re.search(r"wall \(best of \d+\) ([0-9.]+) s", text).group(1))


def import_time():
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import hypoid"], check=True)
    whole = time.perf_counter() - t
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    return whole - (time.perf_counter() - t)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--hypoid", default="target/release/hypoid")
    a = ap.parse_args()
    case = hypoid.load("table1-heavy")
    sweep = lambda: case.sweep(omega=GRID).to_numpy()
    up = lambda: case.sweep(omega=GRID, direction="up").to_numpy()

    def two():
        ts = [threading.Thread(target=up) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    sweep()  # warm
    imports, ratios, pairs = [], [], []
    for r in range(a.rounds):
        imports.append(import_time())
        rust = rust_sweep(a.hypoid, a.repeat)
        py = best(sweep, a.repeat)
        pairs.append((py, rust))
        one = best(up, a.repeat)
        ratios.append(best(two, a.repeat) / one)
        print(
            f"round {r + 1}: import {imports[-1] * 1e3:.1f} ms; sweep python {py:.4f} s, "
            f"rust {rust:.4f} s ({(py / rust - 1) * 100:+.1f} %); two threads {ratios[-1]:.2f}× one"
        )
    rel = [p / r - 1 for p, r in pairs]
    print(
        f"median: import {statistics.median(imports) * 1e3:.1f} ms; "
        f"sweep {statistics.median(rel) * 100:+.1f} % of rust; "
        f"two threads {statistics.median(ratios):.2f}× one"
    )


if __name__ == "__main__":
    main()
