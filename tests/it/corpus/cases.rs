//! Running the committed cases through `kindred run` and `kindred check`.

use super::*;

// ------------------------------------------------------------------ running

/// A temporary folder holding a good output in `out/`.
pub(crate) fn good_output() -> (tempfile::TempDir, PathBuf, BTreeMap<PathBuf, Vec<u8>>) {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("out");
    let out_s = out.to_str().expect("utf-8 temp path");
    let run = kindred(&["run", "-q", "tests/corpus/good.toml", "--out", out_s]);
    assert_eq!(run.code, 0, "the good corpus lineage runs: {}", run.stderr);
    let before = snapshot(&out);
    assert!(
        before.contains_key(Path::new("manifest.json")),
        "good output has a manifest"
    );
    (tmp, out, before)
}

/// Runs `run` and `check` on a corpus lineage (relative to the repository)
/// and checks the goldens `expected/<name>.{run,check}.txt`, the exit code,
/// that the previous output is untouched and that no staging folder is left.
pub(crate) fn expect_failure(
    lineage: &str,
    name: &str,
    code: u8,
    extra: &[&str],
    scrub: Option<&Path>,
) {
    let (tmp, out, before) = good_output();
    let out_s = out.to_str().expect("utf-8 temp path");
    // Machine-specific folders (a symlink's target is shown resolved) become
    // placeholders, so the goldens hold on every checkout.
    let clean = |text: &str| {
        let text = match scrub {
            Some(p) => text.replace(p.to_str().expect("utf-8"), "<tmp>"),
            None => text.to_string(),
        };
        let repo = root().canonicalize().expect("repository root");
        text.replace(repo.to_str().expect("utf-8 repository path"), "<repo>")
    };
    let mut run_args = vec!["run", "-q", lineage, "--out", out_s];
    run_args.extend(extra);
    let mut check_args = vec!["check", lineage];
    check_args.extend(extra);
    for (command, args) in [("run", run_args), ("check", check_args)] {
        let r = kindred(&args);
        assert_eq!(
            r.code,
            i32::from(code),
            "{name}: kindred {command}: exit code; stderr: {}",
            r.stderr
        );
        assert_eq!(r.stdout, "", "{name}: kindred {command}: stdout on failure");
        assert!(
            r.stderr.starts_with("error: ") && !r.stderr.contains("panicked"),
            "{name}: kindred {command}: {}",
            r.stderr
        );
        golden_at(
            &format!("expected/{name}.{command}.txt"),
            clean(&r.stderr).as_bytes(),
        );
        assert!(
            snapshot(&out) == before,
            "{name}: kindred {command} changed the previous output"
        );
        let mut names: Vec<String> = std::fs::read_dir(tmp.path())
            .expect("tmp readable")
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        // The good run's lock file stays beside its output by design.
        assert_eq!(
            names,
            [".out.kindred-lock", "out"],
            "{name}: kindred {command} left {names:?}"
        );
    }
}

macro_rules! corpus {
    ($($name:ident => $code:expr),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                let name = stringify!($name);
                expect_failure(&format!("{CORPUS}/{name}.toml"), name, $code, &[], None);
            }
        )*
        /// Every committed case has a test (and no test lacks its file).
        #[test]
        fn every_committed_case_is_run() {
            let mut listed: Vec<&str> = vec![$(stringify!($name)),*];
            listed.push("good");
            listed.sort_unstable();
            let mut committed: Vec<String> = std::fs::read_dir(root().join(CORPUS))
                .expect("corpus")
                .flatten()
                .filter_map(|e| e.file_name().to_str()?.strip_suffix(".toml").map(String::from))
                .collect();
            committed.sort_unstable();
            assert_eq!(committed, listed);
        }
    };
}

