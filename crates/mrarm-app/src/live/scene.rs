//! What the scene shows, as plain primitives in world coordinates [m]: the road, the tracked
//! chassis and the arm with its dampers. Built from the model and one output sample; the renderer
//! knows nothing of the simulation.

use glam::DVec2;
use mrarm_core::parts::arm::ArmPose;
use mrarm_core::plant::model::Model;
use mrarm_core::plant::Sample;
use mrarm_core::road::Road;

/// A primitive: drawn as a signed-distance shape, antialiased in the fragment shader.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Prim {
    /// Filled disc.
    Circle {
        /// Centre [m].
        c: [f32; 2],
        /// Radius [m].
        r: f32,
        /// Linear RGBA.
        color: [f32; 4],
    },
    /// Capsule from `a` to `b` with half-width `w` (a thick line with round ends).
    Segment {
        /// Start [m].
        a: [f32; 2],
        /// End [m].
        b: [f32; 2],
        /// Half-width [m].
        w: f32,
        /// Linear RGBA.
        color: [f32; 4],
    },
    /// Box with centre `c`, half extents `h` and rotation `angle` [rad].
    Box {
        /// Centre [m].
        c: [f32; 2],
        /// Half extents [m].
        h: [f32; 2],
        /// Rotation [rad].
        angle: f32,
        /// Linear RGBA.
        color: [f32; 4],
    },
}

/// A text label at a world position.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Position [m].
    pub at: [f32; 2],
    /// Text.
    pub text: String,
}

/// How to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewOptions {
    /// Deflection magnification of the arm's joint deviations (1 = true scale).
    pub magnification: f64,
    /// Draw the nominal (q = 0) arm as a ghost.
    pub ghost: bool,
    /// Force at which the dampers' colour saturates [N].
    pub force_scale: f64,
    /// Visible world x range [m] (for the road).
    pub x_range: [f64; 2],
}

/// Everything to draw.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Back to front.
    pub prims: Vec<Prim>,
    /// Labels.
    pub labels: Vec<Label>,
    /// Where the camera should look [m].
    pub focus: [f64; 2],
}

/// The sky behind the scene, as 8-bit sRGB (the egui painter's fallback paints it too).
pub const SKY_RGB: [u8; 3] = [150, 180, 205];
const GROUND: [f32; 4] = [0.36, 0.30, 0.24, 1.0];
const SURFACE: [f32; 4] = [0.20, 0.16, 0.12, 1.0];
const HULL: [f32; 4] = [0.30, 0.40, 0.28, 1.0];
const HULL_DARK: [f32; 4] = [0.18, 0.24, 0.17, 1.0];
const WHEEL: [f32; 4] = [0.12, 0.12, 0.13, 1.0];
const HUB: [f32; 4] = [0.55, 0.56, 0.58, 1.0];
const TRACK: [f32; 4] = [0.08, 0.08, 0.08, 1.0];
const LINK: [f32; 4] = [0.93, 0.63, 0.13, 1.0];
const JOINT: [f32; 4] = [0.15, 0.15, 0.18, 1.0];
const MASS: [f32; 4] = [0.80, 0.22, 0.20, 1.0];
const GHOST: [f32; 4] = [0.9, 0.9, 0.95, 0.28];
const ROD: [f32; 4] = [0.85, 0.86, 0.88, 1.0];

/// The sky as the scene's first shape: a box over the view centred at `center` with half
/// extents `half` [m] and a metre beyond them. Drawn by the scene's pipeline rather than as an
/// egui rectangle under it: in a software renderer the untextured shape costs less per pixel than
/// egui's textured fill (docs/app.md, "Frame and first frame").
pub fn sky(center: [f64; 2], half: [f64; 2]) -> Prim {
    let [r, g, b] = SKY_RGB.map(|c| c as f32 / 255.0);
    Prim::Box {
        c: [center[0] as f32, center[1] as f32],
        h: [half[0] as f32 + 1.0, half[1] as f32 + 1.0],
        angle: 0.0,
        color: [r, g, b, 1.0],
    }
}

