//! A small z-buffer rasterizer, so that a person can look at every shape:
//! flat-shaded triangles coloured per part, cuboid wireframes on top, several
//! views side by side, written as PNG. Written here because the renderers on
//! crates.io either need a GPU context or are full engines; this one is a
//! few hundred lines and runs anywhere.

use crate::cuboid::Cuboid;
use crate::mesh::{Aabb, TriMesh};
use crate::{write_atomic, Result};
use glam::{DMat3, DVec3};
use image::{Rgb, RgbImage};

/// Part colours (a qualitative palette in the manner of ColorBrewer's Set3
/// and Tableau's), indexed by part label modulo its length.
pub const PALETTE: [[u8; 3]; 12] = [
    [78, 121, 167],
    [242, 142, 43],
    [225, 87, 89],
    [118, 183, 178],
    [89, 161, 79],
    [237, 201, 72],
    [176, 122, 161],
    [255, 157, 167],
    [156, 117, 95],
    [186, 176, 172],
    [31, 119, 180],
    [148, 103, 189],
];

pub fn part_color(part: u32) -> [u8; 3] {
    PALETTE[part as usize % PALETTE.len()]
}

/// What to draw: meshes with one colour per face, and line segments.
#[derive(Default)]
pub struct Scene {
    pub meshes: Vec<(TriMesh, Vec<[u8; 3]>)>,
    pub lines: Vec<(DVec3, DVec3, [u8; 3])>,
}

impl Scene {
    /// Adds a mesh coloured by its part labels.
    pub fn add_mesh_by_part(&mut self, mesh: &TriMesh) {
        let colors = mesh.face_parts.iter().map(|&p| part_color(p)).collect();
        self.meshes.push((mesh.clone(), colors));
    }

    /// Adds a mesh with one colour per vertex-free face value in [0, 1],
    /// mapped through a blue-to-red heat scale (for fields on a surface).
    pub fn add_mesh_heat(&mut self, mesh: &TriMesh, face_values: &[f64]) {
        let colors = face_values.iter().map(|&v| heat_color(v)).collect();
        self.meshes.push((mesh.clone(), colors));
    }

    /// Adds a cuboid's twelve edges.
    pub fn add_cuboid(&mut self, c: &Cuboid, color: [u8; 3]) {
        let k = c.corners();
        for (a, b) in Cuboid::EDGES {
            self.lines.push((k[a], k[b], color));
        }
    }

    pub fn bounds(&self) -> Aabb {
        let mut b = Aabb::EMPTY;
        for (m, _) in &self.meshes {
            b = b.union(m.aabb());
        }
        for (a, c, _) in &self.lines {
            b = b.grow(*a).grow(*c);
        }
        b
    }
}

/// A blue (0) to white (1/2) to red (1) colour scale.
pub fn heat_color(v: f64) -> [u8; 3] {
    let v = if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 };
    let (lo, mid, hi) = ([59.0, 76.0, 192.0], [221.0, 221.0, 221.0], [180.0, 4.0, 38.0]);
    let (a, b, t) = if v < 0.5 { (lo, mid, v * 2.0) } else { (mid, hi, v * 2.0 - 1.0) };
    [0, 1, 2].map(|i| (a[i] + (b[i] - a[i]) * t) as u8)
}

/// A camera looking at the scene's centre from a direction given by azimuth
/// and elevation (degrees; y up), with a perspective lens.
#[derive(Clone, Copy, Debug)]
pub struct View {
    pub azimuth: f64,
    pub elevation: f64,
}

impl View {
    /// Front-left three-quarter, front, side, and back-right views.
    pub const SHEET: [View; 4] = [
        View { azimuth: 35.0, elevation: 20.0 },
        View { azimuth: 0.0, elevation: 0.0 },
        View { azimuth: 90.0, elevation: 0.0 },
        View { azimuth: 215.0, elevation: 30.0 },
    ];
}

struct Camera {
    eye: DVec3,
    /// World to camera rotation (rows: right, up, backward).
    rot: DMat3,
    focal: f64,
    width: usize,
    height: usize,
}

impl Camera {
    fn new(view: View, bounds: Aabb, width: usize, height: usize) -> Self {
        let center = bounds.center();
        let radius = (bounds.extent().length() * 0.5).max(1e-9);
        let (az, el) = (view.azimuth.to_radians(), view.elevation.to_radians());
        // Azimuth 0 looks from +z (the front of a PartNet shape) towards -z.
        let dir = DVec3::new(az.sin() * el.cos(), el.sin(), az.cos() * el.cos());
        let fov = 30f64.to_radians();
        let distance = radius / (fov * 0.5).sin();
        let eye = center + dir * distance;
        let back = dir;
        let right = DVec3::Y.cross(back).normalize_or(DVec3::X);
        let up = back.cross(right);
        let rot = DMat3::from_cols(right, up, back).transpose();
        let focal = 0.5 * width.min(height) as f64 / (fov * 0.5).tan();
        Self { eye, rot, focal, width, height }
    }

