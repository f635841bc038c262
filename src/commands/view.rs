//! `kindred view OUT [--trait GENE[=ALLELE]] [--file-meshes] [--serve]`:
//! writes the web viewer into an output folder (see [`crate::viewer`]) and
//! optionally serves it on localhost.

use std::io::Write;
use std::path::PathBuf;

use crate::error::{Error, Result};

/// What `kindred view` is asked.
#[derive(Debug)]
pub struct ViewOptions {
    /// The output folder.
    pub output: PathBuf,
    /// The chart's first allele (`GENE` or `GENE=ALLELE`).
    pub followed: Option<String>,
    /// Also write the GLB script wrappers for `file://`.
    pub file_meshes: bool,
    /// Serve on this port after writing.
    pub serve: Option<u16>,
    /// The server's timeout (default: [`crate::viewer::serve::Limits`]'s).
    pub serve_timeout: Option<std::time::Duration>,
}

/// Writes (and serves) the viewer; says where on `out`.
pub fn view(options: &ViewOptions, out: &mut dyn Write) -> Result<()> {
    let written = crate::viewer::write(
        &options.output,
        options.followed.as_deref(),
        options.file_meshes,
    )?;
    let io = |e| Error::io("write", std::path::Path::new("<stdout>"), e);
    writeln!(
        out,
        "wrote {} ({} individuals, {} alleles to pick)",
        written.page.display(),
        written.individuals,
        written.traits
    )
    .map_err(io)?;
    if let Some(port) = options.serve {
        out.flush().map_err(io)?;
        let mut limits = crate::viewer::serve::Limits::default();
        if let Some(t) = options.serve_timeout {
            limits.timeout = t;
        }
        crate::viewer::serve::serve_with(&options.output, port, limits, &mut |url| {
            // Printed on stdout so that scripts and tests can read the port.
            println!("serving {url} (Ctrl-C to stop)");
        })?;
    }
    Ok(())
}
