# Times Blender's Freestyle lines on a mesh, for comparison with `campelo bench`.
# Run by bench/blender_compare.sh:  blender -b --factory-startup --python bench/blender_freestyle.py -- MESH SIZE
# Renders campelo's default framing (30° vertical field of view, bounding sphere fitted, the
# model's front) with the Workbench engine, three times without and three times with Freestyle
# (silhouettes, borders, creases), and prints the median wall times as JSON.
import json
import math
import sys
import time

import bpy
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:]
mesh_path, size = argv[0], int(argv[1])

bpy.ops.wm.read_factory_settings(use_empty=True)
if mesh_path.lower().endswith(".ply"):
    bpy.ops.import_mesh.ply(filepath=mesh_path)
else:
    bpy.ops.import_scene.obj(filepath=mesh_path, axis_forward="-Z", axis_up="Y")
obj = bpy.context.selected_objects[0]
scene = bpy.context.scene

# Frame like campelo: bounding sphere in a 30° vertical field of view.
corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
center = sum(corners, Vector()) / 8.0
radius = max((c - center).length for c in corners)
cam_data = bpy.data.cameras.new("camera")
cam_data.angle = math.radians(30.0)
cam = bpy.data.objects.new("camera", cam_data)
scene.collection.objects.link(cam)
distance = 1.05 * radius / math.sin(math.radians(15.0))
cam.location = center + Vector((0.0, -distance, 0.0))  # Blender is Z-up; imported Y-up → -Y front
cam.rotation_euler = (math.radians(90.0), 0.0, 0.0)
scene.camera = cam

scene.render.engine = "BLENDER_WORKBENCH"
scene.render.resolution_x = scene.render.resolution_y = size
scene.render.resolution_percentage = 100
scene.render.filepath = "/tmp/campelo_blender_bench.png"


def timed_render():
    start = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    return (time.perf_counter() - start) * 1000.0


without = [timed_render() for _ in range(3)]
scene.render.use_freestyle = True
settings = scene.view_layers[0].freestyle_settings
lineset = settings.linesets[0] if settings.linesets else settings.linesets.new("lines")
if lineset.linestyle is None:
    lineset.linestyle = bpy.data.linestyles.new("lines")
lineset.select_silhouette = True
lineset.select_border = True
lineset.select_crease = True
with_lines = [timed_render() for _ in range(3)]
median = lambda v: sorted(v)[len(v) // 2]
print("CAMPELO_BLENDER " + json.dumps({
    "triangles": sum(len(p.vertices) - 2 for p in obj.data.polygons),
    "size": size,
    "render_ms_median": median(without),
    "render_freestyle_ms_median": median(with_lines),
    "freestyle_ms_median": median(with_lines) - median(without),
}))
