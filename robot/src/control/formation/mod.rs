//! Leader-follower formations (section 4.3 of the paper).
//!
//! A follower keeps a slot fixed in the frame of the robot it follows
//! ([`reference`](mod@reference), equation (5)). It is driven by one of two controllers: C1, the
//! formation controller of `rules/formation.fcl`, or C2, the navigation controller
//! steering toward the slot while avoiding obstacles. [`switching`] picks one each
//! step, with hysteresis. The followed robot's state reaches the follower over a
//! [`link`] with latency and packet loss.

pub mod controller;
pub mod follower;
pub mod link;
pub mod reference;
pub mod spec;
pub mod stats;
pub mod switching;
pub mod trail;

pub use controller::{C1Input, FormationController, Slot};
pub use follower::{broadcast, C2Target, Follower, FollowerError, FollowerSpec};
pub use link::{Broadcast, DropPolicy, Link, LinkConfig};
pub use reference::{reference_point, Offset};
pub use stats::{FollowerMetrics, FollowerStats, FormationMetrics};
pub use switching::{Mode, Switch, SwitchConfig};
