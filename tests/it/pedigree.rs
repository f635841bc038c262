//! `kindred pedigree` and `kindred view` end to end with the real binary:
//! the case2 chart agrees with `kindred inspect` for everyone, the SVG is
//! deterministic (golden), bad requests fail with the choices, the viewer
//! page holds the chart, its files do not stop the next run, a pack's page
//! offers the crowd and wraps each part once, and the localhost server
//! serves the folder and nothing outside it.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use serde_json::Value;

use crate::support::{golden, kindred, kindred_command};

/// case2 run once into a temporary folder.
fn case2() -> &'static Path {
    static OUT: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    &OUT.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("case2");
        let r = kindred(&["run", "examples/case2.toml", "--quiet", "--out", path(&out)]);
        assert_eq!(r.code, 0, "kindred run: {}", r.stderr);
        (dir, out)
    })
    .1
}

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 temp path")
}

/// `(id, class, data-status, symbol element)` of every person in a chart.
fn symbols(svg: &str) -> Vec<(String, String, String, String)> {
    let attr = |tag: &str, name: &str| -> String {
        let key = format!("{name}=\"");
        let start = tag.find(&key).expect("attribute") + key.len();
        tag[start..start + tag[start..].find('"').expect("closing quote")].to_string()
    };
    svg.split("<g class=\"person ")
        .skip(1)
        .map(|rest| {
            let tag = format!(
                "<g class=\"person {}",
                &rest[..rest.find('>').expect("tag end")]
            );
            // The person's own elements: up to its closing tag.
            let body = &rest[..rest.find("</g>").expect("group end")];
            let shape = ["rect", "circle", "polygon"]
                .into_iter()
                .find(|s| body.contains(&format!("<{s} class=\"symbol\"")))
                .unwrap_or("none")
                .to_string();
            (
                attr(&tag, "data-id"),
                attr(&tag, "class"),
                attr(&tag, "data-status"),
                shape,
            )
        })
        .collect()
}

/// What `kindred inspect` says of `id`'s chin_width: the expressed allele
/// (last column of the gene's row) and whether wade's allele is hidden.
fn inspect_chin(id: &str) -> (String, bool) {
    let r = kindred(&["inspect", "examples/case2.toml", id]);
    assert_eq!(r.code, 0, "inspect {id}: {}", r.stderr);
    let row = r
        .stdout
        .lines()
        .find(|l| l.starts_with("chin_width "))
        .expect("a chin_width row");
    let expressed = row
        .split_whitespace()
        .last()
        .expect("expressed")
        .to_string();
    let hidden = r
        .stdout
        .split("carries hidden")
        .nth(1)
        .expect("carries hidden section")
        .lines()
        .any(|l| l.trim() == "chin_width: wade (recessive)");
    (expressed, hidden)
}

