"""The Python overhead of one call over the Rust call (issue: under 50 µs for `modes`).

For `modes` of the M113 A1, Model IV, the time of `trackride.modes(...)` from Python (argument
reading, the GIL released and taken back, the result converted into numpy arrays and
dataclasses) against the same Rust work timed inside the extension (`_rust_modes_seconds`:
the overrides' check, the model, the linear model, the eigen-analysis). Batches of the two
alternate, so that both see the same machine; the overhead is the median of the pairs'
differences, and the difference of the fastest batches is printed beside it. Run with
`python bench/overhead.py`. Prints the figures; asserts nothing (a timing).
"""

import statistics
import time

import trackride
from trackride import _native


def batch_seconds(call, n):
    started = time.perf_counter()
    for _ in range(n):
        call()
    return (time.perf_counter() - started) / n


def main(batches=31, n=200):
    v = trackride.Vehicle.preset("m113a1")
    trackride.modes(v, model="IV")  # warm up
    pairs = []
    for _ in range(batches):
        python_s = batch_seconds(lambda: trackride.modes(v, model="IV"), n)
        rust_s = _native._rust_modes_seconds(v, "IV", n)
        pairs.append((python_s, rust_s))
    overhead = statistics.median(p - r for p, r in pairs)
    fastest = min(p for p, _ in pairs) - min(r for _, r in pairs)
    python_s = statistics.median(p for p, _ in pairs)
    rust_s = statistics.median(r for _, r in pairs)
    print(f"modes, m113a1 Model IV: Python call {python_s * 1e6:.1f} us, Rust work {rust_s * 1e6:.1f} us "
          f"(medians of {batches} alternating batches of {n}); overhead {overhead * 1e6:.1f} us per call "
          f"(median of the differences; fastest batches: {fastest * 1e6:.1f} us)")
    return overhead


if __name__ == "__main__":
    main()
