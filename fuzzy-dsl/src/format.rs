//! The canonical FCL formatter (IEC style) and the fuzzylite-dialect writer.
