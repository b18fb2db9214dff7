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
//!
//! `parse` reads a program's text into [`Program`]; `execute` runs it the
//! way the reference does.

mod execute;
mod parse;
#[cfg(test)]
pub(crate) mod tests;

use glam::DVec3;
use neuform_geometry::cuboid::Cuboid;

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

/// The program files (`<annotation id>.txt`) in `dir`, sorted.
pub fn list_programs(dir: &std::path::Path) -> std::io::Result<Vec<std::path::PathBuf>> {
    let mut out: Vec<_> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    out.sort();
    Ok(out)
}
