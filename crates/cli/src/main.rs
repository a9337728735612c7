//! The `shadelab` command line.
fn main() {}
