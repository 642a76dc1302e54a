//! A small dynamics engine written for the referee's tests, independent of semdyn's
//! model and engines: it reads the URDF with urdf-rs itself and runs Newton–Euler in
//! world coordinates (Craig, *Introduction to Robotics*, 3rd ed., §6.5, with every
//! vector in the base frame), one link after another. Each [`Mistake`] makes it read
//! the model the way a known convention mistake does, so that the referee's diagnosis
//! can be checked against a mistake made on purpose.

#![allow(dead_code)]

use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Vector3};
use semdyn::testing::{Answer, Conventions, NotAnswered, UserEngine};

/// The shipped cases it reads: serial, without mimic joints.
pub const SERIAL: [&str; 10] = [
    "synthetic_planar2",
    "synthetic_prismatic",
    "synthetic_negative_tilted_axes",
    "synthetic_inertial_rpy",
    "synthetic_fixed_rotated",
    "synthetic_youbot5",
    "ur5",
    "panda7",
    "kinova6",
    "youbot_store",
];

/// A mistake the engine makes on purpose.
#[derive(Clone, Debug, PartialEq)]
pub enum Mistake {
    /// None: the engine is right.
    None,
    /// The link's CoM read in its child joint's frame (KDL's segment tip frame).
    TipFrameCom(&'static str),
    /// The link's tensor (about its CoM in URDF) taken as about the link origin.
    InertiaAboutOrigin(&'static str),
    /// The joint's axis with the other sign.
    FlippedAxis(&'static str),
    /// The joints read in the reverse of the order it declares.
    ReversedOrder,
    /// The joint it declares at position `k` read as its joint `order[k]`.
    Order(Vec<usize>),
    /// The link's mass read as grams (×1000).
    Grams(&'static str),
    /// Joint values taken in degrees while radians are declared.
    Degrees,
    /// youBot raw angles (zero at the stops) expected where candle angles are sent:
    /// it takes off the candle offsets.
    RawAngles([f64; 5]),
    /// Jacobians in the link's own axes while world-aligned ones are declared.
    LocalJacobian,
    /// The mass matrix with only its upper triangle filled.
    UpperTriangleOnly,
}

struct Body {
    name: String,
    mass: f64,
    /// In the link frame.
    com: Vector3<f64>,
    /// About the CoM, in the link frame.
    inertia: Matrix3<f64>,
}

struct Hinge {
    name: String,
    parent: usize,
    child: usize,
    origin_r: Rotation3<f64>,
    origin_p: Vector3<f64>,
    axis: Vector3<f64>,
    prismatic: bool,
    /// Its index in `q`, `None` when fixed.
    coordinate: Option<usize>,
}

/// The engine.
pub struct Independent {
    name: String,
    bodies: Vec<Body>,
    /// In the order parents come first.
    hinges: Vec<Hinge>,
    joints: Vec<String>,
    gravity: Vector3<f64>,
    mistake: Mistake,
}

fn rpy(r: &[f64; 3]) -> Rotation3<f64> {
    // URDF: fixed-axis roll, pitch, yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll).
    Rotation3::from_axis_angle(&Vector3::z_axis(), r[2])
        * Rotation3::from_axis_angle(&Vector3::y_axis(), r[1])
        * Rotation3::from_axis_angle(&Vector3::x_axis(), r[0])
}

/// World pose of every link at `q`, and each hinge's axis and origin in the world.
struct Kinematics {
    r: Vec<Rotation3<f64>>,
    p: Vec<Vector3<f64>>,
}

impl Independent {
    /// The engine of the URDF `text`, making `mistake`.
    pub fn new(name: &str, text: &str, mistake: Mistake) -> Independent {
        let robot = urdf_rs::read_from_string(text).expect("the test's URDF reads");
        let index = |n: &str| robot.links.iter().position(|l| l.name == n).unwrap();
        let bodies: Vec<Body> = robot
            .links
            .iter()
            .map(|l| {
                let i = &l.inertial;
                let r = rpy(&i.origin.rpy.0);
                let t = &i.inertia;
                let tensor = Matrix3::new(
                    t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
                );
                Body {
                    name: l.name.clone(),
                    mass: i.mass.value,
                    com: Vector3::from(i.origin.xyz.0),
                    inertia: r.matrix() * tensor * r.matrix().transpose(),
                }
            })
            .collect();
        // Parents first: the root is the link that is no joint's child.
        let children: Vec<usize> = robot.joints.iter().map(|j| index(&j.child.link)).collect();
        let root = (0..bodies.len()).find(|i| !children.contains(i)).unwrap();
        let mut placed = vec![root];
        let mut order = Vec::new();
        while order.len() < robot.joints.len() {
            for (k, j) in robot.joints.iter().enumerate() {
                if !order.contains(&k) && placed.contains(&index(&j.parent.link)) {
                    order.push(k);
                    placed.push(index(&j.child.link));
                }
            }
        }
        let mut joints = Vec::new();
        let hinges = order
            .iter()
            .map(|&k| {
                let j = &robot.joints[k];
                let fixed = matches!(j.joint_type, urdf_rs::JointType::Fixed);
                let coordinate = (!fixed).then(|| {
                    joints.push(j.name.clone());
                    joints.len() - 1
                });
                Hinge {
                    name: j.name.clone(),
                    parent: index(&j.parent.link),
                    child: index(&j.child.link),
                    origin_r: rpy(&j.origin.rpy.0),
                    origin_p: Vector3::from(j.origin.xyz.0),
                    // A fixed joint's axis may be zero: it is never used.
                    axis: if fixed {
                        Vector3::x()
                    } else {
                        Vector3::from(j.axis.xyz.0).normalize()
                    },
                    prismatic: matches!(j.joint_type, urdf_rs::JointType::Prismatic),
                    coordinate,
                }
            })
            .collect();
        let mut e = Independent {
            name: name.to_string(),
            bodies,
            hinges,
            joints,
            gravity: Vector3::new(0.0, 0.0, -9.81),
            mistake: mistake.clone(),
        };
        if mistake == Mistake::ReversedOrder {
            e.mistake = Mistake::Order((0..e.joints.len()).rev().collect());
        }
        e.misread();
        e
    }

    /// Reads the model the mistaken way.
    fn misread(&mut self) {
        let body = |e: &Independent, n: &str| e.bodies.iter().position(|b| b.name == n).unwrap();
        match self.mistake.clone() {
            Mistake::TipFrameCom(link) => {
                let b = body(self, link);
                let child = self.hinges.iter().find(|h| h.parent == b).unwrap();
                let c = self.bodies[b].com;
                self.bodies[b].com = child.origin_p + child.origin_r * c;
            }
            Mistake::InertiaAboutOrigin(link) => {
                let b = body(self, link);
                let (m, c) = (self.bodies[b].mass, self.bodies[b].com);
                self.bodies[b].inertia -=
                    m * (c.norm_squared() * Matrix3::identity() - c * c.transpose());
            }
            Mistake::FlippedAxis(joint) => {
                let h = self.hinges.iter_mut().find(|h| h.name == joint).unwrap();
                h.axis = -h.axis;
            }
            Mistake::Grams(link) => {
                let b = body(self, link);
                self.bodies[b].mass *= 1000.0;
            }
            _ => {}
        }
    }

    fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Whether coordinate `k` is a rotation.
    fn revolute(&self, k: usize) -> bool {
        self.hinges
            .iter()
            .any(|h| h.coordinate == Some(k) && !h.prismatic)
    }

    /// Degrees to radians on the revolute coordinates (`back`: the other way).
    fn degrees(&self, v: &mut [f64], back: bool) {
        for (k, a) in v.iter_mut().enumerate() {
            if self.revolute(k) {
                *a = if back { a.to_degrees() } else { a.to_radians() };
            }
        }
    }

    /// `q` as the engine reads what it is sent.
    fn read(&self, x: &[f64]) -> Vec<f64> {
        let mut q = x.to_vec();
        match &self.mistake {
            Mistake::Order(o) => q = self.unorder(o, x),
            Mistake::Degrees => self.degrees(&mut q, false),
            Mistake::RawAngles(c) => q.iter_mut().zip(c).for_each(|(v, c)| *v -= c),
            _ => {}
        }
        q
    }

    /// Rates (velocities, accelerations) as it reads them.
    fn read_rate(&self, x: &[f64]) -> Vec<f64> {
        let mut v = x.to_vec();
        match &self.mistake {
            Mistake::Order(o) => v = self.unorder(o, x),
            Mistake::Degrees => self.degrees(&mut v, false),
            _ => {}
        }
        v
    }

    /// What it was sent, in its own order under `Order(o)`.
    fn unorder(&self, o: &[usize], x: &[f64]) -> Vec<f64> {
        let mut q = vec![0.0; x.len()];
        for (k, &e) in o.iter().enumerate() {
            q[e] = x[k];
        }
        q
    }

    /// A result in the order it writes it.
    fn write(&self, v: Vec<f64>) -> Vec<f64> {
        match &self.mistake {
            Mistake::Order(o) => o.iter().map(|&e| v[e]).collect(),
            _ => v,
        }
    }

    fn kinematics(&self, q: &[f64]) -> Kinematics {
        let n = self.bodies.len();
        let mut r = vec![Rotation3::identity(); n];
        let mut p = vec![Vector3::zeros(); n];
        for h in &self.hinges {
            let x = h.coordinate.map_or(0.0, |k| q[k]);
            let (rp, pp) = (r[h.parent], p[h.parent]);
            let base_r = rp * h.origin_r;
            let base_p = pp + rp * h.origin_p;
            if h.prismatic {
                r[h.child] = base_r;
                p[h.child] = base_p + base_r * (h.axis * x);
            } else {
                r[h.child] =
                    base_r * Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(h.axis), x);
                p[h.child] = base_p;
            }
        }
        Kinematics { r, p }
    }

    /// Newton–Euler: the joint torques for `(q, q̇, q̈)` under `gravity`.
    fn rnea(&self, q: &[f64], qd: &[f64], qdd: &[f64], gravity: Vector3<f64>) -> Vec<f64> {
        let k = self.kinematics(q);
        let n = self.bodies.len();
        let mut w = vec![Vector3::zeros(); n];
        let mut dw = vec![Vector3::zeros(); n];
        // The acceleration of each link origin; the base accelerates against gravity.
        let mut a = vec![-gravity; n];
        let mut order = Vec::new();
        for h in &self.hinges {
            let (c, pa) = (h.child, h.parent);
            let axis = k.r[c] * h.axis;
            let (x, v) = h.coordinate.map_or((0.0, 0.0), |j| (qd[j], qdd[j]));
            let d = k.p[c] - k.p[pa];
            let origin = a[pa] + dw[pa].cross(&d) + w[pa].cross(&w[pa].cross(&d));
            if h.prismatic {
                w[c] = w[pa];
                dw[c] = dw[pa];
                a[c] = origin + axis * v + 2.0 * w[pa].cross(&(axis * x));
            } else {
                w[c] = w[pa] + axis * x;
                dw[c] = dw[pa] + axis * v + w[pa].cross(&(axis * x));
                a[c] = origin;
            }
            order.push(c);
        }
        let mut f = vec![Vector3::zeros(); n];
        let mut m = vec![Vector3::zeros(); n];
        for &c in &order {
            let b = &self.bodies[c];
            let rc = k.r[c] * b.com;
            let ac = a[c] + dw[c].cross(&rc) + w[c].cross(&w[c].cross(&rc));
            let iw = k.r[c].matrix() * b.inertia * k.r[c].matrix().transpose();
            f[c] = b.mass * ac;
            // Moment about the link origin.
            m[c] = iw * dw[c] + w[c].cross(&(iw * w[c])) + rc.cross(&f[c]);
        }
        let mut tau = vec![0.0; self.dof()];
        for h in self.hinges.iter().rev() {
            let (c, pa) = (h.child, h.parent);
            let axis = k.r[c] * h.axis;
            if let Some(j) = h.coordinate {
                tau[j] = if h.prismatic {
                    axis.dot(&f[c])
                } else {
                    axis.dot(&m[c])
                };
            }
            let d = k.p[c] - k.p[pa];
            let (fc, mc) = (f[c], m[c]);
            f[pa] += fc;
            m[pa] += mc + d.cross(&fc);
        }
        tau
    }

    fn mass(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let zero = vec![0.0; n];
        DMatrix::from_fn(n, n, |i, j| {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            self.rnea(q, &zero, &e, Vector3::zeros())[i]
        })
    }

    /// The body of `link`.
    fn body(&self, link: &str) -> Answer<usize> {
        self.bodies
            .iter()
            .position(|x| x.name == link)
            .ok_or(NotAnswered::NotComputed)
    }

    /// The chain of hinges from the root to `link`.
    fn chain(&self, link: usize) -> Vec<&Hinge> {
        let mut out = Vec::new();
        let mut at = link;
        while let Some(h) = self.hinges.iter().find(|h| h.child == at) {
            out.push(h);
            at = h.parent;
        }
        out
    }
}

impl UserEngine for Independent {
    fn name(&self) -> String {
        self.name.clone()
    }

    fn conventions(&self) -> Conventions {
        // It declares its own joint order (the URDF's, parents first), radians, and
        // world-aligned Jacobians with linear rows first (the default).
        Conventions::default().joints(self.joints.clone())
    }

    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        let t = self.rnea(
            &self.read(q),
            &self.read_rate(qd),
            &self.read_rate(qdd),
            self.gravity,
        );
        Ok(self.write(t))
    }

    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        let z = vec![0.0; self.dof()];
        Ok(self.write(self.rnea(&self.read(q), &z, &z, self.gravity)))
    }

    fn mass_matrix(&mut self, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        let mut m = self.mass(&self.read(q));
        if let Mistake::Order(o) = &self.mistake {
            let n = m.nrows();
            m = DMatrix::from_fn(n, n, |i, j| m[(o[i], o[j])]);
        }
        if self.mistake == Mistake::UpperTriangleOnly {
            m = m.upper_triangle();
        }
        Ok(m.row_iter().map(|r| r.iter().copied().collect()).collect())
    }

    fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Answer<Vec<f64>> {
        let z = vec![0.0; self.dof()];
        let t = self.rnea(&self.read(q), &self.read_rate(qd), &z, Vector3::zeros());
        Ok(self.write(t))
    }

    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        let (q, qd) = (self.read(q), self.read_rate(qd));
        let z = vec![0.0; self.dof()];
        let bias = DVector::from_vec(self.rnea(&q, &qd, &z, self.gravity));
        let mut t = DVector::from_vec(tau.to_vec());
        if let Mistake::Order(o) = &self.mistake {
            t = DVector::from_vec(self.unorder(o, tau));
        }
        let a = self
            .mass(&q)
            .lu()
            .solve(&(t - bias))
            .ok_or_else(|| NotAnswered::from("singular mass matrix"))?;
        let mut a: Vec<f64> = a.iter().copied().collect();
        if self.mistake == Mistake::Degrees {
            self.degrees(&mut a, true);
        }
        Ok(self.write(a))
    }

    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        let b = self.body(link)?;
        let k = self.kinematics(&self.read(q));
        let (r, p) = (k.r[b].matrix(), k.p[b]);
        let mut x = [[0.0; 4]; 4];
        for i in 0..3 {
            for j in 0..3 {
                x[i][j] = r[(i, j)];
            }
            x[i][3] = p[i];
        }
        x[3][3] = 1.0;
        Ok(x)
    }

    fn jacobian(&mut self, link: &str, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        let b = self.body(link)?;
        let k = self.kinematics(&self.read(q));
        let n = self.dof();
        // Linear rows first, at the link origin, world axes (what it declares).
        let mut j = DMatrix::zeros(6, n);
        for h in self.chain(b) {
            let Some(c) = h.coordinate else { continue };
            let axis = k.r[h.child] * h.axis;
            let (lin, ang) = if h.prismatic {
                (axis, Vector3::zeros())
            } else {
                (axis.cross(&(k.p[b] - k.p[h.child])), axis)
            };
            for r in 0..3 {
                j[(r, c)] = lin[r];
                j[(r + 3, c)] = ang[r];
            }
        }
        if self.mistake == Mistake::LocalJacobian {
            let rt = k.r[b].matrix().transpose();
            for c in 0..n {
                let lin = rt * Vector3::new(j[(0, c)], j[(1, c)], j[(2, c)]);
                let ang = rt * Vector3::new(j[(3, c)], j[(4, c)], j[(5, c)]);
                for r in 0..3 {
                    j[(r, c)] = lin[r];
                    j[(r + 3, c)] = ang[r];
                }
            }
        }
        Ok(j.row_iter()
            .map(|r| self.write(r.iter().copied().collect()))
            .collect())
    }
}
