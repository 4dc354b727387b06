//! The followed robot's track, for C2 in [`C2Target::Track`](super::follower::C2Target) mode.
//!
//! The follower records where the followed robot has been (as the link tells it),
//! one vertex per received pose, as a polyline. The leader's own path is one that a
//! robot of its size got through, so steering for a point on it is a way around
//! the obstacle that needs no map. The follower's place on the track is its
//! projection onto the polyline; the pursuit point is [`Trail::LOOKAHEAD_CM`]
//! further along the track, but never closer to the followed robot (along the
//! track) than a gap, and never behind the follower's place: a follower that has
//! caught up waits on the track.
//!
//! Both the place and the pursuit point are interpolated along the polyline, so
//! they move continuously with the follower and the track. Picking recorded points
//! instead would make the target jump by a point spacing whenever rounding decides
//! a tie (a leader at 10 cm/s moves exactly 0.5 cm per 0.05 s step), and a run would
//! no longer be reproducible to the last digits from a slightly different step.
//!
//! The vertices sit in a ring of [`Trail::CAPACITY`] slots: a full ring forgets
//! its oldest vertex for each new one. The serialized trail (part of the Formation
//! FMU's state) is the whole ring, every slot as the 16 hex digits of its bits, so
//! its size is the same at any time and a restore is exact.

use std::collections::VecDeque;

/// A recorded track.
#[derive(Debug, Clone, Default)]
pub struct Trail {
    /// `[x, y, s]`: position (cm) and arc length from the first point (cm); at
    /// most [`Trail::CAPACITY`] of them.
    points: VecDeque<[f64; 3]>,
    /// Index of the first vertex of the segment the follower was last placed on.
    cursor: usize,
}

impl Trail {
    /// The most vertices kept: 512 cm of track at 0.5 cm a vertex (10 cm/s at
    /// 0.05 s steps), while a follower keeps only 60 cm behind its place plus the
    /// track up to the followed robot (200-370 vertices in the scenarios).
    pub const CAPACITY: usize = 1024;
    /// A pose closer than this to the last vertex adds no vertex, cm.
    pub const MIN_SPACING_CM: f64 = 1e-6;
    /// How far along the track the pursuit point lies, cm.
    pub const LOOKAHEAD_CM: f64 = 40.0;
    /// Vertices this far behind the follower's place are forgotten, cm.
    const KEEP_BEHIND_CM: f64 = 60.0;
    /// The follower's place is searched this far ahead of the last one, cm.
    const SEARCH_AHEAD_CM: f64 = 300.0;

    /// Records the followed robot at `p` (cm).
    /// A full ring forgets its oldest vertex first.
    pub fn record(&mut self, p: [f64; 2]) {
        let v = match self.points.back() {
            None => [p[0], p[1], 0.0],
            Some(l) => {
                let d = (p[0] - l[0]).hypot(p[1] - l[1]);
                if d >= Self::MIN_SPACING_CM {
                    [p[0], p[1], l[2] + d]
                } else {
                    return;
                }
            }
        };
        if self.points.len() == Self::CAPACITY {
            self.points.pop_front();
            self.cursor = self.cursor.saturating_sub(1);
        }
        self.points.push_back(v);
    }

    /// Number of vertices kept.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether nothing has been recorded.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Places a follower at `own` on the track: the arc length of its projection
    /// onto the polyline, searched from the last place onwards. Forgets vertices
    /// well behind it. `None` when nothing is recorded.
    pub fn locate(&mut self, own: [f64; 2]) -> Option<f64> {
        let n = self.points.len();
        if n == 0 {
            return None;
        }
        if n == 1 {
            return Some(0.0);
        }
        let from = self.cursor.min(n - 2);
        let limit = self.points[from][2] + Self::SEARCH_AHEAD_CM;
        let mut best = (f64::INFINITY, from, 0.0);
        for k in from..n - 1 {
            let (a, b) = (self.points[k], self.points[k + 1]);
            if a[2] > limit {
                break;
            }
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len2 = dx * dx + dy * dy;
            let t = (((own[0] - a[0]) * dx + (own[1] - a[1]) * dy) / len2).clamp(0.0, 1.0);
            let d = (a[0] + t * dx - own[0]).hypot(a[1] + t * dy - own[1]);
            if d < best.0 {
                best = (d, k, t);
            }
        }
        let (_, k, t) = best;
        let s_near = self.points[k][2] + t * (self.points[k + 1][2] - self.points[k][2]);
        self.cursor = k;
        let drop = self
            .points
            .range(..self.cursor)
            .take_while(|p| p[2] < s_near - Self::KEEP_BEHIND_CM)
            .count();
        if drop > 0 {
            self.points.drain(..drop);
            self.cursor -= drop;
        }
        Some(s_near)
    }

