//! The lineage's genome and its references to genes and traits: the genome
//! file (or the default), palettes and materials per colour trait, shape gene
//! look-ups with "did you mean" suggestions.

use std::path::Path;

use toml::Spanned;

use super::field::Field;
use super::{DEFAULT_GENOME, Validator, closest, parse_genome, schema};
use crate::genetics::{GeneKind, Genome};

impl Validator<'_> {
    pub(super) fn genome(&mut self, header: &schema::Header) -> Option<Genome> {
        let spec = header
            .genome
            .as_ref()
            .map(|g| g.get_ref().as_str())
            .unwrap_or("default");
        let result = if spec == "default" {
            parse_genome(Path::new("<default genome>"), DEFAULT_GENOME)
        } else {
            let name = header.genome.as_ref()?;
            if !self.confined(name, "lineage.genome") {
                return None;
            }
            let path = self.base.join(spec);
            match self.read_named(name, &path, "the genome file", "lineage.genome") {
                Ok(text) => parse_genome(&path, &text),
                Err(p) => Err(vec![p]),
            }
        };
        match result {
            Ok(mut genome) => {
                if let Some(c) = &header.crossover {
                    genome.crossover = (*c.get_ref()).into();
                }
                Some(genome)
            }
            Err(problems) => {
                self.problems.extend(problems);
                None
            }
        }
    }

    pub(super) fn palettes(&mut self, file: &schema::LineageFile, genome: &mut Genome) {
        for (name, palette) in &file.palette {
            let field = Field::new("palette").push(name.get_ref());
            let Some(t) = genome.traits.iter().position(|t| &t.name == name.get_ref()) else {
                self.report(name.span(), field, unknown_trait(genome, name.get_ref()));
                continue;
            };
            let colour = &genome.traits[t];
            if let Some(colours) = super::genome::palette(
                &self.source,
                palette,
                colour.rule,
                colour.genes.len(),
                field.as_str(),
                &mut self.problems,
            ) {
                genome.traits[t].palette = colours;
            }
        }
        for (name, materials) in &file.materials {
            match genome.traits.iter_mut().find(|t| &t.name == name.get_ref()) {
                Some(t) => t.materials = materials.clone(),
                None => {
                    let msg = unknown_trait(genome, name.get_ref());
                    let field = Field::new("materials").push(name.get_ref());
                    self.report(name.span(), field, msg);
                }
            }
        }
    }

    /// Looks up a shape gene by name, reporting unknown or non-shape genes.
    pub(super) fn shape_gene(
        &mut self,
        genome: &Genome,
        name: &Spanned<String>,
        field: &str,
    ) -> Option<usize> {
        match genome.gene(name.get_ref()) {
            Some(g) if genome.genes[g].kind == GeneKind::Shape => Some(g),
            Some(_) => {
                self.report(
                    name.span(),
                    field,
                    format!("'{}' is not a shape gene", name.get_ref()),
                );
                None
            }
            None => {
                self.report(name.span(), field, unknown_gene(genome, name.get_ref()));
                None
            }
        }
    }
}

pub(super) fn unknown_gene(genome: &Genome, name: &str) -> String {
    let shown = crate::paths::shown(name);
    let names: Vec<&str> = genome.genes.iter().map(|g| g.name.as_str()).collect();
    match closest(name, &names) {
        Some(best) => format!("'{shown}' is not a gene of the genome (did you mean '{best}'?)"),
        None => format!("'{shown}' is not a gene of the genome"),
    }
}

pub(super) fn unknown_trait(genome: &Genome, name: &str) -> String {
    let names: Vec<&str> = genome.traits.iter().map(|t| t.name.as_str()).collect();
    format!(
        "'{}' is not a colour trait of the genome (traits: {})",
        crate::paths::shown(name),
        names.join(", ")
    )
}
