//! The `petal-serve` program: the same as `petal serve`.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match petal_serve::cli::run(&args, &mut std::io::stdout()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("petal serve: {e}");
            ExitCode::FAILURE
        }
    }
}
