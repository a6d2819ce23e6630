// The bad-input contract of the mdn command: a corpus of broken files made here, each refused
// with exit code 2, a one-line message naming the file (and the line where there is one), no
// crash, and nothing left at the output path.
#include <gtest/gtest.h>

#include <fstream>

#include "mdn/io/npy.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

namespace {

const std::string kGood =
    "HIERARCHY\n"
    "ROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT chest\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n"
    "  JOINT leg\n  {\n    OFFSET 2 -10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -8 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
    "0 90 0 0 0 0 1 2 3 4 5 6\n"
    "0.1 90 0 1 0 0 1.5 2 3 4 5 6.5\n"
    "0.2 90 0 2 0 0 2 2 3 4 5 7\n";

void expect_refused(const std::string& dir, const std::string& name, const std::string& content, const std::string& must_contain) {
  const std::string in = dir + "/" + name;
  write_text(in, content);
  const std::string out = dir + "/out_" + name;
  const RunResult r = run_mdn({"convert", in, out});
  EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find(in), std::string::npos) << name << ": message does not name the file: " << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << name << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": not one line: " << r.err;
  EXPECT_FALSE(file_exists(out)) << name << ": left an output file";
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  const auto p = s.find(a);
  EXPECT_NE(p, std::string::npos) << a;
  return s.replace(p, a.size(), b);
}

}  // namespace

TEST(BadInput, TheGoodFileConverts) {
  const std::string dir = temp_dir("good");
  write_text(dir + "/good.bvh", kGood);
  const RunResult r = run_mdn({"convert", dir + "/good.bvh", dir + "/copy.bvh"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir + "/copy.bvh"));
}

TEST(BadInput, TruncatedAtEveryFewBytes) {
  const std::string dir = temp_dir("trunc");
  int refused = 0;
  for (size_t cut = 0; cut + 1 < kGood.size(); cut += 17) {
    const std::string in = dir + "/t.bvh", out = dir + "/o.bvh";
    write_text(in, kGood.substr(0, cut));
    const RunResult r = run_mdn({"convert", in, out});
    // A cut inside the last value can still leave a complete, shorter number: then the file is
    // valid and converts. Anything else must be refused cleanly.
    if (r.exit_code == 0) {
      EXPECT_GT(cut, kGood.rfind('\n', kGood.size() - 2)) << "cut at " << cut << " accepted";
      continue;
    }
    ++refused;
    EXPECT_EQ(r.exit_code, 2) << "cut at " << cut << ": " << r.err;
    EXPECT_NE(r.err.find(in), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(file_exists(out));
  }
  EXPECT_GT(refused, 20);
}

TEST(BadInput, MalformedBvhCorpus) {
  const std::string d = temp_dir("bvh");
  expect_refused(d, "channels.bvh", replace(kGood, "0 90 0 0 0 0 1 2 3 4 5 6\n", "0 90 0 0 0 0 1 2 3 4 5\n"), ".bvh:28: motion line has 11 values");
  expect_refused(d, "extra_values.bvh", replace(kGood, "0 90 0 0 0 0 1 2 3 4 5 6\n", "0 90 0 0 0 0 1 2 3 4 5 6 7\n"), "more than the 12");
  expect_refused(d, "word.bvh", replace(kGood, "1.5 2 3", "1.5 two 3"), "expected a number, found 'two'");
  expect_refused(d, "nan.bvh", replace(kGood, "1.5 2 3", "1.5 nan 3"), "frame 1, channel chest.Xrotation");
  expect_refused(d, "inf.bvh", replace(kGood, "1.5 2 3", "1.5 inf 3"), "non-finite");
  expect_refused(d, "no_motion.bvh", kGood.substr(0, kGood.find("MOTION")), "expected 'MOTION'");
  expect_refused(d, "fewer.bvh", replace(kGood, "Frames: 3", "Frames: 5"), "after 3 of the 5 frames");
  expect_refused(d, "zero_time.bvh", replace(kGood, "Frame Time: 0.0333333", "Frame Time: 0"), "frame time must be a positive");
  expect_refused(d, "neg_time.bvh", replace(kGood, "Frame Time: 0.0333333", "Frame Time: -0.01"), "frame time must be a positive");
  expect_refused(d, "empty.bvh", "HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 0.01\n", "expected 'ROOT'");
  expect_refused(d, "unbalanced.bvh", replace(kGood, "    }\n  }\n  JOINT leg", "    }\n  JOINT leg"), "MOTION inside the hierarchy");
  expect_refused(d, "cycle.bvh", replace(kGood, "JOINT leg", "JOINT hip"), "appears twice");
  expect_refused(d, "bad_channel.bvh", replace(kGood, "CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0",
                                               "CHANNELS 3 Zrotation Xrotation Wrotation\n    End Site\n    {\n      OFFSET 0 5 0"),
                 "expected a channel name");
  expect_refused(d, "count.bvh", replace(kGood, "CHANNELS 6", "CHANNELS 9"), "channel count from 0 to 6");
  expect_refused(d, "frames_huge.bvh", replace(kGood, "Frames: 3", "Frames: 1000000000000"), "over the limit");
  expect_refused(d, "frames_word.bvh", replace(kGood, "Frames: 3", "Frames: many"), "expected a frame count");
  expect_refused(d, "binary.bvh", std::string("\x00\x01\x02garbage", 10), "expected 'HIERARCHY'");
}

TEST(BadInput, AbsurdJointCountIsRefusedQuickly) {
  const std::string d = temp_dir("joints");
  std::string many = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < 1000000; ++i) many += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n}\n";
  many += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  expect_refused(d, "million.bvh", many, "more than 10000 joints");
}

