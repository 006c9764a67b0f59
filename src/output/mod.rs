//! Output: the JSON reports and plain-text tables.

pub mod report;
pub mod table;
