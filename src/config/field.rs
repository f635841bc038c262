//! Field paths for problems, built rather than formatted: `founder "ada"`,
//! `.mesh`, `[2]`, rendered as `founder "ada".mesh` or `couple[2].father`
//! (as `gltf_json::Path` builds JSON paths).

use std::fmt;

/// A path to a field of a lineage, genome or regions file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Field(String);

impl Field {
    /// A top-level key (`region`, `palette`, `mesh`).
    pub fn new(key: &str) -> Self {
        Field(key.to_string())
    }

    /// The founder with this id: `founder "ada"`.
    pub fn founder(id: &str) -> Self {
        Field(format!("founder \"{id}\""))
    }

    /// The `c`-th `[[couple]]`: `couple[c]`.
    pub fn couple(c: usize) -> Self {
        Field::new("couple").index(c)
    }

    /// A key below this field: `.key`.
    pub fn push(mut self, key: &str) -> Self {
        self.0.push('.');
        self.0.push_str(key);
        self
    }

    /// An element of this array field: `[i]`.
    pub fn index(mut self, i: usize) -> Self {
        use fmt::Write;
        let _ = write!(self.0, "[{i}]");
        self
    }

    /// The rendered path.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<Field> for String {
    fn from(field: Field) -> String {
        field.0
    }
}

impl From<&Field> for String {
    fn from(field: &Field) -> String {
        field.0.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::Field;

    #[test]
    fn renders_as_the_messages_write_them() {
        assert_eq!(
            Field::founder("ada").push("mesh").as_str(),
            "founder \"ada\".mesh"
        );
        assert_eq!(
            Field::founder("ada").push("weights").push("nose").as_str(),
            "founder \"ada\".weights.nose"
        );
        assert_eq!(Field::couple(2).push("father").as_str(), "couple[2].father");
        assert_eq!(
            Field::new("region")
                .push("jaw")
                .push("landmarks")
                .index(0)
                .as_str(),
            "region.jaw.landmarks[0]"
        );
        assert_eq!(
            Field::new("chromosome").index(3).to_string(),
            "chromosome[3]"
        );
    }
}
