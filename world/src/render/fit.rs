//! The mapping from world metres (y up) to picture pixels (y down) that fits a scene into a
//! picture, centred, with a margin and the aspect ratio kept.

/// A uniform scale and an offset: world point `(x, y)` is drawn at
/// `(left + x * scale, top + (height - y) * scale)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Fit {
    /// Pixels per metre.
    pub(crate) scale: f64,
    /// Pixel x of world x = 0.
    pub(crate) left: f64,
    /// Pixel y of world y = `height`.
    pub(crate) top: f64,
    /// The scene's height (m).
    pub(crate) height: f64,
}

impl Fit {
    /// Fits a `width` x `height` m scene into a `px_w` x `px_h` pixel box leaving `margin`
    /// pixels on every side. A scene without extent is drawn at one pixel per metre.
    #[must_use]
    pub(crate) fn new(width: f64, height: f64, px_w: f64, px_h: f64, margin: f64) -> Self {
        let sx = (px_w - 2.0 * margin) / width;
        let sy = (px_h - 2.0 * margin) / height;
        let scale = sx.min(sy);
        let scale = if scale.is_finite() && scale > 0.0 {
            scale
        } else {
            1.0
        };
        Fit {
            scale,
            left: (px_w - width * scale) / 2.0,
            top: (px_h - height * scale) / 2.0,
            height,
        }
    }

    /// A world point in pixels.
    #[must_use]
    pub(crate) fn point(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.left + p[0] * self.scale,
            self.top + (self.height - p[1]) * self.scale,
        ]
    }

    /// A world length in pixels.
    #[must_use]
    pub(crate) fn length(&self, metres: f64) -> f64 {
        metres * self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wide_scene_fills_the_width_and_is_centred_vertically() {
        let f = Fit::new(20.0, 10.0, 220.0, 220.0, 10.0);
        assert_eq!(f.scale, 10.0);
        assert_eq!(f.point([0.0, 0.0]), [10.0, 160.0]);
        assert_eq!(f.point([20.0, 10.0]), [210.0, 60.0]);
    }

    #[test]
    fn a_tall_scene_fills_the_height() {
        let f = Fit::new(5.0, 10.0, 300.0, 120.0, 10.0);
        assert_eq!(f.scale, 10.0);
        assert_eq!(f.point([0.0, 10.0]), [125.0, 10.0]);
        assert_eq!(f.point([5.0, 0.0]), [175.0, 110.0]);
    }

    #[test]
    fn y_points_down_in_pixels_and_lengths_scale() {
        let f = Fit::new(4.0, 4.0, 40.0, 40.0, 0.0);
        assert!(f.point([1.0, 3.0])[1] < f.point([1.0, 1.0])[1]);
        assert_eq!(f.length(0.5), 5.0);
    }

    #[test]
    fn a_scene_without_extent_is_one_pixel_per_metre() {
        let f = Fit::new(0.0, 0.0, 100.0, 100.0, 10.0);
        assert_eq!(f.scale, 1.0);
        assert_eq!(f.point([0.0, 0.0]), [50.0, 50.0]);
    }
}