    /// The point of the track at arc length `s`, interpolated (clamped to the
    /// recorded part at or after the cursor).
    fn point_at(&self, s: f64) -> [f64; 2] {
        let n = self.points.len();
        for k in self.cursor..n.saturating_sub(1) {
            let (a, b) = (self.points[k], self.points[k + 1]);
            if s <= b[2] {
                let t = ((s - a[2]) / (b[2] - a[2])).clamp(0.0, 1.0);
                return [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            }
        }
        let l = self.points[n - 1];
        [l[0], l[1]]
    }

    /// The pursuit point for a follower at `own` that keeps `gap_cm` of track
    /// between itself and the followed robot: [`Trail::LOOKAHEAD_CM`] beyond the
    /// follower's place on the track ([`Trail::locate`]), at most up to `gap_cm`
    /// before the track's end, and never behind the follower's place (a follower
    /// that has caught up waits on the track). `None` when nothing is recorded.
    pub fn pursuit(&mut self, own: [f64; 2], gap_cm: f64) -> Option<[f64; 2]> {
        let s_near = self.locate(own)?;
        let end = self.points.back()?[2];
        let want = (s_near + Self::LOOKAHEAD_CM).min(end - gap_cm).max(s_near);
        Some(self.point_at(want))
    }
}

/// The serialized form of a [`Trail`]: the whole ring, so that its size does
/// not depend on how many vertices are kept.
#[derive(serde::Serialize, serde::Deserialize)]
struct Ring {
    cursor: usize,
    len: usize,
    /// Every slot's `x`, `y`, `s` as 16 hex digits of its bits, the kept vertices
    /// first (oldest first), the unused slots as zeros.
    slots: String,
}

/// Hex digits of one slot.
const SLOT_DIGITS: usize = 3 * 16;

impl serde::Serialize for Trail {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use std::fmt::Write as _;
        let mut slots = String::with_capacity(Self::CAPACITY * SLOT_DIGITS);
        let unused = [0.0; 3];
        let all = self.points.iter().chain(std::iter::repeat(&unused));
        for v in all.take(Self::CAPACITY) {
            for x in v {
                write!(slots, "{:016x}", x.to_bits()).expect("writing to a String");
            }
        }
        Ring {
            cursor: self.cursor,
            len: self.points.len(),
            slots,
        }
        .serialize(serializer)
    }
}

impl<'de> serde::Deserialize<'de> for Trail {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Trail, D::Error> {
        use serde::de::Error as _;
        let r = Ring::deserialize(deserializer)?;
        if r.len > Self::CAPACITY
            || r.cursor >= r.len.max(1)
            || r.slots.len() != Self::CAPACITY * SLOT_DIGITS
            || !r.slots.is_ascii()
        {
            return Err(D::Error::custom(format!(
                "a trail ring of {} slots with {} vertices, cursor {} and {} hex digits",
                Self::CAPACITY,
                r.len,
                r.cursor,
                r.slots.len()
            )));
        }
        let number = |i: usize| {
            u64::from_str_radix(&r.slots[16 * i..16 * (i + 1)], 16)
                .map(f64::from_bits)
                .map_err(|e| D::Error::custom(format!("trail slot {}: {e}", i / 3)))
        };
        let points = (0..r.len)
            .map(|k| Ok([number(3 * k)?, number(3 * k + 1)?, number(3 * k + 2)?]))
            .collect::<Result<VecDeque<_>, D::Error>>()?;
        Ok(Trail {
            points,
            cursor: r.cursor,
        })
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
        // Within 50 cm of the end, never past end − gap.
        let p = t.pursuit([30.0, 100.0], 50.0).unwrap();
        assert!((p[0] - 50.0).abs() < 1e-9, "{p:?}");
        // Caught up (inside the gap): it waits at its place on the track.
        let p = t.pursuit([80.0, 103.0], 50.0).unwrap();
        assert!((p[0] - 80.0).abs() < 1e-9 && p[1] == 100.0, "{p:?}");
        // Old points behind the follower were dropped.
        assert!(t.len() < 201);
    }

