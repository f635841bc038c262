//! `[output]`'s settings of how a run writes: the format and the size of
//! a pack's parts (whom to express is part of the population plan).

use super::{Validator, schema};
use crate::lineage::{OutputFormat, OutputSettings};
use crate::pack::PART_SIZE;

impl Validator<'_> {
    /// `[output]`'s format and pack part size.
    pub(super) fn output(&mut self, output: Option<&schema::OutputDef>) -> OutputSettings {
        let mut settings = OutputSettings::default();
        let Some(output) = output else {
            return settings;
        };
        settings.format = match output.format {
            schema::Format::Glb => OutputFormat::Glb,
            schema::Format::Pack => OutputFormat::Pack,
        };
        if let Some(size) = &output.part_size {
            match usize::try_from(*size.get_ref()) {
                Ok(n) if (1..=PART_SIZE).contains(&n) => settings.part_size = n,
                _ => self.report(
                    size.span(),
                    "output.part_size",
                    format!("must be between 1 and {PART_SIZE} individuals per pack part"),
                ),
            }
        }
        settings
    }
}
