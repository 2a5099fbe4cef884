//! The README's section "Using trackride from Rust" shows `examples/quickstart.rs` (below its
//! `//!` header) verbatim, so the code a reader copies is the code that `cargo test` compiles
//! and CI runs.
#![cfg(test)]

use std::path::Path;

/// The README: the workspace's in the repository, the crate's own copy in a packaged crate.
fn readme() -> String {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = [crate_dir.join("README.md"), crate_dir.join("../../README.md")]
        .into_iter()
        .find(|p| p.is_file())
        .expect("README.md beside the crate or at the workspace root");
    std::fs::read_to_string(path).unwrap()
}

/// The first ```rust block after the heading `heading`.
fn rust_block_after(text: &str, heading: &str) -> String {
    let section = &text[text.find(heading).unwrap_or_else(|| panic!("no heading {heading:?}"))..];
    let start = section.find("```rust\n").expect("a ```rust block in the section") + "```rust\n".len();
    let end = start + section[start..].find("```").expect("the block's closing fence");
    section[start..end].to_string()
}

#[test]
fn the_readme_shows_the_quickstart_example_verbatim() {
    let example = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/quickstart.rs")).unwrap();
    let code = example.lines().skip_while(|l| l.starts_with("//!")).skip_while(|l| l.is_empty());
    let code: String = code.map(|l| format!("{l}\n")).collect();
    assert!(code.contains("fn main()"), "the example's code was not found below its header");
    assert_eq!(rust_block_after(&readme(), "## Using trackride from Rust"), code);
}
