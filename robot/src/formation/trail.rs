//! The followed robot's track, for C2 in [`C2Target::Track`](super::follower::C2Target) mode.
//!
//! The follower records where the followed robot has been (as the link tells it)
//! every centimetre of its travel. The leader's own path is one that a robot of
//! its size got through, so steering for a point on it is a way around the
//! obstacle that needs no map: the pursuit point is [`Trail::LOOKAHEAD_CM`] further
//! along the track than the track point nearest to the follower, but never closer
//! to the followed robot than the slot distance.

/// A recorded track.
#[derive(Debug, Clone, Default)]
pub struct Trail {
    /// `[x, y, s]`: position (cm) and arc length from the first point (cm).
    points: Vec<[f64; 3]>,
    /// Index of the point nearest to the follower at the last query.
    cursor: usize,
}

impl Trail {
    /// Spacing of recorded points, cm.
    pub const SPACING_CM: f64 = 1.0;
    /// How far along the track the pursuit point lies, cm.
    pub const LOOKAHEAD_CM: f64 = 40.0;
    /// Points this far behind the follower's nearest point are forgotten, cm.
    const KEEP_BEHIND_CM: f64 = 60.0;
    /// The nearest point is searched this far ahead of the last one, cm.
    const SEARCH_AHEAD_CM: f64 = 300.0;

    /// Records the followed robot at `p` (cm).
    pub fn record(&mut self, p: [f64; 2]) {
        match self.points.last() {
            None => self.points.push([p[0], p[1], 0.0]),
            Some(l) => {
                let d = (p[0] - l[0]).hypot(p[1] - l[1]);
                if d >= Self::SPACING_CM {
                    self.points.push([p[0], p[1], l[2] + d]);
                }
            }
        }
    }

    /// Number of points kept.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether nothing has been recorded.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The pursuit point for a follower at `own` that keeps `gap_cm` of track
    /// between itself and the followed robot; `None` when the follower is already
    /// within `gap_cm` of the track's end (then the slot is the better target).
    pub fn pursuit(&mut self, own: [f64; 2], gap_cm: f64) -> Option<[f64; 2]> {
        let end = self.points.last()?[2];
        let from = self.cursor.min(self.points.len() - 1);
        let limit = self.points[from][2] + Self::SEARCH_AHEAD_CM;
        let mut best = (f64::INFINITY, from);
        for (k, p) in self.points.iter().enumerate().skip(from) {
            if p[2] > limit {
                break;
            }
            let d = (p[0] - own[0]).hypot(p[1] - own[1]);
            if d < best.0 {
                best = (d, k);
            }
        }
        self.cursor = best.1;
        let s_near = self.points[self.cursor][2];
        // Forget what lies well behind the follower.
        let drop = self.points[..self.cursor]
            .iter()
            .take_while(|p| p[2] < s_near - Self::KEEP_BEHIND_CM)
            .count();
        if drop > 0 {
            self.points.drain(..drop);
            self.cursor -= drop;
        }
        let s_max = end - gap_cm;
        if s_near >= s_max {
            return None;
        }
        let want = (s_near + Self::LOOKAHEAD_CM).min(s_max);
        let p = self.points[self.cursor..]
            .iter()
            .find(|p| p[2] >= want)
            .unwrap_or(&self.points[self.points.len() - 1]);
        Some([p[0], p[1]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pursues_ahead_along_the_track_and_keeps_the_gap() {
        let mut t = Trail::default();
        // An L-shaped track: up 100 cm, then right 100 cm.
        for k in 0..=100 {
            t.record([0.0, k as f64]);
        }
        for k in 1..=100 {
            t.record([k as f64, 100.0]);
        }
        assert_eq!(t.len(), 201);
        // A follower beside the start: the pursuit point is 40 cm up the track.
        let p = t.pursuit([-10.0, 0.0], 50.0).unwrap();
        assert!(
            (p[0] - 0.0).abs() < 1e-9 && (p[1] - 40.0).abs() < 1e-9,
            "{p:?}"
        );
        // Near the corner it cuts no corner: the point is on the second leg.
        let p = t.pursuit([-3.0, 90.0], 50.0).unwrap();
        assert!(
            (p[1] - 100.0).abs() < 1e-9 && (p[0] - 30.0).abs() < 1e-9,
            "{p:?}"
        );
        // Within 50 cm of the end, never past end − gap; at the end, None.
        let p = t.pursuit([30.0, 100.0], 50.0).unwrap();
        assert!((p[0] - 50.0).abs() < 1e-9, "{p:?}");
        assert_eq!(t.pursuit([80.0, 100.0], 50.0), None);
        // Old points behind the follower were dropped.
        assert!(t.len() < 201);
    }

    #[test]
    fn records_every_centimetre() {
        let mut t = Trail::default();
        assert!(t.is_empty());
        assert_eq!(t.pursuit([0.0, 0.0], 10.0), None);
        for k in 0..1000 {
            t.record([0.0, k as f64 * 0.1]);
        }
        assert_eq!(t.len(), 100, "0.1 cm steps: one point per cm");
    }
}
