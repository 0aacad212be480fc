"""process() on an in-memory trial against the C++ chain alone (docs/performance.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_process.py [N]

The C++ side (_quadwalk.chain_seconds) runs the same stages on the same Trial N times with
no Python in between; the Python side calls quadwalk.process N times and reads the summary
row. Prints both and their ratio (the issue's bound: 1.2).
"""

import os
import sys
import time

import quadwalk

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main(n: int) -> None:
    trial = quadwalk.read_trial(os.path.join(ROOT, "sample_trials", "dog1", "trial_01"))
    dog = quadwalk._quadwalk.load_dog(os.path.join(ROOT, "config", "dogs", "dog1.yaml"))
    quadwalk.process(trial, dog)  # warm
    best_cpp = best_py = float("inf")
    for _ in range(3):
        best_cpp = min(best_cpp, quadwalk._quadwalk.chain_seconds(trial._core, dog, n))
        t0 = time.perf_counter()
        for _ in range(n):
            quadwalk.process(trial, dog).summary
        best_py = min(best_py, time.perf_counter() - t0)
    print(f"C++ chain   {best_cpp / n * 1e3:.3f} ms per trial")
    print(f"process()   {best_py / n * 1e3:.3f} ms per trial")
    print(f"ratio       {best_py / best_cpp:.3f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 200)
