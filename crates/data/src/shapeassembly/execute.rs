//! Running a [`Program`] as the reference executor (`ShapeAssembly.py`)
//! does, operation by operation.

use super::{error, Assembly, Face, LeafCuboid, Program, ProgramError, Statement};
use glam::{DMat3, DVec3};
use neuform_geometry::cuboid::Cuboid;

/// Thresholds of the reference executor.
const EPS: f64 = 0.01;
const SMALL_EPS: f64 = 1e-4;
const COS_DIST_THRESH: f64 = 0.9;

impl Program {
    fn assembly(&self, name: &str) -> Option<&Assembly> {
        self.assemblies.iter().find(|a| a.name == name)
    }

    /// Executes the program: its leaf cuboids in the program's frame (y up),
    /// in the order the reference executor gives them (breadth first).
    pub fn execute(&self) -> Result<Vec<LeafCuboid>, ProgramError> {
        let root = &self.assemblies[0];
        let Some(Statement::Cuboid { dims, .. }) = root.statements.first() else {
            return Err(error(format!("assembly {}", root.name), "no bbox"));
        };
        let mut placed_root = Box3::unit("bbox", true);
        placed_root.dims = *dims;
        struct Pending<'a> {
            assembly: &'a Assembly,
            placed: Box3,
            flip: Option<usize>,
            path: Vec<String>,
            mirrored: bool,
        }
        let mut queue = std::collections::VecDeque::from([Pending {
            assembly: root,
            placed: placed_root,
            flip: None,
            path: vec![],
            mirrored: false,
        }]);
        let mut leaves = Vec::new();
        let mut executed = 0usize;
        while let Some(p) = queue.pop_front() {
            executed += 1;
            if executed > 10_000 {
                return Err(error("whole program", "more than 10,000 sub-program executions (a cycle?)"));
            }
            let mut local = Local::run(p.assembly)?;
            if let Some(axis) = p.flip {
                local.flip(axis);
            }
            let rbox = local.cuboids.remove(0);
            // The declared children, in declaration order; bbox is the first statement.
            let declared: Vec<&str> = p
                .assembly
                .statements
                .iter()
                .filter_map(|s| if let Statement::Cuboid { name, .. } = s { Some(name.as_str()) } else { None })
                .collect();
            let mut path = p.path.clone();
            path.push(p.assembly.name.clone());
            let keys: Vec<String> = local.cuboids.iter().map(|c| c.name.clone()).collect();
            for (i, c) in local.cuboids.iter().enumerate() {
                let mut flip = None;
                let mut mirrored = p.mirrored;
                // The child program of a cuboid: its own declaration, or, for a
                // copy, its original's (mirrored for `reflect`).
                let child: Option<&str> = if i + 1 < declared.len() {
                    Some(declared[i + 1])
                } else if let Some(parent) = &c.parent {
                    let pi = keys.iter().position(|k| k == parent).unwrap_or(usize::MAX);
                    let child = declared.get(pi.wrapping_add(1)).copied();
                    if c.parent_axis.is_some() {
                        mirrored = !mirrored;
                        if child.is_some_and(|n| n.starts_with("Program_")) {
                            flip = c.parent_axis;
                        }
                    }
                    child
                } else {
                    None
                };
                let mut c = c.clone();
                c.apply_delta(&p.placed, &rbox);
                match child.filter(|n| n.starts_with("Program_")).and_then(|n| self.assembly(n)) {
                    Some(sub) => {
                        queue.push_back(Pending { assembly: sub, placed: c, flip, path: path.clone(), mirrored })
                    }
                    None => leaves.push(LeafCuboid {
                        cuboid: c.to_cuboid(),
                        path: {
                            let mut p = path.clone();
                            p.push(c.name.clone());
                            p
                        },
                        copy_of: c.parent.clone(),
                        mirrored,
                    }),
                }
            }
        }
        Ok(leaves)
    }
}

/// A point in a cuboid's unit frame ([0, 1]^3), as the reference's `AttPoint`.
#[derive(Clone, Copy, Debug)]
struct AttPoint {
    cuboid: usize,
    at: DVec3,
}

/// An attachment a cuboid already has: its point, where it was put, and the other cuboid.
#[derive(Clone, Copy, Debug)]
struct Attachment {
    point: AttPoint,
    target: DVec3,
    other: usize,
}

