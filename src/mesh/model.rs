//! The expression model: turns a phenotype into vertex positions and normals.
//!
//! Built once per lineage from the founder meshes:
//!
//! - the female and male averages (given, or the mean of the founders of each
//!   sex, or of all founders when a sex has none);
//! - each founder's allele as a displacement from the average of its own sex,
//!   so an allele expressed in a child of the other sex is "the same feature,
//!   in that sex's form";
//! - the zones of the shape genes ([`super::regions`]).
//!
//! `region` expression: `child = avg[sex] + Σ_gene Σ_vertex w_gene(v) · Σ_allele x_allele · D_allele(v)`.
//! `landmark` expression (the paper's Figure 10): each landmark's displacement
//! `v` moves the vertices within `R` of it by `v (R - d) / R`.

use glam::Vec3;

use super::normals::{Welds, recompute, unit_or};
use super::regions::{
    Landmark, Zone, landmark_zone, normalise, read_weight_map, resolve_landmark, sphere,
};
use super::{MeshFile, Topology};
use crate::error::Problem;
use crate::genetics::expression::ShapeExpression;
use crate::genetics::{AlleleKind, AlleleTable, GeneIndex, Sex};
use crate::lineage::{ExpressionModel, Lineage, NormalModel, RegionSource};

/// One landmark of a gene in `landmark` expression.
#[derive(Clone, Debug)]
struct LandmarkZone {
    gene: GeneIndex,
    landmark: Landmark,
    /// Sphere on the female and the male average.
    spheres: [Vec<(u32, f32)>; 2],
}

/// Everything needed to express any individual of a lineage.
#[derive(Clone, Debug)]
pub struct Model {
    /// The shared topology.
    pub topology: Topology,
    expression: ExpressionModel,
    normals: NormalModel,
    /// Female and male average positions.
    averages: [Vec<Vec3>; 2],
    average_normals: [Vec<Vec3>; 2],
    /// Per founder: displacement from its sex's average.
    displacements: Vec<Vec<Vec3>>,
    normal_deltas: Vec<Vec<Vec3>>,
    /// Per founder: its own mesh, written as is for the founder itself.
    founders: Vec<(Vec<Vec3>, Vec<Vec3>)>,
    zones: Vec<Zone>,
    landmarks: Vec<LandmarkZone>,
    welds: Welds,
    /// Share of the founders' variation that no gene covers (0..=1).
    pub uncovered: f64,
}

/// Inputs of [`Model::build`]: founder meshes by founder index, their sexes,
/// and the given averages.
pub struct ModelInputs<'a> {
    /// One mesh per founder, in pedigree order (founders come first).
    pub founders: &'a [MeshFile],
    /// Sex of each founder.
    pub sexes: &'a [Sex],
    /// Given female average, if any.
    pub female_average: Option<&'a MeshFile>,
    /// Given male average, if any.
    pub male_average: Option<&'a MeshFile>,
}

fn slot(sex: Sex) -> usize {
    match sex {
        Sex::Female => 0,
        Sex::Male => 1,
    }
}

