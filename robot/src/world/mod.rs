//! The robot's surroundings: plane [`geometry`], the segment [`obstacles`] the rays
//! see, and seeded random obstacle [`fields`].

pub mod fields;
pub mod geometry;
pub mod obstacles;