fn v(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// Colour of a damper body for force `f` at scale `scale`: grey-blue at rest to red at the scale.
pub fn damper_color(f: f64, scale: f64) -> [f32; 4] {
    let s = (f.abs() / scale.max(1e-9)).clamp(0.0, 1.0) as f32;
    [0.25 + 0.7 * s, 0.35 + 0.1 * (1.0 - s), 0.75 - 0.6 * s, 1.0]
}

/// The sample as the scene places it along the road. A recording without an `x_A` column has
/// its hinge's horizontal motion counted from where the level hinge starts (docs/model.md §3),
/// a chassis run its world x from where the CG starts: the scene draws the recording `a_x`
/// further on, where a chassis run's hinge starts, so that the road's steps meet the tracks when
/// the recorded pitch says they did (the measured-motion preset's recording is of the default
/// robot's chassis). The CSV and the readouts keep the card's `x_A`.
fn on_road(model: &Model, s: &Sample) -> Sample {
    let dx = model
        .motion
        .as_ref()
        .map_or(0.0, |m| m.chassis_x_origin(model.chassis.hinge));
    let mut out = *s;
    out.x_a += dx;
    out.b[0] += dx;
    out.c[0] += dx;
    out
}

/// Where the camera should look at this sample [m]: above the hull, or the quarter car's body.
pub fn focus(model: &Model, s: &Sample) -> [f64; 2] {
    if !model.plant.has_arm() {
        return [s.x_a, 0.35];
    }
    robot_focus(model, &on_road(model, s))
}

/// [`focus`] of a robot's sample placed on the road already ([`on_road`]).
fn robot_focus(model: &Model, s: &Sample) -> [f64; 2] {
    let ch = &model.chassis;
    [
        s.x_a - (ch.hinge[0] * s.theta.cos() - ch.hinge[1] * s.theta.sin()),
        model.cg_height + 0.25,
    ]
}

/// The world rectangle `[x0, z0, x1, z1]` [m] that holds the whole robot (hull, tracks and the
/// nominal arm) or the two-mass oscillator at this sample, with a margin: what "fit" frames.
pub fn bounds(model: &Model, s: &Sample) -> [f64; 4] {
    let r = model.plant.wheel_radius(model);
    if !model.plant.has_arm() {
        return [s.x_a - 0.45, -0.05, s.x_a + 0.45, r + 0.55];
    }
    let s = &on_road(model, s);
    let ch = &model.chassis;
    let lo = ch.stations().iter().cloned().fold(f64::MAX, f64::min) - r - 0.30;
    let hi = ch.stations().iter().cloned().fold(f64::MIN, f64::max) + r + 0.30;
    let theta = s.theta;
    let x_hull = s.x_a - (ch.hinge[0] * theta.cos() - ch.hinge[1] * theta.sin());
    let a = [s.x_a, model.hinge_height() + s.z_a];
    let nominal = model.arm.pose(a, theta, [0.0, 0.0]);
    let xs = [x_hull + lo, x_hull + hi, a[0], nominal.b[0], nominal.c[0]];
    let zs = [0.0, a[1], nominal.b[1], nominal.c[1], model.cg_height + 0.1];
    let (x0, x1) = xs
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    let (z0, z1) = zs
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &z| (l.min(z), h.max(z)));
    let m = 0.08 * (x1 - x0).max(z1 - z0);
    // room on the right for the label "C gripper"
    [x0 - m, z0.min(0.0) - m, x1 + m + 0.2, z1 + m]
}

/// The arm's hinges as drawn (deviations magnified): A, B, C [m]; `None` for the oscillator.
pub fn hinges(model: &Model, s: &Sample, magnification: f64) -> Option<[[f64; 2]; 3]> {
    if !model.plant.has_arm() {
        return None;
    }
    let s = &on_road(model, s);
    let a = [s.x_a, model.hinge_height() + s.z_a];
    let k = magnification;
    let p = model.arm.pose(a, s.theta, [s.q[0] * k, s.q[1] * k]);
    Some([a, p.b, p.c])
}

/// A pinned reference's arm at one of its samples as a ghost in `color` (linear RGBA): the links
/// A-B-C and discs at B and C, with the deviations magnified as the live arm's are. Drawn over
/// the scene; nothing for the two-mass oscillator.
pub fn reference_arm(model: &Model, s: &Sample, magnification: f64, color: [f32; 4]) -> Vec<Prim> {
    let Some([a, b, c]) = hinges(model, s, magnification) else {
        return Vec::new();
    };
    let (a, b, c) = (DVec2::from(a), DVec2::from(b), DVec2::from(c));
    let mut out = Vec::with_capacity(4);
    for (p, q) in [(a, b), (b, c)] {
        out.push(Prim::Segment {
            a: v(p),
            b: v(q),
            w: 0.014,
            color,
        });
    }
    for p in [b, c] {
        out.push(Prim::Circle {
            c: v(p),
            r: 0.02,
            color,
        });
    }
    out
}

