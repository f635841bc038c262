//! Reading founder GLBs and writing individuals' GLBs.
//!
//! Reading checks the container first (magic, version, a length header that
//! matches the file: a file Blender is still writing fails here), refuses
//! compression extensions with advice on how to re-export, and then uses the
//! `gltf` crate for the document and its embedded buffer. Writing builds a
//! `gltf_json::Root` and wraps it in a [`gltf::binary::Glb`], with 4-byte
//! aligned views and exact POSITION bounds.

use std::path::Path;

use glam::Vec3;
use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;

use super::{MeshFile, Topology};

/// The largest GLB kindred reads.
pub const MAX_GLB_BYTES: u64 = 512 * 1024 * 1024;
/// The most vertices a founder mesh may have.
pub const MAX_VERTICES: usize = 4_000_000;
/// The most primitives a founder mesh may have.
pub const MAX_PRIMITIVES: usize = 256;

/// Why a GLB could not be read. [`GlbError::Incomplete`] is what a file being
/// written looks like; the watcher waits on it instead of reporting it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GlbError {
    /// Shorter than its header says, or cut inside a chunk.
    Incomplete(String),
    /// Anything else: not a GLB, unsupported, no mesh, limits.
    Invalid(String),
    /// The file could not be read (missing, not a regular file, too big);
    /// the message follows the path (`PATH does not exist; ...`).
    Unreadable(String),
}

impl GlbError {
    /// The sentence describing the problem.
    pub fn message(&self) -> &str {
        match self {
            GlbError::Incomplete(m) | GlbError::Invalid(m) | GlbError::Unreadable(m) => m,
        }
    }
}

/// Extensions that change vertex data and that kindred cannot read.
const COMPRESSION: [(&str, &str); 3] = [
    ("KHR_draco_mesh_compression", "Draco mesh compression"),
    ("KHR_mesh_quantization", "mesh quantization"),
    ("EXT_meshopt_compression", "meshopt compression"),
];

/// Reads a founder GLB file (a regular file within [`MAX_GLB_BYTES`]).
pub fn read_file(path: &Path) -> Result<MeshFile, GlbError> {
    let bytes = crate::input::read_limited(path, MAX_GLB_BYTES)
        .map_err(|e| GlbError::Unreadable(e.message()))?;
    read(&bytes)
}

/// Reads a founder GLB from bytes.
pub fn read(bytes: &[u8]) -> Result<MeshFile, GlbError> {
    check_container(bytes)?;
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| {
        GlbError::Invalid(format!(
            "not a valid glTF binary: {e} (re-export it from Blender as glTF Binary .glb)"
        ))
    })?;
    let document = &gltf.document;
    if document
        .buffers()
        .any(|b| !matches!(b.source(), gltf::buffer::Source::Bin))
    {
        return Err(GlbError::Invalid(
            "it refers to external buffer files; kindred reads self-contained GLB files only (export as glTF Binary .glb)".into(),
        ));
    }
    let blob = gltf.blob.as_deref().unwrap_or(&[]);
    for buffer in document.buffers() {
        if buffer.length() > blob.len() {
            return Err(GlbError::Incomplete(format!(
                "its binary chunk has {} bytes but the buffer needs {}",
                blob.len(),
                buffer.length()
            )));
        }
    }
    let mut meshes = document.meshes();
    let mesh = meshes
        .next()
        .ok_or_else(|| GlbError::Invalid("it holds no mesh".into()))?;
    if meshes.next().is_some() {
        return Err(GlbError::Invalid(format!(
            "it holds {} meshes; export one object per founder (Selected Objects only)",
            document.meshes().count()
        )));
    }
    let primitive_count = mesh.primitives().count();
    if primitive_count > MAX_PRIMITIVES {
        return Err(GlbError::Invalid(format!(
            "it has {primitive_count} primitives, over the limit of {MAX_PRIMITIVES}"
        )));
    }
    for (i, p) in mesh.primitives().enumerate() {
        for (semantic, accessor) in p.attributes() {
            check_accessor(&accessor, &semantic, blob.len())
                .map_err(|m| GlbError::Invalid(format!("primitive {i}: {m}")))?;
        }
        if let Some(accessor) = p.indices() {
            check_accessor(
                &accessor,
                &gltf::Semantic::Extras("indices".into()),
                blob.len(),
            )
            .map_err(|m| GlbError::Invalid(format!("primitive {i}: {m}")))?;
        }
    }

    let decoded = super::decode::decode(&mesh, blob)?;
    let warnings = super::decode::dropped(document, &mesh);
    let materials = document.as_json().materials.clone();
    Ok(MeshFile {
        topology: Topology {
            primitives: decoded.primitives,
            materials,
        },
        positions: decoded.positions,
        normals: decoded.normals,
        warnings,
    })
}

