//! Ids and the pedigree: portable, unique ids, the persons (founders with
//! their genotypes and meshes, children), couples resolved by id, and the
//! pedigree's structural errors placed at the ids and couples they concern.

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;

use toml::Spanned;

use super::field::Field;
use super::founders::FounderDraft;
use super::{Validator, schema};
use crate::genetics::Genotype;
use crate::genetics::pedigree::{Couple, Pedigree, PedigreeError, Person, PersonKind};
use crate::lineage::{FileRef, MAX_ID_LEN, MAX_INDIVIDUALS};

/// Every founder and child id: the first definition of each, by person
/// index, and where each person's id is written.
pub(super) struct Ids {
    pub index: BTreeMap<String, usize>,
    pub spans: Vec<Range<usize>>,
}

impl Validator<'_> {
    /// Checks every id (portable, unique, at least one founder, not too
    /// many persons); `None` when the lineage is too large to go on.
    pub(super) fn ids(&mut self, file: &schema::LineageFile) -> Option<Ids> {
        let founder_ids: Vec<&Spanned<String>> =
            file.founder.iter().map(|f| &f.get_ref().id).collect();
        let child_ids: Vec<&Spanned<String>> = file
            .couple
            .iter()
            .flat_map(|c| c.get_ref().children.iter().map(|ch| &ch.get_ref().id))
            .collect();
        if founder_ids.len() + child_ids.len() > MAX_INDIVIDUALS {
            self.report(
                0..0,
                "",
                format!("a lineage may hold at most {MAX_INDIVIDUALS} individuals"),
            );
            return None;
        }
        let mut ids: BTreeMap<String, usize> = BTreeMap::new();
        let mut spans: Vec<Range<usize>> = Vec::new();
        for (i, id) in founder_ids.iter().chain(child_ids.iter()).enumerate() {
            self.check_id(id, "id");
            if let Some(&first) = ids.get(id.get_ref()) {
                let (line, _) = self
                    .source
                    .at(spans[first].clone())
                    .line_col
                    .unwrap_or((0, 0));
                self.report(
                    id.span(),
                    "id",
                    format!(
                        "'{}' is already defined on line {line}; ids must be unique",
                        id.get_ref()
                    ),
                );
            } else {
                ids.insert(id.get_ref().clone(), i);
            }
            spans.push(id.span());
        }
        if founder_ids.is_empty() {
            self.report(
                0..0,
                "founder",
                "the lineage has no founders; add [[founder]] tables",
            );
        }
        Some(Ids { index: ids, spans })
    }

    /// The persons in index order (founders, then children couple by
    /// couple) and each one's mesh (founders only).
    pub(super) fn persons(
        &mut self,
        drafts: &[FounderDraft],
        genotypes: Vec<Genotype>,
        couples: &[Spanned<schema::Couple>],
    ) -> (Vec<Person>, Vec<Option<FileRef>>) {
        let mut persons: Vec<Person> = Vec::new();
        let mut meshes: Vec<Option<FileRef>> = Vec::new();
        for (draft, genotype) in drafts.iter().zip(genotypes) {
            let spec = draft.spec.get_ref();
            persons.push(Person {
                id: spec.id.get_ref().clone(),
                kind: PersonKind::Founder {
                    sex: (*spec.sex.get_ref()).into(),
                    genotype,
                },
            });
            let field = Field::founder(spec.id.get_ref()).push("mesh");
            meshes.push(spec.mesh.as_ref().map(|m| self.file_ref(m, field.as_str())));
        }
        for couple in couples {
            for child in &couple.get_ref().children {
                let child = child.get_ref();
                persons.push(Person {
                    id: child.id.get_ref().clone(),
                    kind: PersonKind::Child {
                        sex: child.sex.as_ref().map(|s| (*s.get_ref()).into()),
                    },
                });
                meshes.push(None);
            }
        }
        (persons, meshes)
    }

    /// Resolves the couples by id and builds the pedigree, reporting its
    /// structural errors; `founders` persons come before the children.
    pub(super) fn pedigree(
        &mut self,
        persons: Vec<Person>,
        file_couples: &[Spanned<schema::Couple>],
        founders: usize,
        ids: &Ids,
    ) -> Option<Pedigree> {
        let lookup = |id: &str| -> Option<usize> {
            // The first definition wins; duplicates are already reported.
            ids.index.get(id).copied()
        };
        let mut couples = Vec::new();
        let mut next_child = founders;
        let mut couple_spans = Vec::new();
        let mut dropped_children = BTreeSet::new();
        for (c, couple) in file_couples.iter().enumerate() {
            let spec = couple.get_ref();
            let resolve = |name: &Spanned<String>, role: &str, v: &mut Self| {
                let found = lookup(name.get_ref());
                if found.is_none() {
                    v.report(
                        name.span(),
                        Field::couple(c).push(role),
                        format!(
                            "'{}' is not defined; add a [[founder]] or a child with this id",
                            crate::paths::shown(name.get_ref())
                        ),
                    );
                }
                found
            };
            let father = resolve(&spec.father, "father", self);
            let mother = resolve(&spec.mother, "mother", self);
            let children: Vec<usize> = (next_child..next_child + spec.children.len()).collect();
            next_child += spec.children.len();
            if let (Some(father), Some(mother)) = (father, mother) {
                couples.push(Couple {
                    father,
                    mother,
                    children,
                });
                couple_spans.push((c, spec.father.span(), spec.mother.span()));
            } else {
                dropped_children.extend(children);
            }
        }
        // A child listed twice (same id) resolves to its first index; only
        // well-formed couples go on to the structural checks.
        match Pedigree::new(persons, couples) {
            Ok(p) => Some(p),
            Err(errors) => {
                // Ids by person index, built once (not searched per problem).
                let mut names: Vec<Option<&str>> = vec![None; ids.spans.len()];
                for (n, &i) in &ids.index {
                    if let Some(slot) = names.get_mut(i) {
                        *slot = Some(n.as_str());
                    }
                }
                for e in errors {
                    if matches!(e, PedigreeError::Orphan { person } if dropped_children.contains(&person))
                    {
                        continue;
                    }
                    self.pedigree_problem(e, &ids.spans, &couple_spans, &names);
                }
                None
            }
        }
    }

    /// Ids become file names: keep them portable.
    pub(super) fn check_id(&mut self, id: &Spanned<String>, field: &str) {
        let s = id.get_ref();
        if !crate::lineage::is_valid_id(s) {
            self.report(
                id.span(),
                field,
                format!(
                    "'{}'{} is not a valid id: use 1 to {MAX_ID_LEN} letters, digits, '_', '-' or '.', not starting with '.'",
                    crate::paths::shown(s),
                    if s.len() > MAX_ID_LEN {
                        format!(" ({} characters)", s.chars().count())
                    } else {
                        String::new()
                    }
                ),
            );
        }
    }

    fn pedigree_problem(
        &mut self,
        error: PedigreeError,
        id_spans: &[Range<usize>],
        couples: &[(usize, Range<usize>, Range<usize>)],
        names: &[Option<&str>],
    ) {
        let name = |p: usize| {
            names
                .get(p)
                .copied()
                .flatten()
                .map_or("?".to_string(), crate::paths::shown)
        };
        let couple = |c: usize| &couples[c];
        match error {
            PedigreeError::FounderIsChild { person, couple: c } => {
                let (idx, ..) = couple(c);
                self.report(
                    id_spans[person].clone(),
                    Field::couple(*idx).push("children"),
                    format!("'{}' is a founder and cannot also be a child", name(person)),
                );
            }
            PedigreeError::TwoParentCouples { person, .. } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!("'{}' is listed as the child of two couples", name(person)),
                );
            }
            PedigreeError::Orphan { person } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!("'{}' has no parents", name(person)),
                );
            }
            PedigreeError::SelfCouple { couple: c } => {
                let (idx, f, _) = couple(c).clone();
                self.report(
                    f,
                    Field::couple(idx),
                    "father and mother are the same person",
                );
            }
            PedigreeError::FemaleFather { couple: c } => {
                let (idx, f, _) = couple(c).clone();
                // The id as written, without its TOML quotes, quoted like
                // every other id in messages ('eve', not "eve").
                let father = self.source.text[f.clone()].trim_matches(['"', '\'']);
                self.report(
                    f,
                    Field::couple(idx).push("father"),
                    format!("'{father}' is female; a father must be male (swap father and mother, or fix the sex)"),
                );
            }
            PedigreeError::MaleMother { couple: c } => {
                let (idx, _, m) = couple(c).clone();
                let mother = self.source.text[m.clone()].trim_matches(['"', '\'']);
                self.report(
                    m,
                    Field::couple(idx).push("mother"),
                    format!("'{mother}' is male; a mother must be female (swap father and mother, or fix the sex)"),
                );
            }
            PedigreeError::BothRoles { person } => {
                self.report(
                    id_spans[person].clone(),
                    "couple",
                    format!(
                        "'{}' is a father in one couple and a mother in another",
                        name(person)
                    ),
                );
            }
            PedigreeError::OwnAncestor { person } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!(
                        "'{}' is their own ancestor; check the couples' children lists",
                        name(person)
                    ),
                );
            }
            PedigreeError::DuplicateCouple { couple: c, first } => {
                let (idx, f, _) = couple(c).clone();
                let (first_idx, ..) = couple(first);
                self.report(f, Field::couple(idx), format!("the same couple is already couple[{first_idx}]; list all their children there"));
            }
        }
    }
}
