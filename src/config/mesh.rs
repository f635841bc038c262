//! Mesh settings and regions: the expression and normal models, inline
//! `[region.*]` tables and a regions file, landmarks, and the warning for a
//! shape gene without a region.

use std::collections::BTreeMap;
use std::path::Path;

use toml::Spanned;

use super::field::Field;
use super::{Source, Validator, schema};
use crate::error::{Location, Problem};
use crate::genetics::Genome;
use crate::lineage::{FileRef, LandmarkAt, LandmarkDef, MeshSettings, RegionDef, RegionSource};

impl Validator<'_> {
    pub(super) fn mesh_settings(
        &mut self,
        mesh: &schema::Mesh,
        inline: &BTreeMap<Spanned<String>, Spanned<schema::Region>>,
        genome: &Genome,
    ) -> MeshSettings {
        let mut regions: Vec<RegionDef> = Vec::new();
        self.regions(inline, genome, &mut regions, None);
        if let Some(file) = mesh
            .regions
            .as_ref()
            .filter(|f| self.confined(f, "mesh.regions"))
        {
            let path = self.base.join(file.get_ref());
            match self.read_named(file, &path, "the regions file", "mesh.regions") {
                Err(p) => self.problems.push(p),
                Ok(text) => {
                    let source = Source::new(&path, &text);
                    match source.parse::<schema::RegionsFile>() {
                        Err(p) => self.problems.push(p),
                        Ok(parsed) => {
                            let mut sub = Validator {
                                source,
                                base: path.parent().unwrap_or(Path::new("")).to_path_buf(),
                                root: self.root.clone(),
                                problems: Vec::new(),
                                read: Vec::new(),
                                plan_only: self.plan_only,
                            };
                            sub.regions(&parsed.region, genome, &mut regions, Some(&self.source));
                            self.problems.extend(sub.problems);
                        }
                    }
                }
            }
        }
        regions.sort_by_key(|r| r.gene);
        let rest = regions
            .iter()
            .filter(|r| r.source == RegionSource::Rest)
            .count();
        if rest > 1 {
            let at = regions
                .iter()
                .filter(|r| r.source == RegionSource::Rest)
                .nth(1)
                .map(|r| r.declared_at.clone());
            if let Some(at) = at {
                self.problems.push(Problem::new(
                    at,
                    "rest",
                    "only one gene may take the remaining weight",
                ));
            }
        }
        MeshSettings {
            expression: mesh.expression.into(),
            normals: mesh.normals.into(),
            regions,
            female_average: mesh
                .female_average
                .as_ref()
                .map(|f| self.file_ref(f, "mesh.female_average")),
            male_average: mesh
                .male_average
                .as_ref()
                .map(|f| self.file_ref(f, "mesh.male_average")),
        }
    }

    /// Validates `[region.*]` tables into `out`; `other` is the lineage file
    /// when these come from a regions file (for duplicate messages).
    pub(super) fn regions(
        &mut self,
        specs: &BTreeMap<Spanned<String>, Spanned<schema::Region>>,
        genome: &Genome,
        out: &mut Vec<RegionDef>,
        _other: Option<&Source<'_>>,
    ) {
        for (name, region) in specs {
            let field = Field::new("region").push(name.get_ref());
            let Some(gene) = self.shape_gene(genome, name, field.as_str()) else {
                continue;
            };
            if let Some(first) = out.iter().find(|r| r.gene == gene) {
                let msg = format!(
                    "gene '{}' already has a region at {}",
                    name.get_ref(),
                    first.declared_at
                );
                self.report(name.span(), field, msg);
                continue;
            }
            let r = region.get_ref();
            let given = [
                r.landmarks.is_some(),
                r.weights.is_some(),
                r.rest == Some(true),
            ];
            if given.iter().filter(|&&g| g).count() != 1 {
                self.report(
                    region.span(),
                    field,
                    "give exactly one of `landmarks`, `weights` or `rest = true`",
                );
                continue;
            }
            let source = if let Some(landmarks) = &r.landmarks {
                let mut defs = Vec::new();
                if landmarks.is_empty() {
                    self.report(region.span(), field.clone(), "`landmarks` is empty");
                }
                for (i, lm) in landmarks.iter().enumerate() {
                    let lf = field.clone().push("landmarks").index(i);
                    defs.extend(self.landmark(lm, r.radius.as_ref(), lf));
                }
                RegionSource::Landmarks(defs)
            } else if let Some(w) = &r.weights {
                RegionSource::Weights(self.file_ref(w, field.clone().push("weights").as_str()))
            } else {
                RegionSource::Rest
            };
            out.push(RegionDef {
                gene,
                source,
                declared_at: self.source.at(name.span()),
            });
        }
    }

    /// A landmark of a region (`region_radius` the region's own radius).
    fn landmark(
        &mut self,
        lm: &Spanned<schema::Landmark>,
        region_radius: Option<&Spanned<f64>>,
        lf: Field,
    ) -> Option<LandmarkDef> {
        let l = lm.get_ref();
        let radius = l.radius.as_ref().or(region_radius);
        let radius = match radius {
            Some(rad) if rad.get_ref().is_finite() && *rad.get_ref() > 0.0 => *rad.get_ref(),
            Some(rad) => {
                self.report(
                    rad.span(),
                    lf.clone(),
                    "the radius must be a positive number",
                );
                return None;
            }
            None => {
                self.report(
                    lm.span(),
                    lf.clone(),
                    "no radius: set `radius` on the region or the landmark",
                );
                return None;
            }
        };
        let at = match (&l.vertex, &l.position) {
            (Some(v), None) => match u32::try_from(*v.get_ref()) {
                Ok(v) => LandmarkAt::Vertex(v),
                Err(_) => {
                    self.report(
                        v.span(),
                        lf,
                        "a vertex index must be between 0 and 4294967295",
                    );
                    return None;
                }
            },
            (None, Some(p)) if p.iter().all(|c| c.is_finite()) => LandmarkAt::Position(*p),
            (None, Some(_)) => {
                self.report(lm.span(), lf, "the position must be three finite numbers");
                return None;
            }
            _ => {
                self.report(lm.span(), lf, "give exactly one of `vertex` or `position`");
                return None;
            }
        };
        Some(LandmarkDef {
            name: l.name.clone(),
            at,
            radius,
            declared_at: self.source.at(lm.span()),
        })
    }

    pub(super) fn warnings(
        &self,
        genome: &Genome,
        mesh: &MeshSettings,
        meshes: &[Option<FileRef>],
    ) -> Vec<Problem> {
        let mut warnings = Vec::new();
        if meshes.iter().any(Option::is_some) {
            for g in genome.shape_genes() {
                if !mesh.regions.iter().any(|r| r.gene == g) {
                    warnings.push(Problem::new(
                        Location::file(self.source.path),
                        Field::new("region").push(&genome.genes[g].name),
                        format!("shape gene '{}' has no region, so its alleles change nothing on the mesh", genome.genes[g].name),
                    ));
                }
            }
        }
        warnings
    }
}
