//! Reading founder GLBs.
//!
//! The container is checked first (magic, version, a length header that
//! matches the file: a file Blender is still writing fails here as
//! [`GlbError::Incomplete`]), compression extensions are refused with advice
//! on how to re-export, and every accessor kindred reads is checked against
//! its buffer view and the binary chunk before anything is allocated from it.
//! Then the `gltf` crate reads the document and [`super::super::decode`]
//! decodes the primitives.

use std::path::Path;

use crate::mesh::{MeshFile, Topology};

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
            check_accessor(&accessor, Role::Attribute(&semantic), blob.len())
                .map_err(|m| GlbError::Invalid(format!("primitive {i}: {m}")))?;
        }
        if let Some(accessor) = p.indices() {
            check_accessor(&accessor, Role::Indices, blob.len())
                .map_err(|m| GlbError::Invalid(format!("primitive {i}: {m}")))?;
        }
        for (t, target) in p.morph_targets().enumerate() {
            if let Some(accessor) = target.positions() {
                check_accessor(&accessor, Role::Target, blob.len()).map_err(|m| {
                    GlbError::Invalid(format!("primitive {i} morph target {t}: {m}"))
                })?;
            }
        }
    }
    for skin in document.skins() {
        if let Some(accessor) = skin.inverse_bind_matrices() {
            check_accessor(&accessor, Role::InverseBind, blob.len())
                .map_err(|m| GlbError::Invalid(format!("skin {}: {m}", skin.index())))?;
        }
    }
    for animation in document.animations() {
        for sampler in animation.samplers() {
            for (accessor, role) in [
                (sampler.input(), Role::KeyTimes),
                (sampler.output(), Role::KeyValues),
            ] {
                check_accessor(&accessor, role, blob.len()).map_err(|m| {
                    GlbError::Invalid(format!("animation {}: {m}", animation.index()))
                })?;
            }
        }
    }

    let decoded = crate::mesh::decode::decode(&mesh, blob)?;
    let ranges: Vec<_> = decoded
        .primitives
        .iter()
        .map(|p| p.vertices.clone())
        .collect();
    let rig = crate::mesh::rig::read::read(document, &mesh, &ranges, blob)?;
    let warnings = crate::mesh::decode::dropped(document, &mesh);
    let materials = document.as_json().materials.clone();
    Ok(MeshFile {
        topology: Topology {
            primitives: decoded.primitives,
            materials,
        },
        positions: decoded.positions,
        normals: decoded.normals,
        rig,
        warnings,
    })
}

/// What a primitive's accessor is for.
#[derive(Clone, Copy)]
enum Role<'a> {
    /// A vertex attribute.
    Attribute(&'a gltf::Semantic),
    /// The triangle indices.
    Indices,
    /// A morph target's position deltas (may be sparse).
    Target,
    /// A skin's inverse bind matrices.
    InverseBind,
    /// An animation sampler's key times.
    KeyTimes,
    /// An animation sampler's key values.
    KeyValues,
}

/// The string `key` of the first node's extras that has it (Blender writes
/// an object's custom properties there, e.g. `kindred_sex`), if any.
pub fn node_extra(bytes: &[u8], key: &str) -> Option<String> {
    let gltf = gltf::Gltf::from_slice(bytes).ok()?;
    gltf.document.nodes().find_map(|n| {
        let raw = n.extras().as_ref()?;
        let value: serde_json::Value = serde_json::from_str(raw.get()).ok()?;
        value.get(key)?.as_str().map(str::to_string)
    })
}

