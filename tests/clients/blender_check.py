"""Imports our GLB files into Blender (the PyPI wheel `bpy`, Blender as a Python module) as an animator would,
and checks what Blender made of them against the expectations `manikin` wrote: armature bone count, the
action's frame range against the clip, shape-key names, the base-colour image, and the lowest evaluated vertex
at rest and at a few frames (a character stands on the ground: y = 0 in glTF is z = 0 in Blender).

    python3 tests/clients/blender_check.py [--render OUT.png] FILE.glb EXPECTED.json [FILE.glb EXPECTED.json ...]

`--render` also renders the last file at a third of its clip (Cycles on the CPU, a ground plane at z = 0, seen
from the front and a little from the side), to look at the body standing on the ground.
"""

import json
import math
import sys

import bpy


def fail(msg):
    print(f"FAIL {msg}")
    fail.count += 1


fail.count = 0


def lowest_z(obj, depsgraph):
    """The lowest vertex of the evaluated (skinned, animated) mesh in world space."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    world = evaluated.matrix_world
    low = min((world @ v.co).z for v in mesh.vertices)
    evaluated.to_mesh_clear()
    return low


def render(path, mesh, frame):
    """A small Cycles picture of the scene at `frame`, with a grey ground plane at z = 0."""
    import mathutils

    scene = bpy.context.scene
    scene.frame_set(frame)
    bpy.ops.mesh.primitive_plane_add(size=6, location=(0, 0, 0))
    plane = bpy.context.active_object
    grey = bpy.data.materials.new("ground")
    grey.diffuse_color = (0.5, 0.5, 0.5, 1)
    plane.data.materials.append(grey)
    box = [mesh.matrix_world @ mathutils.Vector(c) for c in mesh.bound_box]
    centre = sum(box, mathutils.Vector()) / 8
    target = mathutils.Vector((centre.x, centre.y, 0.9))
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.location = target + mathutils.Vector((1.6, -4.2, 0.4))
    cam.rotation_euler = (target - cam.location).to_track_quat("-Z", "Y").to_euler()
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(40), math.radians(10), math.radians(30))
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("sky")
    world.color = (0.8, 0.85, 0.9)
    scene.world = world
    scene.camera = cam
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.render.resolution_x = scene.render.resolution_y = 384
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    print(f"  rendered frame {frame} to {path}")


def check(path, expected_path, picture=None):
    expected = json.load(open(expected_path))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=path)
    if result != {"FINISHED"}:
        fail(f"{path}: import {result}")
        return
    scene = bpy.context.scene
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in scene.objects if o.type == "MESH"]
    if len(armatures) != 1 or not meshes:
        fail(f"{path}: {len(armatures)} armatures, {len(meshes)} meshes")
        return
    arm, mesh = armatures[0], meshes[0]
    bones = len(arm.data.bones)
    keys = [k.name for k in mesh.data.shape_keys.key_blocks[1:]] if mesh.data.shape_keys else []
    images = [i for i in bpy.data.images if i.size[0] > 0]
    actions = list(bpy.data.actions)
    print(f"{path}: Blender {bpy.app.version_string}: {bones} bones, {len(keys)} shape keys, "
          f"{len(actions)} actions, images {[tuple(i.size) for i in images]}")
    if bones != expected["bones"]:
        fail(f"{path}: {bones} bones, expected {expected['bones']}")
    if keys != expected["morph_targets"]:
        fail(f"{path}: shape keys {keys}, expected {expected['morph_targets']}")
    want_texture = expected.get("texture")
    if want_texture and not any(list(i.size) == want_texture for i in images):
        fail(f"{path}: no {want_texture} base-colour image")
    fps = scene.render.fps / scene.render.fps_base
    for a in expected["animations"]:
        action = next((x for x in actions if x.name.startswith(a["name"])), None)
        if action is None:
            fail(f"{path}: no action for animation {a['name']}")
            continue
        start, end = action.frame_range
        want = a["duration"] * fps
        print(f"  action {action.name}: frames {start:.1f}–{end:.1f} at {fps:g} fps "
              f"(clip {a['duration']:.3f} s = {want:.1f} frames)")
        if abs(start) > 1e-3 or abs((end - start) - want) > 0.51:
            fail(f"{path}: action spans {start}–{end}, expected 0–{want:.2f}")
    if expected.get("ground"):
        depsgraph = bpy.context.evaluated_depsgraph_get()
        frames = sorted({round(s["time"] * fps) for s in expected.get("lowest_points", []) if s["animation"]})
        arm.data.pose_position = "REST"
        lows = [("rest", lowest_z(mesh, bpy.context.evaluated_depsgraph_get()))]
        arm.data.pose_position = "POSE"
        for f in frames:
            scene.frame_set(f)
            lows.append((f, lowest_z(mesh, bpy.context.evaluated_depsgraph_get())))
        print("  lowest vertex: " + ", ".join(f"{f}: {z:+.4f} m" for f, z in lows))
        if abs(lows[0][1]) > 2e-3:
            fail(f"{path}: at rest the lowest vertex is at z = {lows[0][1]}, not on the ground")
        if any(z < -2e-3 for _, z in lows) or min(z for _, z in lows[1:] or lows) > 0.05:
            fail(f"{path}: the body is not on the ground: {lows}")
    if picture:
        duration = max((a["duration"] for a in expected["animations"]), default=0.0)
        render(picture, mesh, round(duration * fps / 3))


if __name__ == "__main__":
    args = sys.argv[1:]
    picture = None
    if args[:1] == ["--render"] and len(args) > 1:
        picture, args = args[1], args[2:]
    if not args or len(args) % 2:
        print(__doc__)
        sys.exit(2)
    for i in range(0, len(args), 2):
        last = i + 2 == len(args)
        check(args[i], args[i + 1], picture if last else None)
    if fail.count:
        print("Blender checks FAILED")
        sys.exit(1)
    print(f"Blender checks passed for {len(args) // 2} file(s)")
