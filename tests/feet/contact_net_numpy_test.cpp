// The learned contact detector's features and network against an independent numpy computation:
// numpy reads the foot points of a noisy shared clip, computes the ten channels of
// feet/contact_features.hpp by their definitions and runs the dilated convolutions of
// feet/contact_net.hpp on a detector file with random weights; detect_contacts with that detector
// marks exactly the frames whose numpy logit is above the file's threshold, once runs and gaps
// shorter than 0.1 s are cleaned; an ensemble file's logit is the mean of its members' numpy ones.
#include <gtest/gtest.h>

#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mdn/feet/contact_features.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/noise/noise_model.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

nlohmann::json random_matrix(std::mt19937_64& rng, int rows, int cols, double scale) {
  std::normal_distribution<double> n(0, scale);
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < rows; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < cols; ++c) row.push_back(n(rng));
    m.push_back(row);
  }
  return m;
}

// A detector file of random weights (hidden 6, kernel 3, dilations 1 2 3).
nlohmann::json random_detector(unsigned seed) {
  std::mt19937_64 rng(seed);
  const int H = 6, K = 3;
  nlohmann::json layers = nlohmann::json::array();
  for (int l = 0; l < 3; ++l) {
    nlohmann::json w = nlohmann::json::array();
    for (int o = 0; o < H; ++o) w.push_back(random_matrix(rng, H, K, 0.3));
    layers.push_back({{"w", w}, {"b", random_matrix(rng, 1, H, 0.3)[0]}});
  }
  return {{"format", "mdn-contact-net"}, {"version", 1}, {"channels", kContactFeatures}, {"hidden", H}, {"kernel", K}, {"dilations", {1, 2, 3}},
          {"fps", 30}, {"in_w", random_matrix(rng, H, kContactFeatures, 1.0)}, {"in_b", random_matrix(rng, 1, H, 0.3)[0]}, {"layers", layers},
          {"out_w", random_matrix(rng, 1, H, 1.0)[0]}, {"out_b", 0.1}, {"threshold", 0.2}};
}

