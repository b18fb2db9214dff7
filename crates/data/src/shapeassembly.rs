//! A ShapeAssembly executor: hierarchical cuboid programs (Jones et al.,
//! "ShapeAssembly: Learning to Generate Programs for 3D Shape Structure
//! Synthesis", SIGGRAPH Asia 2020) to leaf cuboids with their place in the
//! hierarchy.
//!
//! The programs (`../shared/shapeassembly/`, derived from PartNet's
//! annotations) are real part *layouts*: thousands of chairs and tables
//! whose proportions and arrangements the procedural generator never makes.
//! No crate executes them, so this is our own; the authors' Python executor
//! (`ShapeAssembly.py`) is the reference for the semantics, which are
//! followed here operation by operation, including their numerical
//! thresholds, so that the cuboids come out as theirs do:
//!
//! - `bbox = Cuboid(l, h, w, aligned)` opens a program: its bounding box, at
//!   the origin, axis-aligned, never moved.
//! - `name = Cuboid(l, h, w, aligned)` declares a unit cube scaled to
//!   (length x, height y, width z); a name starting with `Program_` is a
//!   sub-program, executed in its own frame and placed into this cuboid.
//! - `attach(a, b, x1, y1, z1, x2, y2, z2)` moves `a` so that its local point
//!   (x1, y1, z1) (in [0, 1]^3) lies on `b`'s (x2, y2, z2). Its first
//!   attachment translates; a second one of a free cuboid stretches one of
//!   its dimensions and turns it (so a leg attached at both ends spans the
//!   gap); later ones re-orient it about the axis of two earlier points and
//!   scale it; an aligned cuboid only grows along its axes towards the
//!   nearest point of the other cuboid.
//! - `squeeze(a, b, c, face, u, v)`: `a` between `b` and `c`, its `face`
//!   on one and the opposite face on the other, at (u, v) of those faces.
//! - `reflect(a, axis)`: a mirror copy of `a` across the bounding box's
//!   centre plane, attached as `a` was.
//! - `translate(a, axis, n, d)`: `n` copies of `a`, spaced along the axis by
//!   `d` times the bounding box's extent divided by `n`.
//!
//! Children of a reflected sub-program are mirrored (the whole sub-program
//! is flipped); a placed sub-program's cuboids are scaled by the ratio of
//! its placed to its declared bounding box, rotated into it and moved with
//! its centre.

use glam::{DMat3, DVec3};
use neuform_geometry::cuboid::Cuboid;

/// Thresholds of the reference executor.
const EPS: f64 = 0.01;
const SMALL_EPS: f64 = 1e-4;
const COS_DIST_THRESH: f64 = 0.9;

/// An error in a program's text or structure, naming the line.
#[derive(Debug, thiserror::Error)]
#[error("ShapeAssembly program, {context}: {message}")]
pub struct ProgramError {
    pub context: String,
    pub message: String,
}

fn error(context: impl Into<String>, message: impl Into<String>) -> ProgramError {
    ProgramError { context: context.into(), message: message.into() }
}

/// One statement of a program.
#[derive(Clone, Debug, PartialEq)]
pub enum Statement {
    Cuboid { name: String, dims: DVec3, aligned: bool },
    Attach { moved: String, to: String, at: DVec3, on: DVec3 },
    Squeeze { moved: String, first: String, second: String, face: Face, u: f64, v: f64 },
    Reflect { part: String, axis: usize },
    Translate { part: String, axis: usize, copies: usize, distance: f64 },
}

/// A face of a cuboid, by the names the language uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Right,
    Left,
    Top,
    Bottom,
    Front,
    Back,
}

impl Face {
    fn parse(s: &str) -> Option<Face> {
        Some(match s {
            "right" => Face::Right,
            "left" => Face::Left,
            "top" => Face::Top,
            "bot" => Face::Bottom,
            "front" => Face::Front,
            "back" => Face::Back,
            _ => return None,
        })
    }

    fn opposite(self) -> Face {
        match self {
            Face::Right => Face::Left,
            Face::Left => Face::Right,
            Face::Top => Face::Bottom,
            Face::Bottom => Face::Top,
            Face::Front => Face::Back,
            Face::Back => Face::Front,
        }
    }

