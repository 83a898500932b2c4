//! The scene: named objects with a pose, an optional shape and a collision flag, and the
//! environment history `e_{0:t}` (plain data: points logged with a delay) that the
//! shared-autonomy maps read and the policy loop feeds.

use std::collections::VecDeque;

use nalgebra::{Isometry3, Point3};

use crate::collision::{PlacedShape, placed_shape};
use crate::robot::Geometry;

/// Handle of a scene object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ObjectId(usize);

impl ObjectId {
    pub fn index(self) -> usize {
        self.0
    }
}

#[derive(Debug, Clone)]
pub struct SceneObject {
    name: String,
    pose: Isometry3<f64>,
    geometry: Option<Geometry>,
    shape: Option<PlacedShape>,
    collides: bool,
}

impl SceneObject {
    pub fn name(&self) -> &str {
        &self.name
    }
    /// World pose of the object's frame.
    pub fn pose(&self) -> &Isometry3<f64> {
        &self.pose
    }
    pub fn geometry(&self) -> Option<&Geometry> {
        self.geometry.as_ref()
    }
    /// The collision shape; `None` for markers (targets, frames) and unloaded meshes.
    pub fn shape(&self) -> Option<&PlacedShape> {
        self.shape.as_ref()
    }
    /// Whether collision-aware maps consider this object.
    pub fn collides(&self) -> bool {
        self.collides && self.shape.is_some()
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SceneError {
    #[error("scene object '{0}' is defined twice")]
    Duplicate(String),
    #[error("scene object '{name}': {what}")]
    Invalid { name: String, what: String },
    #[error("unknown scene object '{name}'; objects are: {valid}")]
    Unknown { name: String, valid: String },
}

/// Named objects in world coordinates, and the environment history.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    objects: Vec<SceneObject>,
    history: EnvironmentHistory,
}

impl Scene {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds an object; a shape-less object is a marker (a target frame, say).
    pub fn add(
        &mut self,
        name: &str,
        pose: Isometry3<f64>,
        geometry: Option<Geometry>,
        collides: bool,
    ) -> Result<ObjectId, SceneError> {
        if self.find(name).is_some() {
            return Err(SceneError::Duplicate(name.into()));
        }
        if !pose.to_homogeneous().iter().all(|v| v.is_finite()) {
            return Err(SceneError::Invalid { name: name.into(), what: "pose is not finite".into() });
        }
        let shape = geometry.as_ref().and_then(|g| placed_shape(g, &Isometry3::identity()));
        self.objects.push(SceneObject { name: name.into(), pose, geometry, shape, collides });
        Ok(ObjectId(self.objects.len() - 1))
    }

    pub fn find(&self, name: &str) -> Option<ObjectId> {
        self.objects.iter().position(|o| o.name == name).map(ObjectId)
    }

    /// Like [`Scene::find`], with an error listing the objects there are.
    pub fn lookup(&self, name: &str) -> Result<ObjectId, SceneError> {
        self.find(name).ok_or_else(|| SceneError::Unknown {
            name: name.into(),
            valid: if self.objects.is_empty() {
                "(none)".into()
            } else {
                self.objects.iter().map(|o| o.name.as_str()).collect::<Vec<_>>().join(", ")
            },
        })
    }

    pub fn object(&self, id: ObjectId) -> &SceneObject {
        &self.objects[id.0]
    }

    pub fn objects(&self) -> impl Iterator<Item = (ObjectId, &SceneObject)> {
        self.objects.iter().enumerate().map(|(i, o)| (ObjectId(i), o))
    }

    /// Moves an object (objects the robot carries, targets that follow the human input).
    pub fn set_pose(&mut self, id: ObjectId, pose: Isometry3<f64>) {
        self.objects[id.0].pose = pose;
    }

    pub fn set_collides(&mut self, id: ObjectId, collides: bool) {
        self.objects[id.0].collides = collides;
    }

    /// The environment history `e_{0:t}`.
    pub fn history(&self) -> &EnvironmentHistory {
        &self.history
    }

    pub fn history_mut(&mut self) -> &mut EnvironmentHistory {
        &mut self.history
    }

    /// Starts an empty history whose points become visible `delay` cycles after logging.
    pub fn set_history_delay(&mut self, delay: usize) {
        self.history = EnvironmentHistory::with_delay(delay);
    }
}

/// The environment history `e_{0:t}`: one point logged per control cycle, visible to maps and
/// shapers only `delay` cycles later (the paper delays logging to avoid large repulsive
/// potentials from the point just sprayed).
#[derive(Debug, Clone, Default)]
pub struct EnvironmentHistory {
    visible: Vec<Point3<f64>>,
    pending: VecDeque<Point3<f64>>,
    delay: usize,
}

impl EnvironmentHistory {
    /// An empty history whose points become visible `delay` cycles after they are logged.
    pub fn with_delay(delay: usize) -> Self {
        EnvironmentHistory { visible: Vec::new(), pending: VecDeque::with_capacity(delay + 1), delay }
    }

    /// Reserves room so that logging `additional` more points does not reallocate.
    pub fn reserve(&mut self, additional: usize) {
        self.visible.reserve(additional);
    }

    /// Logs this cycle's point; returns the point that became visible with it, if any (the one
    /// logged `delay` cycles ago).
    pub fn log(&mut self, point: Point3<f64>) -> Option<Point3<f64>> {
        self.pending.push_back(point);
        if self.pending.len() > self.delay {
            let p = self.pending.pop_front()?;
            self.visible.push(p);
            return Some(p);
        }
        None
    }

    /// The points visible now, oldest first.
    pub fn points(&self) -> &[Point3<f64>] {
        &self.visible
    }

    pub fn delay(&self) -> usize {
        self.delay
    }

    /// Points logged but not yet visible.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }

    pub fn clear(&mut self) {
        self.visible.clear();
        self.pending.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_delays_points() {
        let mut h = EnvironmentHistory::with_delay(2);
        assert_eq!(h.log(Point3::new(1.0, 0.0, 0.0)), None);
        assert_eq!(h.log(Point3::new(2.0, 0.0, 0.0)), None);
        assert!(h.points().is_empty());
        assert_eq!(h.log(Point3::new(3.0, 0.0, 0.0)), Some(Point3::new(1.0, 0.0, 0.0)));
        assert_eq!(h.points(), &[Point3::new(1.0, 0.0, 0.0)]);
        assert_eq!(h.pending(), 2);
        let mut immediate = EnvironmentHistory::with_delay(0);
        immediate.log(Point3::origin());
        assert_eq!(immediate.points().len(), 1);
    }

    #[test]
    fn scene_lookup_errors_list_objects() {
        let mut scene = Scene::new();
        scene.add("table", Isometry3::identity(), Some(Geometry::Sphere { radius: 1.0 }), true).unwrap();
        assert_eq!(scene.add("table", Isometry3::identity(), None, false), Err(SceneError::Duplicate("table".into())));
        let err = scene.lookup("chair").unwrap_err().to_string();
        assert!(err.contains("chair") && err.contains("table"), "{err}");
    }
}
