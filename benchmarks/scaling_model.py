#!/usr/bin/python3
"""The scaling model of docs/results/performance.md for the paper grid, 1152 x 768 x 768 in 6 x 4 x 4 R.

Inputs are this machine's measurements (benchmarks/RESULTS.md) and a stated network model; the
output is the Markdown of docs/results/performance.md's tables. Every assumption is a named argument.
Usage: /usr/bin/python3 benchmarks/scaling_model.py [--core-s-per-pt-step X] [--bytes-per-pt B] ...
"""
import argparse
import math

p = argparse.ArgumentParser(description=__doc__)
p.add_argument("--core-s-per-pt-step", type=float, required=True,
               help="measured: tunnel bee step x cores / points, on the coarse grid")
p.add_argument("--measured-points", type=float, default=192 * 128 * 128, help="grid of that measurement")
p.add_argument("--fft-share", type=float, default=0.75, help="share of the step that scales as log N (the transforms)")
p.add_argument("--bytes-per-pt", type=float, required=True, help="measured peak RSS per point of a rank's slab, less the base")
p.add_argument("--base-mb", type=float, default=23.0, help="measured RSS of a rank before any field (MPI, libraries)")
p.add_argument("--beta-gbs", type=float, default=12.5, help="network injection bandwidth per node, GB/s (100 Gb/s)")
p.add_argument("--alpha-us", type=float, default=2.0, help="latency per message, microseconds")
p.add_argument("--cores-per-node", type=int, default=128)
p.add_argument("--cfl", type=float, default=0.1, help="the paper's CFL is not recorded; FLUSI's default")
p.add_argument("--umax", type=float, default=7.2, help="max|u| in R f (measured at R/32)")
p.add_argument("--free-over-tethered", type=float, default=1.2, help="measured step ratio (1.11-1.26)")
a = p.parse_args()

nx, ny, nz = 1152, 768, 768
N = nx * ny * nz
nk = nx // 2 + 1
def kept(n):  # largest |m| the 2/3 rule keeps, as ops::dealias_box
    t = (2.0 / 3.0) * (n / 2 - 1)
    m = 0
    while m + 1 <= n // 2 and ((m + 1) / t) ** 2 < 1.0:
        m += 1
    return m
K, my = kept(nx) + 1, kept(ny)
rows = 2 * my + 1
sponge = nx // 8  # the outlet sponge: 0.75 R of 6 R, as in the coarse case
per_transform = rows * nz * K * 16  # bytes through the pruned transpose, whole grid
# The sponge's band transform sends the source rows (k_y >= 0) of its layer, then the sums of
# their mirror rows (k_y < 0): 3 components of each mode inside the 2/3 ellipse.
t_x, t_y, t_z = ((2.0 / 3.0) * (n / 2 - 1) for n in (nx, ny, nz))
mirror_modes = 0
for m in range(1, my + 1):
    for mz in range(-kept(nz), kept(nz) + 1):
        rest = 1.0 - (m / t_y) ** 2 - (mz / t_z) ** 2
        if rest > 0.0:
            k = min(K, math.ceil(t_x * math.sqrt(rest)))
            while k > 0 and (k - 1) ** 2 / t_x ** 2 >= rest:  # (k/t)^2 < rest, as the mask's test
                k -= 1
            mirror_modes += k
band = 3 * (my + 1) * nz * sponge * 16 + 3 * mirror_modes * 16
step_bytes = 9 * per_transform + band
plain_step_bytes = 12 * ny * nz * nk * 16  # FFTW-MPI transposed: one global transpose per transform (9 + sponge's 3)

scale = a.fft_share * math.log2(N) / math.log2(a.measured_points) + (1 - a.fft_share)
c_pt = a.core_s_per_pt_step * scale
core_s_step = c_pt * N
dx = 6.0 / nx
steps_per_beat = a.umax / (a.cfl * dx)

print(f"grid {nx} x {ny} x {nz} = {N:.4g} points; pruned box kx < {K}, |m_y|, |m_z| <= {my} ({rows} rows)")
print(f"slab limit: at most {min(ny, nz)} ranks (one z plane and one y row each); divisors: 256, 384, 768")
print(f"transpose volume per step: pruned {step_bytes / 1e9:.1f} GB (9 x {per_transform / 1e9:.2f} GB + sponge band "
      f"{band / 1e9:.2f} GB), unpruned FFTW-MPI {plain_step_bytes / 1e9:.1f} GB")
print(f"compute: {a.core_s_per_pt_step:.3g} core-s per point-step measured, x {scale:.2f} for log N: "
      f"{c_pt:.3g}, so {core_s_step:.1f} core-s per step")
print(f"steps per beat: max|u| / (CFL dx) = {a.umax} / ({a.cfl} x {dx:.5f}) = {steps_per_beat:.0f}")
print()
print("| ranks x threads | nodes | memory per rank | compute ms/step | network ms/step | step ms | 6-beat tethered run: wall h, core-h | 8-beat free run: wall h, core-h |")
print("|---|---|---|---|---|---|---|---|")
for ranks, threads in [(256, 1), (768, 1), (768, 2), (768, 4), (768, 8)]:
    cores = ranks * threads
    per_node = a.cores_per_node // threads  # ranks per node
    nodes = math.ceil(cores / a.cores_per_node)
    mem = a.base_mb + a.bytes_per_pt * N / ranks / 1e6
    comp = core_s_step / cores
    off_node = 1.0 - min(per_node, ranks) / ranks
    v_node = step_bytes * min(per_node, ranks) / ranks * off_node
    net = v_node / (a.beta_gbs * 1e9) + 10 * (ranks - 1) * a.alpha_us * 1e-6
    step = comp + net  # no overlap of computation and communication
    t_run = 6 * steps_per_beat * step / 3600
    f_run = 8 * steps_per_beat * step * a.free_over_tethered / 3600
    print(f"| {ranks} x {threads} | {nodes} | {mem:.0f} MB | {1e3 * comp:.0f} | {1e3 * net:.0f} | {1e3 * step:.0f} | "
          f"{t_run:.1f} h, {t_run * cores:.0f} | {f_run:.1f} h, {f_run * cores:.0f} |")
print()
tethered, free = 60, 49
print(f"campaign (Table I: {tethered} tethered realizations, {free} free, each with its own run), at 768 x 4:")
cores = 768 * 4
per_node = a.cores_per_node // 4
step = core_s_step / cores + step_bytes * per_node / 768 * (1 - per_node / 768) / (a.beta_gbs * 1e9) + 10 * 767 * a.alpha_us * 1e-6
t_ch = 6 * steps_per_beat * step * cores / 3600
f_ch = 8 * steps_per_beat * step * a.free_over_tethered * cores / 3600
print(f"  {tethered} x {t_ch:.0f} + {free} x {f_ch:.0f} = {(tethered * t_ch + free * f_ch) / 1e6:.2f} M core-hours "
      f"(compute alone: {(tethered * 6 + free * 8 * a.free_over_tethered) * steps_per_beat * core_s_step / 3600 / 1e6:.2f} M)")
