// `--keep-contacts` through the command line: on a noisy walk it pins the feet (skating falls,
// MPJPE holds), changes only the legs' rotation channels, and refuses a figure without legs or an
// unknown ankle with one line and exit 2, writing nothing; `mdn stream --keep-contacts` pins them
// as frames arrive. `mdn plot --feet` draws the feet.
// $MDN_CONTACT_DETECTOR replaces the shipped contact detector.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/feet/foot_rig.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "mdn/noise/keypoint_noise.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

// Checks that two h36m-17 tracks of the same clip differ only at the knees and ankles (points 2, 3,
// 5 and 6); returns how many values differ.
long changed_h36m_leg_values(const Keypoints& plain, const Keypoints& kept) {
  long changed = 0;
  for (int f = 0; f < plain.num_frames(); ++f)
    for (int p = 0; p < plain.num_points(); ++p)
      for (int c = 0; c < 3; ++c) {
        const bool leg = p == 2 || p == 3 || p == 5 || p == 6;
        if (!leg) {
          EXPECT_EQ(plain.point(f, p)[c], kept.point(f, p)[c]) << "frame " << f << " point " << p;
        }
        changed += plain.point(f, p)[c] != kept.point(f, p)[c];
      }
  return changed;
}

// Checks that the BVH texts `plain` and `kept` of the same clip differ only in the legs' hip, knee
// and ankle rotation channels of `clean`'s skeleton; returns how many values differ.
long changed_leg_values(const std::string& clean, const std::string& plain, const std::string& kept) {
  const Motion m = read_bvh(clean);
  const FootRig rig = find_foot_rig(m.skeleton());
  EXPECT_EQ(rig.legs.size(), 2u);
  std::vector<bool> leg(m.skeleton().num_channels(), false);
  for (const Leg& l : rig.legs)
    for (int j : {l.hip, l.knee, l.ankle})
      for (size_t c = 0; c < m.skeleton().joint(j).channels.size(); ++c)
        if (is_rotation(m.skeleton().joint(j).channels[c])) leg[m.skeleton().channel_offset(j) + c] = true;
  const auto a = bvh_motion_tokens(plain), b = bvh_motion_tokens(kept);
  EXPECT_EQ(a.size(), b.size());
  long changed = 0;
  for (size_t f = 0; f < std::min(a.size(), b.size()); ++f)
    for (size_t c = 0; c < a[f].size(); ++c) {
      if (!leg[c] && a[f][c] != b[f][c]) {
        ADD_FAILURE() << "frame " << f << " channel " << c << " changed: " << a[f][c] << " -> " << b[f][c];
        return changed;
      }
      changed += a[f][c] != b[f][c];
    }
  return changed;
}

}  // namespace

