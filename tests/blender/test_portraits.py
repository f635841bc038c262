"""Portraits and contact sheets of blender_scripts/kindred_tree.py, in both Blenders.

Input: a real `kindred run examples/case1.toml` output. The sheet geometry is
recomputed here from the manifest, as docs/blender.md states it, so a tile is
looked up where the documentation says it is.
"""
import json
import math

import numpy as np
import pytest

from conftest import SCRIPTS, read_png, rust_lineage

TREE = SCRIPTS / "kindred_tree.py"
TILE = 128
TILE_BG = (204, 207, 209)  # (0.80, 0.81, 0.82) in 8 bits
SHEET_BG = (244, 243, 240)
VIEWS = ("front", "three_quarter")


def rnd(v):
    return int(math.floor(v + 0.5))


def geometry(layout, T):
    """The documented sheet geometry: (W, H, {id: (left, top)}, gap, label height)."""
    G, LH, M, TH = T // 16, T // 4, T // 4, T // 4
    CW, CH = 2 * T + G, T + T // 4
    PX, PY = CW + T // 2, CH + T // 2
    xs = [p[0] for p in layout.values()]
    ys = [p[1] for p in layout.values()]
    cells = {i: (M + rnd((x - min(xs)) * PX), M + TH + rnd((y - min(ys)) * PY)) for i, (x, y) in layout.items()}
    W = 2 * M + rnd((max(xs) - min(xs)) * PX) + CW
    H = 2 * M + TH + rnd((max(ys) - min(ys)) * PY) + CH
    return W, H, cells, G, LH


def contact_layout(father, mother, kids):
    """The documented contact-sheet layout: parents in row 0 centred over at
    most 4 columns of children, a short last row centred."""
    n = len(kids)
    cols = min(n, 4)
    layout = {father: ((cols - 1) / 2 - 0.5, 0.0), mother: ((cols - 1) / 2 + 0.5, 0.0)}
    for k, ch in enumerate(kids):
        row, col = divmod(k, cols)
        layout[ch] = (col + (cols - min(cols, n - row * cols)) / 2, 1.0 + row)
    return layout


def test_contact_layout_wraps():
    lay = contact_layout("F", "M", list("abcdefg"))
    assert lay["F"] == (1.0, 0.0) and lay["M"] == (2.0, 0.0)
    assert [lay[k] for k in "abcd"] == [(0, 1), (1, 1), (2, 1), (3, 1)]
    assert [lay[k] for k in "efg"] == [(0.5, 2), (1.5, 2), (2.5, 2)]
    assert contact_layout("F", "M", ["a"]) == {"F": (-0.5, 0.0), "M": (0.5, 0.0), "a": (0, 1)}


def tiles(px, cells, T, G):
    """{(id, view): HxWx3 int array} cut from a sheet."""
    out = {}
    for iid, (x, y) in cells.items():
        for k, view in enumerate(VIEWS):
            tx = x + k * (T + G)
            out[(iid, view)] = px[y:y + T, tx:tx + T].astype(int)
    return out


def foreground(tile):
    return np.abs(tile - np.array(TILE_BG)).max(axis=2) > 10


class Sheets:
    def __init__(self, out, manifest, proc):
        self.out, self.manifest, self.proc = out, manifest, proc
        self.by_id = {i["id"]: i for i in manifest["individuals"]}


@pytest.fixture(scope="session")
def case1(request, tmp_path_factory):
    return rust_lineage("case1", request, tmp_path_factory)


@pytest.fixture(scope="session")
def sheets(blender, case1, tmp_path_factory):
    out = tmp_path_factory.mktemp("portraits-%s" % blender.kind)
    proc = blender.run(TREE, case1 / "manifest.json", "--portraits", out / "portraits.png",
                       "--contact-sheet", out / "contact.png", "--tile", TILE, check=True)
    manifest = json.loads((case1 / "manifest.json").read_text())
    return Sheets(out, manifest, proc)


def portrait_layout(manifest):
    return {i["id"]: tuple(i["layout"]) for i in manifest["individuals"]}


def test_portraits_sheet_size_and_tiles(sheets):
    px = read_png(sheets.out / "portraits.png")[..., :3]
    W, H, cells, G, LH = geometry(portrait_layout(sheets.manifest), TILE)
    assert px.shape[:2] == (H, W), "portraits are %dx%d, the layout gives %dx%d" % (px.shape[1], px.shape[0], W, H)
    assert tuple(px[0, 0]) == SHEET_BG, "the sheet's corner is not the sheet background"
    for (iid, view), t in tiles(px, cells, TILE, G).items():
        for corner in (t[0, 0], t[0, -1]):
            assert tuple(corner) == TILE_BG, "%s %s: the tile's top corners are not the tile background " \
                                             "(tile not where the layout puts it?)" % (iid, view)
        fg = foreground(t)
        assert fg.mean() > 0.2, "%s %s: the tile is (nearly) blank (%.0f%% head)" % (iid, view, 100 * fg.mean())


