#!/usr/bin/python3
"""denoise.py IN OUT [METHOD]: `mdn denoise` from Python, and keypoints as a numpy array (README "Python")."""
import sys
import numpy as np
import mdn

clip = mdn.read(sys.argv[1])                        # .bvh, AMASS .npz, keypoints .npy/.npz/.csv/OpenPose
method = sys.argv[3] if len(sys.argv) > 3 else None  # None: the default `mdn denoise` picks for the clip
mdn.write(sys.argv[2], mdn.denoise(clip, method=method))
points = np.random.default_rng(0).normal(0, 1, (300, 17, 3)).astype(np.float32)  # (frames, joints, 3)
smooth = mdn.denoise(points, method="gaussian:sigma=2", fps=30, layout="coco-17")  # a new float64 array
print(f"{sys.argv[2]}: {clip.frames} frames denoised; keypoints {smooth.shape}")
