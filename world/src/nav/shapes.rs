//! The floor's static geometry as parry shapes: the walls as boxes (the blocked cells merged
//! into rectangles) and a frame of boxes around the map, in a parry bounding-volume hierarchy,
//! with the disc contact queries the world's bodies use (robots and people are discs).

use super::floor::Rect;
use crate::math::parry2d::bounding_volume::Aabb;
use crate::math::parry2d::partitioning::{Bvh, BvhBuildStrategy};
use crate::math::parry2d::query::{Contact, contact};
use crate::math::parry2d::shape::{Ball, Cuboid};
use crate::math::{Isometry2, Point2, Vector2};
use readylog_planner::grid::Grid;

/// How thick the frame of boxes around the map is (m): anything beyond the map's edge is wall.
const FRAME: f64 = 1.0;

/// The blocked cells of a grid as rectangles `[x0, y0, x1, y1]` in cells: maximal runs of
/// each row, a run extended upwards while the next row has the same run.
#[must_use]
pub(crate) fn wall_rects(g: &Grid) -> Vec<[u32; 4]> {
    let mut open: Vec<[u32; 4]> = Vec::new();
    let mut done = Vec::new();
    for y in 0..g.height() {
        let mut runs = Vec::new();
        let mut x = 0;
        while x < g.width() {
            if g.is_free((x, y)) {
                x += 1;
                continue;
            }
            let x0 = x;
            while x < g.width() && !g.is_free((x, y)) {
                x += 1;
            }
            runs.push((x0, x));
        }
        let mut next = Vec::new();
        for r in open.drain(..) {
            if let Some(i) = runs.iter().position(|&(a, b)| a == r[0] && b == r[2]) {
                runs.remove(i);
                next.push([r[0], r[1], r[2], y + 1]);
            } else {
                done.push(r);
            }
        }
        next.extend(runs.into_iter().map(|(a, b)| [a, y, b, y + 1]));
        open = next;
    }
    done.extend(open);
    done.sort_unstable_by_key(|r| (r[1], r[0]));
    done
}

/// A rectangle as a parry box and where it stands.
fn rect_box(r: &Rect) -> (Isometry2, Cuboid) {
    let [cx, cy] = r.centre();
    let half = Vector2::new((r.x1 - r.x0) / 2.0, (r.y1 - r.y0) / 2.0);
    (Isometry2::translation(cx, cy), Cuboid::new(half))
}

/// The contact of a disc at `c` of radius `r` with a rectangle, when they overlap (parry's
/// `dist` < 0 is the depth; touching is not a contact).
#[must_use]
pub(crate) fn contact_disc_rect(c: [f64; 2], r: f64, rect: &Rect) -> Option<Contact> {
    let (at, b) = rect_box(rect);
    let disc = Isometry2::translation(c[0], c[1]);
    contact(&disc, &Ball::new(r), &at, &b, 0.0)
        .expect("parry supports ball-cuboid contacts")
        .filter(|k| k.dist < 0.0)
}

/// The contact of two discs `[x, y, r]`, when they overlap.
#[must_use]
pub(crate) fn contact_disc_disc(a: [f64; 3], b: [f64; 3]) -> Option<Contact> {
    let (pa, pb) = (
        Isometry2::translation(a[0], a[1]),
        Isometry2::translation(b[0], b[1]),
    );
    contact(&pa, &Ball::new(a[2]), &pb, &Ball::new(b[2]), 0.0)
        .expect("parry supports ball-ball contacts")
        .filter(|k| k.dist < 0.0)
}

/// The walls of a floor as parry boxes in a bounding-volume hierarchy.
#[derive(Clone)]
pub(crate) struct WallShapes {
    rects: Vec<Rect>,
    bvh: Bvh,
}

impl std::fmt::Debug for WallShapes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "WallShapes({} boxes)", self.rects.len())
    }
}