// The one-line error read_contact_net gives on `path` (empty where it reads the file).
std::string read_error(const std::string& path) {
  try {
    read_contact_net(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_numpy_agrees(const std::string& data, const nlohmann::json& detector, const std::string& d) {
  const Motion clean = read_bvh(data + "/other/bandai_namco/dataset-1_walk_normal_001.bvh").slice(0, 120);
  std::vector<int> body;
  for (int j = 2; j < clean.num_joints(); ++j) body.push_back(j);
  NoiseSpec noise;
  noise.sigma = 0.1;
  noise.space = NoiseSpace::Rotation;
  const Motion noisy = noisy_motion(clean, body, noise, 5);
  const FootRig rig = find_foot_rig(noisy.skeleton());
  ASSERT_EQ(rig.points.size(), 6u);
  const Eigen::MatrixXd x = foot_point_positions_mm(noisy, rig);
  std::vector<int> legs;
  for (const auto& p : rig.points) legs.push_back(p.leg);
  const UpAxis up = find_up_axis(noisy, rig);
  ASSERT_EQ(up.axis, 1);
  write_text(d + "/net.json", detector.dump());
  {
    std::ofstream out(d + "/points.txt");
    out << std::setprecision(17);
    for (int f = 0; f < x.rows(); ++f) {
      for (int c = 0; c < x.cols(); ++c) out << x(f, c) << " ";
      out << "\n";
    }
    std::ofstream l(d + "/legs.txt");
    for (int v : legs) l << v << "\n";
  }
  write_text(d + "/net.py", R"PY(
import sys, json, numpy as np
d = sys.argv[1]
x = np.loadtxt(d + '/points.txt'); legs = np.loadtxt(d + '/legs.txt').astype(int)
T, P = x.shape[0], x.shape[1] // 3
p = x.reshape(T, P, 3)
h = p[:, :, 1]
v = np.gradient(p, axis=0)                          # central differences, one-sided at the ends
vh = np.hypot(v[:, :, 0], v[:, :, 2]); vu = v[:, :, 1]; sp = np.linalg.norm(v, axis=2)
floor = np.quantile(h, 0.05, axis=0)                # linear interpolation
ground = floor.min()
d3 = x[3:] - 3 * x[2:-1] + 3 * x[1:-2] - x[:-3]
jit = np.median(np.abs(d3)) / (0.6745 * np.sqrt(20))
g = h - ground
F = np.zeros((P, 10, T))
for k in range(P):
    own = legs == legs[k]; other = ~own
    F[k] = [(h[:, k] - floor[k]) / 100, g[:, k] / 100, vh[:, k] / 30, vu[:, k] / 30, np.full(T, jit / 30), g.min(1) / 100,
            g[:, own].min(1) / 100, g[:, other].min(1) / 100, sp[:, own].min(1) / 30, sp[:, other].min(1) / 30]
n = json.load(open(d + '/net.json'))
def conv(hh, w, b, dil):                            # w: out x in x kernel, zero padding
    K = w.shape[2]; pad = (K - 1) // 2 * dil
    z = np.pad(hh, ((0, 0), (pad, pad)))
    return b[:, None] + sum(w[:, :, j] @ z[:, j * dil: j * dil + hh.shape[1]] for j in range(K))
def logit(m, f):
    hh = np.array(m['in_w']) @ f + np.array(m['in_b'])[:, None]
    for layer, dil in zip(m['layers'], m['dilations']):
        hh = hh + np.maximum(conv(hh, np.array(layer['w']), np.array(layer['b']), dil), 0)
    return np.array(m['out_w']) @ hh + m['out_b']
for k in range(P):
    z = np.mean([logit(m, F[k]) for m in n.get('members', [n])], axis=0)
    on = list(z > n['threshold'])                   # then gaps and runs under 0.1 s (3 frames) cleaned
    i = 0
    while i < T:
        j = i
        while j < T and on[j] == on[i]: j += 1
        if not on[i] and i > 0 and j < T and j - i < 3: on[i:j] = [True] * (j - i)
        i = j
    i = 0
    while i < T:
        j = i
        while j < T and on[j] == on[i]: j += 1
        if on[i] and j - i < 3: on[i:j] = [False] * (j - i)
        i = j
    print(' '.join('%.9g' % t for t in F[k].ravel()))
    print(' '.join('%.9g' % t for t in z))
    print(' '.join(str(int(t)) for t in on))
)PY");
  const RunResult r = run_shell("/usr/bin/python3 " + d + "/net.py " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ContactNet net = read_contact_net(d + "/net.json");
  const auto features = contact_features(x, legs, up);
  ContactOptions o;
  o.net = &net;
  const FootContacts c = detect_contacts(x, noisy.fps(), up, o, legs);
  std::istringstream in(r.out);
  long positive = 0, cleaned = 0;
  for (int k = 0; k < 6; ++k) {
    for (int i = 0; i < kContactFeatures; ++i)
      for (int f = 0; f < x.rows(); ++f) {
        double want;
        in >> want;
        ASSERT_NEAR(features[k](i, f), want, 1e-5 * std::max(1.0, std::abs(want))) << "point " << k << " channel " << i << " frame " << f;
      }
    const Eigen::VectorXf z = net.logits(features[k]);
    bool near_threshold = false;
    for (int f = 0; f < x.rows(); ++f) {
      double want;
      in >> want;
      ASSERT_NEAR(z(f), want, 1e-3 * std::max(1.0, std::abs(want))) << "point " << k << " frame " << f;
      near_threshold |= std::abs(want - net.threshold) < 1e-3;
    }
    ASSERT_FALSE(near_threshold) << "point " << k << ": a logit at the threshold leaves the decision to rounding";
    for (int f = 0; f < x.rows(); ++f) {
      int want;
      in >> want;
      EXPECT_EQ(c.on[k][f], want) << "point " << k << " frame " << f;
      positive += want;
      cleaned += (z(f) > net.threshold) != (want == 1);
    }
  }
  EXPECT_GT(positive, 0);
  EXPECT_LT(positive, 6 * x.rows());
  EXPECT_GT(cleaned, 0) << "no short run or gap to clean: the test does not reach the cleaning";
  // The thresholds decide where the detector is turned off, and on the clean clip.
  o.learned = false;
  const FootContacts rule = detect_contacts(x, noisy.fps(), up, o, legs);
  const FootContacts clean_rule = detect_contacts(foot_point_positions_mm(clean, rig), clean.fps(), up, o, legs);
  o.learned = true;
  EXPECT_EQ(detect_contacts(foot_point_positions_mm(clean, rig), clean.fps(), up, o, legs).on, clean_rule.on);
  EXPECT_NE(rule.on, c.on);
}

}  // namespace

TEST(ContactNet, FeaturesAndNetworkAgreeWithNumpy) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  expect_numpy_agrees(data, random_detector(11), temp_dir("contactnet"));
}

TEST(ContactNet, AnEnsemblesLogitIsTheMeanOfItsMembersAsNumpyComputesIt) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  nlohmann::json members = nlohmann::json::array();
  for (unsigned seed : {11u, 12u, 13u}) {
    nlohmann::json m = random_detector(seed);
    for (const char* k : {"format", "version", "channels", "fps", "threshold"}) m.erase(k);
    members.push_back(m);
  }
  members[2]["dilations"] = {1, 4, 2};  // members may differ
  const nlohmann::json ensemble = {{"format", "mdn-contact-net"}, {"version", 1}, {"channels", kContactFeatures}, {"fps", 30},
                                   {"threshold", -30.37}, {"members", members}};  // the members' mean falls from -80 to -10
  const std::string d = temp_dir("contactnet_ensemble");
  ASSERT_NO_FATAL_FAILURE(expect_numpy_agrees(data, ensemble, d));
  const ContactNet net = read_contact_net(d + "/net.json");
  EXPECT_EQ(net.members.size(), 3u);
  nlohmann::json bad = ensemble;
  bad["members"][1]["layers"][0]["w"][1].erase(0);
  write_text(d + "/bad.json", bad.dump());
  const std::string short_member = read_error(d + "/bad.json");
  EXPECT_NE(short_member.find("member 1: layer 0"), std::string::npos) << "an ensemble with a short member: " << short_member;
  bad["members"] = nlohmann::json::array();
  write_text(d + "/empty.json", bad.dump());
  EXPECT_THROW(read_contact_net(d + "/empty.json"), InputError);
}

TEST(ContactNet, AMalformedDetectorFileNamesItself) {
  const std::string d = temp_dir("contactnetbad");
  nlohmann::json j = random_detector(3);
  j["layers"][1]["w"][2].erase(0);
  write_text(d + "/bad.json", j.dump());
  const std::string missing_row = read_error(d + "/bad.json");
  EXPECT_NE(missing_row.find("bad.json"), std::string::npos) << "a detector with a missing row: " << missing_row;
  EXPECT_NE(missing_row.find("layer 1"), std::string::npos) << missing_row;
  write_text(d + "/trunc.json", j.dump().substr(0, 100));
  EXPECT_THROW(read_contact_net(d + "/trunc.json"), InputError);
  EXPECT_THROW(read_contact_net(d + "/missing.json"), InputError);
  j = random_detector(3);
  j["kernel"] = 999999999;  // refused by its arrays' sizes, before anything that size is allocated
  write_text(d + "/huge.json", j.dump());
  EXPECT_NE(read_error(d + "/huge.json").find("layer 0 w should have 999999999 columns"), std::string::npos) << read_error(d + "/huge.json");
  j = random_detector(3);
  j["channels"] = kContactFeatures + 1;
  write_text(d + "/wide.json", j.dump());
  EXPECT_THROW(read_contact_net(d + "/wide.json"), InputError);
}
