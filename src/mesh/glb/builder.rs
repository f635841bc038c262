//! The binary layout of a GLB being written: buffer views 4-byte aligned in
//! order in one binary chunk, accessors over them, and the container (header,
//! JSON chunk padded with spaces, binary chunk padded with zeros) written in
//! one pass, each view's data converted in place: no intermediate buffers.
//!
//! Every GLB kindred writes (an individual, a crowd pack) is laid out by
//! [`Bin`], so the layout rules live here once.

use glam::{Mat4, Vec3};
use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use serde_json::Value;

/// `ARRAY_BUFFER`, the target of vertex attribute views.
pub(crate) const ARRAY: json::buffer::Target = json::buffer::Target::ArrayBuffer;

/// A document with kindred as its generator, to which a writer adds views,
/// accessors, meshes and nodes.
pub(crate) fn root() -> json::Root {
    json::Root {
        asset: json::Asset {
            generator: Some(format!("kindred {}", env!("CARGO_PKG_VERSION"))),
            version: "2.0".into(),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Where one buffer view's bytes come from; filled straight into the output.
#[derive(Clone, Copy, Debug)]
pub(crate) enum ViewData<'a> {
    /// `VEC3` of `f32`.
    Vec3s(&'a [Vec3]),
    /// `VEC2` of `f32`.
    Vec2s(&'a [[f32; 2]]),
    /// Scalars written as `u16` (each must fit).
    U16s(&'a [u32]),
    /// Scalars written as `u32`.
    U32s(&'a [u32]),
    /// `f32`s as they are (scalars, or the components of any vector type).
    F32s(&'a [f32]),
    /// `VEC4` of `f32` (skin weights).
    Vec4s(&'a [[f32; 4]]),
    /// `VEC4` joint indices written as `u8` (each must fit).
    Joints8(&'a [[u16; 4]]),
    /// `VEC4` joint indices written as `u16`.
    Joints16(&'a [[u16; 4]]),
    /// `MAT4` of `f32`, column-major.
    Mat4s(&'a [Mat4]),
}

impl ViewData<'_> {
    /// Length in bytes.
    pub(crate) fn len(&self) -> usize {
        match self {
            ViewData::Vec3s(v) => v.len() * 12,
            ViewData::Vec2s(v) => v.len() * 8,
            ViewData::U16s(v) => v.len() * 2,
            ViewData::U32s(v) => v.len() * 4,
            ViewData::F32s(v) => v.len() * 4,
            ViewData::Vec4s(v) => v.len() * 16,
            ViewData::Joints8(v) => v.len() * 4,
            ViewData::Joints16(v) => v.len() * 8,
            ViewData::Mat4s(v) => v.len() * 64,
        }
    }

    /// Appends the little-endian bytes to `out`. On a little-endian machine
    /// the floats and `u32`s already are those bytes, and are copied whole.
    fn append(&self, out: &mut Vec<u8>) {
        #[cfg(target_endian = "little")]
        match self {
            ViewData::Vec3s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::Vec2s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::U32s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::F32s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::Vec4s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::Joints16(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::Mat4s(v) => return out.extend_from_slice(bytemuck::cast_slice(v)),
            ViewData::U16s(_) | ViewData::Joints8(_) => {}
        }
        let start = out.len();
        out.resize(start + self.len(), 0);
        self.fill(&mut out[start..]);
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
            ViewData::F32s(v) => {
                for (d, x) in dst.chunks_exact_mut(4).zip(*v) {
                    d.copy_from_slice(&x.to_le_bytes());
                }
            }
            ViewData::Vec4s(v) => {
                let flat: &[f32] = bytemuck::cast_slice(v);
                ViewData::F32s(flat).fill(dst);
            }
            ViewData::Mat4s(v) => {
                let flat: &[f32] = bytemuck::cast_slice(v);
                ViewData::F32s(flat).fill(dst);
            }
            ViewData::Joints8(v) => {
                for (d, j) in dst.chunks_exact_mut(4).zip(*v) {
                    for k in 0..4 {
                        d[k] = j[k] as u8;
                    }
                }
            }
            ViewData::Joints16(v) => {
                for (d, j) in dst.chunks_exact_mut(8).zip(*v) {
                    for k in 0..4 {
                        d[2 * k..2 * k + 2].copy_from_slice(&j[k].to_le_bytes());
                    }
                }
            }
        }
    }
}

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
        // Views are laid out in order: each is appended after the zeros
        // that align it (no pass clearing the whole chunk first).
        let start = out.len();
        for (offset, data) in &self.views {
            out.resize(start + offset, 0);
            data.append(out);
        }
        out.resize(start + bin_len, 0);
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

/// Lays out `data` and adds an accessor over the whole view: the common case
/// of one attribute or index array.
pub(crate) fn data<'a>(
    bin: &mut Bin<'a>,
    root: &mut json::Root,
    data: ViewData<'a>,
    target: Option<json::buffer::Target>,
    bounds: Option<(serde_json::Value, serde_json::Value)>,
) -> json::Index<json::Accessor> {
    use json::accessor::{ComponentType, Type};
    let (count, component, type_) = match data {
        ViewData::Vec3s(v) => (v.len(), ComponentType::F32, Type::Vec3),
        ViewData::Vec2s(v) => (v.len(), ComponentType::F32, Type::Vec2),
        ViewData::U16s(v) => (v.len(), ComponentType::U16, Type::Scalar),
        ViewData::U32s(v) => (v.len(), ComponentType::U32, Type::Scalar),
        ViewData::F32s(v) => (v.len(), ComponentType::F32, Type::Scalar),
        ViewData::Vec4s(v) => (v.len(), ComponentType::F32, Type::Vec4),
        ViewData::Joints8(v) => (v.len(), ComponentType::U8, Type::Vec4),
        ViewData::Joints16(v) => (v.len(), ComponentType::U16, Type::Vec4),
        ViewData::Mat4s(v) => (v.len(), ComponentType::F32, Type::Mat4),
    };
    let view = bin.view(root, data, target);
    accessor(root, Some(view), count, component, type_, bounds)
}

/// JSON `min`/`max` of bounds.
pub(crate) fn json_bounds((lo, hi): (Vec3, Vec3)) -> (Value, Value) {
    (
        serde_json::json!(lo.to_array()),
        serde_json::json!(hi.to_array()),
    )
}

pub(crate) static ZERO_INDEX: [u32; 1] = [0];
pub(crate) static ZERO_VALUE: [Vec3; 1] = [Vec3::ZERO];

/// A sparse VEC3 accessor of `count` elements: zeros but `values` at `local`.
pub(crate) fn sparse<'a>(
    root: &mut json::Root,
    bin: &mut Bin<'a>,
    local: &'a [u32],
    values: &'a [Vec3],
    count: usize,
    bounds: Option<(Value, Value)>,
) -> json::Index<json::Accessor> {
    let f32s = json::accessor::ComponentType::F32;
    let vec3 = json::accessor::Type::Vec3;
    // Indices as small as the primitive allows, as for its triangles.
    let (indices, index_type) = if count <= usize::from(u16::MAX) {
        (ViewData::U16s(local), json::accessor::ComponentType::U16)
    } else {
        (ViewData::U32s(local), json::accessor::ComponentType::U32)
    };
    let index_view = bin.view(root, indices, None);
    let value_view = bin.view(root, ViewData::Vec3s(values), None);
    let a = accessor(root, None, count, f32s, vec3, bounds);
    root.accessors[a.value()].sparse = Some(json::accessor::sparse::Sparse {
        count: USize64::from(values.len()),
        indices: json::accessor::sparse::Indices {
            buffer_view: index_view,
            byte_offset: USize64(0),
            component_type: Valid(json::accessor::IndexComponentType(index_type)),
            extensions: None,
            extras: Default::default(),
        },
        values: json::accessor::sparse::Values {
            buffer_view: value_view,
            byte_offset: USize64(0),
            extensions: None,
            extras: Default::default(),
        },
        extensions: None,
        extras: Default::default(),
    });
    a
}

/// The accessor of a morph target's position (`position`) or normal deltas
/// on a primitive of `count` vertices: zeros but `values` at the local
/// indices `local`; a target that does not touch the primitive gets the
/// primitive's shared all-zero accessor (`zeros`, made on first use).
pub(crate) fn sparse_delta<'a>(
    root: &mut json::Root,
    bin: &mut Bin<'a>,
    local: &'a [u32],
    values: &'a [Vec3],
    count: usize,
    position: bool,
    zeros: &mut Option<json::Index<json::Accessor>>,
) -> json::Index<json::Accessor> {
    if values.is_empty() {
        // A target that does not touch the primitive: one explicit zero
        // (readers such as the `gltf` crate want data behind an accessor),
        // shared by every such target of the primitive.
        if let Some(z) = zeros {
            return *z;
        }
        let zero = json_bounds((Vec3::ZERO, Vec3::ZERO));
        let z = sparse(root, bin, &ZERO_INDEX, &ZERO_VALUE, count, Some(zero));
        *zeros = Some(z);
        return z;
    }
    let bounds = position.then(|| {
        let (mut l, mut h) = super::write::bounds(values);
        if values.len() < count {
            // The vertices not listed are zero.
            l = l.min(Vec3::ZERO);
            h = h.max(Vec3::ZERO);
        }
        json_bounds((l, h))
    });
    sparse(root, bin, local, values, count, bounds)
}
