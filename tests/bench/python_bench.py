"""Sampling from Python against the C++ batch call, in one process: 65 536 slerp samples through
quatviz.sample (numpy arrays out) and through the same SlerpFrame batch call in C++ (timed in C++).
Prints the best time of each over many runs and their ratio. Usage:
    PYTHONPATH=build/release/python python3 tests/bench/python_bench.py"""
import time

import quatviz

SAMPLES = 65536
REPEATS = 200


def best_python():
    best = float("inf")
    for _ in range(REPEATS):
        start = time.perf_counter()
        s = quatviz.sample("slerp", "quat:1,0,0,0", "quat:0.7648421872844885,0.3865010563693454,0,0.5153347418257939", SAMPLES - 1)
        best = min(best, time.perf_counter() - start)
    assert s.q.shape == (SAMPLES, 4)
    return best


python = best_python()
cpp = quatviz._core._bench_slerp_batch(SAMPLES, REPEATS)
print(f"slerp, {SAMPLES} samples: python {python * 1e3:.3f} ms, C++ batch {cpp * 1e3:.3f} ms, ratio {python / cpp:.2f}")
