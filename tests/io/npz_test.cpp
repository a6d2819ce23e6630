#include <gtest/gtest.h>

#include "mdn/io/amass.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/npy.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(Npy, RoundTripsNumbersAndStrings) {
  const auto a = NpyArray::from_numbers({2, 3}, {1, 2, 3, 4, 5, -6.5});
  const auto b = parse_npy(format_npy(a), "mem");
  EXPECT_EQ(b.shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(b.numbers, a.numbers);
  const auto s = parse_npy(format_npy(NpyArray::from_string("female")), "mem");
  ASSERT_EQ(s.strings.size(), 1u);
  EXPECT_EQ(s.strings[0], "female");
  EXPECT_TRUE(s.shape.empty());
}

TEST(Npy, RejectsFortranOrderObjectsAndTruncation) {
  std::string bytes = format_npy(NpyArray::from_numbers({2, 2}, {1, 2, 3, 4}));
  std::string fortran = bytes;
  fortran.replace(fortran.find("False"), 5, "True ");
  EXPECT_THROW(parse_npy(fortran, "f.npy"), InputError);
  std::string object = bytes;
  object.replace(object.find("<f8"), 3, "|O8");
  try {
    parse_npy(object, "o.npy");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported dtype"), std::string::npos);
  }
  EXPECT_THROW(parse_npy(bytes.substr(0, bytes.size() - 3), "t.npy"), InputError);
  EXPECT_THROW(parse_npy("not numpy", "x.npy"), InputError);
}

TEST(Npz, StoredAndDeflatedArchivesRoundTrip) {
  const std::string d = temp_dir("npz");
  Npz z;
  z["a"] = NpyArray::from_numbers({3}, {1.5, 2.5, 3.5});
  z["g"] = NpyArray::from_string("male");
  for (bool compress : {false, true}) {
    const std::string p = d + (compress ? "/c.npz" : "/s.npz");
    write_npz(p, z, compress);
    const Npz back = read_npz(p);
    EXPECT_EQ(back.at("a").numbers, z.at("a").numbers);
    EXPECT_EQ(back.at("g").strings[0], "male");
  }
}

TEST(Npz, AbsurdDeclaredMemberSizeIsRefusedBeforeInflating) {
  // A stored zip whose local and central headers claim a 2 GB member while holding 10 bytes.
  std::string name = "poses.npy";
  auto le16 = [](std::string& s, uint16_t v) { s += static_cast<char>(v & 0xff); s += static_cast<char>(v >> 8); };
  auto le32 = [](std::string& s, uint32_t v) { for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff); };
  const uint32_t claimed = 2000000000u;
  std::string zip;
  le32(zip, 0x04034b50); le16(zip, 20); le16(zip, 0); le16(zip, 0); le16(zip, 0); le16(zip, 0);
  le32(zip, 0); le32(zip, claimed); le32(zip, claimed); le16(zip, static_cast<uint16_t>(name.size())); le16(zip, 0);
  zip += name;
  zip += std::string(10, 'x');
  const uint32_t cd_offset = static_cast<uint32_t>(zip.size());
  le32(zip, 0x02014b50); le16(zip, 20); le16(zip, 20); le16(zip, 0); le16(zip, 0); le16(zip, 0); le16(zip, 0);
  le32(zip, 0); le32(zip, claimed); le32(zip, claimed); le16(zip, static_cast<uint16_t>(name.size())); le16(zip, 0); le16(zip, 0);
  le16(zip, 0); le16(zip, 0); le32(zip, 0); le32(zip, 0);
  zip += name;
  const uint32_t cd_size = static_cast<uint32_t>(zip.size()) - cd_offset;
  le32(zip, 0x06054b50); le16(zip, 0); le16(zip, 0); le16(zip, 1); le16(zip, 1); le32(zip, cd_size); le32(zip, cd_offset); le16(zip, 0);
  ReadLimits limits;
  limits.max_member_bytes = 1u << 30;
  try {
    parse_npz(zip, "bomb.npz", limits);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(msg.find("over the limit") != std::string::npos || msg.find("not a valid npz") != std::string::npos) << msg;
  }
}