/// Builds the scene of a robot model at one sample.
pub fn build(model: &Model, s: &Sample, opt: &ViewOptions) -> Scene {
    let mut sc = Scene::default();
    road(&model.road, opt.x_range, &mut sc);
    if !model.plant.has_arm() {
        quarter_car(model, s, &mut sc);
        return sc;
    }
    let s = &on_road(model, s);
    let hull = Hull::at(model, s);
    sc.focus = robot_focus(model, s);
    let centres = wheel_centres(model, s, &hull);
    hull_body(model, &hull, &mut sc);
    // sprocket (rear) and idler (front), raised, fixed to the hull
    let sprocket = hull.to_world(DVec2::new(hull.lo - 0.16, hull.bottom + 0.02));
    let idler = hull.to_world(DVec2::new(hull.hi + 0.16, hull.bottom + 0.02));
    let rs = (hull.r * 0.9) as f32;
    let belt = track_belt(&hull, &centres, [sprocket, idler], rs);
    track(&belt, s.x_a, &mut sc);
    wheels(&hull, &centres, [sprocket, idler], rs, &mut sc);
    arm(model, s, opt, &hull, &mut sc);
    sc
}

/// The hull at one sample: its pose and the extents the tracks and the arm are drawn from.
struct Hull {
    /// Pitch [rad].
    theta: f64,
    /// `(cos, sin)` of the pitch.
    rot: DVec2,
    /// World x of the CG [m].
    x: f64,
    /// World position of the CG [m].
    o: DVec2,
    /// Road-wheel radius [m].
    r: f64,
    /// The rearmost and the foremost wheel station [m].
    lo: f64,
    /// See `lo`.
    hi: f64,
    /// The hull body's underside, in the hull frame [m].
    bottom: f64,
    /// The hull body's top, in the hull frame [m].
    top: f64,
}

impl Hull {
    /// The hull of `model` at the sample `s`, placed on the road already ([`on_road`]).
    fn at(model: &Model, s: &Sample) -> Hull {
        let ch = &model.chassis;
        let r = ch.wheel_radius;
        let theta = s.theta;
        let x = s.x_a - (ch.hinge[0] * theta.cos() - ch.hinge[1] * theta.sin());
        let bottom = r + 0.04 - model.cg_height;
        Hull {
            theta,
            rot: DVec2::from_angle(theta),
            x,
            o: DVec2::new(x, model.cg_height + s.z_hull),
            r,
            lo: ch.stations().iter().cloned().fold(f64::MAX, f64::min),
            hi: ch.stations().iter().cloned().fold(f64::MIN, f64::max),
            bottom,
            top: bottom + 0.26,
        }
    }

    /// The world position [m] of `p` in the hull frame [m].
    fn to_world(&self, p: DVec2) -> DVec2 {
        self.o + self.rot.rotate(p)
    }
}

/// The road wheels' centres [m]: they follow the wheel states (contact load gives the
/// deflection of the track), or the hull where its motion is prescribed.
fn wheel_centres(model: &Model, s: &Sample, hull: &Hull) -> Vec<DVec2> {
    let (ch, r) = (&model.chassis, hull.r);
    let wheel_z: Vec<f64> = if model.motion.is_none() {
        (0..model.layout.wheels).map(|i| r + s.z_w[i]).collect()
    } else {
        ch.stations()
            .iter()
            .map(|a| r + (hull.to_world(DVec2::new(*a, 0.0)).y - model.cg_height))
            .collect()
    };
    ch.stations()
        .iter()
        .zip(&wheel_z)
        .map(|(a, z)| DVec2::new(hull.x + a, *z))
        .collect()
}

