#!/usr/bin/python3
"""`mdn stream` driven by a second process, as a capture program drives it: frames written to its
standard input one at a time, its standard output read as it comes.
 - each denoised frame must appear within lookahead + 1 frames of its input;
 - what comes out equals, byte for byte, the offline run (`mdn denoise`) of the same method on
   the same file (the same joints), and for keypoints the offline run's float64 values;
 - with --keep-contacts (a BVH, or 3D keypoint lines) the frames come out as early, and only the
   legs change;
 - a malformed line stops it with a message naming the line, exit 2, every frame written before
   it as the full run writes it; a closed input flushes the frames held.
Usage: stream_pipe_test.py MDN WORK_DIR [DATA_DIR]. Exit 0 on success; 77 (skipped) without data."""
import json
import os
import select
import subprocess
import sys
import time
import unittest

import numpy as np

MDN, WORK = sys.argv[1], sys.argv[2]
DATA = os.environ.get("MDN_DATA") or (sys.argv[3] if len(sys.argv) > 3 else "")
BANDAI = os.path.join(DATA, "bandai", "dataset-1_walk_normal_001.bvh")
CMU = os.path.join(DATA, "cmu", "05", "05_18.bvh")


def work(name):
    return os.path.join(WORK, name)


def split_bvh(path):
    """Header lines (through Frame Time) and motion lines of a BVH file."""
    with open(path) as f:
        lines = f.read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.strip().lower().startswith("frame time"))
    return lines[: i + 1], [l for l in lines[i + 1:] if l.strip()]


def write_bvh(path, header, motion):
    header = [("Frames:\t%d" % len(motion)) if h.strip().lower().startswith("frames") else h for h in header]
    with open(path, "w") as f:
        f.write("\n".join(header + motion) + "\n")


def offline(src, method, *extra):
    out = work("offline.bvh")
    if os.path.exists(out):
        os.remove(out)
    subprocess.run([MDN, "-q", "denoise", src, out, "--method", method, *extra], check=True)
    with open(out, "rb") as f:
        return f.read()


def stream_file(src, method, *extra):
    with open(src, "rb") as f:
        p = subprocess.run([MDN, "-q", "stream", "--method", method, *extra], stdin=f, capture_output=True)
    return p.returncode, p.stdout, p.stderr.decode()


