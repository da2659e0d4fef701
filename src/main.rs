//! The `corners` command-line tool.

fn main() {}