#[test]
fn the_case2_chin_chart_agrees_with_kindred_inspect_for_everyone() {
    let out = case2();
    let svg_path = out.with_extension("svg");
    let r = kindred(&[
        "pedigree",
        path(out),
        "--trait",
        "chin_width",
        "--svg",
        path(&svg_path),
    ]);
    assert_eq!(r.code, 0, "pedigree: {}", r.stderr);
    assert!(
        r.stdout.starts_with("case2: chin_width = wade\n"),
        "{}",
        r.stdout
    );
    let svg = std::fs::read_to_string(&svg_path).expect("svg written");
    let manifest: Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("manifest.json")).expect("manifest"),
    )
    .expect("json");
    let people = manifest["individuals"].as_array().expect("individuals");
    let found = symbols(&svg);
    assert_eq!(found.len(), people.len(), "one symbol per individual");
    let (mut carriers, mut g3_filled) = (0, 0);
    for (entry, (id, class, status, shape)) in people.iter().zip(&found) {
        assert_eq!(entry["id"], id.as_str(), "manifest order");
        let want_shape = match entry["sex"].as_str() {
            Some("male") => "rect",
            Some("female") => "circle",
            _ => "polygon",
        };
        assert_eq!(shape, want_shape, "{id}: symbol for its sex");
        let (expressed, hidden) = inspect_chin(id);
        let want = if hidden {
            "carrier"
        } else if expressed == "wade" {
            "expresses"
        } else {
            "clear"
        };
        assert_eq!(
            status, want,
            "{id}: chart says {status}, inspect says {want}"
        );
        assert!(class.split(' ').any(|c| c == want), "{id}: class {class}");
        // The table on stdout says the same.
        assert!(
            r.stdout
                .lines()
                .any(|l| l.split_whitespace().nth(1) == Some(id) && l.ends_with(want)),
            "{id} in the table"
        );
        carriers += usize::from(hidden);
        g3_filled += usize::from(entry["generation"] == 3 && want == "expresses");
    }
    let status_of = |who: &str| found.iter().find(|s| s.0 == who).map(|s| s.2.clone());
    assert_eq!(status_of("wade").as_deref(), Some("expresses"));
    assert_eq!(status_of("tom").as_deref(), Some("carrier"));
    assert_eq!(status_of("rosa").as_deref(), Some("carrier"));
    assert!(carriers >= 4, "case2 has hidden carriers: {carriers}");
    assert!(
        g3_filled >= 1,
        "a great-grandchild of wade shows the wide chin"
    );
    // Rows I..IV, and every connector of the manifest drawn.
    for row in ["I", "II", "III", "IV"] {
        assert!(svg.contains(&format!(">{row}</text>")), "row {row}");
    }
    let connectors = manifest["connectors"].as_array().expect("connectors").len();
    let paths: usize = svg
        .split("<path class=\"line ")
        .skip(1)
        .map(|p| p[..p.find("/>").expect("path end")].matches('M').count())
        .sum();
    assert_eq!(paths, connectors);
    // Marks where they show: a dot for each carrier, no line through.
    assert_eq!(
        svg.matches("<circle class=\"dot\"").count(),
        carriers + 4,
        "carriers and the legend's four"
    );
    golden("pedigree/case2_chin_width.svg", &svg);
}

