//! Scene files as they are read: JSON with `//` line comments.

use super::Scene;
use crate::error::InputError;
use std::path::Path;

/// Reads a scene file: JSON in which `//` starts a comment that runs to the
/// end of its line (outside strings), as `softgrasp template` writes it.
/// A file with nothing but whitespace and comments says it is empty.
pub(super) fn load(path: &Path) -> Result<Scene, InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new("--scene", path.display(), format!("cannot be read: {e}")))?;
    let json = strip_line_comments(&text);
    if json.trim().is_empty() {
        return Err(InputError::new(
            "--scene",
            path.display(),
            "is empty; a scene file is a JSON object (softgrasp template prints one to edit)",
        ));
    }
    Scene::from_json(&json)
}

/// `text` with every `//` comment outside a JSON string replaced by spaces,
/// so that a parse error's line and column still point into the file.
pub fn strip_line_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let (mut in_string, mut escaped, mut in_comment) = (false, false, false);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if in_comment {
            if c == '\n' {
                in_comment = false;
                out.push(c);
            } else {
                out.push(' ');
            }
            continue;
        }
        if in_string {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == '"' {
                in_string = false;
            }
            out.push(c);
            continue;
        }
        match c {
            '"' => {
                in_string = true;
                out.push(c);
            }
            '/' if chars.peek() == Some(&'/') => {
                in_comment = true;
                out.push(' ');
            }
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_go_and_strings_and_positions_stay() {
        let text = "{\n  // a comment \"with a quote\n  \"name\": \"a // b\" // trailing\n}\n";
        let json = strip_line_comments(text);
        assert_eq!(json.len(), text.len(), "positions are kept");
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["name"], "a // b");
    }

    #[test]
    fn a_file_of_comments_only_says_it_is_empty() {
        let p = std::env::temp_dir().join(format!("softgrasp-empty-{}.json", std::process::id()));
        std::fs::write(&p, "// nothing but a comment\n\n").unwrap();
        let e = Scene::load(&p).unwrap_err();
        std::fs::remove_file(&p).unwrap();
        assert_eq!(e.field, "--scene");
        assert!(e.allowed.starts_with("is empty"), "{e}");
    }
}
