//! A one-line rendering of clap's parse errors, as a clap [`ErrorFormatter`]: the error kind,
//! then each piece of clap's own structured context (the argument, the value, the valid
//! values, a suggestion), then the source (e.g. why a number did not parse). No usage block.

use clap::builder::StyledStr;
use clap::error::{ContextKind, ErrorFormatter};

/// Formats a clap error on one line (`error: <kind>; <context>: <value>; ...`).
#[derive(Debug, Clone, Copy)]
pub struct OneLine;

impl ErrorFormatter for OneLine {
    fn format_error(error: &clap::error::Error<Self>) -> StyledStr {
        let mut parts = vec![error
            .kind()
            .as_str()
            .unwrap_or("invalid command line")
            .to_string()];
        for (kind, value) in error.context() {
            if !matches!(kind, ContextKind::Usage | ContextKind::Custom) {
                parts.push(format!("{}: {value}", kind.to_string().to_lowercase()));
            }
        }
        if let Some(source) = std::error::Error::source(error) {
            parts.push(source.to_string());
        }
        StyledStr::from(format!("error: {}\n", parts.join("; ")))
    }
}