/// A cuboid during execution: dimensions, centre and its three face normals
/// (right, top, front), which a mirrored sub-program may turn into a
/// left-handed frame.
#[derive(Clone, Debug)]
struct Box3 {
    name: String,
    dims: DVec3,
    pos: DVec3,
    axes: [DVec3; 3],
    aligned: bool,
    attachments: Vec<Attachment>,
    moves: Vec<Attachment>,
    parent: Option<String>,
    parent_axis: Option<usize>,
}

#[derive(Clone, Copy)]
enum Dim {
    Height,
    Width,
    Length,
}

impl Dim {
    /// The local axis each dimension name stands for.
    fn axis(self) -> usize {
        match self {
            Dim::Length => 0,
            Dim::Height => 1,
            Dim::Width => 2,
        }
    }
}

impl Box3 {
    fn unit(name: &str, aligned: bool) -> Self {
        Box3 {
            name: name.to_string(),
            dims: DVec3::ONE,
            pos: DVec3::ZERO,
            axes: [DVec3::X, DVec3::Y, DVec3::Z],
            aligned,
            attachments: Vec::new(),
            moves: Vec::new(),
            parent: None,
            parent_axis: None,
        }
    }

    fn frame(&self) -> DMat3 {
        DMat3::from_cols(self.axes[0], self.axes[1], self.axes[2])
    }

    fn point(&self, at: DVec3) -> DVec3 {
        self.frame() * ((at - DVec3::splat(0.5)) * self.dims) + self.pos
    }

    /// The unit-frame coordinates of a world point (clamped to [0, 1] when asked).
    fn relative(&self, p: DVec3, clamp: bool) -> DVec3 {
        let o = self.point(DVec3::ZERO);
        let a = DMat3::from_cols(self.axes[0] * self.dims.x, self.axes[1] * self.dims.y, self.axes[2] * self.dims.z);
        let r = a.inverse() * (p - o);
        if clamp {
            r.clamp(DVec3::ZERO, DVec3::ONE)
        } else {
            r
        }
    }

    fn corners(&self) -> [DVec3; 8] {
        let mut out = [DVec3::ZERO; 8];
        for (k, o) in out.iter_mut().enumerate() {
            *o = self.point(DVec3::new((k & 1) as f64, ((k >> 1) & 1) as f64, ((k >> 2) & 1) as f64));
        }
        out
    }

    fn rotate(&mut self, r: DMat3) {
        for a in &mut self.axes {
            *a = r * *a;
        }
    }

    fn increase(&mut self, dim: Dim, by: f64) {
        self.dims[dim.axis()] += by;
    }

    /// How a unit-frame point moves when the dimension grows by one.
    fn change_vector(&self, at: DVec3, dim: Dim) -> DVec3 {
        let k = dim.axis();
        (at[k] - 0.5) * self.axes[k]
    }

    /// The reference's `flipCuboid`: mirror the position and negate the mirrored normals.
    fn flip(&mut self, axis: usize) {
        let mut t = DVec3::ONE;
        t[axis] = -1.0;
        self.pos *= t;
        for a in &mut self.axes {
            *a = -(t * *a);
        }
    }

    /// Places a cuboid of a sub-program (executed in the frame of `local`, its
    /// declared bounding box) into `placed`, the cuboid that stands for it.
    fn apply_delta(&mut self, placed: &Box3, local: &Box3) {
        let r = placed.frame();
        self.dims *= placed.dims / local.dims;
        self.pos = r * self.pos + (placed.pos - local.pos);
        self.rotate(r);
    }

    fn to_cuboid(&self) -> Cuboid {
        let x = self.axes[0].normalize_or_zero();
        let y = self.axes[1].normalize_or_zero();
        // A mirrored frame is the same box: keep the rotation proper.
        let z = x.cross(y);
        Cuboid { center: self.pos, size: self.dims.abs(), rotation: DMat3::from_cols(x, y, z) }
    }
}

/// Rodrigues' rotation about `axis` (unit) by `angle`.
fn rotation(angle: f64, axis: DVec3) -> DMat3 {
    DMat3::from_axis_angle(axis, angle)
}

