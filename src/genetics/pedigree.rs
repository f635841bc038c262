//! Who is whose child: founders, couples, children, and their generations.
//!
//! [`Pedigree::new`] checks the structure (every child in one couple, no one
//! their own ancestor, fathers male and mothers female) and computes a
//! breeding order with parents before children, and each person's generation.

use super::{Genotype, Sex};

/// How a person enters the lineage.
#[derive(Clone, Debug, PartialEq)]
pub enum PersonKind {
    /// A founder: genotype given by the lineage.
    Founder {
        /// Declared sex.
        sex: Sex,
        /// Founder genotype (shape alleles from meshes, colour as declared).
        genotype: Genotype,
    },
    /// A child of one couple.
    Child {
        /// Sex asked for in the lineage, if any.
        sex: Option<Sex>,
    },
    /// A person simulated in a population ([`super::population`]): genotype
    /// and generation given by the simulation; parents, when born there, in
    /// a couple like any child's.
    Simulated {
        /// Sex from the simulated genotype.
        sex: Sex,
        /// The simulated genotype.
        genotype: Genotype,
        /// Generation in its population.
        generation: u32,
    },
}

/// One person of the lineage.
#[derive(Clone, Debug, PartialEq)]
pub struct Person {
    /// Stable id (file names, seeds, manifest).
    pub id: String,
    /// Founder or child.
    pub kind: PersonKind,
}

/// A couple and its children, by person index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Couple {
    /// Index of the father.
    pub father: usize,
    /// Index of the mother.
    pub mother: usize,
    /// Indices of the children, in lineage order.
    pub children: Vec<usize>,
}

/// A structural problem of a pedigree, by person or couple index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PedigreeError {
    /// A founder is also listed as someone's child.
    FounderIsChild { person: usize, couple: usize },
    /// A child appears in two couples.
    TwoParentCouples {
        person: usize,
        first: usize,
        second: usize,
    },
    /// A child appears in no couple.
    Orphan { person: usize },
    /// Father and mother are the same person.
    SelfCouple { couple: usize },
    /// The father is (or must be) female.
    FemaleFather { couple: usize },
    /// The mother is (or must be) male.
    MaleMother { couple: usize },
    /// A person is the father in one couple and the mother in another.
    BothRoles { person: usize },
    /// The person is among their own ancestors.
    OwnAncestor { person: usize },
    /// The same couple is listed twice.
    DuplicateCouple { couple: usize, first: usize },
}

/// A validated pedigree.
#[derive(Clone, Debug, PartialEq)]
pub struct Pedigree {
    /// Everyone, in lineage order (founders then children as written).
    pub persons: Vec<Person>,
    /// The couples.
    pub couples: Vec<Couple>,
    /// For each child, its couple; `None` for founders.
    pub parents: Vec<Option<usize>>,
    /// The sex each child must have (asked for, or implied by being a parent).
    pub required_sex: Vec<Option<Sex>>,
    /// Generation of each person (SPEC §4).
    pub generation: Vec<u32>,
    /// Persons in breeding order: parents before their children.
    pub order: Vec<usize>,
}

impl Pedigree {
    /// Checks the structure and derives order, required sexes and generations.
    /// Returns every problem found.
    pub fn new(persons: Vec<Person>, couples: Vec<Couple>) -> Result<Self, Vec<PedigreeError>> {
        let n = persons.len();
        let mut errors = Vec::new();
        let mut parents: Vec<Option<usize>> = vec![None; n];

        let mut seen_couples: std::collections::HashMap<(usize, usize), usize> =
            std::collections::HashMap::new();
        for (c, couple) in couples.iter().enumerate() {
            if let Some(&first) = seen_couples.get(&(couple.father, couple.mother)) {
                errors.push(PedigreeError::DuplicateCouple { couple: c, first });
            } else {
                seen_couples.insert((couple.father, couple.mother), c);
            }
            if couple.father == couple.mother {
                errors.push(PedigreeError::SelfCouple { couple: c });
            }
            for &child in &couple.children {
                if matches!(persons[child].kind, PersonKind::Founder { .. }) {
                    errors.push(PedigreeError::FounderIsChild {
                        person: child,
                        couple: c,
                    });
                } else if let Some(first) = parents[child] {
                    errors.push(PedigreeError::TwoParentCouples {
                        person: child,
                        first,
                        second: c,
                    });
                } else {
                    parents[child] = Some(c);
                }
            }
        }
        for (p, person) in persons.iter().enumerate() {
            if matches!(person.kind, PersonKind::Child { .. }) && parents[p].is_none() {
                errors.push(PedigreeError::Orphan { person: p });
            }
        }

        let required_sex = required_sexes(&persons, &couples, &mut errors);
        let order = breeding_order(&persons, &couples, &parents, &mut errors);
        if !errors.is_empty() {
            return Err(errors);
        }
        let generation = generations(&persons, &couples, &parents, &order);
        Ok(Pedigree {
            persons,
            couples,
            parents,
            required_sex,
            generation,
            order,
        })
    }

    /// Finds a person by id.
    pub fn find(&self, id: &str) -> Option<usize> {
        self.persons.iter().position(|p| p.id == id)
    }

    /// Whether the person is a founder.
    pub fn is_founder(&self, person: usize) -> bool {
        matches!(self.persons[person].kind, PersonKind::Founder { .. })
    }