def test_portraits_frame_each_head(sheets):
    """The head is framed, not cut off: above the neck (the bottom fifth of
    the tile, where the neck leaves the frame), the head keeps clear of the
    left, right and top edges, is centred across, and fills most of the tile."""
    px = read_png(sheets.out / "portraits.png")[..., :3]
    _, _, cells, G, _ = geometry(portrait_layout(sheets.manifest), TILE)
    T = TILE
    for (iid, view), t in tiles(px, cells, T, G).items():
        fg = foreground(t)
        assert not fg[0].any(), "%s %s: the head touches the top edge" % (iid, view)
        assert not fg[:, 0].any() and not fg[:, -1].any(), "%s %s: the head touches a side edge" % (iid, view)
        assert fg[-1].any(), "%s %s: nothing leaves at the bottom (no neck: is the head framed?)" % (iid, view)
        head = fg[:int(0.8 * T)]
        ys, xs = np.nonzero(head)
        x0, x1, y0 = xs.min(), xs.max(), ys.min()
        assert x0 >= 0.04 * T and x1 <= 0.96 * T, "%s %s: head at x %d..%d of %d" % (iid, view, x0, x1, T)
        assert 0.02 * T <= y0 <= 0.15 * T, "%s %s: crown at row %d of %d" % (iid, view, y0, T)
        assert abs((x0 + x1) / 2 - T / 2) <= 0.08 * T, "%s %s: head not centred (x %d..%d)" % (iid, view, x0, x1)
        assert x1 - x0 >= 0.45 * T, "%s %s: head too small (%d px wide of %d)" % (iid, view, x1 - x0, T)


def test_portraits_front_and_three_quarter(sheets):
    """Founders (whose meshes are symmetric): the front view is a mirror image
    of itself (up to the key light from one side), the three-quarter view is not."""
    px = read_png(sheets.out / "portraits.png")[..., :3]
    _, _, cells, G, _ = geometry(portrait_layout(sheets.manifest), TILE)
    t = tiles(px, cells, TILE, G)
    founders = [i for i, ind in sheets.by_id.items() if ind["founder"]]
    assert founders
    for iid in founders:
        asym = {}
        for view in VIEWS:
            tile = t[(iid, view)][:int(0.8 * TILE)]
            fg = foreground(tile)
            both = fg | fg[:, ::-1]
            asym[view] = np.abs(tile - tile[:, ::-1]).max(axis=2)[both].mean()
        assert asym["front"] < 10, "%s: the front view is not frontal (mirror difference %.1f)" % (iid, asym["front"])
        assert asym["three_quarter"] > 15, "%s: the three-quarter view is not turned (mirror difference %.1f)" \
            % (iid, asym["three_quarter"])


def test_portraits_individuals_differ(sheets):
    px = read_png(sheets.out / "portraits.png")[..., :3]
    _, _, cells, G, _ = geometry(portrait_layout(sheets.manifest), TILE)
    t = tiles(px, cells, TILE, G)
    for a, b in (("kwame", "haruto"), ("amara", "mei"), ("kofi", "kenji"), ("kwame", "amara")):
        d = np.abs(t[(a, "front")] - t[(b, "front")]).mean()
        assert d > 3, "%s and %s have (nearly) the same portrait (mean difference %.2f)" % (a, b, d)
    # Skin colour comes from the GLB materials: the African founders are darker.
    def skin(iid):
        tile = t[(iid, "front")]
        return tile[foreground(tile)].mean()
    assert skin("kwame") < skin("haruto") - 20 and skin("amara") < skin("mei") - 20


