//! The founders' rigs against each other: every founder must carry the same
//! skeleton (joint names and parents, in one order) and the same morph
//! targets (names, in one order), or none, so a child's joint or target
//! means the same thing whichever founders it comes from. Clips need not
//! match: a child carries every clip any founder has.

use super::Rig;
use crate::paths::shown;

/// The first difference between `found`'s rig and the reference founder's
/// (`reference` names its file), described for the user, or `None`.
pub fn first_difference(expected: &Rig, found: &Rig, reference: &str) -> Option<String> {
    match (&expected.skin, &found.skin) {
        (Some(_), None) => {
            return Some(format!(
                "it has no skin (armature) but {reference} has one; export every founder with the same armature"
            ));
        }
        (None, Some(_)) => {
            return Some(format!(
                "it has a skin (armature) but {reference} has none; export every founder with the same armature, or none"
            ));
        }
        (Some(a), Some(b)) => {
            if a.joints.len() != b.joints.len() {
                return Some(format!(
                    "its skeleton has {} joints but {reference}'s has {}",
                    b.joints.len(),
                    a.joints.len()
                ));
            }
            let parent = |s: &super::Skin, p: Option<u16>| {
                p.map_or("no parent (a root)".to_string(), |p| {
                    format!("parent '{}'", shown(&s.joints[p as usize].name))
                })
            };
            for (k, (x, y)) in a.joints.iter().zip(&b.joints).enumerate() {
                if x.name != y.name {
                    return Some(format!(
                        "its joint {k} is '{}' but {reference}'s is '{}'; every founder needs the same skeleton (the same bones, in the same order)",
                        shown(&y.name),
                        shown(&x.name)
                    ));
                }
                if x.parent.map(|p| &a.joints[p as usize].name)
                    != y.parent.map(|p| &b.joints[p as usize].name)
                {
                    return Some(format!(
                        "its joint '{}' has {} but in {reference} it has {}",
                        shown(&y.name),
                        parent(b, y.parent),
                        parent(a, x.parent)
                    ));
                }
            }
        }
        (None, None) => {}
    }
    if expected.targets.len() != found.targets.len() {
        return Some(format!(
            "it has {} morph targets (shape keys) but {reference} has {}; every founder needs the same shape keys",
            found.targets.len(),
            expected.targets.len()
        ));
    }
    for (k, (x, y)) in expected.targets.iter().zip(&found.targets).enumerate() {
        if x.name != y.name {
            return Some(format!(
                "its morph target {k} is '{}' but {reference}'s is '{}'; every founder needs the same shape keys, in the same order",
                shown(&y.name),
                shown(&x.name)
            ));
        }
    }
    None
}
