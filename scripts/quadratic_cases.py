#!/usr/bin/env python3
"""Generates the five large inputs of issue 16 item 6 (error reporting that
was quadratic in the number of problems) into a folder, for timing
`kindred check` on them before and after a change:

  cycle.toml        a 50,000-person cycle (everyone their own ancestor)
  unknown.toml      200,000 unknown genes (in [dominance])
  couples.toml      200,000 duplicate couples
  landmarks.toml    80,000 landmarks out of range
  married.toml      a valid lineage: 50,000 founders married to one (one shape
                    gene, so the founders stay under the 65,535-allele limit)
  married_meshes.toml  the same with every founder naming one of two meshes

Usage: scripts/quadratic_cases.py OUT_DIR   (meshes are copied from tests/corpus)
"""
import os
import shutil
import sys

COLOUR = 'colour = { skin_1 = ["A", "a"], skin_2 = ["B", "b"], eye_1 = ["E", "e"], eye_2 = ["F", "f"] }'


def founder(out, fid, sex, mesh=True):
    out.append(f'[[founder]]\nid = "{fid}"\nsex = "{sex}"\n')
    if mesh:
        out.append(f'mesh = "meshes/{"a_male" if sex == "male" else "b_female"}.glb"\n')
    out.append(COLOUR + "\n")


def header(name):
    return [f'[lineage]\nname = "{name}"\nseed = 1\n']


def main(dest):
    os.makedirs(os.path.join(dest, "meshes"), exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    for m in ("a_male.glb", "b_female.glb"):
        shutil.copy(os.path.join(here, "..", "tests", "corpus", "meshes", m), os.path.join(dest, "meshes", m))

    # A 50,000-person cycle: c_i is the son of c_{i-1} and eve, c_0 of c_{n-1}.
    n = 50_000
    t = header("cycle")
    founder(t, "eve", "female", False)
    for i in range(n):
        father = f"c{i - 1}" if i > 0 else f"c{n - 1}"
        t.append(f'[[couple]]\nfather = "{father}"\nmother = "eve"\nchildren = [{{ id = "c{i}", sex = "male" }}]\n')
    write(dest, "cycle.toml", t)

    t = header("unknown")
    founder(t, "adam", "male", False)
    t.append("[dominance.genes]\n")
    for i in range(200_000):
        t.append(f'nogene{i} = "complete"\n')
    write(dest, "unknown.toml", t)

    t = header("couples")
    founder(t, "adam", "male", False)
    founder(t, "eve", "female", False)
    for i in range(200_000):
        t.append('[[couple]]\nfather = "adam"\nmother = "eve"\n')
    write(dest, "couples.toml", t)

    t = header("landmarks")
    founder(t, "adam", "male")
    founder(t, "eve", "female")
    t.append("[region.nose_width]\nradius = 1.0\nlandmarks = [\n")
    for i in range(80_000):
        t.append(f"  {{ vertex = {1000 + i} }},\n")
    t.append("]\n")
    write(dest, "landmarks.toml", t)

    # One shape gene: 50,001 founders stay under the 65,535-allele limit.
    with open(os.path.join(dest, "one_gene.toml"), "w") as f:
        f.write('[gene]\nshape = { kind = "shape" }\nsex = { kind = "sex" }\n'
                '[[chromosome]]\nname = "1"\ngenes = ["shape"]\n'
                '[[chromosome]]\nname = "sex"\ngenes = ["sex"]\n')
    n = 50_000
    t = [f'[lineage]\nname = "married"\nseed = 1\ngenome = "one_gene.toml"\n']
    t.append('[[founder]]\nid = "adam"\nsex = "male"\n')
    for i in range(n):
        t.append(f'[[founder]]\nid = "w{i}"\nsex = "female"\n')
    for i in range(n):
        t.append(f'[[couple]]\nfather = "adam"\nmother = "w{i}"\n')
    write(dest, "married.toml", t)
    meshes = "".join(t).replace('sex = "female"\n', 'sex = "female"\nmesh = "meshes/b_female.glb"\n')
    meshes = meshes.replace('sex = "male"\n', 'sex = "male"\nmesh = "meshes/a_male.glb"\n')
    write(dest, "married_meshes.toml", [meshes])


def write(dest, name, parts):
    with open(os.path.join(dest, name), "w") as f:
        f.write("".join(parts))


if __name__ == "__main__":
    main(sys.argv[1])
