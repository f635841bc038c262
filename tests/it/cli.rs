//! Golden tests of the real `kindred` binary: stdout, stderr and exit codes.
//!
//! The binary runs in the repository root with relative paths, so outputs
//! hold no machine-specific paths. `KINDRED_BLESS=1` rewrites the goldens.

use crate::support::{golden, kindred, kindred_command};

/// Runs a command that must succeed and compares its stdout with a golden.
fn good(name: &str, args: &[&str]) -> String {
    let run = kindred(args);
    assert_eq!(run.code, 0, "kindred {args:?} failed: {}", run.stderr);
    assert_eq!(run.stderr, "", "kindred {args:?} wrote to stderr");
    golden(name, &run.stdout);
    run.stdout
}

/// Runs a command that must fail with `code` and compares stderr with a golden.
fn bad(name: &str, args: &[&str], code: i32) -> String {
    let run = kindred(args);
    assert_eq!(
        run.code, code,
        "kindred {args:?}: exit code; stderr: {}",
        run.stderr
    );
    assert_eq!(
        run.stdout, "",
        "kindred {args:?}: nothing on stdout on failure"
    );
    golden(name, &run.stderr);
    run.stderr
}

const MENDEL: &str = "tests/lineages/mendel.toml";

#[test]
fn cross_table() {
    let out = good(
        "cross_mendel.txt",
        &[
            "cross",
            MENDEL,
            "--father",
            "f1_son",
            "--mother",
            "f1_daughter",
            "--count",
            "10000",
        ],
    );
    assert!(out.starts_with("f1_son x f1_daughter: 10000 children"));
}

#[test]
fn cross_json_is_one_object_per_child_and_deterministic() {
    let args = [
        "cross",
        MENDEL,
        "--father",
        "f1_son",
        "--mother",
        "f1_daughter",
        "--count",
        "20",
        "--json",
    ];
    let out = good("cross_mendel.jsonl", &args);
    assert_eq!(out.lines().count(), 20);
    for line in out.lines() {
        let v: serde_json::Value = serde_json::from_str(line).expect("a JSON line");
        for key in ["sex", "genotype", "phenotype"] {
            assert!(v.get(key).is_some(), "{key} in {line}");
        }
    }
    // Same inputs and seed: byte-identical output.
    assert_eq!(kindred(&args).stdout, out);
    // A larger run is identical too (not only the golden's 20 lines).
    let mut big = args.to_vec();
    big[7] = "2000";
    assert_eq!(kindred(&big).stdout, kindred(&big).stdout);
}

/// `kindred cross` on the Mendel lineage with `threads` rayon threads.
fn cross_with_threads(threads: &str, extra: &[&str]) -> Vec<u8> {
    let output = kindred_command()
        .args([
            "cross",
            MENDEL,
            "--father",
            "f1_son",
            "--mother",
            "f1_daughter",
        ])
        .args(extra)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("kindred runs");
    assert!(output.status.success(), "{output:?}");
    output.stdout
}

#[test]
fn cross_does_not_depend_on_the_number_of_threads() {
    // More chunks than one batch of JSON lines, and a last partial chunk.
    for extra in [&["--count", "200001"][..], &["--count", "40961", "--json"]] {
        let one = cross_with_threads("1", extra);
        assert!(!one.is_empty());
        assert_eq!(one, cross_with_threads("3", extra), "{extra:?}");
    }
    // The table counts the very children the JSON lines describe.
    let lines =
        String::from_utf8(cross_with_threads("2", &["--count", "3000", "--json"])).expect("UTF-8");
    let males = lines
        .lines()
        .filter(|l| l.starts_with("{\"sex\":\"male\""))
        .count();
    let table = String::from_utf8(cross_with_threads("2", &["--count", "3000"])).expect("UTF-8");
    let row = table
        .lines()
        .find(|l| l.trim_start().starts_with("male "))
        .expect("a male row");
    assert_eq!(
        row.split_whitespace().nth(1),
        Some(males.to_string().as_str())
    );
}

#[test]
fn cross_into_a_closed_pipe_ends_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    for json in [true, false] {
        let mut command = kindred_command();
        command.args([
            "cross",
            MENDEL,
            "--father",
            "f1_son",
            "--mother",
            "f1_daughter",
        ]);
        command.args(["--count", "5000000"]);
        if json {
            command.arg("--json");
        }
        let mut child = command
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("kindred starts");
        // Read a little, then close the pipe, as `| head` does.
        let mut stdout = child.stdout.take().expect("piped");
        let mut first = [0u8; 64];
        stdout.read_exact(&mut first).expect("some output");
        drop(stdout);
        let output = child.wait_with_output().expect("kindred ends");
        assert_eq!(output.status.code(), Some(0), "json {json}: {output:?}");
        assert_eq!(String::from_utf8_lossy(&output.stderr), "", "json {json}");
    }
}

#[test]
fn inspect_f2() {
    let out = good("inspect_mendel_f2_a.txt", &["inspect", MENDEL, "f2_a"]);
    assert!(out.contains("carries hidden"));
}

