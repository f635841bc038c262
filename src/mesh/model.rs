//! The expression model: turns a phenotype into vertex positions and normals.
//!
//! Built once per lineage from the founder meshes:
//!
//! - the female and male averages (given, or the mean of the founders of each
//!   sex, or of all founders when a sex has none);
//! - each founder's displacement from the average of its own sex, so an
//!   allele expressed in a child of the other sex is "the same feature, in
//!   that sex's form";
//! - the zones of the shape genes ([`super::regions`]) and, per zone and
//!   founder, the founder's **local feature**: its zone with the global part
//!   taken out.
//!
//! A founder differs from the average globally (stature, proportions, where
//! the head sits) and locally (the nose, the chin). The global part is
//! inherited through the `rest` gene (e.g. `body_shape`): a child starts as
//! its body allele's founder in the child's sex form, `avg[sex] + D_body`.
//! Each local gene then swaps the body founder's feature in its zone for the
//! expressed allele's. A feature is measured in the frame of the zone's
//! surroundings: the similarity (rotation, scale, translation; [`frames`])
//! that best maps the average's surroundings of the zone onto the founder's
//! is undone before the feature is taken, and the body founder's frame is
//! applied when it is placed. So a nose carries no offset of the head it came
//! from, and two neighbouring zones from founders of different statures meet
//! without a seam:
//!
//! `child(v) = avg[sex](v) + D_body(v) + Σ_zones w(v) · F_body (ℓ_allele(v) − ℓ_body(v))`
//!
//! with `ℓ_f(v) = T_f⁻¹(founder_f(v)) − avg(v)` and `F_body` the linear part
//! of the body founder's frame. A founder crossed with itself gets back its
//! own mesh (every difference is zero). Without a `rest` gene there is no
//! global part: the child is `avg[sex] + Σ w(v) · ℓ_allele(v)`.
//!
//! `landmark` expression (the paper's Figure 10) uses the same global part
//! and frames, but moves each landmark's sphere rigidly: the landmark's local
//! displacement `v` moves the vertices within `R` of it by `v (R − d) / R`.

pub mod morph;
mod rigging;
mod shift;

use glam::{Mat3, Vec3};

use super::diagnostics;
use super::frames::{self, Similarity};
use super::normals::{Faces, Welds, unit_or};
use super::regions::{
    Landmark, SUPPORT_FACTOR, SUPPORT_SHARE, Zone, bounding_diagonal, landmark_zone, normalise,
    read_weight_map, resolve_landmark, sphere, support, uncovered_variation,
};
use super::{MeshFile, Topology};
use crate::error::Problem;
use crate::genetics::expression::ShapeExpression;
use crate::genetics::{AlleleKind, AlleleTable, GeneIndex, Sex};
use crate::lineage::{ExpressionModel, Lineage, NormalModel, RegionSource};

use shift::{add_scaled, place_feature, relative_to_body};

/// How a founder's zone sits relative to the average's: the linear part of
/// its frame, for positions and for normals.
#[derive(Clone, Copy, Debug)]
struct Placement {
    /// `scale · rotation`.
    linear: Mat3,
    /// `rotation`.
    rotation: Mat3,
}

/// One local gene's zone with every founder's feature in it.
#[derive(Clone, Debug)]
struct LocalZone {
    zone: Zone,
    /// Per founder.
    placements: Vec<Placement>,
    /// Per founder, per zone vertex (in `zone.weights` order): the local
    /// feature `ℓ_f(v)` and the normal's `R_f⁻¹ n_f(v) − n_avg(v)`.
    features: Vec<Vec<Vec3>>,
    normal_features: Vec<Vec<Vec3>>,
    /// Per founder and zone vertex: its own feature and normal feature
    /// already placed in its frame (`F_f ℓ_f`, `R_f ν_f`), the part of
    /// `F_body (ℓ_allele − ℓ_body)` that does not depend on the allele.
    placed: Vec<Vec<Vec3>>,
    placed_normals: Vec<Vec<Vec3>>,
}