/// The hull body, resting above the wheels, with its dark top strip, and the pedestal from the
/// hull's top to hinge A (the shoulder stands on the hull).
fn hull_body(model: &Model, hull: &Hull, sc: &mut Scene) {
    let (r, bottom, theta) = (hull.r, hull.bottom, hull.theta);
    let (x0, x1) = (hull.lo - r - 0.10, hull.hi + r + 0.10);
    let hull_c = hull.to_world(DVec2::new(0.5 * (x0 + x1), bottom + 0.13));
    sc.prims.push(Prim::Box {
        c: v(hull_c),
        h: [0.5 * (x1 - x0) as f32, 0.13],
        angle: theta as f32,
        color: HULL,
    });
    sc.prims.push(Prim::Box {
        c: v(hull.to_world(DVec2::new(0.5 * (x0 + x1), bottom + 0.245))),
        h: [0.5 * (x1 - x0) as f32 - 0.02, 0.015],
        angle: theta as f32,
        color: HULL_DARK,
    });
    let top = hull.top;
    let hinge = DVec2::new(model.chassis.hinge[0], model.chassis.hinge[1]);
    if hinge.y > top {
        sc.prims.push(Prim::Box {
            c: v(hull.to_world(DVec2::new(hinge.x, 0.5 * (top + hinge.y)))),
            h: [0.035, (0.5 * (hinge.y - top)) as f32],
            angle: theta as f32,
            color: HULL_DARK,
        });
    }
}

/// The track belt as a closed polyline [m]: the lower run under the road wheels at `centres`,
/// the upper run over the sprocket and the idler (`ends`, of radius `rs` [m]).
fn track_belt(hull: &Hull, centres: &[DVec2], ends: [DVec2; 2], rs: f32) -> Vec<DVec2> {
    let ([sprocket, idler], rot) = (ends, hull.rot);
    let under: Vec<DVec2> = centres
        .iter()
        .map(|c| *c - DVec2::new(0.0, hull.r))
        .collect();
    let top_s = sprocket + rot.rotate(DVec2::new(0.0, rs as f64));
    let top_i = idler + rot.rotate(DVec2::new(0.0, rs as f64));
    let mut belt = vec![top_s];
    belt.push(sprocket - rot.rotate(DVec2::new(rs as f64 * 0.7, 0.0)));
    belt.push(under[0] - DVec2::new(0.02, 0.0));
    belt.extend(under.iter().copied());
    belt.push(under[under.len() - 1] + DVec2::new(0.02, 0.0));
    belt.push(idler + rot.rotate(DVec2::new(rs as f64 * 0.7, 0.0)));
    belt.push(top_i);
    belt.push(top_s);
    belt
}

/// The track along `belt` and its shoes moving with it: marks spaced `pitch` along the
/// polyline, shifted by the distance driven (the hinge's world x `x_a` [m]).
fn track(belt: &[DVec2], x_a: f64, sc: &mut Scene) {
    let tw = 0.012f32;
    for w in belt.windows(2) {
        sc.prims.push(Prim::Segment {
            a: v(w[0]),
            b: v(w[1]),
            w: tw,
            color: TRACK,
        });
    }
    let pitch = 0.06;
    let lengths: Vec<f64> = belt.windows(2).map(|w| (w[1] - w[0]).length()).collect();
    let total: f64 = lengths.iter().sum();
    let shift = (x_a).rem_euclid(pitch);
    let mut d = shift;
    while d < total {
        let (mut acc, mut k) = (0.0, 0);
        while k < lengths.len() && acc + lengths[k] < d {
            acc += lengths[k];
            k += 1;
        }
        if k < lengths.len() && lengths[k] > 0.0 {
            let p = belt[k] + (belt[k + 1] - belt[k]) * ((d - acc) / lengths[k]);
            sc.prims.push(Prim::Circle {
                c: v(p),
                r: 0.011,
                color: [0.32, 0.32, 0.32, 1.0],
            });
        }
        d += pitch;
    }
}

/// The sprocket and the idler (`ends`, of radius `rs` [m]) and the road wheels at `centres`,
/// each with its hub.
fn wheels(hull: &Hull, centres: &[DVec2], ends: [DVec2; 2], rs: f32, sc: &mut Scene) {
    let r = hull.r;
    for p in ends {
        sc.prims.push(Prim::Circle {
            c: v(p),
            r: rs,
            color: WHEEL,
        });
        sc.prims.push(Prim::Circle {
            c: v(p),
            r: rs * 0.35,
            color: HUB,
        });
    }
    for c in centres {
        sc.prims.push(Prim::Circle {
            c: v(*c),
            r: r as f32 - 0.004,
            color: WHEEL,
        });
        sc.prims.push(Prim::Circle {
            c: v(*c),
            r: r as f32 * 0.35,
            color: HUB,
        });
    }
}

