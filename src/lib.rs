//! ringstiff