/// Checks, before anything is read or allocated from it, that an accessor
/// kindred reads has the type it expects and lies within its buffer view and
/// the binary chunk: a count larger than the file could hold is refused here.
fn check_accessor(
    accessor: &gltf::Accessor<'_>,
    semantic: &gltf::Semantic,
    blob_len: usize,
) -> Result<(), String> {
    use gltf::accessor::{DataType, Dimensions};
    let name = match semantic {
        gltf::Semantic::Extras(n) if n == "indices" => "the index accessor".to_string(),
        s => format!("the {} accessor", s.to_string()),
    };
    let (data, dims) = (accessor.data_type(), accessor.dimensions());
    let expected = match semantic {
        gltf::Semantic::Positions | gltf::Semantic::Normals => {
            matches!((data, dims), (DataType::F32, Dimensions::Vec3))
        }
        gltf::Semantic::TexCoords(0) => {
            matches!(dims, Dimensions::Vec2)
                && matches!(data, DataType::F32 | DataType::U8 | DataType::U16)
        }
        gltf::Semantic::Extras(_) => {
            matches!(dims, Dimensions::Scalar)
                && matches!(data, DataType::U8 | DataType::U16 | DataType::U32)
        }
        // Not read by kindred.
        _ => return Ok(()),
    };
    if !expected {
        return Err(format!(
            "{name} has the unsupported type {data:?} {dims:?}; re-export without quantization"
        ));
    }
    if accessor.sparse().is_some() {
        return Err(format!(
            "{name} is sparse, which kindred does not read; re-export without it"
        ));
    }
    let Some(view) = accessor.view() else {
        return Err(format!("{name} has no buffer view"));
    };
    let count = accessor.count();
    // The `gltf` crate's reader computes `count - 1` (it panics on 0 in a
    // debug build); nothing kindred reads may be empty anyway.
    if count == 0 {
        return Err(format!(
            "{name} has no elements (count 0), so the primitive has no vertices; export the object with its geometry"
        ));
    }
    let size = accessor.size();
    let stride = view.stride().unwrap_or(size);
    let view_end = view.offset().checked_add(view.length());
    if view.buffer().index() != 0 || view_end.is_none_or(|end| end > blob_len) {
        return Err(format!(
            "{name}'s buffer view lies outside the binary chunk ({blob_len} bytes)"
        ));
    }
    if stride < size {
        return Err(format!(
            "{name} has a byte stride of {stride}, less than its element size {size}"
        ));
    }
    let needed = (count - 1)
        .checked_mul(stride)
        .and_then(|b| b.checked_add(size))
        .and_then(|b| b.checked_add(accessor.offset()));
    if needed.is_none_or(|n| n > view.length()) {
        return Err(format!(
            "{name} claims {count} elements, more than its buffer view of {} bytes holds",
            view.length()
        ));
    }
    Ok(())
}