TEST(BadInput, MissingFilesAndUnknownFormats) {
  const std::string d = temp_dir("missing");
  RunResult r = run_mdn({"info", d + "/nope.bvh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos);
  write_text(d + "/clip.txt", "hello");
  r = run_mdn({"info", d + "/clip.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown motion format"), std::string::npos);
  write_text(d + "/good.bvh", kGood);
  r = run_mdn({"convert", d + "/good.bvh", d + "/nofolder/out.bvh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("output directory does not exist"), std::string::npos);
  r = run_mdn({"denoise", d + "/good.bvh", d + "/good.bvh", "--method", "gaussian"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos);
  EXPECT_EQ(read_text(d + "/good.bvh"), kGood);
  r = run_mdn({"denoise", d + "/good.bvh", d + "/o.bvh", "--method", "nosuch"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown method 'nosuch'"), std::string::npos);
  r = run_mdn({"denoise", d + "/good.bvh", d + "/o.bvh", "--method", "gaussian:width=3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no parameter 'width'"), std::string::npos);
  EXPECT_FALSE(file_exists(d + "/o.bvh"));
  r = run_mdn({"info"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(BadInput, MalformedNpzCorpus) {
  const std::string d = temp_dir("npz");
  expect_refused(d, "garbage.npz", "PK\x03\x04 this is not a zip at all", "not a valid npz");
  // A valid archive with problems inside.
  auto write = [&](const std::string& name, const Npz& z) { write_npz(d + "/" + name, z, true); };
  const int N = 4;
  Npz ok;
  ok["poses"] = NpyArray::from_numbers({N, 72}, std::vector<double>(N * 72, 0.1));
  ok["trans"] = NpyArray::from_numbers({N, 3}, std::vector<double>(N * 3, 0.0));
  ok["mocap_framerate"] = NpyArray::from_numbers({}, {60.0});
  write("ok.npz", ok);
  EXPECT_EQ(run_mdn({"convert", d + "/ok.npz", d + "/ok_out.bvh"}).exit_code, 0);
  Npz shape = ok;
  shape["poses"] = NpyArray::from_numbers({N, 70}, std::vector<double>(N * 70, 0.1));
  write("shape.npz", shape);
  RunResult r = run_mdn({"convert", d + "/shape.npz", d + "/o.bvh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shape.npz:poses: expected shape (N, 72)"), std::string::npos) << r.err;
  Npz missing = ok;
  missing.erase("trans");
  write("missing.npz", missing);
  r = run_mdn({"convert", d + "/missing.npz", d + "/o.bvh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing key 'trans'"), std::string::npos);
  Npz nan = ok;
  nan["poses"].numbers[5] = std::nan("");
  write("nan.npz", nan);
  r = run_mdn({"convert", d + "/nan.npz", d + "/o.bvh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("non-finite value in frame 0, column 5"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d + "/o.bvh"));
}
