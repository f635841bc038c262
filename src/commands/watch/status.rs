//! Status output: the one line logged per build and the status file
//! `OUT/L.status.json` (written atomically).

use std::path::Path;
use std::time::{Instant, SystemTime};

use serde_json::{Value, json};

use crate::build::BuildReport;
use crate::output::write_atomic;

/// One log line on stderr.
pub(super) fn log(line: &str) {
    eprintln!("[watch] {line}");
}

/// A message on one line (its lines joined with `; `).
pub(super) fn one_line(message: &str) -> String {
    message.lines().collect::<Vec<_>>().join("; ")
}

/// The content of a status file: `ok` with the report's counts, or `error`
/// with nulls. The one builder of every status file.
pub(super) struct Status<'a> {
    /// The lineage's output name (the report's, when there is one).
    pub lineage: &'a str,
    /// The lineage file as the user named it.
    pub file: &'a Path,
    pub message: &'a str,
    pub started: SystemTime,
    pub finished: SystemTime,
    pub seconds: f64,
    /// The counts of a successful build; `None`: state `error`.
    pub report: Option<&'a BuildReport>,
    /// The daemon's count of attempts of that lineage.
    pub build: u64,
}

impl<'a> Status<'a> {
    /// The status of a build attempt that started at `started` (`clock`)
    /// and finishes now.
    pub(super) fn finished(
        lineage: &'a str,
        file: &'a Path,
        started: SystemTime,
        clock: Instant,
        message: &'a str,
        report: Option<&'a BuildReport>,
        build: u64,
    ) -> Self {
        let finished = SystemTime::now();
        Status {
            lineage: report.map_or(lineage, |r| r.lineage.as_str()),
            file,
            message,
            started,
            finished,
            seconds: clock.elapsed().as_secs_f64(),
            report,
            build,
        }
    }

    /// An error reported at once, with no build (a removed lineage file).
    pub(super) fn instant_error(
        lineage: &'a str,
        file: &'a Path,
        message: &'a str,
        build: u64,
    ) -> Self {
        let now = SystemTime::now();
        Status {
            lineage,
            file,
            message,
            started: now,
            finished: now,
            seconds: 0.0,
            report: None,
            build,
        }
    }

    pub(super) fn to_json(&self) -> Value {
        let report = self.report;
        json!({
            "lineage": self.lineage,
            "file": self.file.display().to_string(),
            "state": if report.is_some() { "ok" } else { "error" },
            "message": self.message,
            "started": rfc3339(self.started),
            "finished": rfc3339(self.finished),
            "seconds": self.seconds,
            "individuals": report.map(|r| r.individuals),
            "written": report.map(|r| r.written),
            "reused": report.map(|r| r.reused),
            "build": self.build,
        })
    }

    /// Writes `OUT/L.status.json` atomically (`L`: `name`); a failure is
    /// logged.
    pub(super) fn write(&self, out: &Path, name: &str) {
        let path = out.join(format!("{name}.status.json"));
        let mut text = serde_json::to_string_pretty(&self.to_json()).unwrap_or_default();
        text.push('\n');
        if let Err(e) = write_atomic(&path, text.as_bytes()) {
            log(&format!("{name}: cannot write the status file: {e}"));
        }
    }
}

/// `YYYY-MM-DDTHH:MM:SS.mmmZ`.
pub(super) fn rfc3339(t: SystemTime) -> String {
    let d = t.duration_since(SystemTime::UNIX_EPOCH).unwrap_or_default();
    let secs = d.as_secs();
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    // Howard Hinnant's civil_from_days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{:03}Z",
        rem / 3600,
        rem / 60 % 60,
        rem % 60,
        d.subsec_millis()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn timestamps_are_rfc3339() {
        let t = SystemTime::UNIX_EPOCH + Duration::from_millis(1_700_000_000_123);
        assert_eq!(rfc3339(t), "2023-11-14T22:13:20.123Z");
        assert_eq!(rfc3339(SystemTime::UNIX_EPOCH), "1970-01-01T00:00:00.000Z");
    }

    const KEYS: [&str; 11] = [
        "lineage",
        "file",
        "state",
        "message",
        "started",
        "finished",
        "seconds",
        "individuals",
        "written",
        "reused",
        "build",
    ];

    fn keys(v: &Value) -> Vec<&str> {
        v.as_object().unwrap().keys().map(String::as_str).collect()
    }

    #[test]
    fn an_error_status_has_every_field_in_order_with_null_counts() {
        let at = SystemTime::UNIX_EPOCH + Duration::from_millis(1_700_000_000_123);
        let status = Status {
            lineage: "fam",
            file: Path::new("drop/fam.toml"),
            message: "bad",
            started: at,
            finished: at + Duration::from_millis(250),
            seconds: 0.25,
            report: None,
            build: 3,
        };
        let v = status.to_json();
        assert_eq!(keys(&v), KEYS);
        assert_eq!(
            v,
            json!({
                "lineage": "fam",
                "file": "drop/fam.toml",
                "state": "error",
                "message": "bad",
                "started": "2023-11-14T22:13:20.123Z",
                "finished": "2023-11-14T22:13:20.373Z",
                "seconds": 0.25,
                "individuals": null,
                "written": null,
                "reused": null,
                "build": 3,
            })
        );
    }

    #[test]
    fn an_ok_status_has_the_counts_and_the_report_name() {
        let report = BuildReport {
            lineage: "family".into(),
            individuals: 7,
            written: 2,
            reused: 5,
            seconds: 0.5,
            warnings: Vec::new(),
        };
        let status = Status::finished(
            "guess",
            Path::new("d/f.toml"),
            SystemTime::now(),
            Instant::now(),
            "ok",
            Some(&report),
            1,
        );
        let v = status.to_json();
        assert_eq!(keys(&v), KEYS);
        assert_eq!(v["lineage"], "family");
        assert_eq!(v["state"], "ok");
        assert_eq!(
            (&v["individuals"], &v["written"], &v["reused"]),
            (&json!(7), &json!(2), &json!(5))
        );
    }

    #[test]
    fn a_removed_lineage_reports_at_once() {
        let status = Status::instant_error("fam", Path::new("d/fam.toml"), "gone", 2);
        let v = status.to_json();
        assert_eq!(keys(&v), KEYS);
        assert_eq!(v["state"], "error");
        assert_eq!(v["seconds"], 0.0);
        assert_eq!(v["started"], v["finished"]);
        assert_eq!(v["build"], 2);
    }

    #[test]
    fn messages_go_on_one_line() {
        assert_eq!(one_line("a\nb\nc"), "a; b; c");
        assert_eq!(one_line("a"), "a");
    }
}
