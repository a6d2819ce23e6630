#!/usr/bin/python3
"""The Python module's overhead over the C++ call it wraps (issue 19: under 5% on a 1,800-frame
clip). The same array (1,800 frames x 17 points x 3, float32, saved as .npy) goes to
bench_array_denoise (the C++ `denoise_keypoint_array`, Google Benchmark) and to `mdn.denoise`
(float32: converted once; float64: read in place); a motion clip ($MDN_BENCH_CLIP or the CMU take
given) goes to the C++ `denoise_clip` and to `mdn.denoise(clip)`, each with its default method.
One thread everywhere (OPENBLAS_NUM_THREADS=1, LibTorch's one intra-op thread). Prints a
markdown table. Usage: python_overhead.py BENCH_BINARY [CLIP] [REPEATS]  (PYTHONPATH: the module)"""
import json, os, subprocess, sys, tempfile, time
import numpy as np
import mdn

bench = sys.argv[1]
clip_path = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else ""
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 20
os.environ["OPENBLAS_NUM_THREADS"] = "1"

rng = np.random.default_rng(1)
t = np.arange(1800)[:, None, None] / 30.0
k = np.arange(17)[None, :, None]
c = np.arange(3)[None, None, :]
a32 = (100.0 * k + 300.0 * np.sin(2 * t + 0.3 * k + c) + rng.normal(0, 8, (1800, 17, 3))).astype(np.float32)
a64 = a32.astype(np.float64)
npy = os.path.join(tempfile.mkdtemp(), "points.npy")
np.save(npy, a32)

env = dict(os.environ, MDN_BENCH_NPY=npy, MDN_BENCH_CLIP=clip_path)
out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_repetitions=%d" % max(3, repeats // 4),
                      "--benchmark_report_aggregates_only=true"], env=env, capture_output=True, text=True, check=True).stdout
cpp = {}
for b in json.loads(out)["benchmarks"]:
    if b.get("aggregate_name") == "median" and "error_occurred" not in b:
        cpp[b["run_name"]] = b["real_time"]  # ms


def median_ms(f):
    f()  # warm: the method's model loads once, as in the C++ benchmark
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append((time.perf_counter() - t0) * 1000)
    return float(np.median(times))


rows = []
for name, spec in [("gaussian", "gaussian:sigma=1.75"), ("savgol", "savgol"), ("laplacian", "laplacian:lambda=0.5")]:
    c_ms = cpp["keypoint_array/" + name]
    p64 = median_ms(lambda: mdn.denoise(a64, method=spec, fps=30))
    p32 = median_ms(lambda: mdn.denoise(a32, method=spec, fps=30))
    rows.append((f"keypoints 1800x17x3, {spec}", c_ms, p64, p32))
if clip_path and "clip_default" in cpp:
    clip = mdn.read(clip_path)
    p = median_ms(lambda: mdn.denoise(clip))
    rows.append((f"clip {os.path.basename(clip_path)} ({clip.frames} frames), {mdn.default_method(clip)}", cpp["clip_default"], p, float("nan")))

print("| call | C++ ms | Python ms (float64 / clip) | overhead | Python ms (float32) | overhead |")
print("|---|---|---|---|---|---|")
for name, c_ms, p64, p32 in rows:
    o32 = "" if p32 != p32 else f"{p32:.3f} | {100 * (p32 / c_ms - 1):+.1f}%"
    print(f"| {name} | {c_ms:.3f} | {p64:.3f} | {100 * (p64 / c_ms - 1):+.1f}% | {o32 or '- | -'} |")
