#!/usr/bin/python3
"""The Python module's overhead over the C++ call it wraps (issue 19: under 5% on a 1,800-frame
clip), in one process: each call through `mdn.denoise` against the same C++ work called through
libmdn.so with ctypes (the C API is a checked pass-through; ctypes adds microseconds), the two
interleaved, each timed `repeats` times, medians compared. Keypoints: 1,800 frames x 17 points
x 3 (coco-17) as float64 (read in place) and float32 (converted once, by the C++ call in both); clips: each file given,
with its default method. One thread (OPENBLAS_NUM_THREADS=1; LibTorch's one intra-op thread).
Prints a markdown table. Usage: python_overhead.py LIBMDN_SO [CLIP...] (PYTHONPATH: the module;
$MDN_BENCH_REPEATS, default 20)"""
import ctypes, os, sys, time
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np
import mdn

lib = ctypes.CDLL(sys.argv[1])
clips = sys.argv[2:]
repeats = int(os.environ.get("MDN_BENCH_REPEATS", "20"))
P = ctypes.POINTER
lib.mdn_library_open.argtypes = [ctypes.c_char_p, P(ctypes.c_void_p)]
lib.mdn_denoiser_create.argtypes = [ctypes.c_void_p, ctypes.c_char_p, P(ctypes.c_void_p)]
lib.mdn_denoise_keypoints.argtypes = [ctypes.c_void_p, P(ctypes.c_double), P(ctypes.c_double), ctypes.c_int, ctypes.c_int,
                                      ctypes.c_int, ctypes.c_double, ctypes.c_char_p]
lib.mdn_denoise_keypoints_float.argtypes = [ctypes.c_void_p, P(ctypes.c_float), P(ctypes.c_double), ctypes.c_int, ctypes.c_int,
                                            ctypes.c_int, ctypes.c_double, ctypes.c_char_p]
lib.mdn_clip_read.argtypes = [ctypes.c_char_p, P(ctypes.c_void_p)]
lib.mdn_denoise_clip.argtypes = [ctypes.c_void_p, ctypes.c_void_p, P(ctypes.c_void_p)]
lib.mdn_clip_free.argtypes = [ctypes.c_void_p]
lib.mdn_last_error.restype = ctypes.c_char_p
handle = ctypes.c_void_p()
assert lib.mdn_library_open(None, ctypes.byref(handle)) == 0, lib.mdn_last_error()


def denoiser(spec):
    d = ctypes.c_void_p()
    assert lib.mdn_denoiser_create(handle, spec.encode(), ctypes.byref(d)) == 0, lib.mdn_last_error()
    return d


def interleaved(cpp, py):
    cpp(), py()  # warm: models load once
    tc, tp = [], []
    for _ in range(repeats):
        for f, ts in ((cpp, tc), (py, tp)):
            t0 = time.perf_counter()
            f()
            ts.append((time.perf_counter() - t0) * 1000)
    return float(np.median(tc)), float(np.median(tp))


rng = np.random.default_rng(1)
t = np.arange(1800)[:, None, None] / 30.0
k = np.arange(17)[None, :, None]
c = np.arange(3)[None, None, :]
a64 = 100.0 * k + 300.0 * np.sin(2 * t + 0.3 * k + c) + rng.normal(0, 8, (1800, 17, 3))
a32 = a64.astype(np.float32)
out = np.empty_like(a64)
dp = ctypes.POINTER(ctypes.c_double)

rows = []
for spec in ["gaussian:sigma=1.75", "savgol", "laplacian:lambda=0.5"]:
    d = denoiser(spec)
    fp = ctypes.POINTER(ctypes.c_float)
    calls = {"float64": lambda: lib.mdn_denoise_keypoints(d, a64.ctypes.data_as(dp), out.ctypes.data_as(dp), 1800, 17, 3, 30.0, b"coco-17"),
             "float32": lambda: lib.mdn_denoise_keypoints_float(d, a32.ctypes.data_as(fp), out.ctypes.data_as(dp), 1800, 17, 3, 30.0, b"coco-17")}
    for name, arr in (("float64", a64), ("float32", a32)):
        cpp = calls[name]
        c_ms, p_ms = interleaved(cpp, lambda: mdn.denoise(arr, method=spec, fps=30, layout="coco-17"))
        rows.append((f"keypoints 1800 x 17 x 3 {name}, {spec}", c_ms, p_ms))
        if name == "float64":  # into a given array, as the C++ call writes into its caller's
            into = np.empty_like(a64)
            c_ms, p_ms = interleaved(cpp, lambda: mdn.denoise(arr, method=spec, fps=30, layout="coco-17", out=into))
            rows.append((f"keypoints 1800 x 17 x 3 float64 out=, {spec}", c_ms, p_ms))
for path in clips:
    clip = mdn.read(path)
    spec = mdn.default_method(clip)
    d = denoiser(spec)
    h = ctypes.c_void_p()
    assert lib.mdn_clip_read(path.encode(), ctypes.byref(h)) == 0, lib.mdn_last_error()

    def cpp_clip():
        o = ctypes.c_void_p()
        assert lib.mdn_denoise_clip(d, h, ctypes.byref(o)) == 0, lib.mdn_last_error()
        lib.mdn_clip_free(o)

    c_ms, p_ms = interleaved(cpp_clip, lambda: mdn.denoise(clip, method=spec))
    rows.append((f"clip {os.path.basename(path)} ({clip.frames} frames at {clip.fps:g} fps), {spec}", c_ms, p_ms))

print(f"| call ({repeats} interleaved runs, medians) | C++ ms | Python ms | overhead |")
print("|---|---|---|---|")
for name, c_ms, p_ms in rows:
    print(f"| {name} | {c_ms:.3f} | {p_ms:.3f} | {100 * (p_ms / c_ms - 1):+.1f}% |")
