"""FLUSI's key values of a field (src/postprocessing/keyvalues.f90): max, min, mean, mean of the
square and Q = mean((x + y + z) f) with x = ix xl/nx etc., and its compare_key.f90 error (relative,
absolute where |ref| < 1e-7). Shared by the regression scripts in this folder."""
import h5py
import numpy as np


def key_values(path, name):
    with h5py.File(path) as f:
        d = f[name][...].astype(np.float64)  # (nz, ny, nx)
        L = f[name].attrs["domain_size"]
    nz, ny, nx = d.shape
    z, y, x = np.meshgrid(np.arange(nz) * L[2] / nz, np.arange(ny) * L[1] / ny, np.arange(nx) * L[0] / nx,
                          indexing="ij")
    return np.array([d.max(), d.min(), d.mean(), (d * d).mean(), ((x + y + z) * d).mean()])


def reference(path):
    """The five key values of a FLUSI .ref file (its first number is the time)."""
    return np.loadtxt(path)[1:]


def key_errors(mine, ref):
    diff = np.abs(mine - ref)
    return np.where(np.abs(ref) < 1e-7, diff, diff / np.maximum(np.abs(ref), 1e-300))


def series_errors(mine, ref, groups):
    """Both measures of a FLUSI regression for one .t file, rows already matched (same shape,
    column 0 the time): FLUSI's rule (relative error where |ref| > 1e-4 and |diff| > 1e-7), and
    the scaled error per column group (max |diff| / max |ref| over its rows and columns; a group
    whose scale is below 1e-10, zero on both sides, is left out)."""
    diff = np.abs(mine - ref)[:, 1:]
    ref_abs = np.abs(ref)[:, 1:]
    judged = (ref_abs > 1e-4) & (diff > 1e-7)
    rel = np.where(judged, diff / np.maximum(ref_abs, 1e-300), 0.0)
    scaled = 0.0
    for group in groups:
        cols = [c - 1 for c in group]
        scale = ref_abs[:, cols].max()
        if scale > 1e-10:
            scaled = max(scaled, diff[:, cols].max() / scale)
    i, j = np.unravel_index(rel.argmax(), rel.shape)
    return {"flusi_rule_max_rel_error": float(rel.max()), "values_over_1e-4": int((rel > 1e-4).sum()),
            "values_judged": int(judged.sum()), "scaled_error": float(scaled),
            "worst_at": {"time": float(ref[i, 0]), "column": int(j + 2), "ref": float(ref[i, j + 1]),
                         "mine": float(mine[i, j + 1])}}


def field_errors(mine, ref):
    """Both measures for a field's five key values (scaled by the field's max |value|)."""
    diff, rel = np.abs(mine - ref), key_errors(mine, ref)
    scale = max(abs(ref[0]), abs(ref[1]))
    return {"flusi_rule_max_rel_error": float(rel.max()), "values_over_1e-4": int((rel > 1e-4).sum()),
            "values_judged": 5, "scaled_error": float(diff.max() / scale) if scale > 1e-10 else 0.0,
            "worst_key": ["max", "min", "mean", "mean_sq", "Q"][int(rel.argmax())]}


def finish(summary, out, problems, scaled_max, label):
    """Writes the JSON summary, prints the verdict lines and returns the exit code: failure for
    any problem (a missing file or row, row times that differ) or a scaled error above 1e-4."""
    import json
    summary["problems"] = problems
    with open(out, "w") as f:
        json.dump(summary, f, indent=1)
    print(f"{label}; wrote {out}")
    for p in problems:
        print("FAIL", p)
    if scaled_max > 1e-4:
        print(f"FAIL: scaled error {scaled_max:.3e} above 1e-4")
    return 1 if problems or scaled_max > 1e-4 else 0