/// The reference's `findMinRotation`: the rotation taking `cur`'s direction to `target`'s.
fn min_rotation(cur: DVec3, target: DVec3) -> DMat3 {
    let (nc, nt) = (cur.normalize(), target.normalize());
    let normal = nc.cross(nt);
    if normal.length() == 0.0 {
        // Co-linear: a half turn about a perpendicular, chosen as the reference does.
        let rx = DMat3::from_cols(DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, -1.0, 0.0));
        let ry = DMat3::from_cols(DVec3::new(0.0, 0.0, -1.0), DVec3::new(0.0, 1.0, 0.0), DVec3::new(1.0, 0.0, 0.0));
        let rz = DMat3::from_cols(DVec3::new(0.0, 1.0, 0.0), DVec3::new(-1.0, 0.0, 0.0), DVec3::new(0.0, 0.0, 1.0));
        let c = if (rx * nc).dot(nc) != 0.0 {
            rx * nc
        } else if (ry * nc).dot(nc) != 0.0 {
            ry * cur
        } else {
            rz * nc
        };
        if c.length() == 0.0 {
            return DMat3::IDENTITY;
        }
        return rotation(std::f64::consts::PI, c.normalize());
    }
    let angle = nc.dot(nt).clamp(-1.0, 1.0).acos();
    if angle == 0.0 {
        return DMat3::IDENTITY;
    }
    rotation(angle, normal.normalize())
}

/// The positive root of `a t^2 + b t + c = 0` as the reference takes it, and whether the discriminant is positive.
fn positive_root(a: f64, b: f64, c: f64) -> (f64, bool) {
    let disc = b * b - 4.0 * a * c;
    ((-b + disc.sqrt()) / (2.0 * a + 1e-8), disc > 0.0)
}

/// One assembly executed in its own frame.
struct Local {
    /// `bbox` first, then every cuboid in creation order.
    cuboids: Vec<Box3>,
}

impl Local {
    fn run(a: &Assembly) -> Result<Local, ProgramError> {
        let mut local = Local { cuboids: vec![Box3::unit("bbox", true)] };
        for (k, s) in a.statements.iter().enumerate() {
            local.statement(s).map_err(|m| error(format!("assembly {}, statement {}", a.name, k + 1), m))?;
            if local.cuboids.iter().any(|c| !(c.pos.is_finite() && c.dims.is_finite())) {
                return Err(error(
                    format!("assembly {}, statement {}", a.name, k + 1),
                    "the cuboids became degenerate (not finite)",
                ));
            }
        }
        Ok(local)
    }

    fn index(&self, name: &str) -> Result<usize, String> {
        self.cuboids.iter().position(|c| c.name == name).ok_or_else(|| format!("no cuboid named {name:?}"))
    }

    fn statement(&mut self, s: &Statement) -> Result<(), String> {
        match s {
            Statement::Cuboid { name, dims, aligned } => {
                self.declare(name, *dims, *aligned);
                Ok(())
            }
            Statement::Attach { moved, to, at, on } => {
                let (a, b) = (self.index(moved)?, self.index(to)?);
                self.attach(a, b, *at, *on)
            }
            Statement::Squeeze { moved, first, second, face, u, v } => {
                let (a, b, c) = (self.index(moved)?, self.index(first)?, self.index(second)?);
                let (at1, on1) = squeeze_points(*face, *u, *v, b == 0);
                let (at2, on2) = squeeze_points(face.opposite(), *u, *v, c == 0);
                self.attach(a, b, at1, on1)?;
                self.attach(a, c, at2, on2)
            }
            Statement::Reflect { part, axis } => self.reflect(self.index(part)?, *axis),
            Statement::Translate { part, axis, copies, distance } => {
                self.translate(self.index(part)?, *axis, *copies, *distance)
            }
        }
    }

    /// The reference's `executeCuboid`: a name seen before only gets new dimensions.
    fn declare(&mut self, name: &str, dims: DVec3, aligned: bool) -> usize {
        if let Some(i) = self.cuboids.iter().position(|c| c.name == name) {
            self.cuboids[i].dims = dims;
            return i;
        }
        let mut c = Box3::unit(name, aligned);
        c.dims = dims;
        self.cuboids.push(c);
        self.cuboids.len() - 1
    }

    fn pos(&self, p: AttPoint) -> DVec3 {
        self.cuboids[p.cuboid].point(p.at)
    }

    fn change_vector(&self, p: AttPoint, dim: Dim) -> DVec3 {
        self.cuboids[p.cuboid].change_vector(p.at, dim)
    }

