//! Generators of part-annotated furniture: chairs, tables and lamps, with
//! PartNet's part names and about its part counts (8, 8 and 4 on average).
//!
//! Units are metres, y is up, the front faces +z and the floor is y = 0, as
//! in PartNet. Every random choice comes from one seeded generator, so a
//! seed names a shape.

use super::sdf::{Detail, Element, Primitive};
use super::shape::{ProceduralPart, ProceduralShape};
use glam::{DAffine3, DMat3, DVec3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// The categories the generator knows.
pub const CATEGORIES: [&str; 3] = ["chair", "table", "lamp"];

/// Generates the shape of `category` named by `seed`.
pub fn generate(category: &str, seed: u64) -> Result<ProceduralShape, crate::DataError> {
    // Mix the category in, so that chair 3 and table 3 are unrelated.
    let salt = match category {
        "chair" => 0x9e37_79b9_7f4a_7c15,
        "table" => 0xc2b2_ae3d_27d4_eb4f,
        "lamp" => 0x1656_67b1_9e37_79f9,
        other => return Err(crate::DataError::UnknownCategory(other.to_string())),
    };
    let mut g = Gen { rng: ChaCha8Rng::seed_from_u64(seed ^ salt), parts: Vec::new() };
    let blend = g.u(0.012, 0.028);
    match category {
        "chair" => g.chair(),
        "table" => g.table(),
        _ => g.lamp(),
    }
    Ok(ProceduralShape { category: category.to_string(), seed, blend, parts: g.parts })
}

pub(super) struct Gen {
    pub(super) rng: ChaCha8Rng,
    parts: Vec<ProceduralPart>,
}

fn rbox(half: DVec3, radius: f64) -> Primitive {
    Primitive::RoundBox { half, radius }
}

fn cyl(half_height: f64, radius_bottom: f64, radius_top: f64) -> Primitive {
    Primitive::Cylinder { half_height, radius_bottom, radius_top, turn_amplitude: 0.0, turn_frequency: 0.0 }
}

fn at(t: DVec3) -> DAffine3 {
    DAffine3::from_translation(t)
}

impl Gen {
    pub(super) fn new(seed: u64) -> Self {
        Gen { rng: ChaCha8Rng::seed_from_u64(seed), parts: Vec::new() }
    }

    pub(super) fn u(&mut self, a: f64, b: f64) -> f64 {
        self.rng.random_range(a..b)
    }

    pub(super) fn chance(&mut self, p: f64) -> bool {
        self.rng.random::<f64>() < p
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.rng.random_range(0..items.len())]
    }

    fn phase(&mut self) -> f64 {
        self.u(0.0, TAU)
    }

    /// A random fine detail for a part, amplitude a few millimetres and
    /// wavelength a few centimetres: what an overfitted network can learn
    /// and a generalizable one cannot guess. `axes` lists the local axes
    /// along which a pattern reads well for this part; `thickness` is the
    /// part's smallest dimension, which caps the amplitude so that thin
    /// parts are textured, not eaten away.
    pub(super) fn detail(&mut self, axes: &[usize], turned: bool, thickness: f64) -> Detail {
        let amplitude = self.u(0.0015, 0.004).min(0.06 * thickness);
        let frequency = TAU / self.u(0.025, 0.07);
        let choice = if turned { self.pick(&[0, 2, 2, 3]) } else { self.pick(&[0, 1, 1, 2]) };
        match choice {
            0 => Detail::None,
            1 => Detail::Grooves { axis: self.pick(axes), amplitude, frequency, phase: self.phase() },
            2 if axes.len() >= 2 => {
                let a = self.pick(axes);
                let b = *axes.iter().find(|&&x| x != a).unwrap();
                let f2 = TAU / self.u(0.025, 0.07);
                Detail::Carving {
                    axes: [a, b],
                    amplitude,
                    frequency: [frequency, f2],
                    phase: [self.phase(), self.phase()],
                }
            }
            _ => Detail::Beads { amplitude, frequency, phase: self.phase() },
        }
    }

    fn push(&mut self, hierarchy: &[&str], elements: Vec<Element>, detail: Detail, transform: DAffine3) {
        self.parts.push(ProceduralPart::new(hierarchy, elements, detail, transform));
    }

    /// A leg from the floor (y = 0) to `height`, centred at `(x, z)`: square,
    /// round, tapered or turned, optionally splayed outwards.
    fn leg(&mut self, hierarchy: &[&str], (x, z): (f64, f64), height: f64, thick: f64, style: usize, splay: f64) {
        let half = height * 0.5;
        let (prim, turned) = match style {
            0 => (rbox(DVec3::new(thick * 0.5, half, thick * 0.5), thick * 0.15), false),
            1 => (cyl(half, thick * 0.5, thick * 0.5), true),
            2 => (cyl(half, thick * 0.32, thick * 0.55), true),
            _ => {
                let amp = thick * 0.12;
                let freq = TAU / self.u(0.08, 0.16);
                (
                    Primitive::Cylinder {
                        half_height: half,
                        radius_bottom: thick * 0.42,
                        radius_top: thick * 0.42,
                        turn_amplitude: amp,
                        turn_frequency: freq,
                    },
                    true,
                )
            }
        };
        let detail = if turned { self.detail(&[1], true, thick) } else { self.detail(&[0, 1, 2], false, thick) };
        // Splay: tilt the leg's foot outwards about its top.
        let dir = DVec3::new(x.signum(), 0.0, z.signum());
        let tilt = DMat3::from_rotation_z(-dir.x * splay) * DMat3::from_rotation_x(dir.z * splay);
        let top = DVec3::new(x, height, z);
        let t = at(top) * DAffine3::from_mat3(tilt) * at(DVec3::new(0.0, -half, 0.0));
        self.push(hierarchy, vec![Element::at(prim, DVec3::ZERO)], detail, t);
    }

    /// A straight bar between two points, `thick` across.
    fn bar(&mut self, hierarchy: &[&str], a: DVec3, b: DVec3, thick: f64, round: bool) {
        let d = b - a;
        let len = d.length();
        let axis = d / len;
        // Local y along the bar.
        let rot = DMat3::from_quat(glam::DQuat::from_rotation_arc(DVec3::Y, axis));
        let prim = if round {
            cyl(len * 0.5, thick * 0.5, thick * 0.5)
        } else {
            rbox(DVec3::new(thick * 0.5, len * 0.5, thick * 0.5), thick * 0.2)
        };
        let detail = self.detail(&[1], round, thick);
        self.push(
            hierarchy,
            vec![Element::at(prim, DVec3::ZERO)],
            detail,
            at((a + b) * 0.5) * DAffine3::from_mat3(rot),
        );
    }

    fn chair(&mut self) {
        let seat_h = self.u(0.40, 0.50);
        let (w, d, t) = (self.u(0.40, 0.56), self.u(0.38, 0.52), self.u(0.03, 0.07));
        let round_seat = self.chance(0.2);
        let seat = if round_seat {
            cyl(t * 0.5, w.min(d) * 0.5, w.min(d) * 0.5)
        } else {
            rbox(DVec3::new(w * 0.5, t * 0.5, d * 0.5), self.u(0.004, 0.02))
        };
        let (w, d) = if round_seat { (w.min(d), w.min(d)) } else { (w, d) };
        let detail = self.detail(&[0, 2], false, t);
        self.push(
            &["chair_seat", "seat_surface", "seat_hard_surface"],
            vec![Element::at(seat, DVec3::ZERO)],
            detail,
            at(DVec3::new(0.0, seat_h - t * 0.5, 0.0)),
        );

        let under = seat_h - t;
        let base = self.pick(&["legs", "legs", "legs", "pedestal", "sled"]);
        match base {
            "legs" => {
                let thick = self.u(0.025, 0.05);
                let style = self.rng.random_range(0..4);
                let splay = if self.chance(0.3) { self.u(0.03, 0.12) } else { 0.0 };
                let inset = if round_seat {
                    w * 0.5 * (1.0 - std::f64::consts::FRAC_1_SQRT_2) + thick
                } else {
                    self.u(0.01, 0.04) + thick * 0.5
                };
                let (x, z) = (w * 0.5 - inset, d * 0.5 - inset);
                let leg = ["chair_base", "regular_leg_base", "leg"];
                for (sx, sz) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                    self.leg(&leg, (sx * x, sz * z), under, thick, style, splay);
                }
                let bar = ["chair_base", "regular_leg_base", "bar_stretcher"];
                let y = self.u(0.1, 0.2);
                let bt = thick * self.u(0.45, 0.7);
                let round = style != 0;
                // Where the splayed legs are at height y.
                let spread = (under - y) * splay.tan();
                let (xs, zs) = (x + spread, z + spread);
                match self.pick(&["none", "sides", "all", "h"]) {
                    "sides" => {
                        for sx in [-1.0, 1.0] {
                            self.bar(&bar, DVec3::new(sx * xs, y, -zs), DVec3::new(sx * xs, y, zs), bt, round);
                        }
                    }
                    "all" => {
                        for sx in [-1.0, 1.0] {
                            self.bar(&bar, DVec3::new(sx * xs, y, -zs), DVec3::new(sx * xs, y, zs), bt, round);
                        }
                        for sz in [-1.0, 1.0] {
                            self.bar(
                                &bar,
                                DVec3::new(-xs, y + bt, sz * zs),
                                DVec3::new(xs, y + bt, sz * zs),
                                bt,
                                round,
                            );
                        }
                    }
                    "h" => {
                        for sx in [-1.0, 1.0] {
                            self.bar(&bar, DVec3::new(sx * xs, y, -zs), DVec3::new(sx * xs, y, zs), bt, round);
                        }
                        self.bar(&bar, DVec3::new(-xs, y, 0.0), DVec3::new(xs, y, 0.0), bt, round);
                    }
                    _ => {}
                }
            }
            "pedestal" => {
                let r = self.u(0.025, 0.045);
                let foot_h = self.u(0.03, 0.06);
                let column = cyl((under - foot_h) * 0.5, r * self.u(1.0, 1.4), r);
                let detail = self.detail(&[1], true, 2.0 * r);
                self.push(
                    &["chair_base", "pedestal_base", "central_support"],
                    vec![Element::at(column, DVec3::ZERO)],
                    detail,
                    at(DVec3::new(0.0, foot_h + (under - foot_h) * 0.5, 0.0)),
                );
                let spread = self.u(0.22, 0.32);
                let foot = if self.chance(0.5) {
                    vec![Element::at(cyl(foot_h * 0.5, spread, spread * self.u(0.6, 0.9)), DVec3::ZERO)]
                } else {
                    let n = self.pick(&[4usize, 5, 5]);
                    (0..n)
                        .map(|k| {
                            let a = k as f64 * TAU / n as f64;
                            let dir = DVec3::new(a.cos(), 0.0, a.sin());
                            Element {
                                primitive: rbox(DVec3::new(spread * 0.5, foot_h * 0.5, 0.025), 0.01),
                                offset: dir * spread * 0.5,
                                rotation: DMat3::from_rotation_y(-a),
                            }
                        })
                        .collect()
                };
                let detail = self.detail(&[0, 2], false, foot_h);
                self.push(
                    &["chair_base", "pedestal_base", "pedestal"],
                    foot,
                    detail,
                    at(DVec3::new(0.0, foot_h * 0.5, 0.0)),
                );
            }
            _ => {
                // Sled: on each side a runner on the floor with two posts.
                let thick = self.u(0.02, 0.035);
                let x = w * 0.5 - thick;
                let z = d * 0.5 - thick;
                for sx in [-1.0, 1.0] {
                    let h = under * 0.5;
                    let elements = vec![
                        Element::at(
                            rbox(DVec3::new(thick * 0.5, thick * 0.5, z + thick), thick * 0.4),
                            DVec3::new(0.0, thick * 0.5 - h, 0.0),
                        ),
                        Element::at(cyl(h, thick * 0.5, thick * 0.5), DVec3::new(0.0, 0.0, -z)),
                        Element::at(cyl(h, thick * 0.5, thick * 0.5), DVec3::new(0.0, 0.0, z)),
                    ];
                    let detail = self.detail(&[2], false, thick);
                    self.push(&["chair_base", "sled_base", "runner"], elements, detail, at(DVec3::new(sx * x, h, 0.0)));
                }
            }
        }

        // Back: standing on the seat's rear edge, leaning back.
        let bh = self.u(0.3, 0.5);
        let bt = self.u(0.02, 0.045);
        let bw = w * self.u(0.8, 1.0);
        let tilt = self.u(0.0, 0.25);
        let style = self.pick(&["solid", "solid", "slats", "ladder"]);
        let hh = bh * 0.5;
        let elements = match style {
            "solid" => vec![Element::at(rbox(DVec3::new(bw * 0.5, hh, bt * 0.5), self.u(0.005, 0.02)), DVec3::ZERO)],
            "slats" => {
                let n = self.rng.random_range(3..7);
                let rail = self.u(0.04, 0.08);
                let slat_w = (bw * self.u(0.3, 0.55)) / n as f64;
                let mut e = vec![Element::at(
                    rbox(DVec3::new(bw * 0.5, rail * 0.5, bt * 0.5), 0.006),
                    DVec3::new(0.0, hh - rail * 0.5, 0.0),
                )];
                for k in 0..n {
                    let x = -bw * 0.5 + slat_w + (bw - 2.0 * slat_w) * k as f64 / (n - 1) as f64;
                    e.push(Element::at(rbox(DVec3::new(slat_w * 0.5, hh, bt * 0.35), 0.004), DVec3::new(x, 0.0, 0.0)));
                }
                e
            }
            _ => {
                let post = self.u(0.025, 0.04);
                let n = self.rng.random_range(2..5);
                let mut e: Vec<Element> = [-1.0, 1.0]
                    .iter()
                    .map(|s| {
                        Element::at(
                            rbox(DVec3::new(post * 0.5, hh, bt * 0.5), post * 0.2),
                            DVec3::new(s * (bw - post) * 0.5, 0.0, 0.0),
                        )
                    })
                    .collect();
                let rail = self.u(0.03, 0.06);
                for k in 0..n {
                    let y = hh - rail * 0.5 - k as f64 * (bh * 0.75) / n as f64;
                    e.push(Element::at(
                        rbox(DVec3::new(bw * 0.5 - post, rail * 0.5, bt * 0.35), 0.005),
                        DVec3::new(0.0, y, 0.0),
                    ));
                }
                e
            }
        };
        let detail = self.detail(&[0, 1], false, bt);
        let pivot = DVec3::new(0.0, seat_h, -d * 0.5 + bt * 0.5);
        let t = at(pivot) * DAffine3::from_rotation_x(-tilt) * at(DVec3::new(0.0, hh, 0.0));
        self.push(&["chair_back", "back_surface", "back_hard_surface"], elements, detail, t);

        // Arms on chairs with legs, sometimes.
        if base != "sled" && self.chance(0.35) {
            let at_h = seat_h + self.u(0.17, 0.25);
            let thick = self.u(0.03, 0.05);
            let len = d * self.u(0.75, 0.95);
            for sx in [-1.0, 1.0] {
                let x = sx * (w * 0.5 - thick * 0.5);
                let post_h = at_h - seat_h;
                let elements = vec![
                    Element::at(
                        rbox(DVec3::new(thick * 0.5, thick * 0.4, len * 0.5), thick * 0.3),
                        DVec3::new(0.0, post_h, 0.0),
                    ),
                    Element::at(
                        cyl(post_h * 0.5, thick * 0.35, thick * 0.35),
                        DVec3::new(0.0, post_h * 0.5, len * 0.5 - thick),
                    ),
                ];
                let detail = self.detail(&[2], false, thick);
                self.push(
                    &["chair_arm", "arm_horizontal_bar"],
                    elements,
                    detail,
                    at(DVec3::new(x, seat_h, -d * 0.5 + len * 0.5)),
                );
            }
        }
    }

    fn table(&mut self) {
        let top_h = self.u(0.65, 0.78);
        let t = self.u(0.025, 0.06);
        let round_top = self.chance(0.3);
        let (w, d) = if round_top {
            let r = self.u(0.4, 0.6);
            (2.0 * r, 2.0 * r)
        } else {
            (self.u(0.8, 1.4), self.u(0.5, 0.9))
        };
        let top = if round_top {
            cyl(t * 0.5, w * 0.5, w * 0.5)
        } else {
            rbox(DVec3::new(w * 0.5, t * 0.5, d * 0.5), self.u(0.004, 0.02))
        };
        let detail = self.detail(&[0, 2], false, t);
        self.push(
            &["table_top", "tabletop_surface", "board"],
            vec![Element::at(top, DVec3::ZERO)],
            detail,
            at(DVec3::new(0.0, top_h - t * 0.5, 0.0)),
        );
        let under = top_h - t;
        match self.pick(&["legs", "legs", "legs", "pedestal", "trestle"]) {
            "legs" => {
                let thick = self.u(0.035, 0.07);
                let style = self.rng.random_range(0..4);
                let inset = if round_top {
                    w * 0.5 * (1.0 - std::f64::consts::FRAC_1_SQRT_2) + thick
                } else {
                    self.u(0.02, 0.08) + thick * 0.5
                };
                let (x, z) = (w * 0.5 - inset, d * 0.5 - inset);
                let leg = ["table_base", "regular_leg_base", "leg"];
                for (sx, sz) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                    self.leg(&leg, (sx * x, sz * z), under, thick, style, 0.0);
                }
                let apron = !round_top && self.chance(0.6);
                if apron {
                    let ah = self.u(0.05, 0.1);
                    let at_ = self.u(0.015, 0.025);
                    let y = under - ah * 0.5;
                    let hier = ["table_base", "regular_leg_base", "apron"];
                    for sz in [-1.0, 1.0] {
                        let detail = self.detail(&[0], false, at_);
                        self.push(
                            &hier,
                            vec![Element::at(rbox(DVec3::new(x, ah * 0.5, at_ * 0.5), 0.004), DVec3::ZERO)],
                            detail,
                            at(DVec3::new(0.0, y, sz * z)),
                        );
                    }
                    for sx in [-1.0, 1.0] {
                        let detail = self.detail(&[2], false, at_);
                        self.push(
                            &hier,
                            vec![Element::at(rbox(DVec3::new(at_ * 0.5, ah * 0.5, z), 0.004), DVec3::ZERO)],
                            detail,
                            at(DVec3::new(sx * x, y, 0.0)),
                        );
                    }
                } else if self.chance(0.5) {
                    let y = self.u(0.1, 0.25);
                    let bt = thick * 0.5;
                    let bar = ["table_base", "regular_leg_base", "bar_stretcher"];
                    for sx in [-1.0, 1.0] {
                        self.bar(&bar, DVec3::new(sx * x, y, -z), DVec3::new(sx * x, y, z), bt, style != 0);
                    }
                    self.bar(&bar, DVec3::new(-x, y, 0.0), DVec3::new(x, y, 0.0), bt, style != 0);
                }
            }
            "pedestal" => {
                let r = self.u(0.04, 0.08);
                let foot_h = self.u(0.03, 0.06);
                let column = Primitive::Cylinder {
                    half_height: (under - foot_h) * 0.5,
                    radius_bottom: r * self.u(1.0, 1.5),
                    radius_top: r,
                    turn_amplitude: if self.chance(0.5) { r * 0.15 } else { 0.0 },
                    turn_frequency: TAU / self.u(0.1, 0.2),
                };
                let detail = self.detail(&[1], true, 2.0 * r);
                self.push(
                    &["table_base", "pedestal_base", "central_support"],
                    vec![Element::at(column, DVec3::ZERO)],
                    detail,
                    at(DVec3::new(0.0, foot_h + (under - foot_h) * 0.5, 0.0)),
                );
                let spread = (w.min(d) * 0.5 * self.u(0.5, 0.8)).max(0.2);
                let foot = if self.chance(0.5) {
                    vec![Element::at(cyl(foot_h * 0.5, spread, spread * 0.8), DVec3::ZERO)]
                } else {
                    (0..4)
                        .map(|k| {
                            let a = k as f64 * TAU / 4.0 + TAU / 8.0;
                            Element {
                                primitive: rbox(DVec3::new(spread * 0.5, foot_h * 0.5, 0.03), 0.01),
                                offset: DVec3::new(a.cos(), 0.0, a.sin()) * spread * 0.5,
                                rotation: DMat3::from_rotation_y(-a),
                            }
                        })
                        .collect()
                };
                let detail = self.detail(&[0, 2], false, foot_h);
                self.push(
                    &["table_base", "pedestal_base", "pedestal"],
                    foot,
                    detail,
                    at(DVec3::new(0.0, foot_h * 0.5, 0.0)),
                );
            }
            _ => {
                // Trestle: two end panels and a stretcher between them.
                let pt = self.u(0.03, 0.05);
                let x = w * 0.5 - self.u(0.08, 0.15);
                let pd = d * self.u(0.5, 0.8);
                for sx in [-1.0, 1.0] {
                    let elements = vec![
                        Element::at(rbox(DVec3::new(pt * 0.5, under * 0.5, pd * 0.25), 0.008), DVec3::ZERO),
                        Element::at(
                            rbox(DVec3::new(pt * 0.7, 0.025, pd * 0.5), 0.01),
                            DVec3::new(0.0, -under * 0.5 + 0.025, 0.0),
                        ),
                    ];
                    let detail = self.detail(&[1, 2], false, pt);
                    self.push(
                        &["table_base", "drawer_base", "vertical_side_panel"],
                        elements,
                        detail,
                        at(DVec3::new(sx * x, under * 0.5, 0.0)),
                    );
                }
                let y = self.u(0.15, 0.35);
                let bt = self.u(0.03, 0.05);
                self.bar(
                    &["table_base", "drawer_base", "bar_stretcher"],
                    DVec3::new(-x, y, 0.0),
                    DVec3::new(x, y, 0.0),
                    bt,
                    false,
                );
            }
        }
    }

    fn lamp(&mut self) {
        let base_h = self.u(0.02, 0.06);
        let base_r = self.u(0.08, 0.15);
        let base = match self.pick(&["disc", "box", "cone"]) {
            "disc" => cyl(base_h * 0.5, base_r, base_r),
            "box" => rbox(DVec3::new(base_r, base_h * 0.5, base_r * self.u(0.7, 1.0)), self.u(0.005, 0.015)),
            _ => cyl(base_h * 0.5 + 0.01, base_r, base_r * 0.45),
        };
        let detail = self.detail(&[0, 2], false, base_h);
        self.push(
            &["lamp_base", "lamp_base_part"],
            vec![Element::at(base, DVec3::ZERO)],
            detail,
            at(DVec3::new(0.0, base_h * 0.5, 0.0)),
        );
        let pole_h = self.u(0.3, 0.65);
        let pr = self.u(0.008, 0.02);
        let turned = self.chance(0.4);
        let pole = Primitive::Cylinder {
            half_height: pole_h * 0.5,
            radius_bottom: pr * self.u(1.0, 1.6),
            radius_top: pr,
            turn_amplitude: if turned { pr * 0.3 } else { 0.0 },
            turn_frequency: TAU / self.u(0.05, 0.12),
        };
        let detail = self.detail(&[1], true, 2.0 * pr);
        self.push(
            &["lamp_body", "lamp_pole"],
            vec![Element::at(pole, DVec3::ZERO)],
            detail,
            at(DVec3::new(0.0, base_h + pole_h * 0.5, 0.0)),
        );
        let mut head = DVec3::new(0.0, base_h + pole_h, 0.0);
        if self.chance(0.5) {
            // An arm reaching forward and up from the pole's top.
            let len = self.u(0.12, 0.3);
            let rise = self.u(-0.05, 0.15);
            let end = head + DVec3::new(0.0, rise, len);
            self.bar(&["lamp_arm", "lamp_arm_bar"], head, end, pr * 1.6, true);
            head = end;
        }
        let sh = self.u(0.12, 0.25);
        let rb = self.u(0.1, 0.22);
        let rt = rb * self.u(0.35, 0.8);
        let thick = self.u(0.006, 0.012);
        let shade = Primitive::Shell { half_height: sh * 0.5, radius_bottom: rb, radius_top: rt, thickness: thick };
        // The shade's top ring is held by a hub on the pole or arm.
        let hub = cyl(0.015, rt.min(0.04), rt.min(0.04));
        let elements = vec![Element::at(shade, DVec3::ZERO), Element::at(hub, DVec3::new(0.0, sh * 0.5 - 0.015, 0.0))];
        let detail = self.detail(&[1], true, 4.0 * thick);
        self.push(&["lamp_unit", "lamp_shade"], elements, detail, at(head - DVec3::new(0.0, sh * 0.5 - 0.03, 0.0)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_deterministic_and_varied() {
        for cat in CATEGORIES {
            let a = generate(cat, 4).unwrap();
            let b = generate(cat, 4).unwrap();
            assert_eq!(a, b, "{cat}: the same seed gives the same shape");
            let counts: Vec<usize> = (0..30).map(|s| generate(cat, s).unwrap().parts.len()).collect();
            let mean = counts.iter().sum::<usize>() as f64 / counts.len() as f64;
            let distinct: std::collections::BTreeSet<_> = counts.iter().collect();
            assert!(distinct.len() >= 2, "{cat}: part counts vary across seeds: {counts:?}");
            let (lo, hi) = if cat == "lamp" { (3.0, 5.0) } else { (5.0, 11.0) };
            assert!(mean >= lo && mean <= hi, "{cat}: mean part count {mean}");
            assert_ne!(generate(cat, 5).unwrap(), a);
        }
        assert!(generate("sofa", 1).unwrap_err().to_string().contains("unknown category \"sofa\""));
    }

    #[test]
    fn shapes_stand_on_the_floor_and_are_connected_at_the_seat() {
        for s in 0..20 {
            let shape = generate("chair", s).unwrap();
            let b = shape.bounds();
            assert!(b.min.y.abs() < 0.02, "seed {s}: floor at {}", b.min.y);
            let e = shape.evaluator();
            // The seat's centre is inside the shape.
            let seat = shape.parts[0].transform.translation;
            assert!(e.sdf(seat) < 0.0, "seed {s}");
        }
    }
}
