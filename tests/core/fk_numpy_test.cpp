// FK of a real clip against an independent numpy implementation (when /usr/bin/python3 has numpy):
// the BVH is parsed again in Python, each joint's rotation built from its Euler channels by
// matrix products in numpy, and world positions accumulated down the hierarchy.
#include <gtest/gtest.h>

#include <sstream>

#include "mdn/core/forward_kinematics.hpp"
#include "mdn/io/bvh.hpp"
#include "support/test_support.hpp"

using namespace mdn;
using namespace mdn::test;

TEST(ForwardKinematics, AgreesWithNumpyOnRealClips) {
  MDN_REQUIRE_DATA(data);
  if (!python_has("numpy")) GTEST_SKIP() << "/usr/bin/python3 has no numpy";
  const std::string d = temp_dir("fknp");
  const std::string script = d + "/fk.py";
  write_text(script, R"PY(
import sys, numpy as np
txt = open(sys.argv[1]).read().replace('\r', '')
head, mot = txt.split('MOTION')
names, parents, offs, chans, stack = [], [], [], [], []
for line in head.split('\n'):
    t = line.split()
    if not t: continue
    if t[0] in ('ROOT', 'JOINT'):
        names.append(t[1]); parents.append(stack[-1] if stack else -1); offs.append(None); chans.append([]); last = 'j'
    elif t[0] == 'End': last = 'e'
    elif t[0] == '{': stack.append(len(names) - 1 if last == 'j' else -2)
    elif t[0] == '}': stack.pop()
    elif t[0] == 'OFFSET' and stack[-1] != -2: offs[stack[-1]] = np.array([float(x) for x in t[1:4]])
    elif t[0] == 'CHANNELS': chans[-1] = t[2:]
lines = [l for l in mot.strip().split('\n')[2:] if l.strip()]
frames = [int(a) for a in sys.argv[2].split(',')]
def R(axis, deg):
    a = np.deg2rad(deg); c, s = np.cos(a), np.sin(a)
    return {'X': np.array([[1,0,0],[0,c,-s],[0,s,c]]), 'Y': np.array([[c,0,s],[0,1,0],[-s,0,c]]), 'Z': np.array([[c,-s,0],[s,c,0],[0,0,1]])}[axis]
for f in frames:
    v = [float(x) for x in lines[f].split()]; k = 0
    W = [None] * len(names); P = [None] * len(names)
    for j in range(len(names)):
        rot = np.eye(3); off = offs[j].copy()
        for c in chans[j]:
            if c.endswith('rotation'): rot = rot @ R(c[0], v[k])
            else: off['XYZ'.index(c[0])] = v[k]
            k += 1
        if parents[j] < 0: P[j] = off; W[j] = rot
        else: P[j] = P[parents[j]] + W[parents[j]] @ off; W[j] = W[parents[j]] @ rot
    print(' '.join('%.12g' % x for p in P for x in p))
)PY");
  for (const char* rel : {"cmu/02/02_01.bvh", "other/fixtures/pybvh_bvh_example.bvh", "other/bandai_namco/dataset-1_kick_normal_001.bvh",
                          "other/fixtures/pybvh_rotation_first_root.bvh"}) {
    SCOPED_TRACE(rel);
    const std::string path = data + "/" + rel;
    const Motion m = read_bvh(path);
    const std::vector<int> frames = {0, 1, m.num_frames() / 2, m.num_frames() - 1};
    std::string list;
    for (int f : frames) list += (list.empty() ? "" : ",") + std::to_string(f);
    const RunResult r = run_shell("/usr/bin/python3 " + script + " '" + path + "' " + list);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(r.out);
    const double scale = m.skeleton().rest_height();
    for (int f : frames) {
      std::vector<Vec3> p(m.num_joints());
      forward_kinematics(m.skeleton(), m.rotations_of(f), m.translations_of(f), p.data());
      for (int j = 0; j < m.num_joints(); ++j) {
        Vec3 q;
        in >> q.x() >> q.y() >> q.z();
        ASSERT_LT((p[j] - q).norm(), 1e-9 * scale) << "frame " << f << " joint " << m.skeleton().joint(j).name;
      }
    }
  }
}
