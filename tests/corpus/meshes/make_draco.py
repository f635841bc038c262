"""Regenerates tests/corpus/meshes/draco_from_blender.glb: a small smooth-shaded grid
exported by Blender's glTF exporter with Draco mesh compression on.

kindred must refuse it (KHR_draco_mesh_compression) and say to re-export
without compression. Run from the repository root:

    .venv/bin/python tests/corpus/meshes/make_draco.py
"""

import os
import sys

import bpy

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "draco_from_blender.glb")

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_grid_add(x_subdivisions=4, y_subdivisions=4, size=2.0)
obj = bpy.context.active_object
obj.name = "draco_grid"
mat = bpy.data.materials.new("skin")
obj.data.materials.append(mat)
bpy.ops.object.shade_smooth()
obj.select_set(True)
bpy.ops.export_scene.gltf(
    filepath=OUT,
    export_format="GLB",
    use_selection=True,
    export_draco_mesh_compression_enable=True,
)
with open(OUT, "rb") as f:
    data = f.read()
if b"KHR_draco_mesh_compression" not in data:
    sys.exit("the export is not Draco-compressed")
print(f"wrote {OUT} ({len(data)} bytes)")
