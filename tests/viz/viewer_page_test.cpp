// The viewer's scene (viz/viewer_page.hpp) decodes, as its header says, to the forward-kinematics
// positions in mm with +Y up; missing keypoints become runs; a real clip's feet carry contacts, as
// rotations and as 3D keypoints;
// and the report tables mark the best value and recommend a method (viz/metric_table.hpp).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/core/rotation.hpp"
#include "mdn/eval/keypoints_from_motion.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/io/bvh.hpp"
#include "mdn/viz/metric_table.hpp"
#include "mdn/viz/viewer_page.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

std::string unbase64(const std::string& s) {
  auto v = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : 63;
  };
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    acc = (acc << 6) | v(c);
    bits += 6;
    if (bits >= 8) bits -= 8, out += static_cast<char>((acc >> bits) & 0xff);
  }
  return out;
}

// frames x points x 3, as the page's script decodes them.
std::vector<double> decode(const nlohmann::json& clip) {
  const std::string z = unbase64(clip["positions"].get<std::string>());
  const int T = clip["frames"], P = static_cast<int>(clip["names"].size());
  const size_t half = static_cast<size_t>(T) * P * 3;
  std::string raw(2 * half, '\0');
  uLongf n = raw.size();
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &n, reinterpret_cast<const Bytef*>(z.data()), z.size()), Z_OK);
  EXPECT_EQ(n, raw.size());
  const double step = clip["scale"];
  std::vector<double> out(half);
  size_t o = 0;
  for (int p = 0; p < P; ++p)
    for (int c = 0; c < 3; ++c) {
      std::uint16_t acc = 0;
      for (int t = 0; t < T; ++t, ++o) {
        acc = static_cast<std::uint16_t>(acc + (static_cast<unsigned char>(raw[o]) | (static_cast<unsigned char>(raw[half + o]) << 8)));
        out[(static_cast<size_t>(t) * P + p) * 3 + c] = static_cast<std::int16_t>(acc) * step;
      }
    }
  for (const auto& m : clip["missing"])
    for (int t = m[1]; t < m[2]; ++t)
      for (int c = 0; c < 3; ++c) out[(static_cast<size_t>(t) * P + m[0].get<int>()) * 3 + c] = NAN;
  return out;
}

}  // namespace

