# Run by Blender (blender -b --python-exit-code 1 -P this.py -- IN.bvh OUT.json FRAMES): imports
# a BVH with no axis conversion and writes every bone's world head position for the first FRAMES
# frames as {"bones": [names], "frames": [[[x, y, z], ...], ...]}.
import builtins
import json
import sys

import bpy

_open = builtins.open


def _open_without_U(file, mode="r", *args, **kwargs):  # Blender 3.4's importer still asks for 'rU'
    return _open(file, mode.replace("U", "") if isinstance(mode, str) else mode, *args, **kwargs)


builtins.open = _open_without_U

path, out, frames = sys.argv[sys.argv.index("--") + 1:][:3]
frames = int(frames)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=path, axis_forward="Y", axis_up="Z", global_scale=1.0, frame_start=1, use_fps_scale=False,
                        update_scene_fps=False, update_scene_duration=True, rotate_mode="NATIVE")
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
names = [b.name for b in arm.data.bones]
result = {"bones": names, "frames": []}
for f in range(frames):
    bpy.context.scene.frame_set(f + 1)
    result["frames"].append([list(arm.matrix_world @ arm.pose.bones[n].head) for n in names])
with _open(out, "w") as fh:
    json.dump(result, fh)