impl WallShapes {
    /// The walls `rects` (m) of a `width` x `height` m map, framed by boxes outside the map.
    #[must_use]
    pub(crate) fn new(mut rects: Vec<Rect>, width: f64, height: f64) -> Self {
        let rect = |x0, y0, x1, y1| Rect { x0, y0, x1, y1 };
        rects.extend([
            rect(-FRAME, -FRAME, width + FRAME, 0.0),
            rect(-FRAME, height, width + FRAME, height + FRAME),
            rect(-FRAME, 0.0, 0.0, height),
            rect(width, 0.0, width + FRAME, height),
        ]);
        let leaves: Vec<Aabb> = rects
            .iter()
            .map(|r| Aabb::new(Point2::new(r.x0, r.y0), Point2::new(r.x1, r.y1)))
            .collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &leaves);
        WallShapes { rects, bvh }
    }

    /// The deepest contact of a disc at `c` of radius `r` with the walls, if it overlaps any:
    /// the hierarchy gives the boxes whose bounds meet the disc's, parry the contacts.
    #[must_use]
    pub(crate) fn contact_disc(&self, c: [f64; 2], r: f64) -> Option<Contact> {
        let bound = Aabb::new(
            Point2::new(c[0] - r, c[1] - r),
            Point2::new(c[0] + r, c[1] + r),
        );
        let mut deepest: Option<Contact> = None;
        for leaf in self.bvh.intersect_aabb(&bound) {
            let k = contact_disc_rect(c, r, &self.rects[leaf as usize]);
            if let Some(k) = k
                && deepest.is_none_or(|d| k.dist < d.dist)
            {
                deepest = Some(k);
            }
        }
        deepest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_rects_cover_exactly_the_blocked_cells() {
        let g = Grid::from_fn(12, 9, |x, y| {
            !(x == 0 || y == 0 || (x == 5 && y < 6) || (x > 7 && y == 4))
        });
        let rects = wall_rects(&g);
        let mut count = 0;
        for y in 0..9 {
            for x in 0..12 {
                let n = rects
                    .iter()
                    .filter(|r| x >= r[0] && x < r[2] && y >= r[1] && y < r[3])
                    .count();
                assert_eq!(n, usize::from(!g.is_free((x, y))), "{x},{y}");
                count += n;
            }
        }
        assert!(rects.len() < count);
    }

    #[test]
    fn a_disc_touches_a_box_only_when_it_overlaps() {
        let wall = Rect {
            x0: 1.0,
            y0: 0.0,
            x1: 2.0,
            y1: 1.0,
        };
        assert!(contact_disc_rect([0.5, 0.5], 0.49, &wall).is_none());
        let k = contact_disc_rect([0.5, 0.5], 0.6, &wall).expect("overlaps");
        assert!((k.dist + 0.1).abs() < 1e-12, "{}", k.dist);
        // The normal from the disc points into the wall (+x).
        assert!((k.normal1.x - 1.0).abs() < 1e-12);
        // A corner: the distance is to the corner point.
        let d = (0.3f64).hypot(0.4);
        assert!(contact_disc_rect([0.7, 1.4], d - 1e-9, &wall).is_none());
        assert!(contact_disc_rect([0.7, 1.4], d + 1e-9, &wall).is_some());
    }

    #[test]
    fn discs_overlap_by_the_sum_of_their_radii() {
        assert!(contact_disc_disc([0.0, 0.0, 0.25], [0.5, 0.0, 0.25]).is_none());
        // Touching (0.5 apart) is not a contact; 0.01 nearer is.
        assert!(contact_disc_disc([0.0, 0.0, 0.25], [0.4, 0.3, 0.25]).is_none());
        let k = contact_disc_disc([0.0, 0.0, 0.26], [0.4, 0.3, 0.25]).expect("overlaps");
        assert!((k.dist + 0.01).abs() < 1e-12, "{}", k.dist);
    }

    #[test]
    fn the_frame_walls_off_the_outside_and_the_deepest_box_wins() {
        let inner = Rect {
            x0: 2.0,
            y0: 2.0,
            x1: 3.0,
            y1: 3.0,
        };
        let w = WallShapes::new(vec![inner], 5.0, 4.0);
        assert_eq!(w.rects.len(), 5);
        assert!(w.contact_disc([1.0, 1.0], 0.5).is_none());
        assert!(w.contact_disc([0.2, 1.0], 0.25).is_some());
        assert!(w.contact_disc([4.9, 3.9], 0.05).is_none());
        assert!(
            w.contact_disc([5.1, 2.0], 0.05).is_some(),
            "outside the map"
        );
        // Near the inner box (0.1 deep) and the bottom edge (0.3 deep): the edge is deeper.
        let k = w.contact_disc([2.5, 0.2], 0.5).expect("overlaps");
        assert!((k.dist + 0.3).abs() < 1e-12, "{}", k.dist);
    }
}
