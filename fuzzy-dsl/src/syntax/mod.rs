//! FCL text → statements: everything that knows how FCL is written.
//!
//! * `trivia`: comments and blanks, scanned once over the whole file;
//! * `boundary`: where statements begin and end (and where to go on after an error);
//! * [`grammar`]: the pest grammar (`fcl.pest`), and `lower`, which turns its
//!   pairs into `stmt::Stmt`s;
//! * `direct`: a hand-written reader for the plain `RULE` statement;
//! * `expected`: pest's "expected …" lists turned into sentences;
//! * `tokens`: the tokens around a position, for those sentences.
//!
//! [`crate::parse`] drives these over a file and assembles the model.

pub(crate) mod boundary;
pub(crate) mod direct;
pub(crate) mod expected;
pub mod grammar;
pub(crate) mod lower;
pub(crate) mod stmt;
pub(crate) mod tokens;
pub(crate) mod trivia;