    fn attach(&mut self, a: usize, b: usize, at: DVec3, on: DVec3) -> Result<(), String> {
        if a == 0 {
            return Err("the bbox cannot be moved".into());
        }
        let target_point = AttPoint { cuboid: b, at: on };
        let target = self.pos(target_point);
        self.cuboids[b].attachments.push(Attachment { point: target_point, target, other: a });
        let point = AttPoint { cuboid: a, at };
        let prev = self.cuboids[a].attachments.clone();
        if self.cuboids[a].aligned {
            if prev.is_empty() {
                self.first_attach(point, target);
            } else {
                self.aligned_attach(point, target_point);
            }
        } else {
            match prev.len() {
                0 => self.first_attach(point, target),
                1 => self.second_attach(point, target, prev[0]),
                _ => {
                    if colinear(&prev) {
                        self.orient(point, target, &prev);
                    }
                    self.maybe_scale(point, target, &prev);
                }
            }
        }
        let att = Attachment { point, target, other: b };
        self.cuboids[a].attachments.push(att);
        self.cuboids[a].moves.push(att);
        Ok(())
    }

    fn translate_by(&mut self, c: usize, d: DVec3) {
        self.cuboids[c].pos += d;
    }

    fn first_attach(&mut self, p: AttPoint, target: DVec3) {
        let d = target - self.pos(p);
        self.translate_by(p.cuboid, d);
    }

    /// A free cuboid's second attachment: stretch the dimension whose growth
    /// brings the point to the right distance from the first attachment
    /// (the smallest change), then turn the cuboid about the first point.
    fn second_attach(&mut self, p: AttPoint, target: DVec3, first: Attachment) {
        let (a, b, c) = (first.target, self.pos(p), target);
        if (b - c).length() < SMALL_EPS {
            return;
        }
        let dist = (c - a).length();
        let mut best: Option<(Dim, f64)> = None;
        for dim in [Dim::Height, Dim::Width, Dim::Length] {
            let nsf = self.change_vector(p, dim);
            let psf = self.change_vector(first.point, dim);
            if nsf.abs().element_sum() + psf.abs().element_sum() < SMALL_EPS {
                continue;
            }
            let (cn, dn) = (b - a, nsf - psf);
            let (sf, real) = positive_root(dn.length_squared(), 2.0 * cn.dot(dn), cn.length_squared() - dist * dist);
            if real && sf.abs() < best.map_or(1e8, |(_, s)| s.abs()) {
                best = Some((dim, sf));
            }
        }
        match best {
            Some((dim, sf)) => self.cuboids[p.cuboid].increase(dim, sf),
            None => {
                let all = |q: AttPoint| {
                    self.change_vector(q, Dim::Height)
                        + self.change_vector(q, Dim::Length)
                        + self.change_vector(q, Dim::Width)
                };
                let (cn, dn) = (b - a, all(p) - all(first.point));
                let (sf, real) =
                    positive_root(dn.length_squared(), 2.0 * cn.dot(dn), cn.length_squared() - dist * dist);
                if !sf.is_nan() && real {
                    for dim in [Dim::Height, Dim::Length, Dim::Width] {
                        self.cuboids[p.cuboid].increase(dim, sf);
                    }
                }
            }
        }
        let d = first.target - self.pos(first.point);
        self.translate_by(p.cuboid, d);
        let nb = self.pos(p) - first.target;
        let nc = c - first.target;
        if nb.length() == 0.0 || nc.length() == 0.0 || (nb - nc).length() < SMALL_EPS {
            return;
        }
        self.cuboids[p.cuboid].rotate(min_rotation(nb, nc));
        let d = first.target - self.pos(first.point);
        self.translate_by(p.cuboid, d);
    }

