#!/usr/bin/env python3
"""Reading a generated stream into numpy through the Python module, against the C++ streaming
reader on the same file in the same process, and FAP -> FDT on every frame from numpy.

    PYTHONPATH=build/release/python python3 bench/bench_python.py [FRAMES]   (default 1,000,000)

Prints one line per measurement: CPU seconds of this process (best of 3; the work is single-
threaded, so other load on the machine does not count), the ratio to the C++ reader, frames/s.
"""
import os
import sys
import tempfile
import time

import numpy as np

import fapkit


def best_of(runs, work):
    times = []
    for _ in range(runs):
        start = time.process_time()
        work()
        times.append(time.process_time() - start)
    return min(times)


def main():
    frames = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    random = np.random.default_rng(42)
    values = random.integers(-400, 400, size=(frames, 68)).astype(np.float64)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "generated.fap")
        fapkit.write_fap(path, values)
        size = os.path.getsize(path)
        cpp = best_of(3, lambda: fapkit._fapkit._stream_frames(path))
        numpy_read = best_of(3, lambda: fapkit.read_fap(path))
    print(f"file: {frames} frames, FAPs 3-68 in every frame, {size / 1e6:.0f} MB")
    print(f"C++ streaming reader: {cpp:.3f} s, {size / cpp / 1e6:.0f} MB/s")
    print(f"fapkit.read_fap into numpy: {numpy_read:.3f} s = {numpy_read / cpp:.2f}x the C++ reader (target 1.2x)")
    mask = np.ones_like(values, dtype=bool)
    mask[:, :2] = False
    rig = fapkit.default_rig()
    rig.fap_to_fdt(values[:1000], mask[:1000])  # factorise once
    convert = best_of(3, lambda: rig.fap_to_fdt(values, mask))
    print(f"fapkit.fap_to_fdt on every frame from numpy, into a new array: {convert:.3f} s, "
          f"{frames / convert / 1e6:.2f}M frames/s on one core")
    out = np.empty((frames, 16, 12))
    reused = best_of(3, lambda: rig.fap_to_fdt(values, mask, out=out))
    print(f"  into a reused array (out=): {reused:.3f} s, {frames / reused / 1e6:.2f}M frames/s on one core "
          "(target 1M; the difference is the kernel clearing fresh pages for 1.5 kB of output per frame)")


if __name__ == "__main__":
    main()
