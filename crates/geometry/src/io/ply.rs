//! PLY (ply-rs-bw, binary and ASCII): a face property `part`.

use super::common::format_err;
use crate::{mesh::TriMesh, Result};
use glam::DVec3;
use std::path::Path;

pub fn ply_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    use ply_rs_bw::{parser::Parser, ply::DefaultElement, ply::Property};
    let mut reader = std::io::BufReader::new(bytes);
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut reader)
        .map_err(|e| format_err(path, format!("malformed PLY: {e}")))?;
    let scalar = |p: Option<&Property>| p.map(prop_f64).filter(|v| !v.is_nan());
    let mut mesh = TriMesh::default();
    for v in ply.payload.get("vertex").map(Vec::as_slice).unwrap_or(&[]) {
        let c = ["x", "y", "z"].map(|k| scalar(v.get(k)));
        match c {
            [Some(x), Some(y), Some(z)] => mesh.vertices.push(DVec3::new(x, y, z)),
            _ => return Err(format_err(path, "malformed PLY: a vertex lacks x, y or z")),
        }
    }
    for f in ply.payload.get("face").map(Vec::as_slice).unwrap_or(&[]) {
        let idx = f
            .get("vertex_indices")
            .or_else(|| f.get("vertex_index"))
            .and_then(|p| p.to_u32_list())
            .ok_or_else(|| format_err(path, "malformed PLY: a face lacks vertex_indices"))?;
        let part = f.get("part").map(prop_f64).unwrap_or(0.0) as u32;
        // Fan-triangulate polygons.
        for k in 1..idx.len().saturating_sub(1) {
            mesh.faces.push([idx[0], idx[k], idx[k + 1]]);
            mesh.face_parts.push(part);
        }
    }
    Ok(mesh)
}

fn prop_f64(p: &ply_rs_bw::ply::Property) -> f64 {
    use ply_rs_bw::ply::Property::*;
    match p {
        Char(v) => *v as f64,
        UChar(v) => *v as f64,
        Short(v) => *v as f64,
        UShort(v) => *v as f64,
        Int(v) => *v as f64,
        UInt(v) => *v as f64,
        Float(v) => *v as f64,
        Double(v) => *v,
        _ => f64::NAN,
    }
}

/// Binary little-endian PLY with double coordinates and a `part` face property.
pub fn ply_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    use ply_rs_bw::ply::{
        Addable, DefaultElement, ElementDef, Encoding, Ply, Property, PropertyDef, PropertyType, ScalarType,
    };
    let mut ply = Ply::<DefaultElement>::new();
    ply.header.encoding = Encoding::BinaryLittleEndian;
    ply.header.comments.push("written by neuform; face property `part` is the part label".into());
    let mut ve = ElementDef::new("vertex".into());
    for k in ["x", "y", "z"] {
        ve.properties.add(PropertyDef::new(k.into(), PropertyType::Scalar(ScalarType::Double)));
    }
    ply.header.elements.add(ve);
    let mut fe = ElementDef::new("face".into());
    fe.properties
        .add(PropertyDef::new("vertex_indices".into(), PropertyType::List(ScalarType::UChar, ScalarType::UInt)));
    fe.properties.add(PropertyDef::new("part".into(), PropertyType::Scalar(ScalarType::UInt)));
    ply.header.elements.add(fe);
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| {
            let mut e = DefaultElement::new();
            e.insert("x".into(), Property::Double(v.x));
            e.insert("y".into(), Property::Double(v.y));
            e.insert("z".into(), Property::Double(v.z));
            e
        })
        .collect();
    ply.payload.insert("vertex".into(), vertices);
    let faces = mesh
        .faces
        .iter()
        .zip(&mesh.face_parts)
        .map(|(f, &p)| {
            let mut e = DefaultElement::new();
            e.insert("vertex_indices".into(), Property::ListUInt(f.to_vec()));
            e.insert("part".into(), Property::UInt(p));
            e
        })
        .collect();
    ply.payload.insert("face".into(), faces);
    let mut buf = Vec::new();
    ply_rs_bw::writer::Writer::new().write_ply(&mut buf, &mut ply).expect("writing PLY to memory cannot fail");
    buf
}
