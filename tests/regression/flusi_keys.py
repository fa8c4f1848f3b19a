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
