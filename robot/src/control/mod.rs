//! The controllers between the sensors and the wheels: the [`fuzzy`] navigation
//! controller and the [`reactive`] baseline (either one a [`navigator::Navigator`]),
//! the sensor [`memory`] in front of them, the safety [`reflex`] behind them, and
//! the leader-follower [`formation`] controllers.

pub mod formation;
pub mod fuzzy;
pub mod memory;
pub mod navigator;
pub mod reactive;
pub mod reflex;
