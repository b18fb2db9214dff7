//! The mesh answer of an extraction, in the binary form the page reads
//! (`NFM1`).

use super::requests::PartInfo;
use neuform_geometry::TriMesh;
use serde::Serialize;

/// An extracted mesh with what the page draws it with.
pub struct MeshPayload {
    pub header: MeshHeader,
    pub mesh: TriMesh,
    /// lambda(x) at each vertex (1: the generalizable network).
    pub lambda: Vec<f32>,
    /// The nearest part (cuboid) of each vertex.
    pub vertex_parts: Vec<u32>,
}

#[derive(Serialize)]
pub struct MeshHeader {
    pub variant: String,
    pub resolution: usize,
    pub seconds: f64,
    pub evaluations: usize,
    pub vertices: usize,
    pub faces: usize,
    pub parts: Vec<PartInfo>,
    /// Whether the overfitted networks were used (false: generalizable only, while overfitting runs).
    pub fitted: bool,
}

impl MeshPayload {
    /// `NFM1`, the header's length (u32), the header as JSON padded with
    /// spaces to 4 bytes, then little-endian arrays: positions (f32 x 3),
    /// lambda (f32), vertex parts (u32), faces (u32 x 3). Typed arrays in the
    /// page read them without copying.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut header = serde_json::to_vec(&self.header).expect("the header serialises");
        while !header.len().is_multiple_of(4) {
            header.push(b' ');
        }
        let mut out = Vec::with_capacity(8 + header.len() + self.mesh.vertices.len() * 20 + self.mesh.faces.len() * 12);
        out.extend_from_slice(b"NFM1");
        out.extend_from_slice(&(header.len() as u32).to_le_bytes());
        out.extend_from_slice(&header);
        for v in &self.mesh.vertices {
            for c in v.to_array() {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        for l in &self.lambda {
            out.extend_from_slice(&l.to_le_bytes());
        }
        for p in &self.vertex_parts {
            out.extend_from_slice(&p.to_le_bytes());
        }
        for f in &self.mesh.faces {
            for i in f {
                out.extend_from_slice(&i.to_le_bytes());
            }
        }
        out
    }
}