    /// The reference's `doOrient`: turn about the axis through the first two
    /// attachments so that the point comes to the target's side.
    fn orient(&mut self, p: AttPoint, target: DVec3, prev: &[Attachment]) {
        let (a0, a1) = (prev[0].target, prev[1].target);
        let (b, c) = (self.pos(p), target);
        let axis = (a0 - a1) / ((a0 - a1).length() + 1e-8);
        let aa = axis.dot(axis) + 1e-8;
        let c_p = c + (axis.dot(b) - axis.dot(c)) / aa * axis;
        let a_p = a0 + (axis.dot(b) - axis.dot(a0)) / aa * axis;
        let fn_ = b - a_p;
        let noc = c_p - a_p;
        let (sf, _) = positive_root(fn_.dot(fn_), 2.0 * (b - a_p).dot(fn_), (b - a_p).dot(b - a_p) - noc.dot(noc));
        if sf.is_nan() {
            return;
        }
        let nob = b + sf * fn_ - a_p;
        if nob.length() == 0.0 || noc.length() == 0.0 || (nob - noc).length() < EPS {
            return;
        }
        let nb = nob / (nob.length() + 1e-8);
        let nc = noc / (noc.length() + 1e-8);
        let angle = nb.dot(nc).clamp(-1.0, 1.0).acos();
        let Some(unit) = axis.try_normalize() else { return };
        let mut r = rotation(angle, unit);
        if (r * nb - nc).length() > EPS {
            r = rotation(angle, -unit);
        }
        self.cuboids[p.cuboid].rotate(r);
        let d = a0 - self.pos(prev[0].point);
        self.translate_by(p.cuboid, d);
    }

    /// The reference's `maybeScale`: grow the dimension whose growth moves the
    /// point towards the target (if every earlier attachment moves alike).
    fn maybe_scale(&mut self, p: AttPoint, target: DVec3, prev: &[Attachment]) {
        let (b, c) = (self.pos(p), target);
        let t_dir = c - b;
        if t_dir.length() < EPS {
            return;
        }
        let nt = t_dir / (t_dir.length() + 1e-8);
        let mut best = None;
        for dim in [Dim::Height, Dim::Width, Dim::Length] {
            let cv = self.change_vector(prev[0].point, dim);
            if prev.iter().any(|q| (cv - self.change_vector(q.point, dim)).length() > EPS) {
                continue;
            }
            let sf = self.change_vector(p, dim);
            let nsf = sf / (sf.length() + 1e-8);
            // The reference never raises its threshold, so the last dimension over it wins.
            if nt.dot(nsf) > COS_DIST_THRESH {
                best = Some(dim);
            }
        }
        let Some(dim) = best else { return };
        let axis = self.change_vector(p, dim);
        let paxis = self.change_vector(prev[0].point, dim);
        let d = 1.0 / ((axis - paxis).length() + 1e-8);
        let naxis = axis / (axis.length() + 1e-8);
        let t = (naxis.dot(b) - naxis.dot(c)) / (naxis.dot(naxis) + 1e-8);
        let c_p = c + t * naxis;
        let c_g = c - (c_p - b);
        let sf = (c_g - b).length();
        self.cuboids[p.cuboid].increase(dim, sf * d);
        let d = prev[0].target - self.pos(prev[0].point);
        self.translate_by(p.cuboid, d);
    }

    /// The reference's `aligned_attach`: an aligned cuboid already attached
    /// grows along its axes towards the nearest point of the other cuboid,
    /// its opposite side kept in place.
    fn aligned_attach(&mut self, p: AttPoint, other: AttPoint) {
        let (ai, bi) = (p.cuboid, other.cuboid);
        let Some((b, c)) = closest_points(&self.cuboids[ai], &self.cuboids[bi]) else { return };
        let mv = self.cuboids[ai].dims.max_element().max(self.cuboids[bi].dims.max_element());
        if (b - c).length() < mv * 0.05 {
            return;
        }
        let rp = self.cuboids[ai].relative(b, true);
        let n_ap = AttPoint { cuboid: ai, at: rp };
        let o_ap = AttPoint { cuboid: ai, at: DVec3::ONE - rp };
        let ppos = self.pos(o_ap);
        let growth = |dim: Dim| {
            let k = dim.axis();
            let cv = self.change_vector(n_ap, dim)[k];
            if cv != 0.0 {
                (c[k] - b[k]) / (2.0 * cv)
            } else {
                0.0
            }
        };
        let (dl, dh, dw) = (growth(Dim::Length), growth(Dim::Height), growth(Dim::Width));
        for (dim, g) in [(Dim::Length, dl), (Dim::Height, dh), (Dim::Width, dw)] {
            if g > 0.0 {
                self.cuboids[ai].increase(dim, g);
            }
        }
        let d = ppos - self.pos(o_ap);
        self.translate_by(ai, d);
    }

    fn copy_of(&mut self, c: usize) -> usize {
        let name = format!("cube{}", self.cuboids.len() - 1);
        let (dims, aligned) = (self.cuboids[c].dims, self.cuboids[c].aligned);
        let k = self.declare(&name, dims, aligned);
        self.cuboids[k].parent = Some(self.cuboids[c].name.clone());
        k
    }