    /// Pixel coordinates and depth (distance along the view axis).
    fn project(&self, p: DVec3) -> (f64, f64, f64) {
        let c = self.rot * (p - self.eye);
        let depth = -c.z;
        let x = self.width as f64 * 0.5 + self.focal * c.x / depth;
        let y = self.height as f64 * 0.5 - self.focal * c.y / depth;
        (x, y, depth)
    }
}

/// Renders one view at `size` x `size` pixels (supersampled 2x).
pub fn render_view(scene: &Scene, view: View, size: usize) -> RgbImage {
    render_view_in(scene, view, size, scene.bounds())
}

/// Renders one view framed on `bounds` (so that several scenes share a frame).
pub fn render_view_in(scene: &Scene, view: View, size: usize, bounds: Aabb) -> RgbImage {
    const SS: usize = 2;
    let (w, h) = (size * SS, size * SS);
    let cam = Camera::new(view, bounds, w, h);
    let mut depth = vec![f64::INFINITY; w * h];
    let background = [250u8, 250, 250];
    let mut color = vec![background; w * h];
    let light_dirs = [DVec3::new(-0.4, 0.8, 0.6).normalize(), (cam.rot.transpose() * DVec3::Z).normalize()];
    for (mesh, colors) in &scene.meshes {
        for (f, &base) in colors.iter().enumerate().take(mesh.faces.len()) {
            let tri = mesh.triangle(f);
            let n = mesh.face_area_normal(f).normalize_or_zero();
            // Two-sided: soups from PartNet are not consistently oriented.
            let shade = 0.25 + 0.45 * n.dot(light_dirs[0]).abs() + 0.35 * n.dot(light_dirs[1]).abs();
            let c = base.map(|v| (v as f64 * shade).min(255.0) as u8);
            let p = tri.map(|v| cam.project(v));
            if p.iter().any(|q| q.2 <= 1e-9) {
                continue;
            }
            rasterize_triangle(&p, w, h, |i, z| {
                if z < depth[i] {
                    depth[i] = z;
                    color[i] = c;
                }
            });
        }
    }
    // Lines on top of surfaces they are in front of, with a depth bias so
    // that box edges lying on a surface still show.
    let bias = bounds.extent().length() * 0.01;
    for (a, b, c) in &scene.lines {
        let (pa, pb) = (cam.project(*a), cam.project(*b));
        if pa.2 <= 1e-9 || pb.2 <= 1e-9 {
            continue;
        }
        let steps = ((pb.0 - pa.0).abs().max((pb.1 - pa.1).abs()).ceil() as usize).max(1);
        for s in 0..=steps {
            let t = s as f64 / steps as f64;
            let (x, y, z) = (pa.0 + (pb.0 - pa.0) * t, pa.1 + (pb.1 - pa.1) * t, pa.2 + (pb.2 - pa.2) * t);
            for (dx, dy) in [(0i64, 0i64), (1, 0), (0, 1), (1, 1)] {
                let (xi, yi) = (x as i64 + dx, y as i64 + dy);
                if xi < 0 || yi < 0 || xi >= w as i64 || yi >= h as i64 {
                    continue;
                }
                let i = yi as usize * w + xi as usize;
                if z < depth[i] + bias {
                    color[i] = *c;
                }
            }
        }
    }
    // Downsample.
    let mut img = RgbImage::new(size as u32, size as u32);
    for y in 0..size {
        for x in 0..size {
            let mut acc = [0u32; 3];
            for sy in 0..SS {
                for sx in 0..SS {
                    let c = color[(y * SS + sy) * w + x * SS + sx];
                    for k in 0..3 {
                        acc[k] += c[k] as u32;
                    }
                }
            }
            let n = (SS * SS) as u32;
            img.put_pixel(x as u32, y as u32, Rgb([(acc[0] / n) as u8, (acc[1] / n) as u8, (acc[2] / n) as u8]));
        }
    }
    img
}