    /// The face's centre in the cuboid's unit frame, its axis, and the
    /// coordinate along that axis where it meets another cuboid.
    fn position(self) -> (DVec3, usize, f64) {
        match self {
            Face::Right => (DVec3::new(1.0, 0.5, 0.5), 0, 0.0),
            Face::Left => (DVec3::new(0.0, 0.5, 0.5), 0, 1.0),
            Face::Top => (DVec3::new(0.5, 1.0, 0.5), 1, 0.0),
            Face::Bottom => (DVec3::new(0.5, 0.0, 0.5), 1, 1.0),
            Face::Front => (DVec3::new(0.5, 0.5, 1.0), 2, 0.0),
            Face::Back => (DVec3::new(0.5, 0.5, 0.0), 2, 1.0),
        }
    }
}

/// One `Assembly` block: its name and statements (the first is its `bbox`).
#[derive(Clone, Debug, PartialEq)]
pub struct Assembly {
    pub name: String,
    pub statements: Vec<Statement>,
}

/// A whole program: its assemblies, the first being the root.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub assemblies: Vec<Assembly>,
}

/// A leaf cuboid of an executed program.
#[derive(Clone, Debug, PartialEq)]
pub struct LeafCuboid {
    pub cuboid: Cuboid,
    /// The assemblies from the root down to the one that declared it, then
    /// its own name there (copies made by `reflect` and `translate` are
    /// named as the language names them, `cube<k>`).
    pub path: Vec<String>,
    /// The name of the cuboid it is a copy of (by `reflect` or `translate`), if any.
    pub copy_of: Option<String>,
    /// Whether the copy (or an ancestor) was mirrored by `reflect`.
    pub mirrored: bool,
}

fn parse_axis(s: &str) -> Option<usize> {
    match s {
        "X" => Some(0),
        "Y" => Some(1),
        "Z" => Some(2),
        _ => None,
    }
}

