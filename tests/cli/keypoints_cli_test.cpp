// Keypoint files through the command line: every format reads and writes back to the same numbers
// (numpy writes the arrays and checks what mdn wrote), OpenPose's folder keeps every file as
// OpenPose wrote it but the followed person's smoothed points, and bad input gets one line and
// exit 2 with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_support.hpp"

using namespace mdn::test;
namespace fs = std::filesystem;

TEST(KeypointsCli, EveryArrayFormatRoundTripsThroughTheIdentityMethod) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_roundtrip");
  // 3D H36M-17 with NaN gaps; mmhuman3d-style keypoints3d with confidence (0 = missing) and
  // another member; 2D x, y, c in an npy read with --dims 2.
  numpy("r = np.random.default_rng(3)\n"
        "a = r.normal(size=(40, 17, 3)) * 100; a[5, 3] = np.nan; np.save('" + d + "/h36m.npy', a)\n"
        "b = np.concatenate([r.normal(size=(30, 24, 3)), r.uniform(0.2, 1, size=(30, 24, 1))], 2); b[7, 2, 3] = 0\n"
        "np.savez('" + d + "/mm.npz', keypoints3d=b, meta=np.arange(5), fps=np.array(25.0))\n"
        "c = np.concatenate([r.uniform(0, 640, size=(20, 33, 2)), r.uniform(0, 1, size=(20, 33, 1))], 2); np.save('" + d + "/mp.npy', c)");
  struct Case {
    std::string in, out;
    std::vector<std::string> flags;
  };
  for (const Case& c : {Case{"h36m.npy", "h36m_out.npy", {"--layout", "h36m-17"}}, Case{"mm.npz", "mm_out.npz", {}},
                        Case{"mp.npy", "mp_out.npy", {"--dims", "2"}}, Case{"h36m.npy", "h36m_out.csv", {"--layout", "h36m-17"}},
                        Case{"h36m_out.csv", "h36m_back.npy", {"--layout", "h36m-17"}}}) {
    SCOPED_TRACE(c.out);
    std::vector<std::string> args = {"denoise", d + "/" + c.in, d + "/" + c.out, "--method", "noisy"};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    const RunResult r = run_mdn(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string out = numpy(
      "d = '" + d + "'\n"
      "a = np.load(d + '/h36m.npy'); b = np.load(d + '/h36m_out.npy'); print(np.array_equal(a, b, equal_nan=True))\n"
      "z = np.load(d + '/mm.npz'); y = np.load(d + '/mm_out.npz'); print(np.array_equal(z['keypoints3d'], y['keypoints3d']), "
      "np.array_equal(z['meta'], y['meta']), float(y['fps']))\n"
      "print(np.array_equal(np.load(d + '/mp.npy'), np.load(d + '/mp_out.npy')))\n"
      "c = np.genfromtxt(d + '/h36m_out.csv', delimiter=',', names=True); print(len(c.dtype.names), c.shape[0])\n"
      "print(np.array_equal(a, np.load(d + '/h36m_back.npy'), equal_nan=True))");
  EXPECT_EQ(out, "True\nTrue True 25.0\nTrue\n51 40\nTrue\n");
}

TEST(KeypointsCli, OpenPoseFolderKeepsEveryFileButTheFollowedPersonsPoints) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_openpose"), in = data + "/keypoints/pose2sim_balancing/cam01_json";
  RunResult r = run_mdn({"denoise", in, d + "/same", "--method", "noisy", "--layout", "body_25b", "--fps", "60"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"denoise", in, d + "/smooth", "--layout", "body_25b", "--fps", "60"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("gaussian:sigma=3.5"), std::string::npos) << r.err;  // the default: no layout the keypoint model was measured on
  // Identity: the same JSON, key order and numbers. Smoothed: confidences, other people and missing
  // points as read; the followed person (the rule of io/keypoint_files.hpp, again in Python) with
  // a second difference less than half the input's, and close to the input.
  const std::string out = numpy(
      "src = sorted(glob.glob('" + in + "/*.json'))\n"
      "same = all(json.load(open(f)) == json.load(open('" + d + "/same/' + os.path.basename(f))) for f in src)\n"
      "keys = all(list(json.load(open(f)).keys()) == list(json.load(open('" + d + "/smooth/' + os.path.basename(f))).keys()) for f in src)\n"
      "seen = lambda x: (x[:, 2] > 0) & (x[:, 0] != 0) & (x[:, 1] != 0)\n"
      "seq_in, seq_out, other_same, conf_same, last = [], [], True, True, None\n"
      "for f in src:\n"
      "    i = [np.array(p['pose_keypoints_2d']).reshape(-1, 3) for p in json.load(open(f))['people']]\n"
      "    o = [np.array(p['pose_keypoints_2d']).reshape(-1, 3) for p in json.load(open('" + d + "/smooth/' + os.path.basename(f)))['people']]\n"
      "    if last is None: best = max(range(len(i)), key=lambda k: i[k][:, 2].sum())\n"
      "    else: best = min(range(len(i)), key=lambda k: np.nanmean(np.where(seen(i[k]), np.hypot(i[k][:, 0] - last[:, 0], i[k][:, 1] - last[:, 1]), np.nan)))\n"
      "    last = i[best][:, :2].copy() if last is None else np.where(seen(i[best])[:, None], i[best][:, :2], last)\n"
      "    for k in range(len(i)):\n"
      "        conf_same &= bool((i[k][:, 2] == o[k][:, 2]).all())\n"
      "        if k != best: other_same &= bool((i[k] == o[k]).all())\n"
      "    seq_in.append(i[best]); seq_out.append(o[best])\n"
      "a = np.array(seq_in); b = np.array(seq_out); ok = seen(a.reshape(-1, 3)).reshape(a.shape[:2])\n"
      "v = lambda s: np.nanmean(np.where(ok[2:, :, None] & ok[1:-1, :, None] & ok[:-2, :, None], np.abs(s[2:, :, :2] - 2 * s[1:-1, :, :2] + s[:-2, :, :2]), np.nan))\n"
      "print(same, keys, other_same, conf_same, bool((a[~ok] == b[~ok]).all()))\n"
      "print(v(b) < 0.5 * v(a), np.nanmedian(np.where(ok[:, :, None], np.abs(a[:, :, :2] - b[:, :, :2]), np.nan)) < 5)");
  EXPECT_EQ(out, "True True True True True\nTrue True\n");
}

TEST(KeypointsCli, TheDefaultIsTheLearnedModelOnTheLayoutsItWasMeasuredOn) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  if (run_mdn({"methods"}).out.find("mdn-keypoints") == std::string::npos) GTEST_SKIP() << "this mdn was built without LibTorch";
  const std::string d = temp_dir("kp_default");
  numpy("r = np.random.default_rng(2); t = np.arange(40)[:, None, None] / 30.0; k = np.arange(17)[None, :, None]; c = np.arange(3)[None, None, :]\n"
        "x = 400 * np.sin(1.7 * k + 2.1 * c) + 60 * np.sin(2 * t + k + c) + r.normal(0, 10, (40, 17, 3))\n"
        "np.save('" + d + "/h36m.npy', x); np.save('" + d + "/short.npy', x[:6]); np.save('" + d + "/coco.npy', x); np.save('" + d + "/smpl.npy', np.concatenate([x, x[:, :7]], 1))");
  RunResult r = run_mdn({"denoise", d + "/h36m.npy", d + "/h36m_out.npy", "--layout", "h36m-17"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("denoise: mdn-keypoints (default"), std::string::npos) << r.err;
  r = run_mdn({"denoise", d + "/short.npy", d + "/short_out.npy", "--layout", "h36m-17"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("denoise: gaussian:sigma=1.75 (default: a Gaussian of 0.058 s: 6 frames are too few"), std::string::npos) << r.err;
  r = run_mdn({"denoise", d + "/coco.npy", d + "/coco_out.npy", "--layout", "coco-17"});  // measured, never trained on
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("denoise: mdn-keypoints (default"), std::string::npos) << r.err;
  r = run_mdn({"denoise", d + "/smpl.npy", d + "/smpl_out.npy", "--layout", "smpl-24"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("denoise: gaussian:sigma=1.75 (default: a Gaussian of 0.058 s: the keypoint model was not measured on the smpl-24 layout"), std::string::npos) << r.err;
  // By name, the model serves a layout it was neither trained nor measured on.
  r = run_mdn({"denoise", d + "/smpl.npy", d + "/smpl_named.npy", "--layout", "smpl-24", "--method", "mdn-keypoints"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(KeypointsCli, BadInputGetsOneLineAndWritesNothing) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_bad");
  numpy("np.save('" + d + "/flat.npy', np.zeros((10, 51)))\n"
        "np.save('" + d + "/k25.npy', np.ones((10, 25, 3)))\n"
        "np.save('" + d + "/nan.npy', np.full((10, 17, 3), np.nan))\n"
        "os.makedirs('" + d + "/ragged'); os.makedirs('" + d + "/nobody'); os.makedirs('" + d + "/broken')\n"
        "p = lambda n, x: {'person_id': [-1], 'pose_keypoints_2d': [v for k in range(n) for v in (x + 3 * k, 10.0 + 7 * k, 0.9)]}\n"
        "for f in range(6):\n"
        "    json.dump({'version': 1.3, 'people': [p(25 if f != 4 else 18, 5.0 + f)]}, open('" + d + "/ragged/f%04d.json' % f, 'w'))\n"
        "    json.dump({'version': 1.3, 'people': [] if f == 2 else [p(25, 5.0 + f), p(25, 400.0)]}, open('" + d + "/nobody/f%04d.json' % f, 'w'))\n"
        "    open('" + d + "/broken/f%04d.json' % f, 'w').write('{\\\"people\\\": [' if f == 3 else json.dumps({'people': [p(25, 1.0 + f)]}))\n"
        "open('" + d + "/xonly.csv', 'w').write('frame,nose_x\\n0,2\\n')\n"
        "os.makedirs('" + d + "/huge'); open('" + d + "/huge/f0000.json', 'w').write('{\\\"people\\\": [{\\\"pose_keypoints_2d\\\": [0.65e2598, 1, 1]}]}')");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{d + "/flat.npy", d + "/o.npy"}, d + "/flat.npy: array: expected a (frames, points, 2-4) array of numbers, found 2 dimensions"},
      {{d + "/k25.npy", d + "/o.npy"}, d + "/k25.npy: 25 points per frame fit several layouts: give --layout body_25 or body_25b"},
      {{d + "/k25.npy", d + "/o.npy", "--layout", "coco-17"}, d + "/k25.npy: has 25 points per frame, layout coco-17 has 17"},
      {{d + "/k25.npy", d + "/o.npy", "--layout", "nope"}, d + "/k25.npy: unknown layout 'nope'"},
      {{d + "/nan.npy", d + "/o.npy", "--layout", "coco-17"}, d + "/nan.npy: array: every point of every frame is missing"},
      {{d + "/ragged", d + "/o", "--layout", "body_25"}, d + "/ragged/f0004.json: a person with 18 keypoints, earlier frames have 25"},
      {{d + "/broken", d + "/o", "--layout", "body_25"}, d + "/broken/f0003.json: not valid JSON"},
      {{d + "/huge", d + "/o"}, d + "/huge/f0000.json: not valid JSON"},  // a number out of range (found by fuzz_keypoints)
      {{d + "/xonly.csv", d + "/o.npy"}, d + "/xonly.csv:1: point 'nose': expected nose_x, nose_y"},  // read past the header (fuzz_keypoints)
      {{d + "/missing.npy", d + "/o.npy"}, d + "/missing.npy: no such file or folder"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    std::vector<std::string> args = {"denoise"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--method", "gaussian"});
    const RunResult r = run_mdn(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("mdn: " + c.message, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(d + "/o.npy") || fs::exists(d + "/o"));
  }
  // A frame with nobody is missing, not an error; of two people the more confident one is followed.
  const RunResult r = run_mdn({"denoise", d + "/nobody", d + "/o", "--method", "gaussian", "--layout", "body_25"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 of 6 frames have no followed person"), std::string::npos) << r.err;
  const std::string out = numpy("o = [json.load(open('" + d + "/o/f%04d.json' % f))['people'] for f in range(6)]\n"
                                "print(len(o[2]), [q[1]['pose_keypoints_2d'][0] for q in o if q])");
  EXPECT_EQ(out, "0 [400.0, 400.0, 400.0, 400.0, 400.0]\n");  // the other person untouched
}

TEST(KeypointsCli, EstimatorNoiseThenDenoiseThenEvalAgreesWithNumpy) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_eval");
  // A smooth H36M-17 walk in metres: a rest pose swinging, 120 frames.
  numpy("t = np.arange(120)[:, None, None] / 30.0\n"
        "rest = np.random.default_rng(1).normal(size=(1, 17, 3)) * 0.3\n"
        "np.save('" + d + "/clean.npy', rest + 0.1 * np.sin(2 * np.pi * 0.7 * t + np.arange(17)[None, :, None]) + np.array([0.5, 0, 0]) * t)");
  RunResult r = run_mdn({"noise", d + "/clean.npy", d + "/noisy.npy", "--model", "estimator", "--seed", "4", "--layout", "h36m-17", "--fps", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The Gaussian by name: these 17 points swing each on its own, not a body (the learned default
  // for h36m-17 assumes one, and on this track it is worse than its input: docs/models.md).
  r = run_mdn({"denoise", d + "/noisy.npy", d + "/den.npy", "--layout", "h36m-17", "--fps", "30", "--method", "gaussian:sigma=1.75"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"-q", "eval", "--clean", d + "/clean.npy", "--noisy", d + "/noisy.npy", "--denoised", d + "/den.npy", "--labels", "gaussian",
               "--layout", "h36m-17", "--json", d + "/eval.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("| clip | MPJPE mm | PA-MPJPE mm |"), std::string::npos) << r.out;
  // numpy: the noise has missed detections and moves the points by centimetres; MPJPE, PA-MPJPE
  // (its own Umeyama by SVD), accel and bone-length std recomputed from the arrays (metres -> mm)
  // match mdn's.
  const std::string out = numpy(
      "d = '" + d + "'\n"
      "c = np.load(d + '/clean.npy'); rows = json.load(open(d + '/eval.json'))['rows']\n"
      "bones = [(0,1),(1,2),(2,3),(0,4),(4,5),(5,6),(0,7),(7,8),(8,9),(9,10),(8,11),(11,12),(12,13),(8,14),(14,15),(15,16)]\n"
      "res = []\n"
      "for name, row in zip(['noisy', 'den'], rows):\n"
      "    e = np.load(d + '/' + name + '.npy'); ok = np.isfinite(e).all(2)\n"
      "    mpjpe = 1000 * np.linalg.norm(e - c, axis=2)[ok].mean()\n"
      "    acc = np.linalg.norm((e[2:] - 2 * e[1:-1] + e[:-2]) - (c[2:] - 2 * c[1:-1] + c[:-2]), axis=2); okk = ok[2:] & ok[1:-1] & ok[:-2]\n"
      "    bs = np.mean([1000 * np.std(np.linalg.norm(e[:, a] - e[:, b], axis=1)[ok[:, a] & ok[:, b]]) for a, b in bones])\n"
      "    tot = 0.0\n"
      "    for f in range(len(c)):\n"
      "        X, Y = e[f][ok[f]], c[f][ok[f]]; mx, my = X.mean(0), Y.mean(0); U, S, Vt = np.linalg.svd((Y - my).T @ (X - mx) / len(X))\n"
      "        D = np.diag([1, 1, np.sign(np.linalg.det(U) * np.linalg.det(Vt))]); R = U @ D @ Vt; s = np.trace(np.diag(S) @ D) / ((X - mx) ** 2).sum(1).mean()\n"
      "        tot += np.linalg.norm(s * (X - mx) @ R.T + my - Y, axis=1).sum()\n"
      "    pa = 1000 * tot / ok.sum()\n"
      "    res.append(abs(mpjpe - row['mpjpe']) < 1e-6 * mpjpe and abs(1000 * acc[okk].mean() - row['accel']) < 1e-6 * row['accel'] and abs(bs - row['bone_std']) < 1e-6 * bs and abs(pa - row['pa_mpjpe']) < 1e-6 * pa)\n"
      "    res += [mpjpe, row['accel']]\n"
      "n = np.load(d + '/noisy.npy'); print(int((~np.isfinite(n).all(2)).sum() > 0), res[0], res[3], res[4] < res[1], res[5] < 0.2 * res[2], res[1] > 10)");
  // The estimator's drift is slow: a smoother removes the jitter (accel) far more than the error.
  EXPECT_EQ(out, "1 True True True True True\n") << out;
}

TEST(KeypointsCli, KeypointsFromAMotionAreItsJointPositionsAndTheProtocolRuns) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_from_motion"), bvh = data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh";
  RunResult r = run_mdn({"convert", bvh, d + "/walk.npy", "--to-keypoints", "h36m-17"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // numpy's own FK of the BVH: the H36M points are the named joints (Bandai: cm -> mm), the spine
  // the midpoint of pelvis and thorax, the head top the head's End Site.
  const std::string out = numpy(
      "import sys; sys.path.insert(0, '" MDN_SOURCE_DIR "/tests/support'); import numpy_bvh\n"
      "p = numpy_bvh.parse('" + bvh + "'); n = p[0]; k = np.load('" + d + "/walk.npy')\n"
      "names = ['Hips', 'UpperLeg_R', 'LowerLeg_R', 'Foot_R', 'UpperLeg_L', 'LowerLeg_L', 'Foot_L', None, 'Chest', 'Neck', 'Head', 'UpperArm_L', 'LowerArm_L', 'Hand_L', 'UpperArm_R', 'LowerArm_R', 'Hand_R']\n"
      "err = 0\n"
      "for f in [0, 50, 150]:\n"
      "    P, W = numpy_bvh.fk(p, p[5][f]); q = [None if m is None else 10 * P[n.index(m)] for m in names]\n"
      "    q[10] = 10 * numpy_bvh.site(p, P, W, n.index('Head')); q[7] = 0.5 * (q[0] + q[8])\n"
      "    err = max(err, max(np.abs(k[f, j] - q[j]).max() for j in range(17)))\n"
      "print(k.shape, err < 1e-6)");
  EXPECT_EQ(out, "(195, 17, 3) True\n") << out;
  r = run_mdn({"-q", "eval", "--data", small_cmu_data(data), "--keypoints", "coco-17", "--methods", "noisy,gaussian:sigma=1", "--windows", "12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  double noisy[5], gauss[5];
  for (auto [row, v] : {std::pair{"| noisy |", noisy}, std::pair{"| gaussian:sigma=1 |", gauss}}) {
    const size_t at = r.out.find(row);
    ASSERT_NE(at, std::string::npos) << r.out;
    std::istringstream in(r.out.substr(at + std::string(row).size()));
    char bar;
    for (int i = 0; i < 5; ++i) in >> v[i] >> bar;
  }
  EXPECT_LT(gauss[0], noisy[0]);        // MPJPE
  EXPECT_LT(gauss[2], 0.5 * noisy[2]);  // accel
}

TEST(KeypointsCli, RenderAndPlotDrawKeypointClips) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("kp_render"), in = data + "/keypoints/pose2sim_balancing/cam01_json";
  RunResult r = run_mdn({"denoise", in, d + "/smooth", "--layout", "body_25b", "--fps", "60"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"render", in, d + "/smooth", "--layout", "body_25b", "--fps", "60", "--out", d + "/strip.png", "--strip-frames", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The PNG's size from its header: 4 frames x 240 wide, 2 clips x 320 high.
  const std::string png = read_text(d + "/strip.png");
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](size_t at) { return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
                                      (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]); };
  EXPECT_EQ(be32(16), 960);
  EXPECT_EQ(be32(20), 640);
  EXPECT_NE(r.err.find("render: 2 clip(s)"), std::string::npos) << r.err;
  r = run_mdn({"plot", in, d + "/smooth", "--layout", "body_25b", "--fps", "60", "--joints", "Nose,RWrist", "--out", d + "/curves.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(d + "/curves.png"));
  r = run_mdn({"plot", in, "--layout", "body_25b", "--joints", "Elbow", "--out", d + "/bad.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(in + ": has no point 'Elbow' (layout body_25b)"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d + "/bad.png"));
}

TEST(KeypointsCli, ReportShowsTheNumbersOfEvalCleanAndEveryPart) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("kp_report");
  numpy("t = np.arange(90)[:, None, None] / 30.0\n"
        "rest = np.random.default_rng(2).normal(size=(1, 17, 3)) * 0.3\n"
        "np.save('" + d + "/clean.npy', rest + 0.1 * np.sin(2 * np.pi * 0.5 * t + np.arange(17)[None, :, None]))");
  const std::vector<std::string> layout = {"--layout", "h36m-17", "--fps", "30"};
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), layout.begin(), layout.end());
    return a;
  };
  ASSERT_EQ(run_mdn(with({"noise", d + "/clean.npy", d + "/noisy.npy", "--model", "estimator", "--seed", "2"})).exit_code, 0);
  ASSERT_EQ(run_mdn(with({"denoise", d + "/noisy.npy", d + "/den.npy"})).exit_code, 0);
  RunResult r = run_mdn(with({"report", "--clean", d + "/clean.npy", "--noisy", d + "/noisy.npy", "--denoised", d + "/den.npy", "--labels", "gauss",
                              "--out", d + "/rep"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn(with({"-q", "eval", "--clean", d + "/clean.npy", "--noisy", d + "/noisy.npy", "--denoised", d + "/den.npy", "--labels", "gauss",
                    "--json", d + "/eval.json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = nlohmann::json::parse(read_text(d + "/rep/metrics.json"))["rows"], b = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < 2; ++i)
    for (const char* k : {"mpjpe", "pa_mpjpe", "accel", "bone_std", "foot_skate_mm"}) EXPECT_EQ(a[i][k].get<double>(), b[i][k].get<double>()) << i << " " << k;
  EXPECT_LT(a[1]["accel"].get<double>(), a[0]["accel"].get<double>());
  for (const char* f : {"report.html", "report.md", "metrics.json", "render.gif", "filmstrip.png", "curves.png", "mpjpe_per_point.png", "feet.png"})
    EXPECT_TRUE(file_exists(d + "/rep/" + f)) << f;
  EXPECT_NE(read_text(d + "/rep/report.md").find("(feet.png)"), std::string::npos);
  EXPECT_NE(read_text(d + "/rep/report.html").find("data:image/gif;base64,"), std::string::npos);
}

TEST(KeypointsCli, TwoDimensionalProtocolIsInPixelsAndRefusesOtherDims) {
  MDN_REQUIRE_DATA(data);
  RunResult r = run_mdn({"-q", "eval", "--data", small_cmu_data(data), "--keypoints", "coco-17", "--keypoint-dims", "2", "--methods", "noisy,gaussian:sigma=1",
                         "--windows", "8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(2D, px:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| method | MPJPE px |"), std::string::npos) << r.out;
  r = run_mdn({"-q", "eval", "--data", small_cmu_data(data), "--keypoints", "coco-17", "--keypoint-dims", "4", "--methods", "noisy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--keypoint-dims"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}
