#!/usr/bin/python3
"""The Python module against the mdn command, run as a second process on the same files: the
same numbers (to 1e-6; the command writes float64 .npy and BVH text), the same files byte for
byte, the same one-line messages. Usage: test_mdn.py MDN_BINARY WORK_DIR [DATA_DIR]; `import mdn`
must resolve (PYTHONPATH: the build's python/ folder or an install prefix's). Exit 0 on success."""
import json
import math
import os
import subprocess
import sys
import unittest

import numpy as np

import mdn

MDN, WORK = sys.argv[1], sys.argv[2]
DATA = os.environ.get("MDN_DATA") or (sys.argv[3] if len(sys.argv) > 3 else "")


def run_cli(*args):
    """The command's exit code and its stderr's last line."""
    p = subprocess.run([MDN, "-q", *args], capture_output=True, text=True)
    return p.returncode, (p.stderr.strip().splitlines() or [""])[-1]


def data(path):
    with open(path, "rb") as f:
        return f.read()


def work(name):
    return os.path.join(WORK, name)


def jittery_points(frames, points, dims, seed=1):
    rng = np.random.default_rng(seed)
    t = np.arange(frames)[:, None, None] / 30.0
    k = np.arange(points)[None, :, None]
    c = np.arange(dims)[None, None, :]
    clean = 100.0 * k + 300.0 * np.sin(2 * t + 0.3 * k + c)
    return (clean + rng.normal(0, 8, (frames, points, dims))).astype(np.float32)


