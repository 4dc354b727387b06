//! Test support: an FMI 2.0 host for the exported C ABI.