/// Checks, before anything is read or allocated from it, that an accessor
/// kindred reads has the type it expects and lies within its buffer view and
/// the binary chunk: a count larger than the file could hold is refused here.
fn check_accessor(
    accessor: &gltf::Accessor<'_>,
    role: Role<'_>,
    blob_len: usize,
) -> Result<(), String> {
    use gltf::Semantic;
    use gltf::accessor::{DataType, Dimensions};
    let name = match role {
        Role::Indices => "the index accessor".to_string(),
        Role::Attribute(s) => format!("the {} accessor", s.to_string()),
        Role::Target => "the POSITION delta accessor".to_string(),
        Role::InverseBind => "the inverse bind matrix accessor".to_string(),
        Role::KeyTimes => "a key time accessor".to_string(),
        Role::KeyValues => "a key value accessor".to_string(),
    };
    let (data, dims) = (accessor.data_type(), accessor.dimensions());
    let expected = match role {
        Role::Attribute(Semantic::Positions | Semantic::Normals) => {
            matches!((data, dims), (DataType::F32, Dimensions::Vec3))
        }
        Role::Attribute(Semantic::TexCoords(0)) => {
            matches!(dims, Dimensions::Vec2)
                && matches!(data, DataType::F32 | DataType::U8 | DataType::U16)
        }
        Role::Indices => {
            matches!(dims, Dimensions::Scalar)
                && matches!(data, DataType::U8 | DataType::U16 | DataType::U32)
        }
        Role::Attribute(Semantic::Joints(_)) => {
            matches!(dims, Dimensions::Vec4) && matches!(data, DataType::U8 | DataType::U16)
        }
        Role::Attribute(Semantic::Weights(_)) => {
            matches!(dims, Dimensions::Vec4)
                && matches!(data, DataType::F32 | DataType::U8 | DataType::U16)
        }
        Role::Target => matches!((data, dims), (DataType::F32, Dimensions::Vec3)),
        Role::InverseBind => matches!((data, dims), (DataType::F32, Dimensions::Mat4)),
        Role::KeyTimes => matches!((data, dims), (DataType::F32, Dimensions::Scalar)),
        Role::KeyValues => !matches!(data, DataType::U32),
        // Not read by kindred.
        Role::Attribute(_) => return Ok(()),
    };
    if !expected {
        return Err(format!(
            "{name} has the unsupported type {data:?} {dims:?}; re-export without quantization"
        ));
    }
    let count = accessor.count();
    // The `gltf` crate's reader computes `count - 1` (it panics on 0 in a
    // debug build); nothing kindred reads may be empty anyway.
    if count == 0 {
        return Err(format!(
            "{name} has no elements (count 0), so the primitive has no vertices; export the object with its geometry"
        ));
    }
    let size = accessor.size();
    match (accessor.sparse(), role) {
        (Some(sparse), Role::Target) => {
            let n = sparse.count();
            if n == 0 || n > count {
                return Err(format!(
                    "{name} is sparse with {n} entries for {count} elements"
                ));
            }
            let indices = sparse.indices();
            let values = sparse.values();
            within(
                &name,
                &indices.view(),
                indices.offset(),
                n,
                indices.index_type().size(),
                blob_len,
            )?;
            within(&name, &values.view(), values.offset(), n, size, blob_len)?;
            // A sparse accessor may have no base view: zeros but the entries.
            match accessor.view() {
                Some(view) => within(&name, &view, accessor.offset(), count, size, blob_len),
                None => Ok(()),
            }
        }
        (Some(_), _) => Err(format!(
            "{name} is sparse, which kindred does not read; re-export without it"
        )),
        (None, _) => {
            let Some(view) = accessor.view() else {
                return Err(format!("{name} has no buffer view"));
            };
            within(&name, &view, accessor.offset(), count, size, blob_len)
        }
    }
}

/// Checks that `count` elements of `size` bytes from `offset` in `view`
/// lie within the view and the view within the binary chunk.
fn within(
    name: &str,
    view: &gltf::buffer::View<'_>,
    offset: usize,
    count: usize,
    size: usize,
    blob_len: usize,
) -> Result<(), String> {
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
    let needed = count
        .checked_sub(1)
        .and_then(|c| c.checked_mul(stride))
        .and_then(|b| b.checked_add(size))
        .and_then(|b| b.checked_add(offset));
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