impl Program {
    /// Parses a program's text.
    pub fn parse(text: &str) -> Result<Program, ProgramError> {
        let mut assemblies: Vec<Assembly> = Vec::new();
        let mut current: Option<Assembly> = None;
        for (n, raw) in text.lines().enumerate() {
            let line = raw.trim();
            let ctx = || format!("line {}: {line:?}", n + 1);
            if line.is_empty() {
                continue;
            }
            if let Some(rest) = line.strip_prefix("Assembly ") {
                if current.is_some() {
                    return Err(error(ctx(), "an Assembly inside another (missing `}`)"));
                }
                let name = rest.trim_end_matches('{').trim();
                if name.is_empty() {
                    return Err(error(ctx(), "an Assembly without a name"));
                }
                current = Some(Assembly { name: name.to_string(), statements: Vec::new() });
                continue;
            }
            if line == "}" {
                let a = current.take().ok_or_else(|| error(ctx(), "`}` outside an Assembly"))?;
                if !matches!(a.statements.first(), Some(Statement::Cuboid { name, .. }) if name == "bbox") {
                    return Err(error(ctx(), format!("assembly {} does not begin with its bbox", a.name)));
                }
                assemblies.push(a);
                continue;
            }
            let a = current.as_mut().ok_or_else(|| error(ctx(), "a statement outside an Assembly"))?;
            a.statements.push(parse_statement(line).map_err(|m| error(ctx(), m))?);
        }
        if current.is_some() {
            return Err(error("end of text", "the last Assembly is not closed"));
        }
        if assemblies.is_empty() {
            return Err(error("whole text", "no Assembly"));
        }
        let names: Vec<&str> = assemblies.iter().map(|a| a.name.as_str()).collect();
        for a in &assemblies {
            for s in &a.statements {
                if let Statement::Cuboid { name, .. } = s {
                    if name.starts_with("Program_") && !names.contains(&name.as_str()) {
                        return Err(error(
                            format!("assembly {}", a.name),
                            format!("{name} is declared but has no Assembly"),
                        ));
                    }
                }
            }
        }
        Ok(Program { assemblies })
    }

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

fn parse_statement(line: &str) -> Result<Statement, String> {
    let open = line.find('(').ok_or("no `(`")?;
    let close = line.rfind(')').ok_or("no `)`")?;
    if close < open {
        return Err("`)` before `(`".into());
    }
    let args: Vec<&str> = line[open + 1..close].split(',').map(str::trim).collect();
    let head = line[..open].trim();
    let num = |i: usize| -> Result<f64, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        let v: f64 = s.parse().map_err(|_| format!("argument {} ({s:?}) is not a number", i + 1))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("argument {} is not finite", i + 1))
        }
    };
    let name = |i: usize| -> Result<String, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        if s.is_empty() || !s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!("argument {} ({s:?}) is not a cuboid name", i + 1));
        }
        Ok(s.to_string())
    };
    let count = |n: usize| -> Result<(), String> {
        if args.len() == n {
            Ok(())
        } else {
            Err(format!("{} arguments, expected {n}", args.len()))
        }
    };
    let axis = |i: usize| -> Result<usize, String> {
        let s = args.get(i).ok_or_else(|| format!("argument {} is missing", i + 1))?;
        parse_axis(s).ok_or_else(|| format!("axis {s:?}: expected X, Y or Z"))
    };
    if let Some((lhs, rhs)) = head.split_once('=') {
        if rhs.trim() != "Cuboid" {
            return Err(format!("unknown constructor {:?}", rhs.trim()));
        }
        let name = lhs.trim().to_string();
        if name.is_empty() {
            return Err("a Cuboid without a name".into());
        }
        if args.len() != 3 && args.len() != 4 {
            return Err(format!("{} arguments, expected 3 or 4", args.len()));
        }
        let dims = DVec3::new(num(0)?, num(1)?, num(2)?);
        if dims.min_element() <= 0.0 {
            return Err(format!("dimensions {dims} must be positive"));
        }
        let aligned = match args.get(3) {
            None | Some(&"False") => false,
            Some(&"True") => true,
            Some(s) => return Err(format!("aligned flag {s:?}: expected True or False")),
        };
        return Ok(Statement::Cuboid { name, dims, aligned });
    }
    match head {
        "attach" => {
            count(8)?;
            Ok(Statement::Attach {
                moved: name(0)?,
                to: name(1)?,
                at: DVec3::new(num(2)?, num(3)?, num(4)?),
                on: DVec3::new(num(5)?, num(6)?, num(7)?),
            })
        }
        "squeeze" => {
            count(6)?;
            let face = Face::parse(args[3]).ok_or_else(|| format!("face {:?}", args[3]))?;
            Ok(Statement::Squeeze { moved: name(0)?, first: name(1)?, second: name(2)?, face, u: num(4)?, v: num(5)? })
        }
        "reflect" => {
            count(2)?;
            Ok(Statement::Reflect { part: name(0)?, axis: axis(1)? })
        }
        "translate" => {
            count(4)?;
            let copies: usize = args[2].parse().map_err(|_| format!("copies {:?} is not a count", args[2]))?;
            if copies == 0 || copies > 64 {
                return Err(format!("{copies} copies (1 to 64 allowed)"));
            }
            Ok(Statement::Translate { part: name(0)?, axis: axis(1)?, copies, distance: num(3)? })
        }
        other => Err(format!("unknown statement {other:?}")),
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

/// The program files (`<annotation id>.txt`) in `dir`, sorted.
pub fn list_programs(dir: &std::path::Path) -> std::io::Result<Vec<std::path::PathBuf>> {
    let mut out: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str) -> Vec<LeafCuboid> {
        Program::parse(text).unwrap().execute().unwrap()
    }

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-6
    }

    /// The world extent of a cuboid along the world axes (its corners' box).
    fn extent(c: &Cuboid) -> (DVec3, DVec3) {
        c.corners().iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
    }

    #[test]
    fn one_attach_translates() {
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(1.0, 2.0, 1.0, True)
            cube0 = Cuboid(0.2, 0.4, 0.2, True)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5)
        }");
        assert_eq!(leaves.len(), 1);
        let c = &leaves[0].cuboid;
        // Its bottom centre on the bbox's bottom centre (0, -1, 0).
        assert!(close(c.center, DVec3::new(0.0, -0.8, 0.0)), "{}", c.center);
        assert!(close(c.size, DVec3::new(0.2, 0.4, 0.2)));
        assert_eq!(leaves[0].path, ["Program_0", "cube0"]);
    }

    #[test]
    fn a_second_attach_stretches_and_then_orients_a_free_cuboid() {
        // Top to the bbox's top centre, bottom to its bottom centre: the leg
        // grows from 0.5 to the full height 2 (hand-solved: the quadratic's
        // root is 1.5 along the height, none along the others).
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(2.0, 2.0, 2.0, True)
            cube0 = Cuboid(0.1, 0.5, 0.1, False)
            attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5)
        }");
        let c = &leaves[0].cuboid;
        assert!(close(c.center, DVec3::ZERO) && close(c.size, DVec3::new(0.1, 2.0, 0.1)), "{c:?}");
        // Bottom to the bbox's bottom edge at x = 1: stretched to sqrt(5) and
        // turned, its ends on (0, 1, 0) and (1, -1, 0).
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(2.0, 2.0, 2.0, True)
            cube0 = Cuboid(0.1, 1.0, 0.1, False)
            attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 1.0, 0.0, 0.5)
        }");
        let c = &leaves[0].cuboid;
        assert!((c.size.y - 5f64.sqrt()).abs() < 1e-6 && close(c.center, DVec3::new(0.5, 0.0, 0.0)), "{c:?}");
        let top = c.local_to_world(DVec3::new(0.0, c.size.y / 2.0, 0.0));
        let bottom = c.local_to_world(DVec3::new(0.0, -c.size.y / 2.0, 0.0));
        assert!(close(top, DVec3::new(0.0, 1.0, 0.0)) && close(bottom, DVec3::new(1.0, -1.0, 0.0)), "{top} {bottom}");
    }

    #[test]
    fn squeeze_spans_between_two_cuboids() {
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(1.0, 1.0, 1.0, True)
            cube0 = Cuboid(1.0, 0.2, 1.0, True)
            cube1 = Cuboid(0.1, 0.3, 0.1, False)
            attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
            squeeze(cube1, bbox, cube0, bot, 0.25, 0.75)
        }");
        // cube0 fills the top 0.2; cube1 stands on the floor at (u, v) of the
        // bbox's bottom and reaches cube0's underside at (u, v) of its bottom.
        let c = &leaves[1].cuboid;
        let (lo, hi) = extent(c);
        assert!((lo.y + 0.5).abs() < 1e-6 && (hi.y - 0.3).abs() < 1e-6, "{lo} {hi}");
        assert!(close(DVec3::new(c.center.x, 0.0, c.center.z), DVec3::new(-0.25, 0.0, 0.25)), "{}", c.center);
    }

    #[test]
    fn reflect_and_translate_make_copies() {
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(1.0, 1.0, 1.0, True)
            cube0 = Cuboid(0.1, 0.1, 0.1, True)
            attach(cube0, bbox, 0.0, 0.0, 0.5, 0.0, 0.0, 0.5)
            reflect(cube0, X)
            translate(cube0, Z, 2, 0.4)
        }");
        let centres: Vec<DVec3> = leaves.iter().map(|l| l.cuboid.center).collect();
        // cube0 in the left bottom corner's middle; its mirror image on the
        // right; two copies 0.2 and 0.4 further along z (clamped inside the bbox).
        assert!(close(centres[0], DVec3::new(-0.45, -0.45, 0.0)), "{centres:?}");
        assert!(close(centres[1], DVec3::new(0.45, -0.45, 0.0)), "{centres:?}");
        assert!(close(centres[2], DVec3::new(-0.45, -0.45, 0.2)), "{centres:?}");
        assert!(close(centres[3], DVec3::new(-0.45, -0.45, 0.4)), "{centres:?}");
        assert_eq!(leaves[1].copy_of.as_deref(), Some("cube0"));
        assert!(leaves[1].mirrored && !leaves[2].mirrored);
        assert_eq!(leaves[1].path, ["Program_0", "cube1"]);
    }

    #[test]
    fn a_nested_program_is_placed_into_its_cuboid_and_mirrored_copies_flip_it() {
        // Program_1 (a 0.4 x 1 x 1 side panel with a post at its front) fills
        // the left 0.4 of the bbox, and a mirrored copy fills the right.
        let leaves = run("Assembly Program_0 {
            bbox = Cuboid(2.0, 1.0, 1.0, True)
            Program_1 = Cuboid(0.4, 1.0, 1.0, True)
            attach(Program_1, bbox, 0.0, 0.5, 0.5, 0.0, 0.5, 0.5)
            reflect(Program_1, X)
        }
        Assembly Program_1 {
            bbox = Cuboid(0.4, 1.0, 1.0, True)
            cube0 = Cuboid(0.1, 1.0, 0.1, True)
            attach(cube0, bbox, 0.0, 0.5, 1.0, 0.0, 0.5, 1.0)
        }");
        assert_eq!(leaves.len(), 2);
        // The post at the panel's outer (left) side and front: x = -1 + 0.05, z = 0.45.
        assert!(close(leaves[0].cuboid.center, DVec3::new(-0.95, 0.0, 0.45)), "{:?}", leaves[0]);
        assert_eq!(leaves[0].path, ["Program_0", "Program_1", "cube0"]);
        // The mirrored panel's post at its outer (right) side, still at the front.
        assert!(close(leaves[1].cuboid.center, DVec3::new(0.95, 0.0, 0.45)), "{:?}", leaves[1]);
        assert!(leaves[1].mirrored);
        assert!((leaves[1].cuboid.rotation.determinant() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn bad_programs_are_errors_naming_the_line() {
        let cases = [
            ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nattach(cube9, bbox, 0, 0, 0, 0, 0, 0)\n}", "cube9"),
            ("Assembly Program_0 {\nbbox = Cuboid(1, 1, x, True)\n}", "line 2"),
            ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\n", "not closed"),
            ("Assembly Program_0 {\ncube0 = Cuboid(1, 1, 1, True)\n}", "bbox"),
            ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nProgram_4 = Cuboid(1, 1, 1, True)\n}", "Program_4"),
            ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nspin(bbox)\n}", "spin"),
            ("Assembly Program_0 {\nbbox = Cuboid(1, -1, 1, True)\n}", "positive"),
        ];
        for (text, needle) in cases {
            let e = Program::parse(text).and_then(|p| p.execute().map(|_| ())).unwrap_err().to_string();
            assert!(e.contains(needle), "{e:?} should name {needle:?}");
        }
    }
}