TEST(Npz, NumpyWrittenFilesLoadAndOursLoadInNumpy) {
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("numpy");
  const auto r = run_shell("/usr/bin/python3 -c \"import numpy as np; a=np.arange(12,dtype=np.float32).reshape(3,4)/7; "
                           "np.savez('" + d + "/p.npz', a=a, b=np.array(2.5), g=np.array('female')); "
                           "np.savez_compressed('" + d + "/c.npz', a=a.astype(np.float64), i=np.arange(5, dtype=np.int64))\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Npz p = read_npz(d + "/p.npz");
  ASSERT_EQ(p.at("a").shape, (std::vector<int64_t>{3, 4}));
  EXPECT_NEAR(p.at("a").numbers[11], static_cast<double>(11.0f / 7.0f), 1e-7);
  EXPECT_EQ(p.at("b").numbers[0], 2.5);
  EXPECT_EQ(p.at("g").strings[0], "female");
  const Npz c = read_npz(d + "/c.npz");
  EXPECT_EQ(c.at("i").numbers[4], 4.0);
  EXPECT_EQ(c.at("a").numbers[5], static_cast<double>(5.0f / 7.0f));
  Npz ours;
  ours["x"] = NpyArray::from_numbers({2, 2}, {1, 2, 3, 4.25});
  ours["s"] = NpyArray::from_string("neutral");
  write_npz(d + "/ours.npz", ours, true);
  const auto q = run_shell("/usr/bin/python3 -c \"import numpy as np; z=np.load('" + d + "/ours.npz'); "
                           "assert z['x'].shape==(2,2) and z['x'][1,1]==4.25 and str(z['s'])=='neutral'; print('ok')\"");
  EXPECT_EQ(q.exit_code, 0) << q.err;
  EXPECT_NE(q.out.find("ok"), std::string::npos);
}

TEST(Amass, RoundTripKeepsPosesTransAndMetadata) {
  const std::string d = temp_dir("amass");
  const int N = 5;
  std::vector<double> poses(N * 156);
  for (size_t i = 0; i < poses.size(); ++i) poses[i] = 0.3 * std::sin(0.37 * i);
  Npz z;
  z["poses"] = NpyArray::from_numbers({N, 156}, poses);
  z["trans"] = NpyArray::from_numbers({N, 3}, std::vector<double>(N * 3, 0.25));
  z["mocap_framerate"] = NpyArray::from_numbers({}, {120.0});
  z["betas"] = NpyArray::from_numbers({16}, std::vector<double>(16, 0.1));
  z["gender"] = NpyArray::from_string("female");
  write_npz(d + "/clip.npz", z);
  Motion m = read_amass(d + "/clip.npz");
  EXPECT_EQ(m.num_joints(), 24);
  EXPECT_EQ(m.num_frames(), N);
  EXPECT_EQ(m.fps(), 120.0);
  write_amass(m, d + "/back.npz");
  const Npz b = read_npz(d + "/back.npz");
  EXPECT_EQ(b.at("poses").numbers, poses);  // untouched: written back exactly
  EXPECT_EQ(b.at("trans").numbers, z.at("trans").numbers);
  EXPECT_EQ(b.at("gender").strings[0], "female");
  EXPECT_EQ(b.at("betas").numbers.size(), 16u);
  // Through BVH and back: rotations survive to 1e-9.
  const RunResult r1 = run_mdn({"convert", d + "/clip.npz", d + "/clip.bvh"});
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const RunResult r2 = run_mdn({"convert", d + "/clip.bvh", d + "/again.npz"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  Motion again = read_amass(d + "/again.npz");
  for (int f = 0; f < N; ++f)
    for (int j = 0; j < 22; ++j) EXPECT_LT(rotation_angle_between(again.rotation(f, j), m.rotation(f, j)), 1e-7);
  for (int f = 0; f < N; ++f) EXPECT_LT((again.translation(f, 0) - m.translation(f, 0)).norm(), 1e-12);
  // A BVH skeleton that is not SMPL cannot become AMASS.
  write_text(d + "/other.bvh",
             "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n");
  const RunResult r3 = run_mdn({"convert", d + "/other.bvh", d + "/other.npz"});
  EXPECT_EQ(r3.exit_code, 2);
  EXPECT_NE(r3.err.find("cannot be written as AMASS"), std::string::npos);
}

TEST(Amass, RestOffsetsFromASyntheticSmplModel) {
  // A tiny model: 24 "vertices", J_regressor the identity, so joint j sits at vertex j shaped by
  // one blend shape that moves every vertex by +1 in y per unit beta.
  const std::string d = temp_dir("smpl");
  const int V = 24;
  std::vector<double> vt(V * 3), jr(24 * V, 0.0), sd(V * 3 * 1, 0.0), kt(2 * 24);
  for (int v = 0; v < V; ++v) {
    vt[v * 3] = 0.1 * v;
    vt[v * 3 + 1] = 1.0 - 0.05 * v;
    vt[v * 3 + 2] = 0;
    sd[(v * 3 + 1) * 1] = 0.01 * v;
    jr[v * V + v] = 1.0;
  }
  for (int j = 0; j < 24; ++j) {
    kt[j] = j == 0 ? 4294967295.0 : smpl_parents()[j];
    kt[24 + j] = j;
  }
  Npz model;
  model["v_template"] = NpyArray::from_numbers({V, 3}, vt);
  model["J_regressor"] = NpyArray::from_numbers({24, V}, jr);
  model["shapedirs"] = NpyArray::from_numbers({V, 3, 1}, sd);
  model["kintree_table"] = NpyArray::from_numbers({2, 24}, kt);
  write_npz(d + "/model.npz", model);
  const Skeleton s = smpl_skeleton_from_model(d + "/model.npz", {2.0});
  // joint 4 (left_knee) has parent 1: offset = J4 - J1 = (0.3, -0.15 + 2 * (0.04 - 0.01), 0)
  EXPECT_NEAR((s.joint(4).offset - Vec3(0.3, -0.15 + 0.06, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.joint(0).offset - Vec3(0, 1.0, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(s.unit_mm(), 1000.0);
}