def two_joint_bvh(path, frames=90):
    with open(path, "w") as f:
        f.write("HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                " JOINT knee\n {\n  OFFSET 0 -40 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n"
                "  }\n }\n}\nMOTION\n")
        f.write(f"Frames: {frames}\nFrame Time: 0.0333333\n")
        for t in range(frames):
            jitter = 2.0 if t % 2 else -2.0
            f.write(f"{0.5 * t:g} 90 0 {5 * math.sin(0.1 * t) + jitter:g} 0 0 {30 * math.sin(0.2 * t) + jitter:g} 0 0\n")


def noisy_walker_bvh(path, frames=120, seed=3):
    """A walker in cm whose left leg swings and stands still on frames [45, 75), the right foot
    planted throughout, the hips swaying; Gaussian noise (5.7 degrees) on the legs' channels."""
    rng = np.random.default_rng(seed)
    leg = lambda side, x: (f" JOINT {side}UpLeg\n {{\n  OFFSET {x} 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                           f"  JOINT {side}Leg\n  {{\n   OFFSET 0 -45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
                           f"   JOINT {side}Foot\n   {{\n    OFFSET 0 -45 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                           "    End Site\n    {\n     OFFSET 0 -5 12\n    }\n   }\n  }\n }\n")
    with open(path, "w") as f:
        f.write("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n")
        f.write(leg("Left", 10) + leg("Right", -10))
        f.write(" JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 50 0\n"
                "  }\n }\n}\nMOTION\n")
        f.write(f"Frames: {frames}\nFrame Time: 0.0333333\n")
        for t in range(frames):
            swing = 0.0 if 45 <= t < 75 else math.degrees(0.8 * math.sin(math.pi * t / 15))
            legs = np.array([0, swing, 0, 0, 17.2, 0, 0, 0, 0, 0, 0, 0, 0, 17.2, 0, 0, 0, 0]) + rng.normal(0, 5.7, 18)
            f.write(" ".join(f"{v:.4f}" for v in [1.5 * math.sin(0.05 * t), 95, 0, 0, 0, 0, *legs, 0, 0, 0]) + "\n")


def message(e):
    return str(e)


class Module(unittest.TestCase):
    def test_version_and_methods(self):
        self.assertRegex(mdn.__version__, r"^\d+\.\d+\.\d+$")
        names = {m["name"]: m for m in mdn.methods()}
        for n in ("gaussian", "laplacian", "one-euro", "savgol"):
            self.assertIn(n, names)
        self.assertEqual(names["gaussian"]["family"], "classical")
        self.assertIn(("sigma", "1.75"), [tuple(p) for p in names["gaussian"]["parameters"]])
        out = subprocess.run([MDN, "methods"], capture_output=True, text=True).stdout
        for n in names:
            self.assertIn(n, out, "every method of the module is one of the command's")


class Keypoints(unittest.TestCase):
    def check_same_as_cli(self, a, method=None, tag="k"):
        src, dst = work(f"{tag}_in.npy"), work(f"{tag}_cli.npy")
        np.save(src, a)
        args = ["denoise", src, dst, "--force", "--layout", "coco-17"] + (["--method", method] if method else [])
        code, err = run_cli(*args)
        self.assertEqual(code, 0, err)
        cli = np.load(dst)
        py = mdn.denoise(a, method=method, fps=30, layout="coco-17")
        self.assertEqual(py.shape, a.shape)
        self.assertEqual(py.dtype, np.float64)
        self.assertLessEqual(float(np.nanmax(np.abs(py - cli))), 1e-6)
        return py

    def test_float32_array_default_method_equals_the_command(self):
        a = jittery_points(1800, 17, 3)
        py = self.check_same_as_cli(a, tag="f32")
        rough = lambda x: np.abs(np.diff(x.astype(np.float64), 2, axis=0)).mean()
        self.assertLess(rough(py), 0.2 * rough(a), "the jitter is smoothed")

    def test_float64_and_2d_and_named_methods_equal_the_command(self):
        self.check_same_as_cli(jittery_points(300, 17, 3).astype(np.float64), "laplacian:lambda=0.5", tag="f64")
        self.check_same_as_cli(jittery_points(300, 17, 2), "savgol", tag="two_d")
        # into the caller's array
        a = jittery_points(300, 17, 3).astype(np.float64)
        out = np.empty_like(a)
        got = mdn.denoise(a, method="gaussian", layout="coco-17", out=out)
        self.assertTrue(got is out or np.shares_memory(got, out))
        np.testing.assert_array_equal(out, mdn.denoise(a, method="gaussian", layout="coco-17"))
        with self.assertRaisesRegex(mdn.InputError, "out"):
            mdn.denoise(a, method="gaussian", layout="coco-17", out=np.empty((300, 17, 2)))
        with self.assertRaisesRegex(mdn.InputError, "out: is the input"):
            mdn.denoise(a, method="gaussian", layout="coco-17", out=a)
        # a non-contiguous view is converted, not misread
        a = jittery_points(300, 17, 3).astype(np.float64)
        view = a[::2]
        np.testing.assert_array_equal(mdn.denoise(view, method="gaussian", layout="coco-17"),
                                      mdn.denoise(np.ascontiguousarray(view), method="gaussian", layout="coco-17"))

    def test_missing_points_stay_missing(self):
        a = jittery_points(200, 17, 3)
        a[50:60, 3] = np.nan
        py = self.check_same_as_cli(a, "gaussian:sigma=2", tag="nan")
        self.assertTrue(np.isnan(py[50:60, 3]).all())
        self.assertFalse(np.isnan(py[:50]).any())
        filled = mdn.denoise(a, method="gaussian:sigma=2", layout="coco-17", fill_missing=True)
        self.assertFalse(np.isnan(filled).any())

    def test_pinned_feet_of_3d_keypoints_are_the_commands(self):
        # h36m-17 standing still (mm, Y up), knees a little bent, the points jittering: the ankles are in contact throughout
        rng = np.random.default_rng(4)
        pose = np.zeros((17, 3))
        pose[:, 1] = 1000
        for side, x in ((1, -100), (4, 100)):  # right, left: hip, knee, ankle
            pose[side:side + 3, 0] = x
            pose[side:side + 3, 1] = (900, 480, 80)
            pose[side + 1, 2] = 80  # the knee a little bent
        pose[0, 1] = 900
        a = np.repeat(pose[None], 90, axis=0) + rng.normal(0, 8, (90, 17, 3))
        src, cli = work("stand_in.npy"), work("stand_cli.npy")
        np.save(src, a)
        code, err = run_cli("denoise", src, cli, "--force", "--layout", "h36m-17", "--method", "gaussian:sigma=2", "--keep-contacts")
        self.assertEqual(code, 0, err)
        py = mdn.denoise(a, method="gaussian:sigma=2", fps=30, layout="h36m-17", keep_contacts=True)
        np.testing.assert_allclose(py, np.load(cli), atol=1e-6)
        free = mdn.denoise(a, method="gaussian:sigma=2", fps=30, layout="h36m-17")
        self.assertGreater(float(np.abs(free[:, [3, 6]] - py[:, [3, 6]]).max()), 0.1, "the ankles were pinned")
        np.testing.assert_array_equal(free[:, [0, 1, 4, 7, 10]], py[:, [0, 1, 4, 7, 10]])  # pelvis, hips, spine, head
        self.assertLess(float(np.ptp(py[10:80, 3], axis=0).max()), 1.0, "the right ankle held within a millimetre")
        with self.assertRaisesRegex(mdn.InputError, "3D keypoints"):
            mdn.denoise(a[:, :, :2], method="gaussian:sigma=2", layout="h36m-17", keep_contacts=True)
        # A stream of the same points, frame by frame, is `mdn stream --keep-contacts` on their JSON lines.
        p = subprocess.run([MDN, "-q", "stream", "--method", "kalman:lookahead=2", "--layout", "h36m-17", "--keep-contacts"],
                           input="".join(json.dumps(f.tolist()) + "\n" for f in a), capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        want = np.array([json.loads(l) for l in p.stdout.splitlines()])

        def run_stream(keep_contacts):
            s = mdn.stream("kalman:lookahead=2", fps=30, layout="h36m-17", keep_contacts=keep_contacts)
            self.assertEqual(s.channels, 51)
            got = [out for f in a if (out := s.push(f.ravel())) is not None]
            while (out := s.flush()) is not None:
                got.append(out)
            return np.array(got).reshape(a.shape)
        got = run_stream(True)
        np.testing.assert_allclose(got, want, atol=1e-9)
        self.assertGreater(float(np.abs(run_stream(False)[:, [3, 6]] - got[:, [3, 6]]).max()), 0.1, "the stream pinned the ankles")
        with self.assertRaisesRegex(mdn.InputError, "3D keypoints"):
            mdn.stream("one-euro", layout="h36m-17", dims=2, keep_contacts=True)

    def test_read_denoise_write_is_the_command(self):
        a = jittery_points(240, 17, 3)
        src, cli, py = work("rw_in.npy"), work("rw_cli.npy"), work("rw_py.npy")
        np.save(src, a)
        self.assertEqual(run_cli("denoise", src, cli, "--force", "--layout", "coco-17")[0], 0)
        clip = mdn.read(src, layout="coco-17")
        self.assertEqual((clip.kind, clip.frames, clip.layout), ("keypoints", 240, "coco-17"))
        self.assertEqual(clip.names[0], "nose")
        np.testing.assert_array_equal(clip.values, a.astype(np.float64))
        mdn.write(py, mdn.denoise(clip))
        self.assertEqual(data(py), data(cli))

    def test_stream(self):
        s = mdn.stream("one-euro", 3, fps=30)
        self.assertEqual((s.lookahead, s.channels), (0, 3))
        outs = [s.push(np.array([1.0, 2.0, 3.0])) for _ in range(10)]
        self.assertTrue(all(o is not None for o in outs))
        np.testing.assert_allclose(outs[-1], [1, 2, 3])
        self.assertIsNone(s.flush())
        s.reset()
        with self.assertRaises(mdn.InputError):
            s.push(np.zeros(4))


class Rotations(unittest.TestCase):
    def check_clip(self, path, tag):
        cli, py = work(f"{tag}_cli.bvh"), work(f"{tag}_py.bvh")
        code, err = run_cli("denoise", path, cli, "--force")
        self.assertEqual(code, 0, err)
        clip = mdn.read(path)
        self.assertEqual(clip.kind, "rotations")
        out = mdn.denoise(clip)
        mdn.write(py, out)
        self.assertEqual(data(py), data(cli), "the module writes the command's file byte for byte")
        q = out.values
        self.assertEqual(q.shape, (clip.frames, len(clip.names), 4))
        np.testing.assert_allclose(np.linalg.norm(q, axis=2), 1, atol=1e-9)
        return clip, out

    def test_synthetic_clip_equals_the_command(self):
        path = work("two_joint.bvh")
        two_joint_bvh(path)
        clip, out = self.check_clip(path, "two")
        self.assertEqual(mdn.default_method(clip), "laplacian:lambda=0.5")
        # the raw rotations on the clip's skeleton: the clip's numbers (the root's position aside)
        byclip = mdn.denoise(mdn.read_bvh_text(data(path).decode(), "two_joint.bvh"), method="gaussian:sigma=2")
        raw = mdn.denoise(clip.values, skeleton=clip, fps=clip.fps, method="gaussian:sigma=2")
        self.assertLessEqual(float(np.abs(raw - byclip.values).max()), 1e-9)
        raw32 = mdn.denoise(clip.values.astype(np.float32), skeleton=clip, fps=clip.fps, method="gaussian:sigma=2")
        self.assertLessEqual(float(np.abs(raw32 - raw).max()), 1e-6)

    def test_a_pose_stream_hands_out_the_offline_run(self):
        path = work("two_joint_stream.bvh")
        two_joint_bvh(path)
        clip = mdn.read(path)
        offline = mdn.denoise(clip.values, skeleton=clip, fps=clip.fps, method="kalman:lookahead=2")
        s = mdn.stream("kalman:lookahead=2", skeleton=clip, fps=clip.fps)
        self.assertEqual((s.lookahead, s.channels), (3, 8), "the method's 2 frames, plus the one that tells what the take is")
        got = []
        for t, pose in enumerate(clip.values):
            out = s.push(pose)
            if out is not None:
                got.append(out)
            self.assertEqual(len(got), max(0, t + 1 - 3))
        while (out := s.flush()) is not None:
            got.append(out)
        np.testing.assert_allclose(np.array(got).reshape(offline.shape), offline, atol=1e-12)
        with self.assertRaisesRegex(mdn.InputError, "does not stream"):
            mdn.stream("gaussian", skeleton=clip)
        with self.assertRaisesRegex(mdn.InputError, "give channels"):
            mdn.stream("one-euro")

    def test_rotations_with_translations_and_pinned_feet_are_the_commands(self):
        path, cli = work("walker.bvh"), work("walker_cli.bvh")
        noisy_walker_bvh(path)
        clip = mdn.read(path)
        method = "kalman:lookahead=2"
        code, err = run_cli("denoise", path, cli, "--force", "--method", method, "--keep-contacts")
        self.assertEqual(code, 0, err)
        want = mdn.read(cli)
        q, t = mdn.denoise(clip.values, skeleton=clip, fps=clip.fps, method=method, translations=clip.translations, keep_contacts=True)
        np.testing.assert_allclose(q, want.values, atol=1e-6)
        np.testing.assert_allclose(t, want.translations, atol=1e-6)
        q_free, _ = mdn.denoise(clip.values, skeleton=clip, fps=clip.fps, method=method, translations=clip.translations)
        self.assertGreater(float(np.abs(q_free - q).max()), 1e-3, "the pins changed the legs")
        # the same poses as a stream: `mdn stream --keep-contacts` on the same file
        p = subprocess.run([MDN, "-q", "stream", path, "--method", method, "--keep-contacts"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        streamed = work("walker_stream_cli.bvh")
        with open(streamed, "w") as f:
            f.write(p.stdout)
        want = mdn.read(streamed)
        J = len(clip.names)

        def run_stream(keep_contacts):
            s = mdn.stream(method, skeleton=clip, fps=clip.fps, translations=True, keep_contacts=keep_contacts)
            self.assertEqual(s.channels, 7 * J)
            got = []
            for rot, tr in zip(clip.values, clip.translations):
                if (out := s.push(np.concatenate([rot.ravel(), tr.ravel()]))) is not None:
                    got.append(out)
            while (out := s.flush()) is not None:
                got.append(out)
            return np.array(got)
        got = run_stream(True)
        np.testing.assert_allclose(got[:, :4 * J].reshape(want.values.shape), want.values, atol=1e-6)
        np.testing.assert_allclose(got[:, 4 * J:].reshape(want.translations.shape), want.translations, atol=1e-6)
        self.assertGreater(float(np.abs(run_stream(False) - got).max()), 1e-3, "the stream's pins changed the legs")
        with self.assertRaisesRegex(mdn.InputError, "skeleton="):
            mdn.stream("one-euro", 3, keep_contacts=True)
        with self.assertRaisesRegex(mdn.InputError, "translations"):
            mdn.denoise(clip.values, skeleton=clip, translations=clip.translations[:10])

    @unittest.skipUnless(DATA and os.path.isdir(os.path.join(DATA, "cmu")), "no shared data: the CMU clip is skipped")
    def test_cmu_clip_with_the_learned_default_equals_the_command(self):
        clip, _ = self.check_clip(os.path.join(DATA, "cmu", "02", "02_01.bvh"), "cmu")
        if any(m["name"] == "mdn-denoiser" and m["available"] for m in mdn.methods()):
            self.assertEqual(mdn.default_method(clip), "mdn-denoiser")


class Errors(unittest.TestCase):
    def same_message(self, call, *cli_args):
        code, err = run_cli(*cli_args)
        self.assertEqual(code, 2)
        with self.assertRaises(mdn.InputError) as e:
            call()
        self.assertEqual("mdn: " + message(e.exception), err, "the module's message is the command's")
        self.assertIsInstance(e.exception, ValueError)

    def test_messages_are_the_commands(self):
        missing = work("no_such_take.bvh")
        self.same_message(lambda: mdn.read(missing), "denoise", missing, work("x.bvh"))
        corrupt = work("corrupt.bvh")
        with open(corrupt, "w") as f:
            f.write("HIERARCHY\nROOT hip\n{\n OFFSET 0 0 zero\n")
        self.same_message(lambda: mdn.read(corrupt), "denoise", corrupt, work("x.bvh"))
        src = work("err_in.npy")
        np.save(src, jittery_points(30, 17, 3))
        self.same_message(lambda: mdn.denoise(np.load(src), method="gaussian:sigma=x", layout="coco-17"), "denoise", src, work("x.npy"),
                          "--method", "gaussian:sigma=x", "--layout", "coco-17")
        # 17 points fit two layouts: refused as the command refuses the file
        self.same_message(lambda: mdn.read(src), "denoise", src, work("x.npy"))

    def test_bad_arrays(self):
        with self.assertRaisesRegex(mdn.InputError, r"shape \(10, 17\)"):
            mdn.denoise(np.zeros((10, 17)))
        with self.assertRaisesRegex(mdn.InputError, "unknown layout"):
            mdn.denoise(np.zeros((10, 17, 3)), layout="coco-25")
        with self.assertRaises(ValueError):
            mdn.denoise(np.zeros((10, 17, 3)), fps=float("nan"), layout="coco-17")
        path = work("two_joint_err.bvh")
        two_joint_bvh(path, 20)
        with self.assertRaisesRegex(mdn.InputError, "3 joints, the skeleton 2"):
            mdn.denoise(np.zeros((20, 3, 4)), skeleton=mdn.read(path))
        with self.assertRaisesRegex(mdn.InputError, "not a rotation"):
            mdn.denoise(np.zeros((20, 2, 4)), skeleton=mdn.read(path), method="gaussian")


if __name__ == "__main__":
    os.makedirs(WORK, exist_ok=True)
    unittest.main(argv=[sys.argv[0], "-v"])