/// Checks against real cuboids: the five shared PartNet chairs whose
/// programs are in `../shared/shapeassembly/` (skipped without them).
#[cfg(test)]
mod shared_chairs {
    use super::*;
    use crate::partnet::Node;
    use neuform_geometry::mesh::Aabb;
    use neuform_geometry::obb::oriented_bounding_box;
    use std::path::Path;

    const CHAIRS: [&str; 5] = ["2323", "37574", "37989", "43872", "45075"];

    fn shared() -> Option<std::path::PathBuf> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared");
        root.join("shapeassembly/chair").exists().then_some(root)
    }

    fn nodes<'a>(n: &'a Node, out: &mut Vec<&'a Node>) {
        out.push(n);
        for c in &n.children {
            nodes(c, out);
        }
    }

    /// Every node's box (minimum-volume OBB of its meshes), normalised by the
    /// shape's bounding box, with the name of the part (the paper's level) it belongs to.
    fn partnet_boxes(dir: &Path) -> Vec<(String, String, Cuboid)> {
        let roots: Vec<Node> = serde_json::from_slice(&std::fs::read(dir.join("result.json")).unwrap()).unwrap();
        let mut all = Vec::new();
        nodes(&roots[0], &mut all);
        let selected = crate::partnet::select_parts(&roots[0], "chair");
        let part_of = |n: &Node| -> String {
            selected
                .iter()
                .find(|s| {
                    let mut under = Vec::new();
                    nodes(s, &mut under);
                    under.iter().any(|u| u.id == n.id)
                })
                .map(|s| s.name.clone())
                .unwrap_or_else(|| "chair".into())
        };
        let mesh_points = |n: &Node| -> Vec<DVec3> {
            n.all_objs()
                .iter()
                .flat_map(|o| {
                    neuform_geometry::io::read_mesh(&dir.join("objs").join(format!("{o}.obj"))).unwrap().vertices
                })
                .collect()
        };
        let whole = mesh_points(&roots[0]);
        let b = Aabb::from_points(&whole);
        let (c, s) = (b.center(), 2.0 / b.extent().max_element());
        all.iter()
            .skip(1)
            .filter_map(|n| {
                let pts: Vec<DVec3> = mesh_points(n).iter().map(|p| (*p - c) * s).collect();
                Some((n.name.clone(), part_of(n), oriented_bounding_box(&pts)?))
            })
            .collect()
    }

    fn normalised_leaves(path: &Path) -> Vec<LeafCuboid> {
        let mut leaves = Program::parse(&std::fs::read_to_string(path).unwrap()).unwrap().execute().unwrap();
        let corners: Vec<DVec3> = leaves.iter().flat_map(|l| l.cuboid.corners()).collect();
        let b = Aabb::from_points(&corners);
        let (c, s) = (b.center(), 2.0 / b.extent().max_element());
        for l in &mut leaves {
            l.cuboid.center = (l.cuboid.center - c) * s;
            l.cuboid.size *= s;
        }
        leaves
    }

    fn sorted(v: DVec3) -> DVec3 {
        let mut a = v.to_array();
        a.sort_by(f64::total_cmp);
        DVec3::from_array(a)
    }

    #[test]
    fn executed_cuboids_match_the_partnet_cuboids() {
        let Some(root) = shared() else { return };
        let (mut total, mut names) = ((0, 0), (0, 0));
        for id in CHAIRS {
            let leaves = normalised_leaves(&root.join(format!("shapeassembly/chair/{id}.txt")));
            let boxes = partnet_boxes(&root.join(format!("partnet-sample/chair/{id}")));
            let roles = crate::procedural::structure::name_leaves("chair", &leaves).unwrap();
            let mut centre_errors = Vec::new();
            let mut size_errors = Vec::new();
            for (l, role) in leaves.iter().zip(&roles) {
                let (name, part, best) = boxes
                    .iter()
                    .min_by(|a, b| {
                        let cost = |c: &Cuboid| {
                            (c.center - l.cuboid.center).length()
                                + (sorted(c.size) - sorted(l.cuboid.size)).abs().element_sum()
                        };
                        cost(&a.2).total_cmp(&cost(&b.2))
                    })
                    .unwrap();
                let ce = (best.center - l.cuboid.center).length();
                let se = ((sorted(best.size) - sorted(l.cuboid.size)).abs()
                    / sorted(best.size).max(DVec3::splat(0.02)))
                .max_element();
                let ours = role.part_name("chair");
                names.0 += (ours == part) as usize;
                names.1 += 1;
                eprintln!("{id} {:?} -> {name} (part {part}, named {ours}): centre {ce:.3} size {se:.2}", l.path);
                centre_errors.push(ce);
                size_errors.push(se);
            }
            let within = centre_errors.iter().zip(&size_errors).filter(|(c, s)| **c <= 0.03 && **s <= 0.1).count();
            centre_errors.sort_by(f64::total_cmp);
            size_errors.sort_by(f64::total_cmp);
            let median = |v: &[f64]| v[v.len() / 2];
            eprintln!(
                "{id}: {} leaves, {within} within 0.03 (centre) and 10% (size); centre error median {:.3} max {:.3}; \
                 size error median {:.2} max {:.2}",
                leaves.len(),
                median(&centre_errors),
                centre_errors.last().unwrap(),
                median(&size_errors),
                size_errors.last().unwrap()
            );
            // The programs are the authors' fits to PartNet's parts (our executor
            // agrees with theirs, see `reference`): most leaves sit on a part.
            assert!(median(&centre_errors) <= 0.06 && median(&size_errors) <= 0.15, "{id}");
            total.0 += within;
            total.1 += leaves.len();
        }
        eprintln!("{} of {} leaves within 0.03 and 10%", total.0, total.1);
        assert!(total.0 * 2 >= total.1, "{} of {} leaves near a PartNet part", total.0, total.1);
        // Names by position (procedural::structure) against the real names of the parts they match.
        eprintln!("{} of {} leaves named as the PartNet part they match", names.0, names.1);
        assert!(names.0 * 4 >= names.1 * 3, "{} of {} named as PartNet names them", names.0, names.1);
    }
}