impl Model {
    /// Builds the model. Meshes must already share one topology.
    pub fn build(lineage: &Lineage, inputs: &ModelInputs<'_>) -> Result<Self, Vec<Problem>> {
        let topology = inputs.founders[0].topology.clone();
        let n = topology.vertex_count();
        let welds = Welds::new(inputs.founders.iter().map(|f| f.positions.as_slice()));
        let mut scratch = Vec::new();
        let founders: Vec<(Vec<Vec3>, Vec<Vec3>)> = inputs
            .founders
            .iter()
            .map(|f| {
                let normals = match &f.normals {
                    Some(n) => n.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
                    None => {
                        recompute(&topology, &f.positions, &welds, &mut scratch);
                        scratch.clone()
                    }
                };
                (f.positions.clone(), normals)
            })
            .collect();

        let mean_of = |members: &[usize]| -> (Vec<Vec3>, Vec<Vec3>) {
            let mut p = vec![Vec3::ZERO; n];
            let mut q = vec![Vec3::ZERO; n];
            for &k in members {
                for v in 0..n {
                    p[v] += founders[k].0[v];
                    q[v] += founders[k].1[v];
                }
            }
            let scale = 1.0 / members.len().max(1) as f32;
            (
                p.iter().map(|v| *v * scale).collect(),
                q.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
            )
        };
        let everyone: Vec<usize> = (0..founders.len()).collect();
        let mean = mean_of(&everyone).0;
        let average = |sex: Sex, given: Option<&MeshFile>| -> (Vec<Vec3>, Vec<Vec3>) {
            if let Some(g) = given {
                let mut normals = Vec::new();
                match &g.normals {
                    Some(nn) => normals = nn.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
                    None => recompute(&topology, &g.positions, &welds, &mut normals),
                }
                return (g.positions.clone(), normals);
            }
            let members: Vec<usize> = everyone
                .iter()
                .copied()
                .filter(|&k| inputs.sexes[k] == sex)
                .collect();
            if members.is_empty() {
                mean_of(&everyone)
            } else {
                mean_of(&members)
            }
        };
        let (female, female_n) = average(Sex::Female, inputs.female_average);
        let (male, male_n) = average(Sex::Male, inputs.male_average);
        let averages = [female, male];
        let average_normals = [female_n, male_n];

        let displacements: Vec<Vec<Vec3>> = founders
            .iter()
            .zip(inputs.sexes)
            .map(|((p, _), &s)| {
                p.iter()
                    .zip(&averages[slot(s)])
                    .map(|(a, b)| *a - *b)
                    .collect()
            })
            .collect();
        let normal_deltas: Vec<Vec<Vec3>> = founders
            .iter()
            .zip(inputs.sexes)
            .map(|((_, q), &s)| {
                q.iter()
                    .zip(&average_normals[slot(s)])
                    .map(|(a, b)| *a - *b)
                    .collect()
            })
            .collect();

        // Zones and landmarks sit on the mean of the two sex averages: with
        // given averages, editing one founder then moves no zone, and only the
        // individuals carrying its alleles change.
        let reference: Vec<Vec3> = averages[0]
            .iter()
            .zip(&averages[1])
            .map(|(a, b)| (*a + *b) * 0.5)
            .collect();
        let mut problems = Vec::new();
        let mut zones = Vec::new();
        let mut landmarks = Vec::new();
        let mut rest = None;
        for region in &lineage.mesh.regions {
            let field = format!("region.{}", lineage.genome.genes[region.gene].name);
            match &region.source {
                RegionSource::Rest => rest = Some(region.gene),
                RegionSource::Weights(_) => match read_weight_map(region, n, &field) {
                    Ok(weights) => zones.push(Zone {
                        gene: region.gene,
                        weights,
                    }),
                    Err(p) => problems.push(p),
                },
                RegionSource::Landmarks(defs) => {
                    let mut resolved = Vec::new();
                    for (i, def) in defs.iter().enumerate() {
                        match resolve_landmark(def, &reference, &format!("{field}.landmarks[{i}]"))
                        {
                            Ok(l) => resolved.push(l),
                            Err(p) => problems.push(p),
                        }
                    }
                    for l in &resolved {
                        landmarks.push(LandmarkZone {
                            gene: region.gene,
                            landmark: l.clone(),
                            spheres: [sphere(&averages[0], l), sphere(&averages[1], l)],
                        });
                    }
                    zones.push(Zone {
                        gene: region.gene,
                        weights: landmark_zone(&reference, &resolved),
                    });
                }
            }
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        let (zones, left) = normalise(zones, rest, n);
        let uncovered = uncovered_variation(&founders, &mean, &left);
        Ok(Model {
            topology,
            expression: lineage.mesh.expression,
            normals: lineage.mesh.normals,
            averages,
            average_normals,
            displacements,
            normal_deltas,
            founders,
            zones,
            landmarks,
            welds,
            uncovered,
        })
    }

    /// Feeds everything shared by all individuals (topology, averages, zones,
    /// landmarks) to a hasher, for incremental builds.
    pub fn fingerprint<H: std::hash::Hasher>(&self, h: &mut H) {
        use std::hash::Hash;
        let bits = |v: &Vec3| v.to_array().map(f32::to_bits);
        for p in &self.topology.primitives {
            (p.vertices.clone(), &p.indices, p.material).hash(h);
            for uv in p.uvs.iter().flatten() {
                uv.map(f32::to_bits).hash(h);
            }
        }
        serde_json::to_string(&self.topology.materials)
            .unwrap_or_default()
            .hash(h);
        for v in self.averages.iter().chain(&self.average_normals).flatten() {
            bits(v).hash(h);
        }
        for z in &self.zones {
            z.gene.hash(h);
            for (v, w) in &z.weights {
                (v, w.to_bits()).hash(h);
            }
        }
        for l in &self.landmarks {
            (l.gene, l.landmark.vertex, l.landmark.radius.to_bits()).hash(h);
        }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.topology.vertex_count()
    }

    /// A founder's own mesh.
    pub fn founder(&self, founder: usize) -> (&[Vec3], &[Vec3]) {
        let (p, n) = &self.founders[founder];
        (p, n)
    }

    /// The average mesh of a sex.
    pub fn average(&self, sex: Sex) -> &[Vec3] {
        &self.averages[slot(sex)]
    }

    /// Expresses a child's shape genes on the average of its sex into
    /// `positions` and `normals` (resized and overwritten).
    pub fn express(
        &self,
        sex: Sex,
        shapes: &[(GeneIndex, ShapeExpression)],
        alleles: &AlleleTable,
        positions: &mut Vec<Vec3>,
        normals: &mut Vec<Vec3>,
    ) {
        let s = slot(sex);
        positions.clear();
        positions.extend_from_slice(&self.averages[s]);
        let terms = |gene: GeneIndex| -> Vec<(usize, f32)> {
            shapes
                .iter()
                .find(|(g, _)| *g == gene)
                .map(|(_, e)| {
                    e.by_allele()
                        .into_iter()
                        .filter(|&(_, w)| w > 0.0)
                        .filter_map(|(a, w)| match alleles.get(a).kind {
                            AlleleKind::Shape { source, .. } => Some((source, w as f32)),
                            _ => None,
                        })
                        .collect()
                })
                .unwrap_or_default()
        };
        match self.expression {
            ExpressionModel::Region => {
                let blend = self.normals == NormalModel::Blend;
                if blend {
                    normals.clear();
                    normals.extend_from_slice(&self.average_normals[s]);
                }
                // Plain slices: their pointers and lengths stay in registers.
                let (p, nm) = (&mut positions[..], &mut normals[..]);
                for zone in &self.zones {
                    for (founder, x) in terms(zone.gene) {
                        let d = &self.displacements[founder][..];
                        if blend {
                            // Positions and normals in one pass over the zone
                            // (each vertex's sums keep their order).
                            let dn = &self.normal_deltas[founder][..];
                            for &(v, w) in &zone.weights {
                                let (v, k) = (v as usize, w * x);
                                p[v] += d[v] * k;
                                nm[v] += dn[v] * k;
                            }
                        } else {
                            for &(v, w) in &zone.weights {
                                p[v as usize] += d[v as usize] * (w * x);
                            }
                        }
                    }
                }
                if blend {
                    for n in normals.iter_mut() {
                        *n = unit_or(*n, Vec3::Y);
                    }
                } else {
                    recompute(&self.topology, positions, &self.welds, normals);
                }
            }
            ExpressionModel::Landmark => {
                for lz in &self.landmarks {
                    let at = lz.landmark.vertex as usize;
                    let shift: Vec3 = terms(lz.gene)
                        .iter()
                        .map(|&(f, x)| self.displacements[f][at] * x)
                        .sum();
                    for &(v, falloff) in &lz.spheres[s] {
                        positions[v as usize] += shift * falloff;
                    }
                }
                // Moved vertices need new normals: the founders' do not apply.
                recompute(&self.topology, positions, &self.welds, normals);
            }
        }
    }
}

/// Share of the founders' variation (distance from the mean, summed over
/// vertices and founders) that falls where no zone has weight.
fn uncovered_variation(founders: &[(Vec<Vec3>, Vec<Vec3>)], mean: &[Vec3], left: &[f32]) -> f64 {
    let mut total = 0f64;
    let mut uncovered = 0f64;
    for (p, _) in founders {
        for (v, (a, m)) in p.iter().zip(mean).enumerate() {
            let d = f64::from(a.distance(*m));
            total += d;
            uncovered += d * f64::from(left[v]);
        }
    }
    if total > 0.0 { uncovered / total } else { 0.0 }
}