#[test]
fn pedigree_requests_fail_with_the_choices() {
    let out = case2();
    let r = kindred(&["pedigree", path(out), "--trait", "chin"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("'chin' is not a gene") && r.stderr.contains("chin_width"),
        "{}",
        r.stderr
    );
    let r = kindred(&["pedigree", path(out), "--trait", "chin_width=nobody"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("wade") && r.stderr.contains("bruno"),
        "{}",
        r.stderr
    );
    // No allele of ear_length is hidden in case2: name one.
    let r = kindred(&["pedigree", path(out), "--trait", "ear_length"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("ear_length=ALLELE"), "{}", r.stderr);
    let r = kindred(&["pedigree", path(out), "--trait", "ear_length=otto"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let missing = out.join("no-such-folder");
    let r = kindred(&["pedigree", path(&missing), "--trait", "chin_width"]);
    assert_ne!(r.code, 0);
    assert!(r.stderr.contains("manifest.json"), "{}", r.stderr);
    // A manifest that is not one: its file named.
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("manifest.json"), "{\"format\": \"other\"}").expect("write");
    let r = kindred(&["pedigree", path(dir.path()), "--trait", "chin_width"]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert!(r.stderr.contains("manifest.json"), "{}", r.stderr);
}

#[test]
fn the_viewer_page_holds_the_chart_and_the_next_run_accepts_its_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("case2");
    let r = kindred(&["run", "examples/case2.toml", "--quiet", "--out", path(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let r = kindred(&["view", path(&out), "--trait", "chin_width", "--file-meshes"]);
    assert_eq!(r.code, 0, "view: {}", r.stderr);
    let page = std::fs::read_to_string(out.join("index.html")).expect("index.html");
    let chart = kindred(&[
        "pedigree",
        path(&out),
        "--trait",
        "chin_width",
        "--svg",
        path(&out.with_extension("svg")),
    ]);
    assert_eq!(chart.code, 0);
    let svg = std::fs::read_to_string(out.with_extension("svg")).expect("svg");
    assert!(page.contains(svg.trim_end()), "the page inlines the chart");
    let bundle = std::fs::read(out.join("viewer/viewer.js")).expect("bundle");
    assert_eq!(bundle, kindred::viewer::BUNDLE.as_bytes());
    assert!(out.join("viewer/zones.js").is_file());
    assert!(
        out.join("viewer/meshes/0.js").is_file(),
        "file:// mesh wrappers"
    );
    // Everything the page names is there.
    assert!(page.contains("src=\"viewer/viewer.js\""));
    // GLBs, not a pack: no crowd view.
    assert_eq!(page_data(&page)["crowd"], false);
    // The next run into the folder is not refused for the viewer's files.
    let r = kindred(&["run", "examples/case2.toml", "--quiet", "--out", path(&out)]);
    assert_eq!(r.code, 0, "run after view: {}", r.stderr);
}

/// The page's inline data (`<script id="kindred-data">`).
fn page_data(page: &str) -> Value {
    let start = page
        .find("<script id=\"kindred-data\" type=\"application/json\">")
        .expect("data script");
    let body = &page[start..];
    let body = &body[body.find('>').expect("tag end") + 1..];
    let json = &body[..body.find("</script>").expect("data end")];
    serde_json::from_str(&json.replace("<\\/", "</")).expect("page data")
}

#[test]
fn a_pack_page_offers_the_crowd_and_wraps_each_part_once() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("case1");
    let r = kindred(&[
        "run",
        "examples/case1.toml",
        "--pack",
        "--quiet",
        "--out",
        path(&out),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let r = kindred(&["view", path(&out), "--file-meshes"]);
    assert_eq!(r.code, 0, "view: {}", r.stderr);
    let page = std::fs::read_to_string(out.join("index.html")).expect("index.html");
    let data = page_data(&page);
    assert_eq!(data["crowd"], true);
    let people = data["people"].as_array().expect("people");
    assert!(people.len() > 1);
    assert!(people.iter().all(|p| p["mesh"] == "pack/part-00000.glb"));
    assert!(page.contains("id=\"crowd\""), "the crowd panel");
    // One wrapper for the one part, named by the first individual in it.
    let wrappers: Vec<String> = std::fs::read_dir(out.join("viewer/meshes"))
        .expect("meshes")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(wrappers, ["0.js"]);
    let part = std::fs::read(out.join("pack/part-00000.glb")).expect("part");
    let wrapper = std::fs::read_to_string(out.join("viewer/meshes/0.js")).expect("wrapper");
    assert!(wrapper.starts_with("kindredMesh(0,\""));
    assert_eq!(
        wrapper.len(),
        "kindredMesh(0,\"\");\n".len() + part.len().div_ceil(3) * 4
    );
}

fn get(address: &str, target: &str) -> (String, Vec<u8>) {
    let mut stream = std::net::TcpStream::connect(address).expect("connect");
    write!(stream, "GET {target} HTTP/1.1\r\nHost: {address}\r\n\r\n").expect("send");
    let mut bytes = Vec::new();
    stream.read_to_end(&mut bytes).expect("read");
    let split = bytes
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("headers");
    let head = String::from_utf8_lossy(&bytes[..split]).into_owned();
    (head, bytes[split + 4..].to_vec())
}

#[test]
fn view_serve_serves_the_folder_and_nothing_outside() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("case2");
    let r = kindred(&["run", "examples/case2.toml", "--quiet", "--out", path(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let mut child = kindred_command()
        .args(["view", path(&out), "--serve", "--port", "0"])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let url = loop {
        let line = lines.next().expect("a line").expect("utf-8");
        if let Some(rest) = line.strip_prefix("serving http://") {
            break rest.split('/').next().expect("address").to_string();
        }
    };
    let (head, body) = get(&url, "/");
    assert!(head.starts_with("HTTP/1.1 200"), "{head}");
    assert!(String::from_utf8_lossy(&body).contains("<svg"));
    let (head, body) = get(&url, "/individuals/wade.glb");
    assert!(head.contains("model/gltf-binary"), "{head}");
    assert_eq!(
        body,
        std::fs::read(out.join("individuals/wade.glb")).expect("glb")
    );
    let (head, _) = get(&url, "/../case2.svg");
    assert!(head.starts_with("HTTP/1.1 404"), "{head}");
    let _ = child.kill();
    let _ = child.wait();
}