/// Hand-written programs (ours, not PartNet's) that exercise every
/// operation: a third attachment that re-orients and scales (`orient`),
/// aligned growth and squeeze (`aligned`), reflected and translated
/// sub-programs (`nested`). The authors' executor's output on them is in
/// `tests/shapeassembly/reference.json`, keyed by these names.
#[cfg(test)]
pub(crate) mod hand_written {
    pub(crate) const ORIENT: &str = "Assembly Program_0 {
	bbox = Cuboid(1.0, 1.2, 0.9, True)
	cube0 = Cuboid(0.9, 0.1, 0.8, True)
	cube1 = Cuboid(0.06, 0.5, 0.06, False)
	cube2 = Cuboid(0.05, 0.7, 0.05, False)
	attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.45, 0.5)
	attach(cube1, cube0, 0.5, 1.0, 0.5, 0.1, 0.0, 0.1)
	attach(cube1, bbox, 0.5, 0.0, 0.5, 0.02, 0.0, 0.03)
	attach(cube1, cube0, 0.0, 0.8, 0.5, 0.2, 0.0, 0.25)
	attach(cube2, cube0, 0.5, 0.0, 0.5, 0.5, 1.0, 0.1)
	attach(cube2, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.0)
	attach(cube2, bbox, 0.3, 0.5, 0.5, 0.45, 0.7, 0.05)
	reflect(cube1, X)
	reflect(cube1, Z)
}";
    pub(crate) const ALIGNED: &str = "Assembly Program_0 {
	bbox = Cuboid(1.2, 1.0, 1.0, True)
	cube0 = Cuboid(0.3, 0.2, 0.3, True)
	cube1 = Cuboid(0.2, 0.2, 0.2, True)
	cube2 = Cuboid(0.1, 0.1, 0.4, True)
	attach(cube0, bbox, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
	attach(cube1, bbox, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
	attach(cube0, cube1, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
	attach(cube2, cube0, 0.5, 0.5, 0.0, 0.5, 0.5, 1.0)
	attach(cube2, cube1, 0.5, 0.5, 1.0, 0.5, 0.5, 0.0)
	squeeze(cube2, bbox, cube1, bot, 0.7, 0.2)
}";
    pub(crate) const NESTED: &str = "Assembly Program_0 {
	bbox = Cuboid(1.0, 1.4, 1.0, True)
	Program_1 = Cuboid(0.9, 0.6, 0.8, True)
	cube1 = Cuboid(0.95, 0.1, 0.9, True)
	Program_2 = Cuboid(0.8, 0.8, 0.2, False)
	Program_3 = Cuboid(0.1, 0.3, 0.7, True)
	attach(Program_1, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.55)
	attach(cube1, Program_1, 0.5, 0.0, 0.5, 0.5, 1.0, 0.5)
	attach(Program_2, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.1)
	attach(Program_2, cube1, 0.5, 0.0, 0.5, 0.5, 1.0, 0.05)
	attach(Program_3, cube1, 0.5, 0.0, 0.5, 0.05, 1.0, 0.55)
	reflect(Program_3, X)
}
Assembly Program_1 {
	bbox = Cuboid(0.9, 0.6, 0.8, True)
	cube0 = Cuboid(0.07, 0.6, 0.07, False)
	cube1 = Cuboid(0.8, 0.05, 0.04, True)
	squeeze(cube0, bbox, bbox, top, 0.05, 0.06)
	attach(cube1, cube0, 0.0, 0.5, 0.5, 1.0, 0.3, 0.5)
	reflect(cube0, X)
	translate(cube0, Z, 1, 0.85)
	translate(cube1, Z, 2, 0.8)
}
Assembly Program_2 {
	bbox = Cuboid(0.8, 0.8, 0.2, True)
	cube0 = Cuboid(0.8, 0.25, 0.15, True)
	cube1 = Cuboid(0.05, 0.55, 0.04, False)
	attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
	squeeze(cube1, bbox, cube0, bot, 0.15, 0.5)
	translate(cube1, X, 3, 0.7)
}
Assembly Program_3 {
	bbox = Cuboid(0.1, 0.3, 0.7, True)
	cube0 = Cuboid(0.1, 0.05, 0.7, True)
	cube1 = Cuboid(0.04, 0.25, 0.04, False)
	attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
	squeeze(cube1, bbox, cube0, bot, 0.2, 0.9)
}";

    /// The program of a `reference.json` key.
    pub(crate) fn program(file: &str) -> Option<&'static str> {
        match file {
            "orient" => Some(ORIENT),
            "aligned" => Some(ALIGNED),
            "nested" => Some(NESTED),
            _ => None,
        }
    }
}