def test_portraits_labels_and_connectors(sheets):
    px = read_png(sheets.out / "portraits.png")[..., :3].astype(int)
    _, _, cells, G, LH = geometry(portrait_layout(sheets.manifest), TILE)
    T = TILE
    cw = 2 * T + G
    for iid, (x, y) in cells.items():
        strip = px[y + T:y + T + LH, x:x + cw]
        ink = (strip.max(axis=2) < 120).sum()
        assert ink > 20, "no label under %s" % iid
    for c in sheets.manifest["couples"]:
        (fx, fy), (mx, my) = cells[c["father"]], cells[c["mother"]]
        if fy != my:
            continue
        left, right = sorted((fx, mx))
        ymid = fy + T // 2
        between = px[ymid - 2:ymid + 3, left + cw + 2:right - 2]
        assert between.size and (between.max(axis=2) < 60).any(axis=0).all(), \
            "no marriage line between %s and %s" % (c["father"], c["mother"])
        for ch in c["children"]:
            cx, cy = cells[ch]
            above = px[cy - 6:cy, cx + cw // 2 - 3:cx + cw // 2 + 4]
            assert (above.max(axis=2) < 60).any(), "no descent line into %s" % ch


def test_contact_sheet_default_couple(sheets):
    """Default: the couple of the last generation with the most children; its
    tiles are the same renders as in the portraits sheet."""
    m = sheets.manifest
    gen = {i["id"]: i["generation"] for i in m["individuals"]}
    withkids = [c for c in m["couples"] if c["children"]]
    last = max(max(gen[c["father"]], gen[c["mother"]]) for c in withkids)
    cands = [c for c in withkids if max(gen[c["father"]], gen[c["mother"]]) == last]
    most = max(len(c["children"]) for c in cands)
    couple = [c for c in cands if len(c["children"]) == most][0]
    layout = contact_layout(couple["father"], couple["mother"], couple["children"])
    W, H, cells, G, _ = geometry(layout, TILE)
    sheet = read_png(sheets.out / "contact.png")[..., :3]
    assert sheet.shape[:2] == (H, W), "contact sheet is %dx%d, want %dx%d" % (sheet.shape[1], sheet.shape[0], W, H)
    portraits = read_png(sheets.out / "portraits.png")[..., :3]
    _, _, pcells, _, _ = geometry(portrait_layout(m), TILE)
    mine, theirs = tiles(sheet, cells, TILE, G), tiles(portraits, pcells, TILE, G)
    for key, t in mine.items():
        assert foreground(t).mean() > 0.2, "%s %s: blank tile on the contact sheet" % key
        assert np.array_equal(t, theirs[key]), "%s %s: the contact sheet does not show this individual" % key


@pytest.fixture(scope="session")
def chosen_couple(blender, case1, tmp_path_factory):
    out = tmp_path_factory.mktemp("contact-%s" % blender.kind)
    blender.run(TREE, case1 / "manifest.json", "--contact-sheet", out / "c.png", "--couple", "yui,kofi",
                "--tile", 64, "--lens", 0, check=True)
    return out / "c.png"


def test_contact_sheet_of_a_chosen_couple_orthographic(chosen_couple, case1):
    """--couple in either order; father on the left; orthographic (--lens 0) frames too."""
    m = json.loads((case1 / "manifest.json").read_text())
    c = [c for c in m["couples"] if (c["father"], c["mother"]) == ("kofi", "yui")][0]
    W, H, cells, G, _ = geometry(contact_layout("kofi", "yui", c["children"]), 64)
    px = read_png(chosen_couple)[..., :3]
    assert px.shape[:2] == (H, W)
    t = tiles(px, cells, 64, G)
    for key, tile in t.items():
        fg = foreground(tile)
        assert fg.mean() > 0.2 and not fg[0].any() and not fg[:, 0].any() and not fg[:, -1].any(), key
    # kofi (African father) is darker than yui (half Asian): the father is on the left.
    assert tile_skin(t[("kofi", "front")]) < tile_skin(t[("yui", "front")])


def tile_skin(tile):
    return tile[foreground(tile)].mean()


@pytest.mark.parametrize("couple,message", [("kofi,mei", "are not a couple"),
                                            ("kofi,nobody", "unknown individual 'nobody'")])
def test_contact_sheet_bad_couple_portrait_error(blender, case1, tmp_path, couple, message):
    blend = tmp_path / "t.blend"
    p = blender.run(TREE, case1 / "manifest.json", "--blend", blend, "--contact-sheet", tmp_path / "c.png",
                    "--couple", couple)
    assert p.returncode != 0
    assert "kindred_tree: error:" in p.stderr and message in p.stderr, p.stderr[-2000:]
    assert str(case1 / "manifest.json") in p.stderr
    assert not blend.exists() and not (tmp_path / "c.png").exists(), "written despite the error"


@pytest.fixture(scope="session")
def case2(request, tmp_path_factory):
    return rust_lineage("case2", request, tmp_path_factory)


def test_contact_sheet_wraps_many_children_portrait(blender, case2, tmp_path):
    """A couple with more than 4 children: the children wrap into rows of 4."""
    m = json.loads((case2 / "manifest.json").read_text())
    c = max(m["couples"], key=lambda c: len(c["children"]))
    assert len(c["children"]) > 4, "case2 has no couple with more than 4 children any more"
    png = tmp_path / "big.png"
    blender.run(TREE, case2 / "manifest.json", "--contact-sheet", png, "--tile", 64,
                "--couple", "%s,%s" % (c["mother"], c["father"]), check=True)
    layout = contact_layout(c["father"], c["mother"], c["children"])
    assert max(y for _, y in layout.values()) >= 2
    W, H, cells, G, _ = geometry(layout, 64)
    px = read_png(png)[..., :3]
    assert px.shape[:2] == (H, W), "contact sheet is %dx%d, want %dx%d" % (px.shape[1], px.shape[0], W, H)
    for key, tile in tiles(px, cells, 64, G).items():
        assert tuple(tile[0, 0]) == TILE_BG and foreground(tile).mean() > 0.2, key


def _script():
    """kindred_tree.py as a module (its pure-Python parts need no bpy)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("kindred_tree", TREE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_portrait_geometry_matches_the_documented_one():
    kt = _script()
    lay = {"a": (0.0, 0.0), "b": (1.0, 0.0), "c": (0.5, 1.0), "d": (2.25, 1.0)}
    for T in (64, 128, 256, 320):
        W, H, cells, g = kt.sheet_cells(lay, T)
        assert (W, H, cells) == geometry(lay, T)[:3]
    for kids in (["a"], list("abc"), list("abcd"), list("abcdefgh"), list("abcdefghij")):
        assert kt.contact_layout("F", "M", kids) == contact_layout("F", "M", kids)


def test_portrait_buses_do_not_overlap(request, tmp_path_factory):
    """case2: two couples of one row have children in the next; their bus lines
    lie at different heights wherever they overlap, and every child's line
    starts on its own parents' bus."""
    kt = _script()
    out = rust_lineage("case2", request, tmp_path_factory)
    m = json.loads((out / "manifest.json").read_text())
    layout = portrait_layout(m)
    _, _, cells, g = kt.sheet_cells(layout, 128)
    couples = [(c["father"], c["mother"], c["children"]) for c in m["couples"]]
    segs = kt.connector_segments(cells, couples, g)
    hs = [(min(s[1], s[2]), max(s[1], s[2]), s[3]) for s in segs if s[0] == "h"]
    for i, a in enumerate(hs):
        for b in hs[i + 1:]:
            if a[2] == b[2]:
                assert a[1] < b[0] or b[1] < a[0], "two connector lines overlap at y=%d: %s %s" % (a[2], a, b)
    for ch in (i["id"] for i in m["individuals"] if i["father"]):
        cx, cy = cells[ch]
        drops = [s for s in segs if s[0] == "v" and s[1] == cx + g["CW"] // 2 and s[3] == cy]
        assert len(drops) == 1, "%s: %d lines lead into its cell" % (ch, len(drops))


def test_default_couple_portrait():
    kt = _script()
    ind = lambda i, g: {"id": i, "generation": g}
    m = {"individuals": [ind("a", 0), ind("b", 0), ind("c", 1), ind("d", 1), ind("e", 2), ind("f", 2),
                         ind("g", 2)],
         "couples": [{"father": "a", "mother": "b", "children": ["c", "e", "f"]},
                     {"father": "c", "mother": "d", "children": ["g"]},
                     {"father": "e", "mother": "f", "children": []}]}
    assert kt.default_couple(m)["father"] == "c"  # the last generation with children wins
    m["couples"].append({"father": "d", "mother": "c", "children": ["e", "f"]})
    assert kt.default_couple(m)["father"] == "d"  # then the most children
    m["couples"] = [m["couples"][2]]
    assert kt.default_couple(m) is None


def test_unexpressed_individuals_are_left_out_and_rows_closed_up():
    """`[output] express` leaves some individuals at "mesh": null: the script
    keeps the others, the couples of two kept ones (with their kept
    children), and closes up each row in layout order and the rows in
    generation order."""
    kt = _script()

    def ind(i, g, x, mesh=True):
        return {"id": i, "generation": g, "layout": [x, float(g)],
                "mesh": "individuals/%s.glb" % i if mesh else None}
    m = {"individuals": [ind("f", 0, 0.0), ind("m", 0, 1.0), ind("a", 1, 0.0, False),
                         ind("b", 1, 1.0, False), ind("c", 2, 5.0), ind("d", 2, 2.0)],
         "couples": [{"father": "f", "mother": "m", "children": ["a", "b"]},
                     {"father": "a", "mother": "b", "children": ["c", "d"]}]}
    kept = kt.expressed_only(m)
    assert [i["id"] for i in kept["individuals"]] == ["f", "m", "c", "d"]
    lay = {i["id"]: i["layout"] for i in kept["individuals"]}
    assert lay == {"f": [0.0, 0.0], "m": [1.0, 0.0], "d": [0.0, 1.0], "c": [1.0, 1.0]}
    assert kept["couples"] == [{"father": "f", "mother": "m", "children": []}]
    full = {"individuals": [ind("f", 0, 0.0)], "couples": []}
    assert kt.expressed_only(full) is full
    with pytest.raises(kt.KindredError):
        kt.expressed_only({"individuals": [ind("a", 0, 0.0, False)], "couples": []})
