//! JSON for reading: serde_json's pretty layout, with small arrays and objects on one line.

use serde_json::Value;

/// The widest line [`to_string_fitted`] puts a container on.
pub const WIDTH: usize = 96;

/// `v` as JSON text laid out for reading.
///
/// The layout is serde_json's `to_string_pretty` (two spaces a level, `"key": value`, one
/// element a line) except for this rule: an array or object whose compact form — one line,
/// with `", "` between elements and `": "` after keys — fits on its line (indentation, key,
/// compact form and any trailing comma at most [`WIDTH`] = 96 characters) is printed in that
/// compact form. Scalars and keys are printed by `serde_json::to_string`, so escaping is
/// serde_json's own, and the text parses back to `v`. Empty arrays and objects are `[]` and
/// `{}`. Width counts characters (Unicode scalar values), not bytes.
///
/// ```
/// use serde_json::json;
/// use redimu::outputs::json_text::to_string_fitted;
///
/// let v = json!({"pairs": [[1, 2], [3, 4]], "name": "a \"b\"", "none": {}});
/// assert_eq!(
///     to_string_fitted(&v),
///     r#"{"name": "a \"b\"", "none": {}, "pairs": [[1, 2], [3, 4]]}"#
/// );
/// assert_eq!(serde_json::from_str::<serde_json::Value>(&to_string_fitted(&v)).unwrap(), v);
/// ```
pub fn to_string_fitted(v: &Value) -> String {
    let mut out = String::new();
    fitted(v, 0, 0, 0, &mut out);
    out
}

/// Writes `v`, whose line is indented by `indent` spaces and already holds `used`
/// characters, followed on its last line by `trail` characters (a comma or nothing).
fn fitted(v: &Value, indent: usize, used: usize, trail: usize, out: &mut String) {
    let (open, close, len) = match v {
        Value::Array(a) => ('[', ']', a.len()),
        Value::Object(m) => ('{', '}', m.len()),
        _ => return out.push_str(&scalar(v)),
    };
    let one_line = compact(v);
    if len == 0 || used + one_line.chars().count() + trail <= WIDTH {
        out.push_str(&one_line);
        return;
    }
    let inner = indent + 2;
    out.push(open);
    out.push('\n');
    let item = |i: usize, key: Option<&String>, x: &Value, out: &mut String| {
        out.extend(std::iter::repeat_n(' ', inner));
        let mut used = inner;
        if let Some(k) = key {
            let k = scalar(&Value::String(k.clone()));
            used += k.chars().count() + 2;
            out.push_str(&k);
            out.push_str(": ");
        }
        let last = i + 1 == len;
        fitted(x, inner, used, usize::from(!last), out);
        out.push_str(if last { "\n" } else { ",\n" });
    };
    match v {
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| item(i, None, x, out)),
        Value::Object(m) => m
            .iter()
            .enumerate()
            .for_each(|(i, (k, x))| item(i, Some(k), x, out)),
        _ => unreachable!("scalars returned above"),
    }
    out.extend(std::iter::repeat_n(' ', indent));
    out.push(close);
}

/// The compact one-line form of `v`, with `", "` and `": "` separators.
fn compact(v: &Value) -> String {
    let mut out = String::new();
    compact_into(v, &mut out);
    out
}

fn compact_into(v: &Value, out: &mut String) {
    match v {
        Value::Array(a) => {
            out.push('[');
            for (i, x) in a.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                compact_into(x, out);
            }
            out.push(']');
        }
        Value::Object(m) => {
            out.push('{');
            for (i, (k, x)) in m.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                out.push_str(&scalar(&Value::String(k.clone())));
                out.push_str(": ");
                compact_into(x, out);
            }
            out.push('}');
        }
        _ => out.push_str(&scalar(v)),
    }
}

/// A scalar (or key) exactly as serde_json prints it.
fn scalar(v: &Value) -> String {
    // Serializing a Value cannot fail: its keys are strings and it has no custom Serialize.
    serde_json::to_string(v).expect("a serde_json::Value always serializes")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn round_trip(v: &Value) {
        let text = to_string_fitted(v);
        let back: Value = serde_json::from_str(&text).expect("the text parses");
        assert_eq!(&back, v, "{text}");
    }

    #[test]
    fn scalars_and_empties_are_serde_json_compact() {
        for v in [
            json!(null),
            json!(true),
            json!(-17),
            json!(0.5),
            json!("x"),
            json!([]),
            json!({}),
        ] {
            assert_eq!(to_string_fitted(&v), serde_json::to_string(&v).unwrap());
        }
    }

    #[test]
    fn strings_are_escaped_as_serde_json_does() {
        let s = "q \" b \\ n \n t \t \u{7} √5 α 😀";
        let v = json!({ s: [s] });
        let want = format!(
            "{{{}: [{}]}}",
            serde_json::to_string(s).unwrap(),
            serde_json::to_string(s).unwrap()
        );
        assert_eq!(to_string_fitted(&v), want);
        assert!(want.contains(r#"\""#) && want.contains(r"\\"));
        assert!(want.contains(r"\n") && want.contains(r"\u0007") && want.contains('√'));
        round_trip(&v);
    }

    #[test]
    fn nested_layout_breaks_only_what_does_not_fit() {
        let long: Vec<String> = (0..12).map(|i| format!("item number {i}")).collect();
        let v = json!({
            "empty_a": [],
            "empty_o": {},
            "long": long,
            "nested": {"a": [1, [2, 3], {"b": null}], "c": "d"},
        });
        let want = r#"{
  "empty_a": [],
  "empty_o": {},
  "long": [
    "item number 0",
    "item number 1",
    "item number 2",
    "item number 3",
    "item number 4",
    "item number 5",
    "item number 6",
    "item number 7",
    "item number 8",
    "item number 9",
    "item number 10",
    "item number 11"
  ],
  "nested": {"a": [1, [2, 3], {"b": null}], "c": "d"}
}"#;
        assert_eq!(to_string_fitted(&v), want);
        round_trip(&v);
    }

    #[test]
    fn the_width_counts_indent_key_and_comma() {
        // A line of exactly WIDTH characters stays; one more breaks it.
        for extra in [0usize, 1] {
            // `  "k": ["` + s + `"],` is 12 + len(s) characters.
            let s = "é".repeat(WIDTH - 12 + extra);
            let v = json!({"k": [s], "z": 0});
            let text = to_string_fitted(&v);
            let line = text.lines().nth(1).unwrap();
            if extra == 0 {
                assert_eq!(line.chars().count(), WIDTH, "{text}");
            } else {
                assert_eq!(line, "  \"k\": [", "{text}");
            }
            round_trip(&v);
        }
    }

    #[test]
    fn too_wide_everywhere_is_serde_json_pretty() {
        let s = "w".repeat(WIDTH);
        let v = json!([[s, {"k": [s, s]}], {"a": s, "b": []}]);
        assert_eq!(
            to_string_fitted(&v),
            serde_json::to_string_pretty(&v).unwrap()
        );
        round_trip(&v);
    }
}