/// One landmark of a gene in `landmark` expression.
#[derive(Clone, Debug)]
struct LandmarkZone {
    /// Index into the local zones.
    zone: usize,
    landmark: Landmark,
    /// Sphere on the female and the male average.
    spheres: [Vec<(u32, f32)>; 2],
    /// Per founder: the local feature at the landmark's vertex.
    features: Vec<Vec3>,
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
    /// Per founder: its variant. Founders of one mesh and one sex are one
    /// variant, so their data is held once however many they are. Every
    /// "per founder" array below is indexed by variant.
    variant: Vec<u32>,
    /// Per founder: its mesh (an index into `meshes`).
    founder_mesh: Vec<u32>,
    /// Per variant: its sex slot (whose average its displacement is from).
    variant_sex: Vec<u8>,
    /// Per variant: displacement from its sex's average.
    displacements: Vec<Vec<Vec3>>,
    normal_deltas: Vec<Vec<Vec3>>,
    /// Each distinct mesh's positions and normals, written as is for the
    /// founders who have it.
    meshes: Vec<(Vec<Vec3>, Vec<Vec3>)>,
    /// The gene that carries the global shape (the `rest` region), if any.
    global: Option<GeneIndex>,
    zones: Vec<LocalZone>,
    landmarks: Vec<LandmarkZone>,
    /// The triangles as normal recomputation walks them.
    faces: Faces,
    /// The founders' skeleton, blendshapes and clips, if they carry any.
    rig: Option<super::rig::RigModel>,
    /// Share of the founders' variation that no gene covers (0..=1).
    pub uncovered: f64,
    /// What may break the surface, for `kindred check` ([`diagnostics`]).
    pub warnings: Vec<Problem>,
}

/// Inputs of [`Model::build`]: the founders' distinct meshes, which one each
/// founder has, their sexes, and the given averages.
pub struct ModelInputs<'a> {
    /// Each distinct founder mesh once (founders may share a file).
    pub meshes: &'a [MeshFile],
    /// Per founder, in pedigree order (founders come first): its mesh.
    pub founder_mesh: &'a [usize],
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

/// A zone's `(vertex, weight)` and one value per zone vertex.
pub type ZoneValues<'a> = (&'a [(u32, f32)], &'a [Vec3]);

/// One gene's expressed alleles as `(founder, weight)`, weights > 0.
type Mix = Vec<(usize, f32)>;

