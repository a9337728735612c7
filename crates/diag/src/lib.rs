//! The one plain rendering of a located error's source line, shared by the
//! GLIB scene errors (crates/scene) and the GLSL translator's (crates/glsl):
//!
//! ```text
//!  12 | in vec3 vNormal;
//!     |         ^^^^^^^
//! ```
//!
//! The line is shown with its number, and the caret stands under the
//! problem. Tabs before the column are kept, so the caret lines up in any
//! terminal's tab width. Control characters (other than tabs) are shown as
//! `�`, so a stray byte cannot move the cursor. On a terminal the CLI renders
//! the same errors with miette's graphical handler instead.

#![forbid(unsafe_code)]

/// The source line `text`, numbered `line`, and a caret of `width`
/// characters (at least 1) under the 1-based character `column`, as two
/// lines without a trailing newline.
pub fn caret_lines(line: u32, text: &str, column: usize, width: usize) -> String {
    let text: String = text.chars().map(|c| if c.is_control() && c != '\t' { '\u{fffd}' } else { c }).collect();
    let number = line.to_string();
    let pad = " ".repeat(number.len());
    let prefix: String =
        text.chars().take(column.saturating_sub(1)).map(|c| if c == '\t' { '\t' } else { ' ' }).collect();
    format!(" {number} | {text}\n {pad} | {prefix}{}", "^".repeat(width.max(1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_caret_stands_under_the_column_after_the_tabs() {
        assert_eq!(caret_lines(12, "in vec3 vNormal;", 9, 7), " 12 | in vec3 vNormal;\n    |         ^^^^^^^");
        assert_eq!(caret_lines(3, "\tTeapot x", 9, 1), " 3 | \tTeapot x\n   | \t       ^");
        assert_eq!(caret_lines(1, "a\u{7}b", 3, 0), " 1 | a\u{fffd}b\n   |   ^");
    }
}
