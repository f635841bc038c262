//! The schema's enums to the domain's, in one place.

use super::schema;
use crate::genetics::{CrossoverModel, DominanceMode, Sex};
use crate::lineage::{ExpressionModel, NormalModel};

impl From<schema::Sex> for Sex {
    fn from(s: schema::Sex) -> Self {
        match s {
            schema::Sex::Female => Sex::Female,
            schema::Sex::Male => Sex::Male,
        }
    }
}

impl From<schema::Mode> for DominanceMode {
    fn from(m: schema::Mode) -> Self {
        match m {
            schema::Mode::Complete => DominanceMode::Complete,
            schema::Mode::Incomplete => DominanceMode::Incomplete,
        }
    }
}

impl From<schema::Crossover> for CrossoverModel {
    fn from(c: schema::Crossover) -> Self {
        match c {
            schema::Crossover::Uniform => CrossoverModel::Uniform,
            schema::Crossover::Map => CrossoverModel::Map,
        }
    }
}

impl From<schema::Expression> for ExpressionModel {
    fn from(e: schema::Expression) -> Self {
        match e {
            schema::Expression::Region => ExpressionModel::Region,
            schema::Expression::Landmark => ExpressionModel::Landmark,
        }
    }
}

impl From<schema::Normals> for NormalModel {
    fn from(n: schema::Normals) -> Self {
        match n {
            schema::Normals::Blend => NormalModel::Blend,
            schema::Normals::Recompute => NormalModel::Recompute,
        }
    }
}
