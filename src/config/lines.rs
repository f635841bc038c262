//! A line index of a TOML text, built once per file: turning a byte offset
//! into a line and column costs a binary search, not a scan from the start,
//! so reporting many problems stays linear in the input.

/// Where each line starts, and whether it is ASCII (columns are then byte
/// distances; otherwise characters are counted on that line only).
#[derive(Debug)]
pub(crate) struct LineIndex {
    starts: Vec<usize>,
    ascii: Vec<bool>,
}

impl LineIndex {
    /// Indexes `text`.
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        let mut ascii = Vec::new();
        let mut line_ascii = true;
        for (i, b) in text.bytes().enumerate() {
            line_ascii &= b.is_ascii();
            if b == b'\n' {
                starts.push(i + 1);
                ascii.push(line_ascii);
                line_ascii = true;
            }
        }
        ascii.push(line_ascii);
        LineIndex { starts, ascii }
    }

    /// 1-based line and column (in characters) of a byte offset of `text`
    /// (the text indexed), as [`crate::error::line_col`] gives them.
    pub fn line_col(&self, text: &str, offset: usize) -> (usize, usize) {
        let offset = offset.min(text.len());
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let start = self.starts[line];
        let col = if self.ascii[line] {
            offset - start
        } else {
            text.get(start..offset).map_or(0, |s| s.chars().count())
        };
        (line + 1, col + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_the_scan_everywhere() {
        let text = "a = 1\nbé = [\n  x\n\nlast";
        let index = LineIndex::new(text);
        for offset in (0..=text.len() + 2).filter(|&o| o > text.len() || text.is_char_boundary(o)) {
            assert_eq!(
                index.line_col(text, offset),
                crate::error::line_col(text, offset),
                "offset {offset}"
            );
        }
    }
}