/// Against the reference executor's output: a JSON map from program file
/// name to its leaf cuboids (centre, dims, right and top normals), as
/// `ShapeAssembly.py`'s `hier_execute(..., return_cubes=True)` gives them.
/// [`hand_written`] programs are checked against the committed output; more
/// can be checked with `NEUFORM_SA_REFERENCE` (such a JSON file) and
/// `NEUFORM_SA_PROGRAMS` (the programs' folders, colon-separated).
#[cfg(test)]
mod reference {
    use super::*;
    use std::path::{Path, PathBuf};

    /// The programs that disagree with the reference (corners more than 1e-4 apart), and how many agree.
    fn compare(reference: &Path, program: &dyn Fn(&str) -> String) -> (usize, Vec<String>) {
        let expected: std::collections::BTreeMap<String, Vec<Vec<f64>>> =
            serde_json::from_slice(&std::fs::read(reference).unwrap()).unwrap();
        let (mut good, mut bad) = (0, Vec::new());
        for (file, cubes) in &expected {
            let leaves = Program::parse(&program(file)).unwrap().execute().unwrap();
            let mut worst = if leaves.len() == cubes.len() { 0.0f64 } else { f64::INFINITY };
            for (l, c) in leaves.iter().zip(cubes) {
                let rf = DVec3::new(c[6], c[7], c[8]);
                let tf = DVec3::new(c[9], c[10], c[11]);
                let reference = Cuboid {
                    center: DVec3::new(c[0], c[1], c[2]),
                    size: DVec3::new(c[3], c[4], c[5]).abs(),
                    rotation: DMat3::from_cols(rf, tf, rf.cross(tf)),
                };
                // As boxes (a mirrored frame is the same box): every corner near one of the other's.
                let err = reference
                    .corners()
                    .iter()
                    .map(|p| l.cuboid.corners().iter().map(|q| (*p - *q).length()).fold(f64::INFINITY, f64::min))
                    .fold(0.0, f64::max);
                worst = worst.max(err);
            }
            if worst < 1e-4 {
                good += 1;
            } else {
                bad.push(format!("{file}: {} vs {} cuboids, worst corner error {worst:.5}", leaves.len(), cubes.len()));
            }
        }
        (good, bad)
    }

    #[test]
    fn agrees_with_the_reference_executor_on_hand_written_programs() {
        let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/shapeassembly/reference.json");
        let (good, bad) = compare(&reference, &|file| hand_written::program(file).unwrap().to_string());
        assert!(bad.is_empty(), "{bad:#?}");
        assert_eq!(good, 3);
    }

    #[test]
    fn agrees_with_the_reference_executor_on_given_programs() {
        let (Ok(reference), Ok(dirs)) = (std::env::var("NEUFORM_SA_REFERENCE"), std::env::var("NEUFORM_SA_PROGRAMS"))
        else {
            return;
        };
        let dirs: Vec<PathBuf> = dirs.split(':').map(PathBuf::from).collect();
        let read = |file: &str| {
            let path = dirs.iter().map(|d| d.join(file)).find(|p| p.exists()).unwrap();
            std::fs::read_to_string(path).unwrap()
        };
        let (good, bad) = compare(Path::new(&reference), &read);
        eprintln!("{good} agree, {} differ", bad.len());
        assert!(bad.is_empty(), "{bad:#?}");
    }
}