def piped(header, motion, args, lookahead, close_after=None):
    """Writes the header, then one frame at a time; after frame t, waits (up to 10 s) until frame
    t - lookahead - 1 has come out. Returns the output lines and, per output frame, how many
    input frames had been written when it appeared."""
    p = subprocess.Popen([MDN, "-q", "stream", *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    buf, lines, seen_at = b"", [], []
    written = 0

    def read_some(timeout):
        nonlocal buf
        r, _, _ = select.select([p.stdout], [], [], timeout)
        if not r:
            return False
        chunk = os.read(p.stdout.fileno(), 1 << 16)
        if not chunk:
            return False
        buf += chunk
        while b"\n" in buf:
            line, buf = buf.split(b"\n", 1)
            lines.append(line.decode())
            seen_at.append(written)
        return True

    head_lines = len(header)
    if header:  # keypoint lines have none
        p.stdin.write(("\n".join(header) + "\n").encode())
        p.stdin.flush()
    frames = motion if close_after is None else motion[:close_after]
    for t, line in enumerate(frames):
        p.stdin.write((line + "\n").encode())
        p.stdin.flush()
        written = t + 1
        want = head_lines + max(0, t - lookahead)  # frames 0 .. t - lookahead - 1 must be out
        deadline = time.time() + 10
        while len(lines) < want and time.time() < deadline:
            read_some(deadline - time.time())
        if len(lines) < want:
            p.kill()
            p.wait()
            p.stdout.close()
            p.stderr.close()
            p.stdin.close()
            raise AssertionError(f"frame {t - lookahead - 1} had not come out 10 s after frame {t} went in")
    p.stdin.close()
    while read_some(10):
        pass
    p.wait(10)
    err = p.stderr.read().decode()
    p.stdout.close()
    p.stderr.close()
    return p.returncode, lines, seen_at[head_lines:], err


@unittest.skipUnless(os.path.isfile(BANDAI) and os.path.isfile(CMU), "needs ../shared/data (bandai, cmu)")
class Stream(unittest.TestCase):
    JOINTS = "Spine,Chest,Neck,Head,UpperArm_L,LowerArm_L,UpperArm_R,LowerArm_R,UpperLeg_L,LowerLeg_L,UpperLeg_R,LowerLeg_R"

    def test_piped_frames_come_out_in_time_and_equal_the_offline_run(self):
        header, motion = split_bvh(BANDAI)
        for method, lookahead in [("kalman:lookahead=2", 2), ("one-euro", 0), ("savgol-online:window=9:lookahead=4", 4)]:
            with self.subTest(method=method):
                rc, lines, seen_at, err = piped(header, motion, ["--method", method, "--joints", self.JOINTS], lookahead)
                self.assertEqual(rc, 0, err)
                self.assertEqual(len(seen_at), len(motion))
                for t, n in enumerate(seen_at[: len(motion) - lookahead]):
                    self.assertLessEqual(n, t + lookahead + 2, f"frame {t} came out after input frame {n - 1}")
                self.assertEqual(("\n".join(lines) + "\n").encode(), offline(BANDAI, method, "--joints", self.JOINTS))

    def test_keep_contacts_keeps_the_stream_in_time_and_changes_only_the_legs(self):
        # --keep-contacts decides each frame's contacts on the input already written: the frames
        # come out as early as without it, and only the legs' hip, knee and ankle rotations differ.
        header, motion = split_bvh(BANDAI)
        args = ["--method", "kalman:lookahead=2", "--joints", self.JOINTS]
        rc, plain, _, err = piped(header, motion, args, 2)
        self.assertEqual(rc, 0, err)
        rc, kept, seen_at, err = piped(header, motion, args + ["--keep-contacts"], 2)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(seen_at), len(motion))
        for t, n in enumerate(seen_at[: len(motion) - 2]):
            self.assertLessEqual(n, t + 4, f"frame {t} came out after input frame {n - 1}")
        columns, names = [], []
        for h in header:
            w = h.split()
            if w and w[0] in ("ROOT", "JOINT"):
                names.append(w[1])
            if w and w[0] == "CHANNELS":
                columns += [(names[-1], c) for c in w[2:]]
        legs = {"UpperLeg_L", "LowerLeg_L", "Foot_L", "UpperLeg_R", "LowerLeg_R", "Foot_R"}
        motion_plain, motion_kept = plain[len(header):], kept[len(header):]
        changed = 0
        for a, b in zip(motion_plain, motion_kept):
            for (joint, channel), x, y in zip(columns, a.split(), b.split()):
                if joint not in legs or not channel.endswith("rotation"):
                    self.assertEqual(x, y, f"{joint} {channel}")
                changed += x != y
        self.assertGreater(changed, 100)

    def test_keep_contacts_on_keypoint_lines_keeps_the_stream_in_time_and_moves_only_knees_and_ankles(self):
        kp = work("walk_kp.npy")
        subprocess.run([MDN, "-q", "convert", BANDAI, kp, "--to-keypoints", "h36m-17"], check=True)
        pts = np.load(kp)  # the clean walk's points, mm
        pts = pts + np.random.default_rng(4).normal(0, 15, pts.shape)
        lines = [json.dumps(f.tolist()) for f in pts]
        args = ["--method", "kalman:lookahead=2", "--layout", "h36m-17", "--fps", "30"]
        rc, plain, _, err = piped([], lines, args, 2)
        self.assertEqual(rc, 0, err)
        rc, kept, seen_at, err = piped([], lines, args + ["--keep-contacts"], 2)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(seen_at), len(lines))
        for t, n in enumerate(seen_at[: len(lines) - 2]):
            self.assertLessEqual(n, t + 4, f"frame {t} came out after input frame {n - 1}")
        a, b = np.array([json.loads(l) for l in plain]), np.array([json.loads(l) for l in kept])
        legs = [2, 3, 5, 6]  # h36m-17's knees and ankles
        others = [p for p in range(17) if p not in legs]
        self.assertEqual(a[:, others].tolist(), b[:, others].tolist())
        self.assertGreater(int((a[:, legs] != b[:, legs]).sum()), 100)

    def test_a_file_on_stdin_equals_the_offline_run(self):
        # The CMU skeleton at 120 fps with its cgspeed reference T-pose frame, the root included.
        for method in ["kalman:model=ca:lookahead=8", "butterworth-online"]:
            with self.subTest(method=method):
                rc, out, err = stream_file(CMU, method, "--joints", "abdomen,chest,neck,head,rShldr,rForeArm,lShldr,lForeArm,rThigh,rShin,lThigh,lShin")
                self.assertEqual(rc, 0, err)
                self.assertEqual(out, offline(CMU, method, "--joints", "abdomen,chest,neck,head,rShldr,rForeArm,lShldr,lForeArm,rThigh,rShin,lThigh,lShin"))

    def test_the_default_joints_equal_the_offline_run(self):
        # No --joints: the joints that move, each written as read until it first moves (the
        # stream cannot know a still joint will move; the offline run follows the same rule).
        files = [BANDAI, CMU, os.path.join(DATA, "other", "threejs", "pirouette.bvh"),
                 os.path.join(DATA, "other", "animated_drawings", "rokoko_jesse_dance.bvh")]
        for src in [f for f in files if os.path.exists(f)]:
            for method in ["one-euro", "kalman:lookahead=2", "savgol-online:window=9:lookahead=4"]:
                with self.subTest(file=os.path.basename(src), method=method):
                    rc, out, err = stream_file(src, method)
                    self.assertEqual(rc, 0, err)
                    self.assertEqual(out, offline(src, method))

    def test_the_learned_stream_equals_its_offline_run(self):
        # Every 4th frame of a CMU take (30 fps, the model's rate), the T-pose frame first.
        header, motion = split_bvh(CMU)
        src = work("cmu30.bvh")
        header = ["Frame Time: 0.0333333" if h.lower().startswith("frame time") else h for h in header]
        write_bvh(src, header, [motion[0]] + motion[1::4])
        probe = subprocess.run([MDN, "-q", "methods"], capture_output=True, text=True).stdout
        if "mdn-stream" not in probe:
            self.skipTest("no learned streaming method in this build")
        streamed = 0
        for lookahead in [0, 2, 8]:
            with self.subTest(lookahead=lookahead):
                method = f"mdn-stream:lookahead={lookahead}"
                rc, out, err = stream_file(src, method)
                if rc == 2 and "holds no streaming model" in err:
                    continue
                self.assertEqual(rc, 0, err)
                self.assertEqual(out, offline(src, method))
                streamed += 1
        self.assertGreater(streamed, 0, "mdn-stream is registered but no lookahead found a model")

    def test_a_malformed_line_stops_it_naming_the_line_and_keeps_what_was_written(self):
        header, motion = split_bvh(BANDAI)
        rc_full, full, _ = stream_file(BANDAI, "kalman:lookahead=2")
        self.assertEqual(rc_full, 0)
        full_lines = full.decode().split("\n")
        bad = motion[:40] + [motion[40].replace(" ", " x", 1)] + motion[41:]
        write_bvh(work("bad.bvh"), header, bad)
        rc, out, err = stream_file(work("bad.bvh"), "kalman:lookahead=2")
        self.assertEqual(rc, 2)
        bad_line = len(header) + 41
        self.assertIn(f":{bad_line}: expected a number, found 'x", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        got = out.decode().split("\n")[:-1]
        self.assertGreaterEqual(len(got), len(header) + 38)  # frames 0..37 were out before line 41 came
        self.assertEqual(got, full_lines[: len(got)])
        for args, why in [(["--method", "gaussian"], "does not stream"), (["--method", "kalman:q=-1"], "q")]:
            with open(BANDAI, "rb") as f:
                p = subprocess.run([MDN, "-q", "stream", *args], stdin=f, capture_output=True)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(why, p.stderr.decode())
            self.assertEqual(p.stdout, b"")
        p = subprocess.run([MDN, "-q", "stream"], input=b"HIERARCHY\nROOT a\n{\n", capture_output=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("stdin:", p.stderr.decode())

    def test_a_closed_input_flushes_the_frames_held(self):
        header, motion = split_bvh(BANDAI)
        rc, lines, seen_at, err = piped(header, motion, ["--method", "kalman:lookahead=8", "--joints", self.JOINTS], 8, close_after=50)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(lines), len(header) + 50)
        write_bvh(work("first50.bvh"), header, motion[:50])
        expected = offline(work("first50.bvh"), "kalman:lookahead=8", "--joints", self.JOINTS).decode().split("\n")
        self.assertEqual(lines[len(header):], expected[len(header):-1])  # the header still declares the input's count

    def test_rate_replays_at_the_frame_rate(self):
        _, motion = split_bvh(BANDAI)
        t0 = time.time()
        p = subprocess.run([MDN, "-q", "stream", BANDAI, "--rate", "4", "--method", "one-euro"], capture_output=True)
        elapsed = time.time() - t0
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertGreaterEqual(elapsed, 0.9 * (len(motion) - 1) / (30 * 4))

    def test_keypoint_json_lines_equal_the_offline_run(self):
        rng = np.random.default_rng(3)
        t = np.arange(120)[:, None, None] / 30.0
        pts = 100.0 * np.arange(17)[None, :, None] + 300.0 * np.sin(2 * t + np.arange(3)[None, None, :]) + rng.normal(0, 8, (120, 17, 3))
        np.save(work("kp.npy"), pts)
        subprocess.run([MDN, "-q", "denoise", work("kp.npy"), work("kp_out.npy"), "--method", "kalman:lookahead=2", "--layout", "h36m-17", "--fps", "30"],
                       check=True)
        expected = np.load(work("kp_out.npy"))
        lines = [json.dumps(f.tolist()) for f in pts]
        lines[7] = json.dumps({"frame": 7, "keypoints": pts[7].tolist()})
        p = subprocess.run([MDN, "-q", "stream", "--method", "kalman:lookahead=2", "--layout", "h36m-17", "--fps", "30"],
                           input=("\n".join(lines) + "\n").encode(), capture_output=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        out = [json.loads(l) for l in p.stdout.decode().splitlines()]
        self.assertEqual(out[7]["frame"], 7)
        out[7] = out[7]["keypoints"]
        self.assertEqual(np.asarray(out).tolist(), expected.tolist())
        # A missing point comes out missing; a malformed line names its line.
        lines[5] = json.dumps([None] + pts[5, 1:].tolist())
        lines[60] = "[[1, 2, 3]"
        p = subprocess.run([MDN, "-q", "stream", "--method", "one-euro", "--layout", "h36m-17"], input=("\n".join(lines) + "\n").encode(),
                           capture_output=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("stdin:61: not a JSON line", p.stderr.decode())
        got = [json.loads(l) for l in p.stdout.decode().splitlines()]
        self.assertEqual(len(got), 60)
        self.assertIsNone(got[5][0])
        self.assertIsNotNone(got[5][1])


if __name__ == "__main__":
    os.makedirs(WORK, exist_ok=True)
    if not DATA or not os.path.isdir(DATA):
        print("SKIPPED: no ../shared/data (set MDN_DATA)")
        sys.exit(77)
    r = unittest.main(argv=[sys.argv[0], "-v"], exit=False).result
    sys.exit(0 if r.wasSuccessful() else 1)