    /// The founders' indices, in lineage order (they come first).
    pub fn founders(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.persons.len()).filter(|&p| self.is_founder(p))
    }

    /// A founder's declared sex; `None` for a child.
    pub fn founder_sex(&self, person: usize) -> Option<Sex> {
        match self.persons[person].kind {
            PersonKind::Founder { sex, .. } => Some(sex),
            PersonKind::Child { .. } | PersonKind::Simulated { .. } => None,
        }
    }

    /// Father and mother of a person, if a child.
    pub fn parents_of(&self, person: usize) -> Option<(usize, usize)> {
        self.parents[person].map(|c| (self.couples[c].father, self.couples[c].mother))
    }
}

/// Sexes that children must have: asked for, or implied by being a parent.
fn required_sexes(
    persons: &[Person],
    couples: &[Couple],
    errors: &mut Vec<PedigreeError>,
) -> Vec<Option<Sex>> {
    let declared = |p: usize| match persons[p].kind {
        PersonKind::Founder { sex, .. } | PersonKind::Simulated { sex, .. } => Some(sex),
        PersonKind::Child { sex } => sex,
    };
    let mut role: Vec<Option<Sex>> = vec![None; persons.len()];
    let mut both = vec![false; persons.len()];
    for (c, couple) in couples.iter().enumerate() {
        // Father and mother the same person is reported once, as such.
        if couple.father == couple.mother {
            continue;
        }
        for (p, sex) in [(couple.father, Sex::Male), (couple.mother, Sex::Female)] {
            match declared(p) {
                Some(d) if d != sex => errors.push(if sex == Sex::Male {
                    PedigreeError::FemaleFather { couple: c }
                } else {
                    PedigreeError::MaleMother { couple: c }
                }),
                _ => {}
            }
            match role[p] {
                Some(r) if r != sex => {
                    if !both[p] {
                        both[p] = true;
                        errors.push(PedigreeError::BothRoles { person: p });
                    }
                }
                _ => role[p] = Some(sex),
            }
        }
    }
    (0..persons.len())
        .map(|p| match persons[p].kind {
            PersonKind::Founder { .. } | PersonKind::Simulated { .. } => None,
            PersonKind::Child { sex } => sex.or(role[p]),
        })
        .collect()
}

/// Kahn's algorithm over parent → child edges (linear in the pedigree's
/// size). Persons left over sit on or below a cycle; those on a cycle are
/// reported.
fn breeding_order(
    persons: &[Person],
    couples: &[Couple],
    parents: &[Option<usize>],
    errors: &mut Vec<PedigreeError>,
) -> Vec<usize> {
    let n = persons.len();
    let mut children_of: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut waiting = vec![0u8; n];
    for (p, parent) in parents.iter().enumerate() {
        if let Some(c) = *parent {
            let (f, m) = (couples[c].father, couples[c].mother);
            children_of[f].push(p);
            waiting[p] = 1;
            if m != f {
                children_of[m].push(p);
                waiting[p] = 2;
            }
        }
    }
    let mut order: Vec<usize> = (0..n).filter(|&p| waiting[p] == 0).collect();
    let mut next = 0;
    while next < order.len() {
        let p = order[next];
        next += 1;
        for &child in &children_of[p] {
            waiting[child] -= 1;
            if waiting[child] == 0 {
                order.push(child);
            }
        }
    }
    // Everyone left waits on a parent who is left too; walking up such
    // parents must come back to someone: that loop is a cycle of ancestry.
    if let Some(start) = waiting.iter().position(|&w| w > 0) {
        let mut step_of: Vec<Option<usize>> = vec![None; n];
        let mut walk = Vec::new();
        let mut at = start;
        while step_of[at].is_none() {
            step_of[at] = Some(walk.len());
            walk.push(at);
            let c = parents[at].expect("a person left waiting has parents");
            let (f, m) = (couples[c].father, couples[c].mother);
            at = if waiting[f] > 0 { f } else { m };
        }
        let mut cycle: Vec<usize> = walk[step_of[at].unwrap_or(0)..].to_vec();
        cycle.sort_unstable();
        errors.extend(
            cycle
                .into_iter()
                .map(|person| PedigreeError::OwnAncestor { person }),
        );
    }
    order
}

/// Founders who start the lineage are generation 0; a child is one more than
/// its parents' larger generation; an outsider (a founder whose every spouse
/// is a child) takes its spouses' largest generation.
fn generations(
    persons: &[Person],
    couples: &[Couple],
    parents: &[Option<usize>],
    order: &[usize],
) -> Vec<u32> {
    let n = persons.len();
    let is_founder = |p: usize| matches!(persons[p].kind, PersonKind::Founder { .. });
    let mut spouses: Vec<Vec<usize>> = vec![Vec::new(); n];
    for couple in couples {
        spouses[couple.father].push(couple.mother);
        spouses[couple.mother].push(couple.father);
    }
    let outsider: Vec<bool> = (0..n)
        .map(|p| {
            is_founder(p) && !spouses[p].is_empty() && spouses[p].iter().all(|&s| !is_founder(s))
        })
        .collect();
    let mut generation = vec![0u32; n];
    // Outsiders feed back into their descendants; a few passes settle it. A
    // founder who marries their own descendant keeps the last pass's value.
    for _ in 0..=n.min(64) {
        let mut changed = false;
        for &p in order {
            let g = match (&persons[p].kind, parents[p]) {
                // A population's generation is its own count, whoever joined.
                (PersonKind::Simulated { generation, .. }, _) => *generation,
                (_, Some(c)) => {
                    1 + generation[couples[c].father].max(generation[couples[c].mother])
                }
                (_, None) if outsider[p] => {
                    spouses[p].iter().map(|&s| generation[s]).max().unwrap_or(0)
                }
                (_, None) => 0,
            };
            if g != generation[p] {
                generation[p] = g;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    generation
}