/// Calls `plot(pixel index, depth)` for the pixels whose centres the
/// projected triangle covers (edge functions, perspective-incorrect depth
/// interpolation, which is fine for a z-buffer of small triangles).
fn rasterize_triangle(p: &[(f64, f64, f64); 3], w: usize, h: usize, mut plot: impl FnMut(usize, f64)) {
    let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    if area.abs() < 1e-12 {
        return;
    }
    let xmin = p.iter().map(|q| q.0).fold(f64::INFINITY, f64::min).floor().max(0.0) as usize;
    let xmax = p.iter().map(|q| q.0).fold(f64::NEG_INFINITY, f64::max).ceil().min(w as f64 - 1.0);
    let ymin = p.iter().map(|q| q.1).fold(f64::INFINITY, f64::min).floor().max(0.0) as usize;
    let ymax = p.iter().map(|q| q.1).fold(f64::NEG_INFINITY, f64::max).ceil().min(h as f64 - 1.0);
    if xmax < 0.0 || ymax < 0.0 {
        return;
    }
    let (xmax, ymax) = (xmax as usize, ymax as usize);
    for y in ymin..=ymax {
        let py = y as f64 + 0.5;
        for x in xmin..=xmax {
            let px = x as f64 + 0.5;
            let e0 = (p[2].0 - p[1].0) * (py - p[1].1) - (p[2].1 - p[1].1) * (px - p[1].0);
            let e1 = (p[0].0 - p[2].0) * (py - p[2].1) - (p[0].1 - p[2].1) * (px - p[2].0);
            let e2 = (p[1].0 - p[0].0) * (py - p[0].1) - (p[1].1 - p[0].1) * (px - p[0].0);
            let (b0, b1, b2) = (e0 / area, e1 / area, e2 / area);
            if b0 >= 0.0 && b1 >= 0.0 && b2 >= 0.0 {
                plot(y * w + x, b0 * p[0].2 + b1 * p[1].2 + b2 * p[2].2);
            }
        }
    }
}

/// Images side by side in rows of `columns`, on a light background.
pub fn sheet(images: &[RgbImage], columns: usize) -> RgbImage {
    let columns = columns.max(1);
    let cw = images.iter().map(|i| i.width()).max().unwrap_or(1);
    let ch = images.iter().map(|i| i.height()).max().unwrap_or(1);
    let rows = images.len().div_ceil(columns).max(1);
    let mut out =
        RgbImage::from_pixel(cw * columns.min(images.len().max(1)) as u32, ch * rows as u32, Rgb([250, 250, 250]));
    for (k, img) in images.iter().enumerate() {
        let (cx, cy) = ((k % columns) as u32 * cw, (k / columns) as u32 * ch);
        image::imageops::overlay(&mut out, img, cx as i64, cy as i64);
        // A thin separator so that views read as panels.
        for y in 0..ch {
            out.put_pixel(cx, cy + y, Rgb([220, 220, 220]));
        }
    }
    out
}

/// Renders the standard four views of a scene as one sheet.
pub fn render_sheet(scene: &Scene, size: usize) -> RgbImage {
    let bounds = scene.bounds();
    let views: Vec<RgbImage> = View::SHEET.iter().map(|v| render_view_in(scene, *v, size, bounds)).collect();
    sheet(&views, 4)
}

/// Writes a PNG atomically.
pub fn write_png(path: &std::path::Path, img: &RgbImage) -> Result<()> {
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .map_err(|e| crate::GeometryError::Format { path: path.display().to_string(), message: e.to_string() })?;
    write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;

    #[test]
    fn renders_parts_in_their_colours_and_boxes_on_top() {
        let mut m = box_mesh(DVec3::new(-1.0, -1.0, -1.0), DVec3::new(0.0, 1.0, 1.0), 0);
        m.append(&box_mesh(DVec3::new(0.0, -1.0, -1.0), DVec3::new(1.0, 1.0, 1.0), 1));
        let mut scene = Scene::default();
        scene.add_mesh_by_part(&m);
        let img = render_view(&scene, View { azimuth: 0.0, elevation: 0.0 }, 64);
        // Seen from the front, the left half is part 0's hue, the right part 1's.
        let left = img.get_pixel(20, 32);
        let right = img.get_pixel(44, 32);
        let hue = |c: &Rgb<u8>, p: [u8; 3]| {
            let s = c.0.map(|v| v as f64);
            let q = p.map(|v| v as f64);
            let ns = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            let nq = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
            (s[0] * q[0] + s[1] * q[1] + s[2] * q[2]) / (ns * nq)
        };
        assert!(hue(left, part_color(0)) > 0.99, "{left:?}");
        assert!(hue(right, part_color(1)) > 0.99, "{right:?}");
        // The corner is background.
        assert_eq!(img.get_pixel(0, 0).0, [250, 250, 250]);
        scene.add_cuboid(&Cuboid::axis_aligned(DVec3::ZERO, DVec3::splat(2.0)), [0, 0, 0]);
        let img = render_sheet(&scene, 48);
        assert_eq!(img.width(), 4 * 48);
        assert!(img.pixels().any(|p| p.0 == [0, 0, 0]), "wireframe is drawn");
    }
}
