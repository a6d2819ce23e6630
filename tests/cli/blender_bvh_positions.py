# Run by Blender (blender -b --python-exit-code 1 -P this.py -- LIST FRAMES): LIST holds one
# "IN.bvh<TAB>OUT.json" per line; each BVH is imported, alone in an empty scene, with no axis
# conversion, and every bone's world head position for its first FRAMES frames (or all, if fewer)
# is written to OUT.json as {"bones": [names], "frames": [[[x, y, z], ...], ...]}.
import builtins
import json
import sys

import bpy

_open = builtins.open


def _open_without_U(file, mode="r", *args, **kwargs):  # Blender 3.4's importer still asks for 'rU'
    return _open(file, mode.replace("U", "") if isinstance(mode, str) else mode, *args, **kwargs)


builtins.open = _open_without_U

listing, frames = sys.argv[sys.argv.index("--") + 1:][:2]
frames = int(frames)
with _open(listing) as fh:
    jobs = [line.rstrip("\n").split("\t") for line in fh if line.strip()]
for path, out in jobs:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_anim.bvh(filepath=path, axis_forward="Y", axis_up="Z", global_scale=1.0, frame_start=1, use_fps_scale=False,
                            update_scene_fps=False, update_scene_duration=True, rotate_mode="NATIVE")
    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    names = [b.name for b in arm.data.bones]
    result = {"bones": names, "frames": []}
    action = arm.animation_data.action if arm.animation_data else None
    last = int(round(action.frame_range[1])) if action else 1  # the scene's end is never below its default
    for f in range(min(frames, last)):
        bpy.context.scene.frame_set(f + 1)
        result["frames"].append([list(arm.matrix_world @ arm.pose.bones[n].head) for n in names])
    with _open(out, "w") as fh:
        json.dump(result, fh)
