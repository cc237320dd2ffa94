#!/usr/bin/env python3
"""fapkit.cluster on a LocalCluster: a 200-input run on 1 and 2 worker processes (the speed-up),
and the cost of a task against the command line on one small file.

    PYTHONPATH=build/release/python python3 bench/bench_cluster.py [FRAMES] [FAPKIT]
    (FRAMES: frames of each of the 200 streams, default 2000; FAPKIT: the fapkit binary,
    default build/release/bin/fapkit)

Wall-clock seconds, best of 3, with the cluster already started (its start is printed apart),
and the client process's CPU time (its scheduler, the manifest) per task.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import fapkit
from fapkit import cluster
from distributed import Client

INPUTS = 200


def best_of(runs, work, clock=time.perf_counter):
    times = []
    for _ in range(runs):
        start = clock()
        work()
        times.append(clock() - start)
    return min(times)


def streams(folder, count, frames, random):
    os.makedirs(folder, exist_ok=True)
    envelope = np.sin(np.pi * np.arange(frames) / max(1, frames - 1))
    for i in range(count):
        values = np.zeros((frames, 68))
        for fap in (3, 6, 7, 12, 13, 31, 32, 53, 54):
            values[:, fap - 1] = np.round(envelope * random.uniform(50, 200))
        fapkit.write_fap(os.path.join(folder, f"s{i:03}.fap"), values)


def main():
    frames = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    binary = sys.argv[2] if len(sys.argv) > 2 else os.path.join("build", "release", "bin", "fapkit")
    random = np.random.default_rng(7)
    with tempfile.TemporaryDirectory() as scratch:
        corpus = os.path.join(scratch, "streams")
        streams(corpus, INPUTS, frames, random)
        small = os.path.join(scratch, "small")
        streams(small, INPUTS, 10, random)
        print(f"inputs: {INPUTS} streams of {frames} frames (9 FAPs): fap2fdt --all to .npy; {INPUTS} of 10 frames: "
              "fap2fdt (apex)")
        for workers in (1, 2):
            start = time.perf_counter()
            with cluster.local_cluster(workers) as local, Client(local) as client:
                started = time.perf_counter() - start
                out = os.path.join(scratch, f"out{workers}")
                seconds = best_of(3, lambda: cluster.run("fap2fdt", [corpus], out, client=client, progress=False,
                                                         options={"all": True, "format": "npy"}))
                print(f"{workers} worker(s): {seconds:.2f} s for {INPUTS} inputs ({seconds / INPUTS * 1000:.1f} ms a "
                      f"task; cluster start {started:.1f} s)")
                if workers == 1:
                    one = seconds
                    per_task = best_of(3, lambda: cluster.run("fap2fdt", [small], os.path.join(scratch, "outs"),
                                                              client=client, progress=False)) / INPUTS
                    client_cpu = best_of(3, lambda: cluster.run("fap2fdt", [small], os.path.join(scratch, "outs"),
                                                                client=client, progress=False), time.process_time)
                    single = best_of(3, lambda: cluster.run("fap2fdt", [os.path.join(small, "s000.fap")],
                                                            os.path.join(scratch, "one"), client=client, progress=False))
                else:
                    print(f"speed-up on 2 workers: {one / seconds:.2f}x")
        path = os.path.join(small, "s000.fap")
        target = os.path.join(scratch, "cli.fdt")
        cli = best_of(5, lambda: subprocess.run([binary, "fap2fdt", path, "-o", target, "-q"], check=True))
        options = cluster.default_options("fap2fdt")
        cluster.run_one("fap2fdt", path, os.path.join(scratch, "warm.fdt"), options)  # the rig, made once
        work = best_of(5, lambda: cluster.run_one("fap2fdt", path, os.path.join(scratch, "direct.fdt"), options))
        big = os.path.join(corpus, "s000.fap")
        every = {**options, "all": True, "format": "npy"}
        big_work = best_of(3, lambda: cluster.run_one("fap2fdt", big, os.path.join(scratch, "big.npy"), every))
        print(f"one {frames}-frame stream's fap2fdt --all in-process: {big_work * 1000:.1f} ms")
        print(f"one 10-frame stream: the command line {cli * 1000:.1f} ms (a process); the task's work in-process "
              f"{work * 1000:.2f} ms")
        print(f"per task on 1 worker over {INPUTS} such files: {per_task * 1000:.1f} ms, of it cluster overhead "
              f"{(per_task - work) * 1000:.1f} ms (goal < 50 ms)")
        print(f"the client's own CPU (scheduler, manifest) per task: {client_cpu / INPUTS * 1000:.1f} ms")
        print(f"a run of that one file (manifest, submit, result): {single * 1000:.1f} ms")


if __name__ == "__main__":
    main()
