//! The progress bar of long commands: on a terminal only (never in CI or a pipe), over a
//! count of `unit`s (realisations, sea states, grid rows).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// A bar of `len` `unit`s on stderr when it is a terminal; hidden otherwise.
pub fn bar(len: usize, unit: &str) -> ProgressBar {
    let bar = if std::io::stderr().is_terminal() && std::env::var_os("CI").is_none() {
        ProgressBar::new(len as u64)
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(&format!("{{bar:30}} {{pos}}/{{len}} {unit} ({{eta}})"))
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}