    fn reflect(&mut self, c: usize, axis: usize) -> Result<(), String> {
        if c == 0 {
            return Err("the bbox cannot be reflected".into());
        }
        let dir = self.cuboids[0].axes[axis];
        let centre = self.cuboids[0].pos;
        let k = self.copy_of(c);
        self.cuboids[k].parent_axis = Some(axis);
        for att in self.cuboids[c].moves.clone() {
            let mut at = att.point.at;
            at[axis] = 1.0 - at[axis];
            let cpt = self.pos(att.point);
            let d = dir / dir.length();
            let rpt = cpt - 2.0 * d * d.dot(cpt - centre);
            let on = self.cuboids[att.other].relative(rpt, true);
            self.attach(k, att.other, at, on)?;
        }
        Ok(())
    }

    fn translate(&mut self, c: usize, axis: usize, copies: usize, distance: f64) -> Result<(), String> {
        if c == 0 {
            return Err("the bbox cannot be translated".into());
        }
        let dir = self.cuboids[0].axes[axis];
        let step = self.cuboids[0].dims[axis] * distance / copies as f64;
        for i in 1..=copies {
            let k = self.copy_of(c);
            for att in self.cuboids[c].moves.clone() {
                let rpt = self.pos(att.point) + dir * step * i as f64;
                let on = self.cuboids[att.other].relative(rpt, true);
                self.attach(k, att.other, att.point.at, on)?;
            }
        }
        Ok(())
    }

    fn flip(&mut self, axis: usize) {
        for c in self.cuboids.iter_mut().skip(1) {
            c.flip(axis);
        }
    }
}

/// Whether every earlier attachment point lies on the line of the first two.
fn colinear(prev: &[Attachment]) -> bool {
    if prev.len() == 2 {
        return true;
    }
    let o = prev[0].target;
    let l = prev[1].target - o;
    prev[2..].iter().all(|q| (q.target - o).cross(l).length() <= EPS)
}

/// The squeeze's attachment: `face`'s centre on the moved cuboid, and the
/// point at (u, v) of the facing side of the other one (the bounding box is
/// met from inside, so its own side of that face).
fn squeeze_points(face: Face, u: f64, v: f64, other_is_bbox: bool) -> (DVec3, DVec3) {
    let (at, k, val) = face.position();
    let mut on = DVec3::ZERO;
    let mut q = [u, v].into_iter();
    for i in 0..3 {
        on[i] = if i == k {
            if other_is_bbox {
                1.0 - val
            } else {
                val
            }
        } else {
            q.next().unwrap_or(0.0)
        };
    }
    (at, on)
}

/// The reference's `getClosestPoints`: none when a corner of either lies in
/// the other; else the closest pair of a 10 x 10 x 10 lattice in each.
fn closest_points(a: &Box3, b: &Box3) -> Option<(DVec3, DVec3)> {
    let inside = |p: DVec3, c: &Box3| {
        let r = c.relative(p, false);
        r.min_element() >= 0.0 && r.max_element() <= 1.0
    };
    if a.corners().iter().any(|&p| inside(p, b)) || b.corners().iter().any(|&p| inside(p, a)) {
        return None;
    }
    let lattice = |c: &Box3| -> Vec<DVec3> {
        let x = c.axes[0] / (c.axes[0].length() + 1e-8);
        let y = c.axes[1] / (c.axes[1].length() + 1e-8);
        let r = DMat3::from_cols(x, y, x.cross(y));
        let mut pts = Vec::with_capacity(1000);
        for i in 0..10 {
            for j in 0..10 {
                for k in 0..10 {
                    let u = DVec3::new(k as f64, j as f64, i as f64) / 9.0;
                    pts.push(r * ((u - DVec3::splat(0.5)) * c.dims) + c.pos);
                }
            }
        }
        pts
    };
    let (pa, pb) = (lattice(a), lattice(b));
    let mut best = (f64::INFINITY, DVec3::ZERO, DVec3::ZERO);
    for &p in &pa {
        let (d, q) = pb.iter().map(|&q| ((p - q).length_squared(), q)).fold((f64::INFINITY, DVec3::ZERO), |m, c| {
            if c.0 < m.0 {
                c
            } else {
                m
            }
        });
        if d < best.0 {
            best = (d, p, q);
        }
    }
    Some((best.1, best.2))
}
