//! STL (stl_io): no parts.

use super::common::format_err;
use crate::{mesh::TriMesh, Result};
use glam::DVec3;
use std::path::Path;

pub fn stl_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    let mut cursor = std::io::Cursor::new(bytes);
    let stl = stl_io::read_stl(&mut cursor).map_err(|e| format_err(path, format!("malformed STL: {e}")))?;
    let vertices = stl.vertices.iter().map(|v| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64)).collect();
    let faces = stl.faces.iter().map(|t| t.vertices.map(|i| i as u32)).collect();
    Ok(TriMesh::new(vertices, faces, 0))
}

pub fn stl_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    let tris: Vec<stl_io::Triangle> = (0..mesh.faces.len())
        .map(|f| {
            let t = mesh.triangle(f);
            let n = mesh.face_area_normal(f).normalize_or_zero();
            let v = |p: DVec3| stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32]);
            stl_io::Triangle {
                normal: stl_io::Normal::new([n.x as f32, n.y as f32, n.z as f32]),
                vertices: [v(t[0]), v(t[1]), v(t[2])],
            }
        })
        .collect();
    let mut buf = Vec::new();
    stl_io::write_stl(&mut buf, tris.iter()).expect("writing STL to memory cannot fail");
    buf
}