/// The arm, its deviations magnified: the nominal arm as a ghost if asked for, the dampers,
/// the links, the joints and masses, and the hinges' labels.
fn arm(model: &Model, s: &Sample, opt: &ViewOptions, hull: &Hull, sc: &mut Scene) {
    let (arm, theta) = (&model.arm, hull.theta);
    let a = DVec2::new(s.x_a, model.hinge_height() + s.z_a);
    let k = opt.magnification;
    let shown = arm.pose([a.x, a.y], theta, [s.q[0] * k, s.q[1] * k]);
    let (b, c) = (DVec2::from(shown.b), DVec2::from(shown.c));
    if opt.ghost {
        let nominal = arm.pose([a.x, a.y], theta, [0.0, 0.0]);
        for (p, q) in [
            (a, DVec2::from(nominal.b)),
            (DVec2::from(nominal.b), DVec2::from(nominal.c)),
        ] {
            sc.prims.push(Prim::Segment {
                a: v(p),
                b: v(q),
                w: 0.018,
                color: GHOST,
            });
        }
    }
    dampers(model, s, opt, hull, &shown, a, sc);
    for (p, q) in [(a, b), (b, c)] {
        sc.prims.push(Prim::Segment {
            a: v(p),
            b: v(q),
            w: 0.024,
            color: LINK,
        });
    }
    sc.prims.push(Prim::Circle {
        c: v(a),
        r: 0.035,
        color: JOINT,
    });
    let mass_r = |m: f64| (0.025 + 0.012 * m.cbrt()) as f32;
    for (p, m) in [(b, arm.m_b), (c, arm.m_c)] {
        sc.prims.push(Prim::Circle {
            c: v(p),
            r: mass_r(m),
            color: MASS,
        });
    }
    for (p, t) in [(a, "A shoulder"), (b, "B elbow"), (c, "C gripper")] {
        sc.labels.push(Label {
            at: v(p + DVec2::new(0.04, 0.05)),
            text: t.into(),
        });
    }
}

