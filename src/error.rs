//! The crate's top-level error, with the exit status of the CLI contract.

use crate::algebra::AlgebraError;
use std::fmt;

/// What can stop a command.
#[derive(Debug)]
pub enum Error {
    /// Bad usage (exit status 2).
    Usage(String),
    /// Bad input: a file or an expression, with where (exit status 2).
    Input(String),
    /// A path of the command line the file system refuses as a target (a folder, a
    /// link, an unwritable folder, …), named with why (exit status 2): not bad usage.
    File(String),
    /// An exact computation failed where it should not (exit status 1).
    Algebra(AlgebraError),
    /// Exact and float disagree, or a certificate does not verify (exit status 1).
    Inconsistency(String),
    /// Writing output failed (exit status 1).
    Io(std::io::Error),
}

impl Error {
    /// The exit status of the contract: 2 for usage and input, 1 otherwise.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Usage(_) | Error::Input(_) | Error::File(_) => 2,
            _ => 1,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) => write!(f, "usage: {m}"),
            Error::Input(m) => write!(f, "{m}"),
            Error::File(m) => write!(f, "file system: {m}"),
            Error::Algebra(e) => write!(f, "internal error in exact arithmetic: {e}"),
            Error::Inconsistency(m) => write!(f, "internal inconsistency: {m}"),
            Error::Io(e) => write!(f, "i/o error: {e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<AlgebraError> for Error {
    fn from(e: AlgebraError) -> Self {
        Error::Algebra(e)
    }
}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e)
    }
}

/// The longest user text a message quotes in full.
pub const QUOTE_CHARS: usize = 60;

/// The user's text for a message, in quotes, cut to [`QUOTE_CHARS`] characters; a
/// control character (ESC, a newline, NUL, …) is written as its escape (`\u{1b}`,
/// `\n`), so a message never moves the cursor nor recolours the terminal.
pub fn quote(t: &str) -> String {
    let n = t.chars().count();
    let head: String = t.chars().take(QUOTE_CHARS).map(visible).collect();
    if n <= QUOTE_CHARS {
        format!("'{head}'")
    } else {
        format!("'{head}…' ({n} characters)")
    }
}

/// One character of the user's text as a message shows it: a control character by
/// its escape, any other as it is.
fn visible(c: char) -> String {
    if c.is_control() {
        c.escape_default().to_string()
    } else {
        c.to_string()
    }
}

/// The longest name a file gives (a sensor, a generator's prefix, a group, an array
/// id or a claim id): a message quotes it in full.
pub const MAX_NAME_CHARS: usize = QUOTE_CHARS;

/// The longest title a file gives (an array file's `name`).
pub const MAX_TITLE_CHARS: usize = 200;

/// Why a name or title the user gives (`what`: "sensor name", "group", …) is refused,
/// if it is: more than `max` characters, or a control character in it. Messages then
/// quote every name in full and print it as written.
pub fn check_name(t: &str, what: &str, max: usize) -> std::result::Result<(), String> {
    let n = t.chars().count();
    if n > max {
        return Err(format!(
            "{what} {}: a name may have at most {max} characters",
            quote(t)
        ));
    }
    match t.chars().find(|c| c.is_control()) {
        Some(c) => Err(format!(
            "{what} {}: a name may not hold a control character (U+{:04X})",
            quote(t),
            c as u32
        )),
        None => Ok(()),
    }
}

/// A message of the TOML reader with every text in backticks (a key the user wrote)
/// shown as [`quote`] shows a text: cut to [`QUOTE_CHARS`] characters (`` `…` (N
/// characters) ``), control characters escaped.
pub fn cut_backticked(m: &str) -> String {
    cut_between(m, '`')
}

/// A message of the argument parser (clap) with every text in single quotes (a value
/// or an argument the user typed) shown as [`quote`] shows it: cut to [`QUOTE_CHARS`]
/// characters (`'…' (N characters)`), control characters escaped.
pub fn cut_quoted(m: &str) -> String {
    cut_between(m, '\'')
}

/// The longest text outside the quotes of a message [`cut_between`] keeps whole: a
/// longer one can only be the user's text holding the delimiter itself (`x'y…`).
const OUTSIDE_CHARS: usize = 400;

/// `m` with every text between a pair of `delim`s cut to [`QUOTE_CHARS`] characters
/// and its control characters escaped. The text outside the pairs is the message's own
/// words and is kept, but for its control characters other than a line break or a tab
/// (escaped), and but for a piece past [`OUTSIDE_CHARS`] characters (the user's text
/// with a `delim` in it put the pairs out of step), kept by its first and last
/// [`QUOTE_CHARS`] characters.
fn cut_between(m: &str, delim: char) -> String {
    let parts: Vec<&str> = m.split(delim).collect();
    let mut out = String::new();
    for (i, p) in parts.iter().enumerate() {
        // The odd pieces lie between a pair of delimiters (the last one only when closed).
        if i % 2 == 1 && i + 1 < parts.len() {
            let n = p.chars().count();
            let head: String = p.chars().take(QUOTE_CHARS).map(visible).collect();
            if n <= QUOTE_CHARS {
                out.push_str(&format!("{delim}{head}{delim}"));
            } else {
                out.push_str(&format!("{delim}{head}…{delim} ({n} characters)"));
            }
        } else {
            if i % 2 == 1 {
                out.push(delim);
            }
            out.push_str(&outside(p));
        }
    }
    out
}

/// A piece of a message outside its quotes, as [`cut_between`] keeps it.
fn outside(p: &str) -> String {
    let shown = |c: char| {
        if c == '\n' || c == '\t' {
            c.to_string()
        } else {
            visible(c)
        }
    };
    let n = p.chars().count();
    if n <= OUTSIDE_CHARS {
        return p.chars().map(shown).collect();
    }
    let head: String = p.chars().take(QUOTE_CHARS).map(shown).collect();
    let tail: String = p.chars().skip(n - QUOTE_CHARS).map(shown).collect();
    format!("{head}… ({n} characters) …{tail}")
}

/// The longest path a message shows in full (a path is longer than a name: a folder
/// of the machine's, an absolute path).
pub const PATH_CHARS: usize = 160;

/// A path the user gave, as a message shows it (unquoted, so `PATH: why` reads as
/// before): up to [`PATH_CHARS`] characters in full; a longer one by its first and
/// last [`PATH_CHARS`]` / 2` characters around `…`, with its length, so both its
/// folder and its file name stay recognisable. Control characters are escaped.
pub fn show_path(p: &std::path::Path) -> String {
    let t = p.to_string_lossy();
    let n = t.chars().count();
    if n <= PATH_CHARS {
        return t.chars().map(visible).collect();
    }
    let half = PATH_CHARS / 2;
    let head: String = t.chars().take(half).map(visible).collect();
    let tail: String = t.chars().skip(n - half).map(visible).collect();
    format!("{head}…{tail} ({n} characters)")
}

/// Results of commands.
pub type Result<T> = std::result::Result<T, Error>;
