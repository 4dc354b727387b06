//! What a run writes besides its metrics: a figure ([`svg`]) and a time series
//! ([`csv`]).

pub mod csv;
pub mod svg;