/// The dampers of the arm `shown` with hinge A at `a` [m]: body end on the preceding body, rod
/// end on the lever; the bracket that holds the body end, the cylinder in the colour of its
/// force, then the rod.
fn dampers(
    model: &Model,
    s: &Sample,
    opt: &ViewOptions,
    hull: &Hull,
    shown: &ArmPose,
    a: DVec2,
    sc: &mut Scene,
) {
    let (arm, theta) = (&model.arm, hull.theta);
    let b = DVec2::from(shown.b);
    let joints = [(a, theta), (b, shown.p1)];
    for kd in 0..2 {
        if matches!(model.dampers[kd].kind, mrarm_core::damper::DamperKind::None) {
            continue;
        }
        let mount = &model.mounts[kd];
        let (joint, frame) = joints[kd];
        let lever_nominal = if kd == 0 { arm.alpha1 } else { arm.alpha2 };
        // the preceding body's frame with the lever's nominal direction along +x
        let base = DVec2::from_angle(frame + lever_nominal);
        let body = joint + base.rotate(DVec2::from(mount.body_end()));
        // the bracket that holds the damper's body end on its body: a strut down to the hull's
        // top for damper 1, to the nearest point of link AB for damper 2
        let foot = if kd == 0 {
            let local = DVec2::new(hull.rot.x, -hull.rot.y).rotate(body - hull.o);
            hull.to_world(DVec2::new(local.x, hull.top.min(local.y)))
        } else {
            let ab = b - a;
            let u = ((body - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
            a + ab * u
        };
        sc.prims.push(Prim::Segment {
            a: v(foot),
            b: v(body),
            w: 0.010,
            color: if kd == 0 { HULL_DARK } else { LINK },
        });
        let lever_dir = DVec2::from_angle(if kd == 0 { shown.p1 } else { shown.p2 });
        let rod_end = joint + lever_dir * mount.distance;
        let axis = rod_end - body;
        let len = axis.length().max(1e-6);
        let cyl_end = body + axis / len * (0.6 * mount.length);
        sc.prims.push(Prim::Segment {
            a: v(body),
            b: v(cyl_end),
            w: 0.022,
            color: damper_color(s.r[kd], opt.force_scale),
        });
        sc.prims.push(Prim::Segment {
            a: v(cyl_end),
            b: v(rod_end),
            w: 0.008,
            color: ROD,
        });
        sc.prims.push(Prim::Circle {
            c: v(body),
            r: 0.012,
            color: JOINT,
        });
    }
}

/// The two-mass oscillator: its wheel (of the radius the model rolls it with), the suspension
/// damper in the colour of its force, and the body.
fn quarter_car(model: &Model, s: &Sample, sc: &mut Scene) {
    let r = model.plant.wheel_radius(model);
    let x = s.x_a;
    let zu = r + s.q[1];
    let zs = r + 0.35 + s.q[0];
    sc.focus = focus(model, s);
    sc.prims.push(Prim::Circle {
        c: [x as f32, zu as f32],
        r: r as f32,
        color: WHEEL,
    });
    sc.prims.push(Prim::Segment {
        a: [x as f32, zu as f32],
        b: [x as f32, zs as f32],
        w: 0.02,
        color: damper_color(s.r[0], 500.0),
    });
    sc.prims.push(Prim::Box {
        c: [x as f32, zs as f32 + 0.06],
        h: [0.18, 0.06],
        angle: 0.0,
        color: HULL,
    });
}

/// The road over the visible world x range `x` [m]: the ground with its rectangular
/// protrusions and the surface line, or a tabulated profile filled down to 10 m below.
fn road(road: &Road, x: [f64; 2], sc: &mut Scene) {
    let (lo, hi) = (x[0] as f32, x[1] as f32);
    match road {
        Road::Rects(rs) => {
            sc.prims.push(Prim::Box {
                c: [0.5 * (lo + hi), -5.0],
                h: [0.5 * (hi - lo), 5.0],
                angle: 0.0,
                color: GROUND,
            });
            for q in rs.iter().filter(|q| q.x1 >= x[0] && q.x0 <= x[1]) {
                sc.prims.push(Prim::Box {
                    c: [0.5 * (q.x0 + q.x1) as f32, 0.5 * q.h as f32],
                    h: [0.5 * (q.x1 - q.x0) as f32, 0.5 * q.h as f32],
                    angle: 0.0,
                    color: GROUND,
                });
            }
            sc.prims.push(Prim::Segment {
                a: [lo, 0.0],
                b: [hi, 0.0],
                w: 0.004,
                color: SURFACE,
            });
        }
        Road::Grid(_) => {
            let n = 400;
            let pts: Vec<[f32; 2]> = (0..=n)
                .map(|i| {
                    let xx = x[0] + (x[1] - x[0]) * i as f64 / n as f64;
                    [xx as f32, road.ground(xx) as f32]
                })
                .collect();
            for w in pts.windows(2) {
                // fill under the profile with thin columns down to 1 m below, then the surface line
                let (a, b) = (w[0], w[1]);
                let top = a[1].max(b[1]);
                sc.prims.push(Prim::Box {
                    c: [0.5 * (a[0] + b[0]), 0.5 * (top - 10.0)],
                    h: [0.5 * (b[0] - a[0]) + 1e-3, 0.5 * (top + 10.0)],
                    angle: 0.0,
                    color: GROUND,
                });
                sc.prims.push(Prim::Segment {
                    a,
                    b,
                    w: 0.004,
                    color: SURFACE,
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mrarm_core::run::Simulation;
    use mrarm_core::Scenario;

    /// The two-mass oscillator's wheel is drawn, and framed, at `quarter_car.wheel_radius`, the
    /// radius its road envelope is built with, not at the robot's `chassis.wheel_radius`.
    #[test]
    fn the_oscillators_wheel_is_drawn_at_the_radius_the_model_rolls_it_with() {
        let text = mrarm_core::presets::find("quarter-car").unwrap().text;
        let overrides = ["quarter_car.wheel_radius=0.1".to_string()];
        let s = Scenario::from_toml_with_overrides(text, "quarter-car", &overrides).unwrap();
        let model = Model::build(&s, &mrarm_core::presets::read_data).unwrap();
        assert_ne!(model.chassis.wheel_radius, 0.1);
        let sample = Simulation::new(model.clone()).sample();
        let opt = ViewOptions {
            magnification: 1.0,
            ghost: false,
            force_scale: 300.0,
            x_range: [-2.0, 2.0],
        };
        let wheel = build(&model, &sample, &opt)
            .prims
            .into_iter()
            .find_map(|p| match p {
                Prim::Circle { c, r, color } if color == WHEEL => Some((c, r)),
                _ => None,
            });
        let (centre, r) = wheel.expect("the oscillator's wheel is drawn");
        assert_eq!(r, 0.1);
        assert!((centre[1] as f64 - (0.1 + sample.q[1])).abs() < 1e-6);
        assert!((bounds(&model, &sample)[3] - 0.65).abs() < 1e-12);
    }
}