TEST(KeepContactsCli, PinsTheFeetOfANoisyWalkAndTouchesOnlyTheLegs) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("keepcontacts"), clean = data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh";
  ASSERT_EQ(run_mdn({"noise", clean, d + "/noisy.bvh", "--seed", "5"}).exit_code, 0);
  RunResult r = run_mdn({"denoise", d + "/noisy.bvh", d + "/plain.bvh", "--method", "gaussian:sigma=2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("keep-contacts:"), std::string::npos) << r.err;
  r = run_mdn({"denoise", d + "/noisy.bvh", d + "/kept.bvh", "--method", "gaussian:sigma=2", "--keep-contacts"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The command says what the pins did: the foot points, and the skate on the contacts it pinned.
  double share = 0, before = 0, after = 0;
  const size_t at = r.err.find("keep-contacts: 6 foot points, in contact on ");
  ASSERT_NE(at, std::string::npos) << r.err;
  ASSERT_EQ(std::sscanf(r.err.c_str() + at, "keep-contacts: 6 foot points, in contact on %lf%% of their frames; foot skate there %lf -> %lf", &share,
                        &before, &after),
            3)
      << r.err;
  EXPECT_GT(share, 20);
  EXPECT_LT(share, 90);
  EXPECT_GT(before, 2.0);
  EXPECT_LT(after, 0.2 * before);
  r = run_mdn({"-q", "eval", "--clean", clean, "--noisy", d + "/noisy.bvh", "--denoised", d + "/plain.bvh", d + "/kept.bvh", "--labels", "plain,kept",
               "--json", d + "/eval.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(rows.size(), 3u);
  const double skate_plain = rows[1]["foot_skate_mm"], skate_kept = rows[2]["foot_skate_mm"];
  EXPECT_LT(skate_kept, 0.5 * skate_plain);
  EXPECT_LT(rows[2]["mpjpe_mm"].get<double>(), 1.03 * rows[1]["mpjpe_mm"].get<double>());
  // Every channel outside the legs' hip, knee and ankle rotations is the plain run's, as written.
  EXPECT_GT(changed_leg_values(clean, read_text(d + "/plain.bvh"), read_text(d + "/kept.bvh")), 100);
  r = run_mdn({"plot", "--feet", clean, d + "/kept.bvh", "--out", d + "/feet.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(d + "/feet.png"));

  // $MDN_CONTACT_DETECTOR replaces the shipped detector: one that never sees a contact pins
  // nothing; a file that is not a detector is refused in one line naming it, nothing written.
  auto never = nlohmann::json::parse(read_text(std::string(MDN_SOURCE_DIR) + "/models/contact-detector.json"));
  never["threshold"] = 1e6;  // above every logit
  write_text(d + "/never.json", never.dump());
  const auto denoise = mdn_command({"denoise", d + "/noisy.bvh", d + "/never.bvh", "--method", "gaussian:sigma=2", "--keep-contacts"});
  r = run_shell("MDN_CONTACT_DETECTOR='" + d + "/never.json' " + denoise);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(d + "/never.bvh"), read_text(d + "/plain.bvh"));
  write_text(d + "/notes.json", "{\"format\": \"something else\"}");
  r = run_shell("MDN_CONTACT_DETECTOR='" + d + "/notes.json' " + mdn_command({"denoise", d + "/noisy.bvh", d + "/bad.bvh", "--method", "gaussian", "--keep-contacts"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/notes.json: not a contact detector"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(file_exists(d + "/bad.bvh"));
}

// 3D keypoints (h36m-17 of a Bandai walk, estimator noise): `--keep-contacts` pins the ankles
// (the knees and ankles alone move), `mdn eval --clean` measures the skate fall, and 2D points are
// refused in one line, exit 2, nothing written.
TEST(KeepContactsCli, PinsTheAnklesOf3DKeypoints) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("keepcontacts_keypoints");
  const Keypoints clean = keypoints_from_motion(read_bvh(data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh"), "h36m-17");
  const Keypoints noisy = noisy_keypoints(clean, keypoint_noise_preset("estimator"), 1.0, 5);
  write_keypoints(clean, keypoint_file_of(clean, KeypointFormat::Npy), d + "/clean.npy");
  write_keypoints(noisy, keypoint_file_of(noisy, KeypointFormat::Npy), d + "/noisy.npy");
  RunResult r = run_mdn({"denoise", d + "/noisy.npy", d + "/plain.npy", "--layout", "h36m-17", "--method", "gaussian:sigma=2", "--fill"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mdn({"denoise", d + "/noisy.npy", d + "/kept.npy", "--layout", "h36m-17", "--method", "gaussian:sigma=2", "--fill", "--keep-contacts"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("keep-contacts: 2 foot points"), std::string::npos) << r.err;
  r = run_mdn({"-q", "eval", "--clean", d + "/clean.npy", "--noisy", d + "/noisy.npy", "--denoised", d + "/plain.npy", d + "/kept.npy", "--labels",
               "plain,kept", "--layout", "h36m-17", "--json", d + "/eval.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_LT(rows[2]["foot_skate_mm"].get<double>(), 0.5 * rows[1]["foot_skate_mm"].get<double>());
  EXPECT_LT(rows[2]["mpjpe"].get<double>(), 1.03 * rows[1]["mpjpe"].get<double>());
  KeypointReadOptions h36m;
  h36m.layout = "h36m-17";
  const Keypoints plain = read_keypoints(d + "/plain.npy", h36m).clip, kept = read_keypoints(d + "/kept.npy", h36m).clip;
  EXPECT_GT(changed_h36m_leg_values(plain, kept), 100);
  // The plot's panels are checked against the rotation path in tests/feet/keypoint_pins_test.cpp.
  r = run_mdn({"plot", "--feet", d + "/clean.npy", d + "/kept.npy", "--layout", "h36m-17", "--out", d + "/feet.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("plot: 2 foot points of 2 keypoint clip(s), contacts of clean.npy shaded"), std::string::npos) << r.err;
  EXPECT_TRUE(file_exists(d + "/feet.png"));
  Keypoints flat(named_layout("h36m-17", 2), 30, 10);
  write_keypoints(flat, keypoint_file_of(flat, KeypointFormat::Npy), d + "/flat.npy");
  r = run_mdn({"denoise", d + "/flat.npy", d + "/flat_out.npy", "--layout", "h36m-17", "--keep-contacts"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/flat.npy: --keep-contacts needs 3D keypoints"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(file_exists(d + "/flat_out.npy"));
  r = run_mdn({"plot", "--feet", d + "/flat.npy", "--layout", "h36m-17", "--out", d + "/flat.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/flat.npy: --keep-contacts needs 3D keypoints"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d + "/flat.svg"));
}

// `mdn stream --keep-contacts`: the stream pins the feet on contacts it decides as frames arrive;
// against the same stream without it, skating falls by more than half, no frame pops, and only the
// legs' rotation channels change.
TEST(KeepContactsCli, TheStreamPinsTheFeetAsFramesArrive) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("keepcontacts_stream"), clean = data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh";
  ASSERT_EQ(run_mdn({"noise", clean, d + "/noisy.bvh", "--seed", "5"}).exit_code, 0);
  RunResult plain = run_mdn({"-q", "stream", d + "/noisy.bvh", "--method", "kalman", "--lookahead", "2"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  RunResult kept = run_mdn({"-q", "stream", d + "/noisy.bvh", "--method", "kalman", "--lookahead", "2", "--keep-contacts"});
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  write_text(d + "/plain.bvh", plain.out);
  write_text(d + "/kept.bvh", kept.out);
  RunResult r = run_mdn({"-q", "eval", "--clean", clean, "--noisy", d + "/noisy.bvh", "--denoised", d + "/plain.bvh", d + "/kept.bvh", "--labels",
                         "plain,kept", "--json", d + "/eval.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_LT(rows[2]["foot_skate_mm"].get<double>(), 0.5 * rows[1]["foot_skate_mm"].get<double>());
  // A stream decides a contact's end with two frames of future and holds the foot meanwhile: on
  // this clip MPJPE 23.1 -> 24.5 mm (+6.4%; the offline --keep-contacts run: -2.6%; the test
  // splits' figures are in docs/feet.md). What is asserted: no pop (the worst frame stays within
  // 2 cm of the plain stream's worst).
  EXPECT_LT(rows[2]["mpjpe_max_mm"].get<double>(), rows[1]["mpjpe_max_mm"].get<double>() + 20);
  EXPECT_GT(changed_leg_values(clean, plain.out, kept.out), 100);
}

namespace {

// Keypoints as `mdn stream` reads them: one JSON array of points a line, null for a missing point.
std::string json_lines(const Keypoints& k) {
  std::string out;
  for (int f = 0; f < k.num_frames(); ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int p = 0; p < k.num_points(); ++p)
      frame.push_back(k.missing(f, p) ? nlohmann::json(nullptr) : nlohmann::json(std::vector<double>(k.point(f, p), k.point(f, p) + k.dims())));
    out += frame.dump() + "\n";
  }
  return out;
}

Keypoints from_json_lines(const std::string& text, std::shared_ptr<const KeypointLayout> layout) {
  std::vector<std::string> lines;
  for (size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) lines.push_back(text.substr(at, end - at));
  Keypoints k(layout, 30, static_cast<int>(lines.size()));
  for (size_t f = 0; f < lines.size(); ++f) {
    const auto frame = nlohmann::json::parse(lines[f]);
    for (int p = 0; p < k.num_points(); ++p)
      for (int c = 0; c < k.dims(); ++c) k.point(static_cast<int>(f), p)[c] = frame[p][c].get<double>();
  }
  return k;
}

}  // namespace

// The same on 3D keypoint lines with a pose estimator's noise: skating falls, no frame pops, only
// the knees and ankles move; 2D points and a layout without legs are refused in one line, exit 2,
// before any frame is written.
TEST(KeepContactsCli, TheStreamPinsTheFeetOf3DKeypointLines) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("keepcontacts_stream_keypoints");
  const Keypoints clean = keypoints_from_motion(read_bvh(data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh"), "h36m-17");
  const Keypoints noisy = noisy_keypoints(clean, keypoint_noise_preset("estimator"), 1.0, 5);
  write_text(d + "/noisy.jsonl", json_lines(noisy));
  const std::vector<std::string> args = {"-q", "stream", d + "/noisy.jsonl", "--layout", "h36m-17", "--method", "kalman", "--lookahead", "2", "--fill"};
  RunResult plain = run_mdn(args);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  std::vector<std::string> pinning = args;
  pinning.push_back("--keep-contacts");
  RunResult kept = run_mdn(pinning);
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  const Keypoints p = from_json_lines(plain.out, clean.shared_layout()), k = from_json_lines(kept.out, clean.shared_layout());
  ASSERT_EQ(k.num_frames(), clean.num_frames());
  write_keypoints(clean, keypoint_file_of(clean, KeypointFormat::Npy), d + "/clean.npy");
  write_keypoints(noisy, keypoint_file_of(noisy, KeypointFormat::Npy), d + "/noisy.npy");
  write_keypoints(p, keypoint_file_of(p, KeypointFormat::Npy), d + "/plain.npy");
  write_keypoints(k, keypoint_file_of(k, KeypointFormat::Npy), d + "/kept.npy");
  RunResult r = run_mdn({"-q", "eval", "--clean", d + "/clean.npy", "--noisy", d + "/noisy.npy", "--denoised", d + "/plain.npy", d + "/kept.npy", "--labels",
                         "plain,kept", "--layout", "h36m-17", "--json", d + "/eval.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(read_text(d + "/eval.json"))["rows"];
  ASSERT_EQ(rows.size(), 3u);
  // Measured 7.88 -> 6.03 mm/frame (0.77x; 5.63 with the detector of 2026-12-22; the offline pins on this clip: 0.4x): the stream's
  // contacts, decided with two frames of future on drifting points, find fewer plants (docs/feet.md).
  EXPECT_LT(rows[2]["foot_skate_mm"].get<double>(), 0.85 * rows[1]["foot_skate_mm"].get<double>());
  const auto worst_frame = [&](const Keypoints& e) {
    double worst = 0;
    for (int f = 0; f < e.num_frames(); ++f) {
      double sum = 0;
      for (int q = 0; q < e.num_points(); ++q)
        sum += (Eigen::Map<const Eigen::Vector3d>(e.point(f, q)) - Eigen::Map<const Eigen::Vector3d>(clean.point(f, q))).norm();
      worst = std::max(worst, sum / e.num_points());
    }
    return worst;
  };
  EXPECT_LT(worst_frame(k), worst_frame(p) + 20);  // no pop: the worst frame within 2 cm of the plain stream's
  EXPECT_GT(changed_h36m_leg_values(p, k), 100);
  write_text(d + "/flat.jsonl", "[[0,0],[1,1]]\n[[0,0],[1,1]]\n");
  write_text(d + "/legless.jsonl", "[[0,0,0],[1,1,1]]\n[[0,0,0],[1,1,1]]\n");
  for (const auto& [file, says] : std::vector<std::pair<std::string, std::string>>{{d + "/flat.jsonl", "--keep-contacts needs 3D keypoints"},
                                                                                  {d + "/legless.jsonl", "has no legs"}}) {
    r = run_mdn({"stream", file, "--method", "one-euro", "--keep-contacts"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(file + ": " + (says == "has no legs" ? "--keep-contacts: the layout" : says)), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(KeepContactsCli, AFigureWithoutLegsOrAnUnknownAnkleIsRefused) {
  MDN_REQUIRE_DATA(data);
  const std::string d = temp_dir("keepcontacts_bad");
  const std::string legless = data + "/other/fixtures/pybvh_full_precision_frame_time.bvh";
  RunResult r = run_mdn({"denoise", legless, d + "/o.bvh", "--method", "gaussian", "--keep-contacts"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(legless + ": --keep-contacts: no legs found"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(file_exists(d + "/o.bvh"));
  const std::string walk = data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh";
  r = run_mdn({"denoise", walk, d + "/o.bvh", "--method", "gaussian", "--keep-contacts", "--ankles", "Foot_L,Nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(walk + ": has no joint 'Nope'"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d + "/o.bvh"));
  // A stream refuses them before it writes anything.
  for (const auto& args : std::vector<std::vector<std::string>>{{"stream", legless, "--method", "one-euro", "--keep-contacts"},
                                                               {"stream", walk, "--method", "one-euro", "--keep-contacts", "--ankles", "Foot_L,Nope"}}) {
    r = run_mdn(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  r = run_mdn({"plot", walk, "--out", d + "/p.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--joints NAMES or --feet"), std::string::npos) << r.err;
}

// `mdn eval --keypoints LAYOUT --streaming L --keep-contacts`: the methods run as streams, their
// +keep-contacts rows are pinned as a stream pins (not as the offline pins), the table says how the
// stream's contacts agree with the clean ones, and a method that does not stream is refused.
TEST(KeepContactsCli, TheKeypointTablesMeasureTheStreamsPins) {
  MDN_REQUIRE_DATA(data);
  const std::string cmu = small_cmu_data(data);
  const auto row_of = [](const std::string& out, const std::string& method) {
    const size_t at = out.find("| " + method + " |");
    std::vector<double> v;
    if (at == std::string::npos) return v;
    std::istringstream in(out.substr(at + method.size() + 4, out.find('\n', at) - at - method.size() - 4));
    double x;
    char bar;
    while (in >> x >> bar) v.push_back(x);
    return v;
  };
  const std::vector<std::string> base = {"-q", "eval", "--data", cmu, "--keypoints", "h36m-17", "--methods", "kalman:lookahead=2", "--windows", "30", "--keep-contacts"};
  RunResult offline = run_mdn(base);
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  std::vector<std::string> args = base;
  args.insert(args.end(), {"--streaming", "2"});
  RunResult streamed = run_mdn(args);
  ASSERT_EQ(streamed.exit_code, 0) << streamed.err;
  EXPECT_NE(streamed.out.find("streaming at lookahead 2"), std::string::npos) << streamed.out;
  EXPECT_NE(streamed.out.find("With --keep-contacts at lookahead 2, the contacts a stream decides"), std::string::npos) << streamed.out;
  const auto plain = row_of(streamed.out, "kalman:model=cv:q=3000:lookahead=2"), pinned = row_of(streamed.out, "kalman:model=cv:q=3000:lookahead=2 +keep-contacts"),
             pinned_offline = row_of(offline.out, "kalman:model=cv:q=3000:lookahead=2 +keep-contacts");
  ASSERT_EQ(plain.size(), 9u) << streamed.out;
  ASSERT_EQ(pinned.size(), 9u) << streamed.out;
  ASSERT_EQ(pinned_offline.size(), 9u) << offline.out;
  EXPECT_EQ(plain, row_of(offline.out, "kalman:model=cv:q=3000:lookahead=2"));  // the method itself: its offline run is its stream run
  EXPECT_LT(pinned[5], plain[5]);                                                 // foot skate
  EXPECT_NE(pinned[5], pinned_offline[5]);
  args[7] = "gaussian:sigma=2";
  RunResult r = run_mdn(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not stream"), std::string::npos) << r.err;
}