#[test]
fn check_good_lineages() {
    good("check_mendel.txt", &["check", MENDEL]);
    good("check_hidden.txt", &["check", "tests/lineages/hidden.toml"]);
}

/// The row of `gene` in an inspect report: `[gene, paternal.., maternal.., expressed]`.
fn row<'a>(report: &'a str, gene: &str) -> &'a str {
    report
        .lines()
        .find(|l| l.split_whitespace().next() == Some(gene))
        .unwrap_or_else(|| panic!("no row for {gene} in\n{report}"))
}

fn expressed(report: &str, gene: &str) -> String {
    row(report, gene)
        .split_whitespace()
        .last()
        .expect("expressed column")
        .to_string()
}

fn hidden_section(report: &str) -> Vec<&str> {
    report
        .split("\ncarries hidden\n")
        .nth(1)
        .expect("a carries hidden section")
        .lines()
        .map(str::trim)
        .collect()
}

#[test]
fn a_recessive_hidden_in_every_f1_returns_in_the_f2() {
    let lineage = "tests/lineages/hidden.toml";
    for id in ["f1_a", "f1_b", "f1_c", "f1_d"] {
        let report = kindred(&["inspect", lineage, id]).stdout;
        assert!(
            hidden_section(&report).contains(&"chin_width: p (recessive)"),
            "{id} carries p's chin hidden:\n{report}"
        );
        assert_eq!(expressed(&report, "chin_width"), "q", "{id} shows q's chin");
    }
    golden(
        "inspect_hidden_f1_a.txt",
        &kindred(&["inspect", lineage, "f1_a"]).stdout,
    );

    let mut shows_p = Vec::new();
    for i in 1..=40 {
        let id = format!("f2_{i:02}");
        let report = kindred(&["inspect", lineage, &id]).stdout;
        match expressed(&report, "chin_width").as_str() {
            "p" => {
                // Homozygous p/p, each copy through an F1 parent from p.
                let r = row(&report, "chin_width");
                assert!(
                    r.contains("p via f1_a < p") && r.contains("p via f1_b < p"),
                    "{r}"
                );
                assert!(
                    !hidden_section(&report)
                        .iter()
                        .any(|h| h.starts_with("chin_width"))
                );
                shows_p.push(id);
            }
            "q" => {}
            other => panic!("{id}: chin_width expressed as {other}"),
        }
    }
    // Expected 10 of 40 (the fraction over many seeds is tested in genetics).
    assert!(
        (4..=18).contains(&shows_p.len()),
        "F2 showing p's chin: {shows_p:?}"
    );
    golden(
        "inspect_hidden_f2_p.txt",
        &kindred(&["inspect", lineage, &shows_p[0]]).stdout,
    );
}

// ---------------------------------------------------------------- bad input

const USAGE_ERROR: i32 = 2;

#[test]
fn usage_errors_exit_2() {
    let stderr = bad(
        "usage_female_father.txt",
        &[
            "cross",
            MENDEL,
            "--father",
            "f1_daughter",
            "--mother",
            "f1_son",
        ],
        USAGE_ERROR,
    );
    assert!(
        stderr.contains("--father 'f1_daughter' is female"),
        "{stderr}"
    );
    bad(
        "usage_unknown_individual.txt",
        &["inspect", MENDEL, "nobody"],
        USAGE_ERROR,
    );
    bad(
        "usage_zero_count.txt",
        &[
            "cross",
            MENDEL,
            "--father",
            "f1_son",
            "--mother",
            "f1_daughter",
            "--count",
            "0",
        ],
        USAGE_ERROR,
    );
    // clap's own usage errors share the code.
    assert_eq!(kindred(&["cross", MENDEL]).code, USAGE_ERROR);
}

#[test]
fn golden_mismatch_fails_with_a_diff() {
    if crate::support::blessing() {
        return;
    }
    let result = std::panic::catch_unwind(|| golden("check_mendel.txt", "something else\n"));
    let message = *result
        .expect_err("a different output fails")
        .downcast::<String>()
        .expect("a message");
    assert!(
        message.contains("KINDRED_BLESS=1") && message.contains("+ something else"),
        "{message}"
    );
}

#[test]
fn a_carried_allele_that_would_show_is_warned_about() {
    let text = crate::support::read("examples/case2.toml");
    let hidden = crate::support::lineage_str("examples/case2.toml", &text);
    assert!(
        hidden.warnings.iter().all(|w| !w.field.contains("carries")),
        "{:?}",
        hidden.warnings
    );
    let shown = text.replace(
        r#"recessive = ["chin_width"]"#,
        r#"dominant = ["chin_width"]"#,
    );
    let lineage = crate::support::lineage_str("examples/case2.toml", &shown);
    let warning = lineage
        .warnings
        .iter()
        .find(|w| w.field == r#"founder "rosa".carries.chin_width"#)
        .expect("rosa's carried allele is now dominant");
    assert!(warning.message.contains("not recessive"), "{warning}");
}
