#!/usr/bin/env python3
"""Build the Kindred Blender add-on zip: target/kindred-addon-<version>.zip.

    python3 scripts/build_addon.py [--out ZIP]

The zip holds one folder, kindred/, with blender_addon/ (bl_info in
__init__.py for Blender 3.4+ legacy installs, blender_manifest.toml for 4.2+
extensions) and the shared scripts from blender_scripts/ (kindred_common.py,
export_founders.py, kindred_tree.py, kindred_rig.py, kindred_rig_bpy.py) as
modules of the package, so the add-on runs the same code as the command-line
scripts and `kindred tree`. Install it with Edit > Preferences > Add-ons >
Install from Disk (either kind of Blender).
Entries are written in sorted order with a fixed date: the same sources give
the same bytes.
"""
import argparse
import os
import re
import sys
import zipfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
ADDON = os.path.join(ROOT, "blender_addon")
SHARED = ["kindred_common.py", "export_founders.py", "kindred_tree.py", "kindred_rig.py", "kindred_rig_bpy.py"]
PACKAGE = "kindred"


def manifest_version():
    with open(os.path.join(ADDON, "blender_manifest.toml"), encoding="utf-8") as f:
        m = re.search(r'^version\s*=\s*"([^"]+)"', f.read(), re.M)
    if not m:
        sys.exit("build_addon: blender_addon/blender_manifest.toml has no version")
    return m.group(1)


def bl_info_version():
    with open(os.path.join(ADDON, "__init__.py"), encoding="utf-8") as f:
        m = re.search(r'"version":\s*\((\d+),\s*(\d+),\s*(\d+)\)', f.read())
    return ".".join(m.groups()) if m else None


def files():
    out = []
    for name in sorted(os.listdir(ADDON)):
        if name.endswith(".py") or name == "blender_manifest.toml":
            out.append((os.path.join(ADDON, name), name))
    for name in SHARED:
        if os.path.exists(os.path.join(ADDON, name)):
            sys.exit("build_addon: blender_addon/%s would shadow the shared script" % name)
        out.append((os.path.join(ROOT, "blender_scripts", name), name))
    return sorted(out, key=lambda x: x[1])


def main():
    version = manifest_version()
    if bl_info_version() != version:
        sys.exit("build_addon: bl_info version %s differs from blender_manifest.toml's %s"
                 % (bl_info_version(), version))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default=os.path.join(ROOT, "target", "kindred-addon-%s.zip" % version))
    ns = p.parse_args()
    os.makedirs(os.path.dirname(os.path.abspath(ns.out)), exist_ok=True)
    tmp = ns.out + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for src, name in files():
            info = zipfile.ZipInfo("%s/%s" % (PACKAGE, name), date_time=(2024, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            with open(src, "rb") as f:
                z.writestr(info, f.read())
    os.replace(tmp, ns.out)
    print(ns.out)


if __name__ == "__main__":
    main()
