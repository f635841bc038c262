"""Kindred: breed families of 3D characters from inside Blender.

A sidebar tab (3D View > Sidebar > Kindred) with six panels: Founders (mark
and export founder meshes), Lineage (create or pick a lineage, Breed with
`kindred run`, import the family tree), Live (follow a `kindred watch`
output), Inspect (genotype, origins, hidden alleles, a gene's zone),
Preview children (N children of two individuals from fresh meioses) and,
for a rigged individual, Pose (play or pose its clips, its shape keys;
rig.py).

Installable as a Blender 4.2+ extension (blender_manifest.toml) and as a
legacy add-on in Blender 3.4+ (bl_info); build the zip with
`python3 scripts/build_addon.py`. The zip also carries the shared scripts
(kindred_common.py, export_founders.py, kindred_tree.py, kindred_rig.py,
kindred_rig_bpy.py) as modules of this package: the add-on uses the same
code as the command-line scripts.
"""

bl_info = {
    "name": "Kindred",
    "author": "kindred",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Kindred",
    "description": "Breed families of 3D characters (founders, lineage, family tree, live, inspect, preview)",
    "category": "3D View",
}

from . import ops, rig  # noqa: E402


def register():
    ops.register()
    rig.register()


def unregister():
    rig.unregister()
    ops.unregister()
