#!/usr/bin/python3
"""Asserts that two runs ended in the same state bit for bit: the checkpoints' û, AB2 history,
time and step, and the .t files (except timesteps_info.t, which holds wall times).
Usage: compare_runs.py CHECKPOINT_A CHECKPOINT_B RUN_DIR_A RUN_DIR_B"""
import glob
import os
import sys

import h5py
import numpy as np

a, b, dir_a, dir_b = sys.argv[1:5]
failures = []
with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
    for name in ["uhat_x", "uhat_y", "uhat_z", "nhat_prev_x", "nhat_prev_y", "nhat_prev_z"]:
        if not np.array_equal(fa[name][...], fb[name][...]):
            diff = np.max(np.abs(fa[name][...] - fb[name][...]))
            failures.append(f"{name} differs (max |diff| {diff:.3e})")
    for attr in ["time", "step", "last_dt"]:
        if fa.attrs[attr][0] != fb.attrs[attr][0]:
            failures.append(f"{attr}: {fa.attrs[attr][0]!r} vs {fb.attrs[attr][0]!r}")
    # Each term's own state (penalization history, a free body's STATE and AB2 history).
    layers_a, layers_b = dict(fa["layers"].attrs), dict(fb["layers"].attrs)
    if sorted(layers_a) != sorted(layers_b):
        failures.append(f"layers: {sorted(layers_a)} vs {sorted(layers_b)}")
    for name in layers_a:
        if name in layers_b and not np.array_equal(layers_a[name], layers_b[name]):
            failures.append(f"layers/{name} differs")
# Every .t file of run A (several insects write theirs per insect), except the wall times.
all_series = sorted(os.path.basename(p) for p in glob.glob(f"{dir_a}/*.t") if not p.endswith("timesteps_info.t"))
if not all_series:
    failures.append(f"no .t files in {dir_a}")
for series in all_series:
    if not os.path.exists(f"{dir_b}/{series}"):
        failures.append(f"{series} missing in {dir_b}")
        continue
    with open(f"{dir_a}/{series}") as fa, open(f"{dir_b}/{series}") as fb:
        la, lb = fa.read().splitlines(), fb.read().splitlines()
    if la != lb:
        failures.append(f"{series}: {len(la)} vs {len(lb)} lines, first difference at line "
                        f"{next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y), min(len(la), len(lb)))}")
for f in failures:
    print("FAIL:", f)
print(f"compare {a} vs {b}: {'identical' if not failures else 'DIFFERENT'}")
sys.exit(1 if failures else 0)