TEST(ViewerScene, DecodesToTheForwardKinematicsInMillimetresWithYUp) {
  const int T = 40;
  Motion m(test::chain_skeleton(), 30.0, T);  // Y up, 10 mm per unit
  for (int f = 0; f < T; ++f) {
    m.translation(f, 0) = Vec3(3.0 * f, 2.0, -1.0);
    m.rotation(f, 1) = axis_angle_to_quat(Vec3(0, 0, 0.02 * f));
    m.rotation(f, 2) = axis_angle_to_quat(Vec3(0.5 * std::sin(0.3 * f), 0, 0));
  }
  ViewerScene scene;
  scene.clips.push_back({"chain", Clip(m), {{"MPJPE mm", std::vector<double>(T, 1.5)}}});
  const auto j = nlohmann::json::parse(viewer_scene_json(scene));
  const auto& c = j["clips"][0];
  ASSERT_EQ(c["frames"], T);
  ASSERT_EQ(c["names"].size(), 5u);  // four joints and the End Site
  const std::vector<double> got = decode(c);
  const double step = c["scale"];
  EXPECT_LT(step, 0.12);  // a figure about 220 mm tall: 1/2000 of it
  std::vector<Vec3> jp(4), ep(1);
  auto fk = [&](int f, int p) -> Vec3 {
    forward_kinematics(m.skeleton(), m.rotations_of(f), m.translations_of(f), jp.data(), ep.data());
    return (p < 4 ? jp[p] : ep[0]) * 10.0;
  };
  auto at = [&](int f, int p) { return Vec3(got[(f * 5 + p) * 3], got[(f * 5 + p) * 3 + 1], got[(f * 5 + p) * 3 + 2]); };
  // Differences between points and frames are the FK's (the scene is only shifted), and the lowest
  // point of the clip lies on the ground, y = 0.
  double lowest = INFINITY;
  for (int f = 0; f < T; ++f)
    for (int p = 0; p < 5; ++p) {
      EXPECT_LT(((at(f, p) - at(0, 0)) - (fk(f, p) - fk(0, 0))).norm(), 2 * step) << f << " " << p;
      lowest = std::min(lowest, at(f, p).y());
    }
  EXPECT_NEAR(lowest, 0.0, step);
  EXPECT_EQ(c["metrics"]["MPJPE mm"].size(), static_cast<size_t>(T));
  EXPECT_EQ(c["bones"].size(), 4u);
  EXPECT_EQ(j["reference"], -1);
  EXPECT_EQ(c["frame_step"], 1);

  // Past the byte budget, every k-th frame: the kept frames are the FK's frames 0, k, 2k...
  scene.max_bytes = j.dump().size() / 2;
  const auto small = nlohmann::json::parse(viewer_scene_json(scene))["clips"][0];
  const int k = small["frame_step"];
  ASSERT_GE(k, 2);
  EXPECT_EQ(small["frames"], (T + k - 1) / k);
  EXPECT_NEAR(small["fps"].get<double>(), 30.0 / k, 1e-9);
  EXPECT_EQ(small["metrics"]["MPJPE mm"].size(), static_cast<size_t>((T + k - 1) / k));
  const std::vector<double> kept = decode(small);
  const double ks = small["scale"];
  for (int i = 0; i < small["frames"].get<int>(); ++i)
    for (int p = 0; p < 5; ++p) {
      const Vec3 v(kept[(i * 5 + p) * 3], kept[(i * 5 + p) * 3 + 1], kept[(i * 5 + p) * 3 + 2]);
      const Vec3 v0(kept[0], kept[1], kept[2]);
      EXPECT_LT(((v - v0) - (fk(i * k, p) - fk(0, 0))).norm(), 2 * ks) << i << " " << p;
    }
}

TEST(ViewerScene, MissingKeypointsAreRunsAndTwoDimensionalTracksLieInAPlane) {
  Keypoints k(named_layout("coco-17", 2), 30.0, 20);
  for (int f = 0; f < 20; ++f)
    for (int p = 0; p < 17; ++p) k.point(f, p)[0] = 100 + 5 * p + f, k.point(f, p)[1] = 400 - 20 * p;
  for (int f = 5; f < 9; ++f) k.point(f, 2)[0] = NAN;
  ViewerScene scene;
  scene.clips.push_back({"kp", Clip(k), {}});
  const auto j = nlohmann::json::parse(viewer_scene_json(scene));
  EXPECT_EQ(j["dims"], 2);
  EXPECT_EQ(j["unit"], "px");
  const auto& c = j["clips"][0];
  ASSERT_EQ(c["missing"].size(), 1u);
  EXPECT_EQ(c["missing"][0], nlohmann::json({2, 5, 9}));
  const std::vector<double> got = decode(c);
  for (int f = 0; f < 20; ++f)
    for (int p = 0; p < 17; ++p) {
      const double* v = &got[(f * 17 + p) * 3];
      if (p == 2 && f >= 5 && f < 9) {
        EXPECT_TRUE(std::isnan(v[0]));
        continue;
      }
      EXPECT_NEAR(v[0] - got[0], (5 * p + f) - 0.0, 0.35);  // x right as in the image
      EXPECT_NEAR(v[1] - got[1], 20 * p, 0.35);            // image y down is display y up
      EXPECT_NEAR(v[2], 0.0, 1e-9);
    }
}

