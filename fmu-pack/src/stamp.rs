//! When a package says it was made: `SOURCE_DATE_EPOCH`
//! (<https://reproducible-builds.org/specs/source-date-epoch/>), so that the
//! same inputs give the same bytes.
//!
//! - `SOURCE_DATE_EPOCH` set (seconds since 1970-01-01 UTC): every zip entry of
//!   the `.fmu` and `.ssp` archives carries that time (clamped to the zip
//!   format's 1980–2107 range, rounded down to its 2-second resolution), and
//!   modelDescription.xml and SystemStructure.ssd carry it as
//!   `generationDateAndTime`.
//! - Unset: zip entries carry [`UNDATED_ZIP`] (1980-01-01 00:00:00, the
//!   earliest time a zip entry can hold, as other reproducible-build tools
//!   write), and the XML files carry no `generationDateAndTime` (the attribute
//!   is optional; a made-up date would be wrong). Packing twice still gives the
//!   same bytes.
//!
//! A value that is not a whole number of seconds is refused
//! ([`PackError::SourceDateEpoch`]), as the specification asks.

use crate::error::PackError;

/// The environment variable that fixes the packages' date.
pub const SOURCE_DATE_EPOCH: &str = "SOURCE_DATE_EPOCH";

/// The zip entry time written when `SOURCE_DATE_EPOCH` is unset:
/// (year, month, day, hour, minute, second).
pub const UNDATED_ZIP: (u16, u8, u8, u8, u8, u8) = (1980, 1, 1, 0, 0, 0);

/// A UTC date and time, to the second.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stamp {
    /// Seconds since 1970-01-01 00:00:00 UTC.
    pub unix: i64,
}

/// A civil (proleptic Gregorian) date and time in UTC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Civil {
    /// The year.
    pub year: i64,
    /// 1–12.
    pub month: u8,
    /// 1–31.
    pub day: u8,
    /// 0–23.
    pub hour: u8,
    /// 0–59.
    pub minute: u8,
    /// 0–59.
    pub second: u8,
}

impl Stamp {
    /// The stamp `SOURCE_DATE_EPOCH` gives, `None` when it is unset or empty.
    pub fn from_env() -> Result<Option<Stamp>, PackError> {
        match std::env::var(SOURCE_DATE_EPOCH) {
            Ok(text) if text.trim().is_empty() => Ok(None),
            Ok(text) => Stamp::parse(&text).map(Some),
            Err(std::env::VarError::NotPresent) => Ok(None),
            Err(std::env::VarError::NotUnicode(raw)) => Err(PackError::SourceDateEpoch(
                raw.to_string_lossy().into_owned(),
            )),
        }
    }

    /// The stamp of a `SOURCE_DATE_EPOCH` value: a decimal number of seconds.
    pub fn parse(text: &str) -> Result<Stamp, PackError> {
        let t = text.trim();
        if t.is_empty() || !t.bytes().all(|b| b.is_ascii_digit()) {
            return Err(PackError::SourceDateEpoch(text.to_string()));
        }
        t.parse()
            .map(|unix| Stamp { unix })
            .map_err(|_| PackError::SourceDateEpoch(text.to_string()))
    }

    /// The date and time in UTC.
    pub fn civil(self) -> Civil {
        let days = self.unix.div_euclid(86_400);
        let secs = self.unix.rem_euclid(86_400);
        // Howard Hinnant's civil_from_days.
        let z = days + 719_468;
        let era = z.div_euclid(146_097);
        let doe = z.rem_euclid(146_097);
        let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
        let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
        let mp = (5 * doy + 2) / 153;
        let day = (doy - (153 * mp + 2) / 5 + 1) as u8;
        let month = if mp < 10 { mp + 3 } else { mp - 9 } as u8;
        let year = yoe + era * 400 + i64::from(month <= 2);
        Civil {
            year,
            month,
            day,
            hour: (secs / 3600) as u8,
            minute: (secs % 3600 / 60) as u8,
            second: (secs % 60) as u8,
        }
    }

    /// ISO 8601 in UTC, as `generationDateAndTime` wants it: `2026-12-22T03:41:10Z`.
    pub fn iso8601(self) -> String {
        let c = self.civil();
        format!(
            "{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z",
            c.year, c.month, c.day, c.hour, c.minute, c.second
        )
    }
}

/// The time every zip entry carries for `stamp` (see the module comment).
pub fn zip_time(stamp: Option<Stamp>) -> zip::DateTime {
    let (y, mo, d, h, mi, s) = match stamp.map(Stamp::civil) {
        Some(c) if c.year < 1980 => UNDATED_ZIP,
        Some(c) if c.year > 2107 => (2107, 12, 31, 23, 59, 58),
        Some(c) => (
            c.year as u16,
            c.month,
            c.day,
            c.hour,
            c.minute,
            c.second & !1,
        ),
        None => UNDATED_ZIP,
    };
    zip::DateTime::from_date_and_time(y, mo, d, h, mi, s).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates_match_known_epochs() {
        let at = |unix| Stamp { unix }.iso8601();
        assert_eq!(at(0), "1970-01-01T00:00:00Z");
        assert_eq!(at(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(at(1_798_256_470), "2026-12-26T03:41:10Z");
        assert_eq!(at(4_107_542_399), "2100-02-28T23:59:59Z");
    }

    #[test]
    fn source_date_epoch_must_be_whole_seconds() {
        assert_eq!(Stamp::parse("1700000000").unwrap().unix, 1_700_000_000);
        for bad in ["", "-5", "1.5", "now", "0x10"] {
            assert!(Stamp::parse(bad).is_err(), "{bad:?} accepted");
        }
    }

    #[test]
    fn zip_times_are_clamped_and_even() {
        let t = zip_time(Some(Stamp {
            unix: 1_798_256_471,
        }));
        assert_eq!(
            (
                t.year(),
                t.month(),
                t.day(),
                t.hour(),
                t.minute(),
                t.second()
            ),
            (2026, 12, 26, 3, 41, 10)
        );
        let early = zip_time(Some(Stamp { unix: 0 }));
        assert_eq!((early.year(), early.month(), early.day()), (1980, 1, 1));
        assert_eq!(zip_time(None), early);
    }
}