    #[test]
    fn a_follower_in_the_paper_slot_pursues_the_track() {
        // The leader drove 200 cm up the y axis and stands at (0, 200). The paper's
        // slot (50 cm at 150°) is at (25, 156.7): its nearest track point is 43.3 cm
        // behind the leader, so with the default 35 cm gap the follower there is
        // sent 8.3 cm up the track. (With a gap as long as the slot distance,
        // 50 cm, it would count as caught up and wait abeam of its slot.)
        let mut t = Trail::default();
        for k in 0..=200 {
            t.record([0.0, k as f64]);
        }
        let slot = [25.0, 200.0 - 50.0 * 30f64.to_radians().cos()];
        let p = t.clone().pursuit(slot, 35.0).unwrap();
        assert!(p[0].abs() < 1e-9 && (p[1] - 165.0).abs() < 1e-9, "{p:?}");
        let p = t.pursuit(slot, 50.0).unwrap();
        assert!(p[0].abs() < 1e-9 && (p[1] - slot[1]).abs() < 1e-9, "{p:?}");
    }

    #[test]
    fn records_every_pose_and_places_the_follower_continuously() {
        let mut t = Trail::default();
        assert!(t.is_empty());
        assert_eq!(t.pursuit([0.0, 0.0], 10.0), None);
        for k in 0..1000 {
            t.record([0.0, k as f64 * 0.1]);
        }
        t.record([0.0, 99.9]);
        assert_eq!(t.len(), 1000, "a repeated pose adds no vertex");
        // A follower moved by a hair gets a target moved by about as much.
        let a = t.clone().pursuit([3.0, 20.0], 10.0).unwrap();
        let b = t.pursuit([3.0, 20.0 + 1e-9], 10.0).unwrap();
        assert!(
            (a[1] - 60.0).abs() < 1e-9 && (b[1] - a[1]).abs() < 1e-8,
            "{a:?} {b:?}"
        );
        // The place is the projection, between vertices too.
        let s = t.locate([3.0, 50.04]).unwrap();
        assert!((s - 50.04).abs() < 1e-9, "{s}");
    }

    #[test]
    fn a_full_ring_forgets_the_oldest_and_serializes_to_one_size() {
        let mut t = Trail::default();
        let size = |t: &Trail| serde_json::to_string(t).unwrap().len();
        let empty = size(&t);
        for k in 0..Trail::CAPACITY + 10 {
            t.record([0.0, k as f64]);
        }
        assert_eq!(t.len(), Trail::CAPACITY);
        assert_eq!(t.points[0], [0.0, 10.0, 10.0]);
        // The follower is placed on the kept part (within 300 cm of the oldest vertex).
        let s = t.locate([1.0, 250.25]).unwrap();
        assert!((s - 250.25).abs() < 1e-9, "{s}");
        let back: Trail = serde_json::from_str(&serde_json::to_string(&t).unwrap()).unwrap();
        assert_eq!(back.points, t.points);
        assert_eq!(back.cursor, t.cursor);
        // Only the cursor's digits and the count's may differ in length.
        assert!(size(&t).abs_diff(empty) <= 6, "{} {empty}", size(&t));
        assert!(serde_json::from_str::<Trail>(r#"{"cursor":0,"len":2,"slots":"00"}"#).is_err());
    }
}