/// Checks the GLB header and chunk layout and the required extensions,
/// before any parsing that could misreport a truncated file.
fn check_container(bytes: &[u8]) -> Result<(), GlbError> {
    if bytes.len() < 12 {
        if bytes.is_empty() || b"glTF".starts_with(&bytes[..bytes.len().min(4)]) {
            return Err(GlbError::Incomplete(format!(
                "the file has only {} bytes",
                bytes.len()
            )));
        }
        return Err(GlbError::Invalid(
            "it is not a GLB file (export as glTF Binary .glb)".into(),
        ));
    }
    if &bytes[..4] != b"glTF" {
        return Err(GlbError::Invalid(
            "it is not a GLB file: it does not start with 'glTF' (export as glTF Binary .glb)"
                .into(),
        ));
    }
    let word =
        |at: usize| u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
    let version = word(4);
    if version != 2 {
        return Err(GlbError::Invalid(format!(
            "it is glTF version {version}; kindred reads glTF 2.0"
        )));
    }
    let declared = word(8) as usize;
    if declared > bytes.len() {
        return Err(GlbError::Incomplete(format!(
            "it is truncated: its header says {declared} bytes but it has {} (is it still being written?)",
            bytes.len()
        )));
    }
    if bytes.len() < 20 {
        return Err(GlbError::Incomplete("it ends before its JSON chunk".into()));
    }
    let json_len = word(12) as usize;
    if word(16) != 0x4E4F_534A || 20 + json_len > declared {
        return Err(GlbError::Invalid(
            "its first chunk is not a complete JSON chunk".into(),
        ));
    }
    let value: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len])
        .map_err(|e| GlbError::Invalid(format!("its JSON chunk is not valid JSON: {e}")))?;
    check_attribute_indices(&value)?;
    let listed = |key: &str| -> Vec<String> {
        value
            .get(key)
            .and_then(|v| v.as_array())
            .map(|a| {
                a.iter()
                    .filter_map(|x| x.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default()
    };
    let used: Vec<String> = listed("extensionsRequired")
        .into_iter()
        .chain(listed("extensionsUsed"))
        .collect();
    for (ext, what) in COMPRESSION {
        if used.iter().any(|u| u == ext) {
            return Err(GlbError::Invalid(format!(
                "it uses {what} ({ext}), which changes vertex order and values; re-export from Blender with Compression off and without quantization"
            )));
        }
    }
    if let Some(other) = listed("extensionsRequired").first() {
        return Err(GlbError::Invalid(format!(
            "it requires the glTF extension {other}, which kindred does not support; re-export without it"
        )));
    }
    Ok(())
}

/// Checks that every accessor index a mesh primitive names exists. The
/// `gltf` crate's own validation indexes the POSITION accessor without a
/// bounds check (gltf-json 1.4.1, `primitive_validate_hook`) and panics on a
/// file that names a missing one, so this runs first.
fn check_attribute_indices(value: &serde_json::Value) -> Result<(), GlbError> {
    let accessors = value
        .get("accessors")
        .and_then(|a| a.as_array())
        .map_or(0, Vec::len);
    let meshes = value.get("meshes").and_then(|m| m.as_array());
    for (m, mesh) in meshes.into_iter().flatten().enumerate() {
        let primitives = mesh.get("primitives").and_then(|p| p.as_array());
        for (p, primitive) in primitives.into_iter().flatten().enumerate() {
            let attributes = primitive.get("attributes").and_then(|a| a.as_object());
            let named = attributes
                .into_iter()
                .flatten()
                .map(|(k, v)| (k.as_str(), v))
                .chain(primitive.get("indices").map(|v| ("indices", v)));
            for (name, index) in named {
                if index.as_u64().is_none_or(|i| i >= accessors as u64) {
                    return Err(GlbError::Invalid(format!(
                        "mesh {m} primitive {p} names accessor {index} for {name}, but the file has {accessors} accessors (re-export it from Blender as glTF Binary .glb)"
                    )));
                }
            }
        }
    }
    Ok(())
}

/// What goes into one individual's GLB.
pub struct GlbContent<'a> {
    /// Topology and materials shared by every individual.
    pub topology: &'a Topology,
    /// Vertex positions, concatenated over primitives.
    pub positions: &'a [Vec3],
    /// Unit normals, concatenated over primitives.
    pub normals: &'a [Vec3],
    /// The node (and mesh) name: the individual's id.
    pub name: &'a str,
    /// Node extras, as a JSON value.
    pub extras: &'a serde_json::Value,
    /// Base colour overrides: `(material index, rgba)`.
    pub colours: &'a [(usize, [f32; 4])],
}

/// Where one buffer view's bytes come from; filled straight into the output.
pub(crate) enum ViewData<'a> {
    /// `f32` triples.
    Vec3s(&'a [Vec3]),
    /// `f32` pairs.
    Vec2s(&'a [[f32; 2]]),
    /// Indices written as `u16` (each must fit).
    U16s(&'a [u32]),
    /// Indices written as `u32`.
    U32s(&'a [u32]),
}

impl ViewData<'_> {
    fn len(&self) -> usize {
        match self {
            ViewData::Vec3s(v) => v.len() * 12,
            ViewData::Vec2s(v) => v.len() * 8,
            ViewData::U16s(v) => v.len() * 2,
            ViewData::U32s(v) => v.len() * 4,
        }
    }

    /// Writes the little-endian bytes into `dst` (exactly [`Self::len`] long).
    fn fill(&self, dst: &mut [u8]) {
        match self {
            ViewData::Vec3s(v) => {
                for (d, v) in dst.chunks_exact_mut(12).zip(*v) {
                    d[0..4].copy_from_slice(&v.x.to_le_bytes());
                    d[4..8].copy_from_slice(&v.y.to_le_bytes());
                    d[8..12].copy_from_slice(&v.z.to_le_bytes());
                }
            }
            ViewData::Vec2s(v) => {
                for (d, uv) in dst.chunks_exact_mut(8).zip(*v) {
                    d[0..4].copy_from_slice(&uv[0].to_le_bytes());
                    d[4..8].copy_from_slice(&uv[1].to_le_bytes());
                }
            }
            ViewData::U16s(v) => {
                for (d, &i) in dst.chunks_exact_mut(2).zip(*v) {
                    d.copy_from_slice(&(i as u16).to_le_bytes());
                }
            }
            ViewData::U32s(v) => {
                for (d, &i) in dst.chunks_exact_mut(4).zip(*v) {
                    d.copy_from_slice(&i.to_le_bytes());
                }
            }
        }
    }
}

/// Exact component-wise bounds of `positions`, as one sequential pass of
/// `min`/`max` gives them. Four independent chains hide the latency of
/// `min`/`max`; a non-zero, non-NaN extreme does not depend on the order, and
/// otherwise (where the sign of a zero could) the sequential pass decides.
pub(crate) fn bounds(positions: &[Vec3]) -> (Vec3, Vec3) {
    let sequential = || {
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for v in positions {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        (lo, hi)
    };
    let mut lo = [Vec3::splat(f32::INFINITY); 4];
    let mut hi = [Vec3::splat(f32::NEG_INFINITY); 4];
    let chunks = positions.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    let (mut l, mut h) = (
        lo[0].min(lo[1]).min(lo[2].min(lo[3])),
        hi[0].max(hi[1]).max(hi[2].max(hi[3])),
    );
    for v in rest {
        l = l.min(*v);
        h = h.max(*v);
    }
    let ambiguous = |b: Vec3| b.to_array().iter().any(|c| *c == 0.0 || c.is_nan());
    if ambiguous(l) || ambiguous(h) {
        return sequential();
    }
    (l, h)
}

/// `ARRAY_BUFFER`, the target of vertex attribute views.
pub(crate) const ARRAY: json::buffer::Target = json::buffer::Target::ArrayBuffer;

/// A GLB's binary chunk being laid out: views 4-byte aligned, in order, their
/// bytes converted straight into the output by [`Bin::write`].
#[derive(Default)]
pub(crate) struct Bin<'a> {
    views: Vec<(usize, ViewData<'a>)>,
    len: usize,
}

impl<'a> Bin<'a> {
    /// Lays out one view of `data` and adds it to `root` (`target` `None` for
    /// views that are not vertex or index data, such as sparse accessors').
    pub(crate) fn view(
        &mut self,
        root: &mut json::Root,
        data: ViewData<'a>,
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        let offset = self.len.next_multiple_of(4);
        self.len = offset + data.len();
        let index = root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(data.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            extensions: None,
            extras: Default::default(),
            name: None,
            target: target.map(Valid),
        });
        self.views.push((offset, data));
        index
    }

    /// Length of the binary chunk, padded.
    pub(crate) fn padded_len(&self) -> usize {
        self.len.next_multiple_of(4)
    }

    /// Adds the one buffer to `root` and serialises it.
    pub(crate) fn finish(&self, root: &mut json::Root) -> Vec<u8> {
        root.buffers.push(json::Buffer {
            byte_length: USize64::from(self.padded_len()),
            extensions: None,
            extras: Default::default(),
            name: None,
            uri: None,
        });
        json::serialize::to_vec(root).unwrap_or_default()
    }

    /// Writes the container into `out` (cleared first), as
    /// `gltf::binary::Glb::to_writer` lays it out: header, the JSON chunk
    /// padded with spaces, the BIN chunk padded with zeros, each view
    /// converted in place.
    pub(crate) fn write(&self, json_bytes: &[u8], out: &mut Vec<u8>) {
        let bin_len = self.padded_len();
        let json_padded = json_bytes.len().next_multiple_of(4);
        let length = 12 + 8 + json_padded + 8 + bin_len;
        out.clear();
        out.reserve(length);
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&(length as u32).to_le_bytes());
        out.extend_from_slice(&(json_padded as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(json_bytes);
        out.resize(20 + json_padded, b' ');
        out.extend_from_slice(&(bin_len as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        let start = out.len();
        out.resize(start + bin_len, 0);
        let bin = &mut out[start..];
        for (offset, data) in &self.views {
            data.fill(&mut bin[*offset..*offset + data.len()]);
        }
    }
}

/// Adds an accessor to `root` (`view` `None`: all zeros, or sparse).
pub(crate) fn accessor(
    root: &mut json::Root,
    view: Option<json::Index<json::buffer::View>>,
    count: usize,
    component: json::accessor::ComponentType,
    type_: json::accessor::Type,
    bounds: Option<(serde_json::Value, serde_json::Value)>,
) -> json::Index<json::Accessor> {
    let (min, max) = bounds.unzip();
    root.push(json::Accessor {
        buffer_view: view,
        byte_offset: view.map(|_| USize64(0)),
        count: USize64::from(count),
        component_type: Valid(json::accessor::GenericComponentType(component)),
        extensions: None,
        extras: Default::default(),
        type_: Valid(type_),
        min,
        max,
        name: None,
        normalized: false,
        sparse: None,
    })
}

/// Encodes one individual as a GLB into `out` (cleared first).
///
/// The JSON is built first with the binary chunk's layout (views 4-byte
/// aligned, in order); then the header, the JSON chunk (padded with spaces)
/// and the binary chunk (padded with zeros) go straight into `out`, each view
/// converted in place: no intermediate buffers, one pass over the vertex data.
pub fn write(content: &GlbContent<'_>, out: &mut Vec<u8>) {
    let topology = content.topology;
    let mut root = json::Root {
        asset: json::Asset {
            generator: Some(format!("kindred {}", env!("CARGO_PKG_VERSION"))),
            version: "2.0".into(),
            ..Default::default()
        },
        ..Default::default()
    };
    let mut bin = Bin::default();

    let mut primitives = Vec::new();
    for p in &topology.primitives {
        let range = p.vertices.clone();
        let positions = &content.positions[range.clone()];
        let (lo, hi) = bounds(positions);
        let view = bin.view(&mut root, ViewData::Vec3s(positions), Some(ARRAY));
        let bounds = (
            serde_json::json!(lo.to_array()),
            serde_json::json!(hi.to_array()),
        );
        let pos = accessor(
            &mut root,
            Some(view),
            positions.len(),
            json::accessor::ComponentType::F32,
            json::accessor::Type::Vec3,
            Some(bounds),
        );

        let normals = ViewData::Vec3s(&content.normals[range.clone()]);
        let view = bin.view(&mut root, normals, Some(ARRAY));
        let nor = accessor(
            &mut root,
            Some(view),
            positions.len(),
            json::accessor::ComponentType::F32,
            json::accessor::Type::Vec3,
            None,
        );

        let mut attributes = std::collections::BTreeMap::new();
        attributes.insert(Valid(json::mesh::Semantic::Positions), pos);
        attributes.insert(Valid(json::mesh::Semantic::Normals), nor);
        if let Some(uvs) = &p.uvs {
            let view = bin.view(&mut root, ViewData::Vec2s(uvs), Some(ARRAY));
            let tex = accessor(
                &mut root,
                Some(view),
                uvs.len(),
                json::accessor::ComponentType::F32,
                json::accessor::Type::Vec2,
                None,
            );
            attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), tex);
        }

        let small = positions.len() <= usize::from(u16::MAX);
        let data = if small {
            ViewData::U16s(&p.indices)
        } else {
            ViewData::U32s(&p.indices)
        };
        let view = bin.view(
            &mut root,
            data,
            Some(json::buffer::Target::ElementArrayBuffer),
        );
        let component = if small {
            json::accessor::ComponentType::U16
        } else {
            json::accessor::ComponentType::U32
        };
        let indices = accessor(
            &mut root,
            Some(view),
            p.indices.len(),
            component,
            json::accessor::Type::Scalar,
            None,
        );

        primitives.push(json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: Default::default(),
            indices: Some(indices),
            material: p.material.map(|m| json::Index::new(m as u32)),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        });
    }
    root.materials = topology.materials.iter().map(untextured).collect();
    for &(m, rgba) in content.colours {
        if let Some(material) = root.materials.get_mut(m) {
            material.pbr_metallic_roughness.base_color_factor =
                json::material::PbrBaseColorFactor(rgba);
        }
    }

    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: Default::default(),
        name: Some(content.name.to_string()),
        primitives,
        weights: None,
    });
    let extras = serde_json::value::to_raw_value(content.extras).ok();
    let node = root.push(json::Node {
        mesh: Some(mesh),
        name: Some(content.name.to_string()),
        extras,
        ..Default::default()
    });
    let scene = root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: None,
        nodes: vec![node],
    });
    root.scene = Some(scene);

    let json_bytes = bin.finish(&mut root);
    bin.write(&json_bytes, out);
}

/// A founder's material without textures (kindred writes no images) and
/// without extensions that would refer to them.
pub(crate) fn untextured(m: &json::Material) -> json::Material {
    let mut m = m.clone();
    m.pbr_metallic_roughness.base_color_texture = None;
    m.pbr_metallic_roughness.metallic_roughness_texture = None;
    m.pbr_metallic_roughness.extensions = None;
    m.normal_texture = None;
    m.occlusion_texture = None;
    m.emissive_texture = None;
    m.extensions = None;
    m
}