TEST(ViewerScene, ARealClipCarriesItsFootContacts) {
  MDN_REQUIRE_DATA(data);
  const Motion m = read_bvh(data + "/cmu/02/02_01.bvh");
  ViewerScene scene;
  scene.clips.push_back({"walk", Clip(m), {}});
  const auto c = nlohmann::json::parse(viewer_scene_json(scene))["clips"][0];
  ASSERT_GE(c["contacts"].size(), 2u);
  for (const auto& k : c["contacts"]) {
    const int p = k["point"];
    ASSERT_LT(p, static_cast<int>(c["names"].size()));
    EXPECT_FALSE(k["runs"].empty()) << k["name"];  // a walk plants each foot
    if (p < m.num_joints()) {
      EXPECT_EQ(c["names"][p], k["name"]);
    }
  }
}

TEST(ViewerScene, ThreeDimensionalKeypointsCarryTheirFootContacts) {
  // The same walk as h36m-17 keypoints: its ankles carry the contacts the keypoint detection finds.
  MDN_REQUIRE_DATA(data);
  const Keypoints k = keypoints_from_motion(read_bvh(data + "/cmu/02/02_01.bvh"), "h36m-17");
  ViewerScene scene;
  scene.clips.push_back({"walk", Clip(k), {}});
  const auto c = nlohmann::json::parse(viewer_scene_json(scene))["clips"][0];
  const FootRig rig = find_foot_rig(k.layout());
  const FootContacts expected = detect_contacts(k, rig, keypoint_unit_mm(k, rig));
  ASSERT_EQ(c["contacts"].size(), 2u);
  for (int p = 0; p < 2; ++p) {
    const auto& shown = c["contacts"][p];
    EXPECT_EQ(shown["point"], rig.points[p].joint);
    EXPECT_EQ(c["names"][rig.points[p].joint], shown["name"]);
    const auto runs = contact_runs(expected, p);
    ASSERT_FALSE(runs.empty());  // a walk plants each foot
    ASSERT_EQ(shown["runs"].size(), runs.size());
    EXPECT_EQ(shown["runs"][0][0], runs[0].first);
    EXPECT_EQ(shown["runs"][0][1], runs[0].second);
  }
  Keypoints flat(named_layout("h36m-17", 2), 30.0, 20);
  ViewerScene two;
  two.clips.push_back({"flat", Clip(flat), {}});
  EXPECT_TRUE(nlohmann::json::parse(viewer_scene_json(two))["clips"][0]["contacts"].empty());
}

TEST(MetricTable, MarksTheLowestOrTheNearestToTheTargetAndRecommendsTheLowestPrimary) {
  MetricTable t;
  t.rows = {"noisy", "a", "b", "c"};
  t.columns = {{"MPJPE", {50, 20, 18, NAN}, 1}, {"accel", {9, 3, 5, 2}, 2}, {"grad", {0.9, 0.1, 0.25, 0.3}, 2, 0.2}};
  const auto best = best_rows(t);
  EXPECT_EQ(best[0], std::vector<size_t>({2}));     // NaN never wins, noisy does not compete
  EXPECT_EQ(best[1], std::vector<size_t>({3}));
  EXPECT_EQ(best[2], std::vector<size_t>({2}));     // |0.25 - 0.2| is the smallest
  const Recommendation r = recommend(t, 0, 1);
  EXPECT_EQ(r.row, 2u);
  EXPECT_NE(r.why.find("b: the lowest MPJPE of the 3 methods (18.0 against 50.0 for noisy)"), std::string::npos) << r.why;
  EXPECT_NE(r.why.find("a is smoother"), std::string::npos) << r.why;  // c has no MPJPE, a is the smoothest with one
  const std::string html = table_html(t);
  EXPECT_NE(html.find("<td class=\"best\"><b>18.0</b></td>"), std::string::npos) << html;
  EXPECT_NE(table_markdown(t).find("| **2.00** |"), std::string::npos);
  t.columns[0].values = {50, 18.04, 17.96, 30};  // equal as printed: both marked
  EXPECT_EQ(best_rows(t)[0], std::vector<size_t>({1, 2}));
}
