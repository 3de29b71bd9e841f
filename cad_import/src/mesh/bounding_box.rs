//! Axis-aligned bounding boxes.

use nalgebra::Vector3;

/// An axis-aligned box, in the axes of the frame its points were given in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingBox {
    /// \[m\] the smallest x, y, z.
    pub min: Vector3<f64>,
    /// \[m\] the largest x, y, z.
    pub max: Vector3<f64>,
}

impl BoundingBox {
    /// The smallest box holding `points`; `None` when there are none.
    pub fn of_points<'a>(points: impl IntoIterator<Item = &'a Vector3<f64>>) -> Option<BoundingBox> {
        let mut points = points.into_iter();
        let first = *points.next()?;
        Some(
            points.fold(BoundingBox { min: first, max: first }, |b, p| BoundingBox {
                min: b.min.inf(p),
                max: b.max.sup(p),
            }),
        )
    }

    /// \[m\] side lengths along x, y, z.
    pub fn size(&self) -> Vector3<f64> {
        self.max - self.min
    }

    /// \[m\] the centre.
    pub fn center(&self) -> Vector3<f64> {
        (self.min + self.max) * 0.5
    }

    /// \[m\] length of the diagonal (the box's largest extent).
    pub fn diagonal(&self) -> f64 {
        self.size().norm()
    }

    /// Whether `volume` \[m³\] is a volume at all for a solid of this size: above
    /// single precision's resolution of it (1e-6 × the diagonal³); a flat or
    /// degenerate mesh encloses less.
    pub fn resolves_volume(&self, volume: f64) -> bool {
        volume > 1e-6 * self.diagonal().powi(3)
    }

    /// Whether `p` \[m\] lies inside the box grown by `margin` \[m\] on every side.
    pub fn contains(&self, p: &Vector3<f64>, margin: f64) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] - margin && p[k] <= self.max[k] + margin)
    }

    /// \[m\] how far `p` lies outside the box (0 inside).
    pub fn distance_outside(&self, p: &Vector3<f64>) -> f64 {
        let below = self.min - p;
        let above = p - self.max;
        below.sup(&above).sup(&Vector3::zeros()).norm()
    }

    /// The smallest box holding this one and `other`.
    pub fn union(&self, other: &BoundingBox) -> BoundingBox {
        BoundingBox { min: self.min.inf(&other.min), max: self.max.sup(&other.max) }
    }
}