impl Model {
    /// Builds the model. Meshes must already share one topology.
    pub fn build(lineage: &Lineage, inputs: &ModelInputs<'_>) -> Result<Self, Vec<Problem>> {
        let topology = inputs.meshes[0].topology.clone();
        let n = topology.vertex_count();
        let welds = Welds::new(inputs.meshes.iter().map(|f| f.positions.as_slice()));
        let faces = Faces::new(&topology, &welds);
        let mut scratch = Vec::new();
        let meshes: Vec<(Vec<Vec3>, Vec<Vec3>)> = inputs
            .meshes
            .iter()
            .map(|f| {
                let normals = match &f.normals {
                    Some(n) => n.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
                    None => {
                        faces.recompute(&f.positions, &mut scratch);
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
                let (mp, mq) = &meshes[inputs.founder_mesh[k]];
                for v in 0..n {
                    p[v] += mp[v];
                    q[v] += mq[v];
                }
            }
            let scale = 1.0 / members.len().max(1) as f32;
            (
                p.iter().map(|v| *v * scale).collect(),
                q.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
            )
        };
        let everyone: Vec<usize> = (0..inputs.founder_mesh.len()).collect();
        let mean = mean_of(&everyone).0;
        let average = |sex: Sex, given: Option<&MeshFile>| -> (Vec<Vec3>, Vec<Vec3>) {
            if let Some(g) = given {
                let mut normals = Vec::new();
                match &g.normals {
                    Some(nn) => normals = nn.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
                    None => faces.recompute(&g.positions, &mut normals),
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

        let difference = |a: &[Vec3], b: &[Vec3]| -> Vec<Vec3> {
            a.iter().zip(b).map(|(a, b)| *a - *b).collect()
        };
        let (variant, variants) = variants(inputs);
        let displacements: Vec<Vec<Vec3>> = variants
            .iter()
            .map(|&(m, s)| difference(&meshes[m].0, &averages[s]))
            .collect();
        let normal_deltas: Vec<Vec<Vec3>> = variants
            .iter()
            .map(|&(m, s)| difference(&meshes[m].1, &average_normals[s]))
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
        let mut landmark_defs = Vec::new();
        let mut warnings = Vec::new();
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
                        let field = format!("{field}.landmarks[{i}]");
                        match resolve_landmark(def, &reference, &field) {
                            Ok(l) => {
                                let count = sphere(&reference, &l).len();
                                warnings.extend(diagnostics::landmark(
                                    def, &l, count, &reference, &field,
                                ));
                                landmark_defs.push((region.gene, l.clone(), def, field));
                                resolved.push(l);
                            }
                            Err(p) => problems.push(p),
                        }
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
        let uncovered = uncovered_variation(
            inputs.founder_mesh.iter().map(|&m| meshes[m].0.as_slice()),
            &mean,
            &left,
        );

        let diagonal = bounding_diagonal(&reference);
        let mut worst = vec![diagnostics::Placement::default(); variants.len()];
        let local: Vec<LocalZone> = zones
            .into_iter()
            .filter(|z| Some(z.gene) != rest)
            .map(|zone| {
                let (support, centre, extent) = support(&reference, &zone, diagonal);
                let mut placements = Vec::new();
                let mut features = Vec::new();
                let mut normal_features = Vec::new();
                let mut placed = Vec::new();
                let mut placed_normals = Vec::new();
                for (f, &(m, s)) in variants.iter().enumerate() {
                    let (p, q) = &meshes[m];
                    let frame = frames::fit(&averages[s], p, &support);
                    let offset = frame.apply(centre).distance(centre);
                    let w = &mut worst[f];
                    if offset * w.radius.max(f32::MIN_POSITIVE) > w.offset * extent {
                        *w = diagnostics::Placement {
                            offset,
                            radius: extent,
                            gene: zone.gene,
                        };
                    }
                    let placement = placement(&frame);
                    let inverse = placement.rotation.transpose();
                    let feature: Vec<Vec3> = zone
                        .weights
                        .iter()
                        .map(|&(v, _)| frame.unapply(p[v as usize]) - averages[s][v as usize])
                        .collect();
                    let normal_feature: Vec<Vec3> = zone
                        .weights
                        .iter()
                        .map(|&(v, _)| inverse * q[v as usize] - average_normals[s][v as usize])
                        .collect();
                    placed.push(feature.iter().map(|d| placement.linear * *d).collect());
                    placed_normals.push(
                        normal_feature
                            .iter()
                            .map(|d| placement.rotation * *d)
                            .collect(),
                    );
                    features.push(feature);
                    normal_features.push(normal_feature);
                    placements.push(placement);
                }
                LocalZone {
                    zone,
                    placements,
                    features,
                    normal_features,
                    placed,
                    placed_normals,
                }
            })
            .collect();
        // A variant is named by its first founder.
        let mut variant_ids: Vec<&str> = vec![""; variants.len()];
        for (f, &v) in variant.iter().enumerate().rev() {
            variant_ids[v as usize] = &lineage.pedigree.persons[f].id;
        }
        let mut landmarks: Vec<LandmarkZone> = landmark_defs
            .into_iter()
            .filter_map(|(gene, landmark, def, field)| {
                let z = local.iter().position(|l| l.zone.gene == gene)?;
                let k = local[z]
                    .zone
                    .weights
                    .iter()
                    .position(|&(v, _)| v == landmark.vertex)?;
                let features: Vec<Vec3> = local[z].features.iter().map(|f| f[k]).collect();
                if lineage.mesh.expression == ExpressionModel::Landmark {
                    warnings.extend(diagnostics::landmark_shift(
                        &variant_ids,
                        def,
                        landmark.radius,
                        &features,
                        &field,
                    ));
                }
                Some(LandmarkZone {
                    zone: z,
                    spheres: [
                        sphere(&averages[0], &landmark),
                        sphere(&averages[1], &landmark),
                    ],
                    features,
                    landmark,
                })
            })
            .collect();
        normalise_spheres(&mut landmarks, n);
        let worst: Vec<_> = variant.iter().map(|&v| worst[v as usize]).collect();
        warnings.extend(diagnostics::placements(lineage, &worst, rest.is_some()));
        let rig = rigging::build(inputs.meshes, &variants, &local);
        Ok(Model {
            topology,
            expression: lineage.mesh.expression,
            normals: lineage.mesh.normals,
            averages,
            average_normals,
            variant,
            founder_mesh: inputs.founder_mesh.iter().map(|&m| m as u32).collect(),
            variant_sex: variants.iter().map(|&(_, s)| s as u8).collect(),
            displacements,
            normal_deltas,
            meshes,
            global: rest,
            zones: local,
            landmarks,
            faces,
            rig,
            uncovered,
            warnings,
        })
    }

    /// Feeds everything shared by all individuals (topology, averages, zones,
    /// landmarks, the expression's own constants) to a hasher, for
    /// incremental builds.
    pub fn fingerprint<H: std::hash::Hasher>(&self, h: &mut H) {
        use std::hash::Hash;
        let bits = |v: &Vec3| v.to_array().map(f32::to_bits);
        (
            "local features in similarity frames",
            SUPPORT_FACTOR.to_bits(),
            SUPPORT_SHARE.to_bits(),
        )
            .hash(h);
        self.global.hash(h);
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
            z.zone.gene.hash(h);
            for (v, w) in &z.zone.weights {
                (v, w.to_bits()).hash(h);
            }
        }
        for l in &self.landmarks {
            (l.zone, l.landmark.vertex, l.landmark.radius.to_bits()).hash(h);
        }
        if let Some(rig) = &self.rig {
            rig.fingerprint(h);
        }
    }

    /// The shape genes' zones: which vertices each gene moves, how much.
    pub fn zones(&self) -> impl Iterator<Item = &Zone> {
        self.zones.iter().map(|z| &z.zone)
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.topology.vertex_count()
    }

    /// A founder's own mesh.
    pub fn founder(&self, founder: usize) -> (&[Vec3], &[Vec3]) {
        let (p, n) = &self.meshes[self.founder_mesh[founder] as usize];
        (p, n)
    }

    /// A local gene's zone (`(vertex, weight)`, after normalisation) and a
    /// founder's local feature `ℓ_f` at each of its vertices: the founder's
    /// zone with its surroundings' placement undone, minus its sex average.
    pub fn local_feature(&self, gene: GeneIndex, founder: usize) -> Option<ZoneValues<'_>> {
        let zone = self.zones.iter().find(|z| z.zone.gene == gene)?;
        let variant = *self.variant.get(founder)? as usize;
        Some((&zone.zone.weights, zone.features.get(variant)?))
    }

    /// The average mesh of a sex.
    pub fn average(&self, sex: Sex) -> &[Vec3] {
        &self.averages[slot(sex)]
    }

    /// The triangles as normal recomputation walks them.
    pub fn faces(&self) -> &Faces {
        &self.faces
    }

    /// Expresses a child's shape genes into `positions` and `normals`
    /// (resized and overwritten): the global gene's founder(s) in the child's
    /// sex form, then each local gene's feature in its zone.
    pub fn express(
        &self,
        sex: Sex,
        shapes: &[(GeneIndex, ShapeExpression)],
        alleles: &AlleleTable,
        positions: &mut Vec<Vec3>,
        normals: &mut Vec<Vec3>,
    ) {
        let s = slot(sex);
        let mix = |gene: GeneIndex| self.mix(shapes, alleles, gene);
        let body = self.global.map(mix).unwrap_or_default();
        let blend =
            self.expression == ExpressionModel::Region && self.normals == NormalModel::Blend;

        add_scaled(positions, &self.averages[s], &body, &self.displacements);
        if blend {
            add_scaled(
                normals,
                &self.average_normals[s],
                &body,
                &self.normal_deltas,
            );
        }
        match self.expression {
            ExpressionModel::Region => {
                for zone in &self.zones {
                    let alleles = mix(zone.zone.gene);
                    if alleles == body {
                        // The body founder's own feature is already there.
                        continue;
                    }
                    place_feature(
                        zone,
                        &alleles,
                        &body,
                        positions,
                        blend.then_some(&mut normals[..]),
                    );
                }
                if blend {
                    for n in normals.iter_mut() {
                        *n = unit_or(*n, Vec3::Y);
                    }
                } else {
                    self.faces.recompute(positions, normals);
                }
            }
            ExpressionModel::Landmark => {
                for lz in &self.landmarks {
                    let zone = &self.zones[lz.zone];
                    let alleles = mix(zone.zone.gene);
                    if alleles == body {
                        continue;
                    }
                    let features = &lz.features;
                    let target: Vec3 = alleles.iter().map(|&(f, y)| features[f] * y).sum();
                    let shift = relative_to_body(zone, &body, |b| features[b], target);
                    for &(v, falloff) in &lz.spheres[s] {
                        positions[v as usize] += shift * falloff;
                    }
                }
                // Moved vertices need new normals: the founders' do not apply.
                self.faces.recompute(positions, normals);
            }
        }
    }
}

impl Model {
    /// One gene's expressed alleles as `(variant, weight)`, weights > 0, in
    /// the order of the expression's terms (empty when the gene is absent).
    /// A mutant ([`AlleleKind::Blend`]) stands for its founders, each with
    /// the allele's weight times its coefficient: everything expression
    /// does is linear in these weights, so the mutant's deformation is the
    /// mix of its parents'.
    fn mix(
        &self,
        shapes: &[(GeneIndex, ShapeExpression)],
        alleles: &AlleleTable,
        gene: GeneIndex,
    ) -> Mix {
        let Some((_, e)) = shapes.iter().find(|(g, _)| *g == gene) else {
            return Mix::new();
        };
        let mut mix = Mix::new();
        for (a, w) in e.by_allele().into_iter().filter(|&(_, w)| w > 0.0) {
            match &alleles.get(a).kind {
                AlleleKind::Shape { source, .. } => {
                    mix.push((self.variant[*source] as usize, w as f32));
                }
                AlleleKind::Blend(b) => mix.extend(
                    b.sources
                        .iter()
                        .map(|&(f, c)| (self.variant[f] as usize, (w * c) as f32)),
                ),
                AlleleKind::Colour { .. } | AlleleKind::Sex { .. } => {}
            }
        }
        mix
    }
}

/// Where landmark spheres overlap so that their falloffs sum above 1, scales
/// them to sum to 1, as region zones are: a point two landmarks share (the
/// nasion of `face_height` and `nose_height`) moves once, not twice.
fn normalise_spheres(landmarks: &mut [LandmarkZone], vertex_count: usize) {
    for s in 0..2 {
        let mut total = vec![0f32; vertex_count];
        for l in landmarks.iter() {
            for &(v, w) in &l.spheres[s] {
                total[v as usize] += w;
            }
        }
        for l in landmarks.iter_mut() {
            for (v, w) in &mut l.spheres[s] {
                let t = total[*v as usize];
                if t > 1.0 {
                    *w /= t;
                }
            }
        }
    }
}

/// Per founder its variant, and per variant `(mesh, sex slot)`, in order of
/// first appearance.
fn variants(inputs: &ModelInputs<'_>) -> (Vec<u32>, Vec<(usize, usize)>) {
    let mut index = std::collections::HashMap::new();
    let mut variants = Vec::new();
    let variant = inputs
        .founder_mesh
        .iter()
        .zip(inputs.sexes)
        .map(|(&m, &s)| {
            let key = (m, slot(s));
            *index.entry(key).or_insert_with(|| {
                variants.push(key);
                variants.len() as u32 - 1
            })
        })
        .collect();
    (variant, variants)
}

fn placement(frame: &Similarity) -> Placement {
    Placement {
        linear: frame.linear(),
        rotation: frame.rotation.as_mat3(),
    }
}
