//! `ringstiff`: the command line. See `ringstiff --help`.

#![warn(missing_docs)]

use clap::error::ErrorKind;
use clap::Parser;
use ringstiff::cli::{clap_error::OneLine, run, Cli};
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                print!("{e}");
                return ExitCode::SUCCESS;
            }
            // clap's structured error, rendered by a clap formatter on one line.
            eprint!("{}", e.apply::<OneLine>());
            return ExitCode::from(2);
        }
    };
    let mut stdout = std::io::stdout().lock();
    match run(cli, &mut stdout).map_err(anyhow::Error::from) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
