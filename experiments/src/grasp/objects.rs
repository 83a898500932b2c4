//! The objects, posts and what the gripper holds during a trial: the context the operator and
//! the hooks share.

use nalgebra::{Isometry3, Point3};
use oxotica_core::collision::{PlacedShape, placed_shape, separation};
use oxotica_core::{Geometry, ObjectId};

/// What the hooks and the operator share during a trial.
pub struct GraspState {
    pub objects: Vec<TrackedObject>,
    /// Index into `objects` of the held one.
    pub held: Option<usize>,
    /// The held object's pose in the grasp frame.
    pub(crate) held_offset: Isometry3<f64>,
    pub placed: usize,
    /// The grasp frame's pose after the last solve.
    pub grasp_pose: Isometry3<f64>,
    pub posts: Vec<(ObjectId, PlacedShape, Isometry3<f64>)>,
    /// A point-sized ball, for distances from a point to the obstacles (built once).
    probe: PlacedShape,
    /// Per cycle: the smallest signed distance between the robot and the scene (m).
    pub clearance: Vec<f64>,
    pub attach_times: Vec<f64>,
    /// For the viewer: `(cycle, object index, new pose)` whenever an object moves.
    pub moves: Vec<(usize, usize, Isometry3<f64>)>,
    /// For the viewer: `(cycle, what happened)` (attach, release).
    pub events: Vec<(usize, String)>,
    /// The operator's gripper yaw command (what the unassisted mode's orientation goal follows).
    pub operator_yaw: f64,
}

pub struct TrackedObject {
    pub name: String,
    pub id: ObjectId,
    pub colour: [u8; 3],
    pub grasp_yaw: f64,
    pub symmetric: bool,
    pub pose: Isometry3<f64>,
    pub shape: PlacedShape,
    pub in_bin: bool,
}

impl TrackedObject {
    /// Where the grasp frame goes to take it: the object's centre.
    pub fn grasp_point(&self) -> Point3<f64> {
        Point3::from(self.pose.translation.vector)
    }
}

impl GraspState {
    /// The objects and posts at the start of a trial: nothing held or placed.
    pub fn new(objects: Vec<TrackedObject>, posts: Vec<(ObjectId, PlacedShape, Isometry3<f64>)>) -> Self {
        GraspState {
            objects,
            held: None,
            held_offset: Isometry3::identity(),
            placed: 0,
            grasp_pose: Isometry3::identity(),
            posts,
            probe: placed_shape(&Geometry::Sphere { radius: 1e-6 }, &Isometry3::identity())
                .expect("a sphere has a shape"),
            clearance: Vec::new(),
            attach_times: Vec::new(),
            moves: Vec::new(),
            events: Vec::new(),
            operator_yaw: 0.0,
        }
    }

    /// The unplaced, unheld object whose grasp point is closest to `p` (intent prediction).
    pub fn closest_object(&self, p: &Point3<f64>) -> Option<usize> {
        (0..self.objects.len()).filter(|&i| !self.objects[i].in_bin && self.held != Some(i)).min_by(|&a, &b| {
            let da = (self.objects[a].grasp_point() - p).norm();
            let db = (self.objects[b].grasp_point() - p).norm();
            da.total_cmp(&db)
        })
    }

    /// Closest point of every obstacle (posts and the objects other than `except`) to `p`,
    /// with its distance.
    pub fn obstacle_points(&self, p: &Point3<f64>, except: Option<usize>) -> Vec<(Point3<f64>, f64)> {
        let probe = &self.probe;
        let at = Isometry3::translation(p.x, p.y, p.z);
        let mut out = Vec::new();
        for (_, shape, pose) in &self.posts {
            if let Some(s) = separation(probe, &at, shape, pose) {
                out.push((s.point_b, s.distance));
            }
        }
        for (i, o) in self.objects.iter().enumerate() {
            if o.in_bin || Some(i) == except || Some(i) == self.held {
                continue;
            }
            if let Some(s) = separation(probe, &at, &o.shape, &o.pose) {
                out.push((s.point_b, s.distance));
            }
        }
        out
    }
}
