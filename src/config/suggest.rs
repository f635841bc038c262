//! "Did you mean" suggestions for misspelt names (genes, fields): the
//! closest candidate within a small edit distance. It runs once per problem,
//! so candidates that cannot be close are skipped before the distance.

/// The candidate within edit distance 3 of `name`, if any.
pub(crate) fn closest<'a>(name: &str, candidates: &[&'a str]) -> Option<&'a str> {
    // Names whose lengths differ by more than 3 cannot be within 3 edits:
    // skipped without the quadratic distance (it runs once per problem).
    candidates
        .iter()
        .filter(|c| c.len().abs_diff(name.len()) <= 3 * 4)
        .filter(|c| c.chars().count().abs_diff(name.chars().count()) <= 3)
        .map(|c| (edit_distance(name, c), *c))
        .filter(|(d, _)| *d <= 3)
        .min()
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