corpus! {
    invalid_utf8 => LINEAGE,
    wrong_type => LINEAGE,
    unclosed_table => LINEAGE,
    unknown_founder_field => LINEAGE,
    unknown_mesh_field => LINEAGE,
    unknown_gene_in_region => LINEAGE,
    unknown_gene_in_dominance => LINEAGE,
    duplicated_gene => LINEAGE,
    duplicated_gene_table => LINEAGE,
    colour_gene_on_no_chromosome => LINEAGE,
    own_ancestor_loop => LINEAGE,
    male_mother => LINEAGE,
    undefined_mother => LINEAGE,
    undefined_carrier => LINEAGE,
    missing_mesh => MESH,
    missing_genome => LINEAGE,
    missing_regions => LINEAGE,
    missing_weight_map => LINEAGE,
    truncated_mesh => MESH,
    not_gltf_text => MESH,
    gltf_json_not_glb => MESH,
    empty_mesh_file => MESH,
    draco => MESH,
    quantized => MESH,
    external_buffer => MESH,
    data_uri_buffer => MESH,
    count_beyond_blob => MESH,
    mismatched_topology => MESH,
    mismatched_average => MESH,
    landmark_vertex_out_of_range => LINEAGE,
    landmark_vertex_negative => LINEAGE,
    landmark_bad_radius => LINEAGE,
    palette_too_short => LINEAGE,
    palette_bad_colour => LINEAGE,
    weight_map_wrong_length => LINEAGE,
    escape_absolute_mesh => LINEAGE,
    escape_dotdot_mesh => LINEAGE,
    escape_symlink_mesh => LINEAGE,
    escape_genome => LINEAGE,
    escape_regions => LINEAGE,
    escape_average => LINEAGE,
    escape_weight_map_in_regions_file => LINEAGE,
    limit_meioses => LINEAGE,
    limit_part_size => LINEAGE,
    limit_id_length => LINEAGE,
    bad_id_characters => LINEAGE,
    limit_seed => LINEAGE,
    fuzz_missing_position_accessor => MESH,
    fuzz_normal_count => MESH,
    zero_vertices => MESH,
    huge_positions => MESH,
    empty_mesh_path => LINEAGE,
    self_couple => LINEAGE,
    syntax_error => LINEAGE,
    unknown_gene => LINEAGE,
    gene_on_two_chromosomes => LINEAGE,
    gene_on_no_chromosome => LINEAGE,
    own_ancestor => LINEAGE,
    female_father => LINEAGE,
    unknown_field => LINEAGE,
    undefined_individual => LINEAGE,
    duplicate_id => LINEAGE,
    palette_length => LINEAGE,
    missing_colour => LINEAGE,
    mismatched_triangles => MESH,
    png_named_glb => MESH,
    draco_from_blender => MESH,
    mutation_rate_out_of_range => LINEAGE,
    mutation_unknown_gene => LINEAGE,
    mutation_colour_gene => LINEAGE,
    mutation_unknown_field => LINEAGE,
}

/// Where lineage errors must point: `(case, file, line:column, field and
/// message)`. Checked on the committed goldens, so a bless that loses a
/// location fails here.
pub(crate) const LOCATED: [(&str, &str, &str, &str); 13] = [
    (
        "syntax_error",
        "syntax_error.toml",
        "5:39",
        "unclosed array",
    ),
    (
        "unknown_gene",
        "unknown_gene.toml",
        "10:13",
        "founder \"tall\".dominant: 'statur'",
    ),
    (
        "gene_on_two_chromosomes",
        "genomes/two_chromosomes_genome.toml",
        "12:10",
        "chromosome[1].genes: gene 'stature' is already on chromosome '1'",
    ),
    (
        "gene_on_no_chromosome",
        "genomes/no_chromosome_genome.toml",
        "4:1",
        "gene.chin: gene 'chin' is on no chromosome",
    ),
    (
        "own_ancestor",
        "own_ancestor.toml",
        "20:20",
        "their own ancestor",
    ),
    (
        "female_father",
        "female_father.toml",
        "18:10",
        "couple[0].father: 'eve' is female",
    ),
    ("unknown_field", "unknown_field.toml", "11:1", "`dominnat`"),
    (
        "undefined_individual",
        "undefined_individual.toml",
        "14:10",
        "couple[0].mother: 'eva' is not defined",
    ),
    (
        "duplicate_id",
        "duplicate_id.toml",
        "20:37",
        "id: 'adam' is already defined on line 8",
    ),
    (
        "palette_length",
        "palette_length.toml",
        "8:8",
        "palette.skin: the palette has 3 colours but needs 5",
    ),
    (
        "missing_colour",
        "missing_colour.toml",
        "8:6",
        "founder \"adam\".colour.skin_2: founder 'adam' has no alleles for colour gene 'skin_2'",
    ),
    (
        "mutation_rate_out_of_range",
        "mutation_rate_out_of_range.toml",
        "23:21",
        "population[0].mutation.rate: must be between 0 and 1",
    ),
    (
        "mutation_unknown_gene",
        "mutation_unknown_gene.toml",
        "23:37",
        "population[0].mutation.genes.chin_widht: 'chin_widht' is not a gene of the genome (did you mean 'chin_width'?)",
    ),
];

#[test]
pub(crate) fn lineage_errors_name_the_file_line_column_and_field() {
    for (case, file, line_col, field) in LOCATED {
        for command in ["run", "check"] {
            let golden = root()
                .join(CORPUS)
                .join(format!("expected/{case}.{command}.txt"));
            let text = std::fs::read_to_string(&golden)
                .unwrap_or_else(|e| panic!("{}: {e}", golden.display()));
            let located = format!("error: {CORPUS}/{file}:{line_col}: ");
            assert!(
                text.starts_with(&located),
                "{case} ({command}): starts with {located}:\n{text}"
            );
            assert!(
                text.contains(field),
                "{case} ({command}): names {field}:\n{text}"
            );
        }
    }
}
