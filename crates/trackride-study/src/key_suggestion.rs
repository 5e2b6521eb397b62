//! The nearest valid name for a mistyped key or value: serde's "unknown field `a`, expected
//! one of `b`, `c`" and "unknown variant" messages get a "did you mean `b`?".

/// `" (did you mean `x`?)"` for a serde unknown-field or unknown-variant message whose nearest
/// candidate is close enough (Jaro–Winkler similarity above 0.75), else `""`.
pub fn did_you_mean(message: &str) -> String {
    let Some(rest) = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("unknown variant `"))
    else {
        return String::new();
    };
    let Some((got, expected)) = rest.split_once('`') else {
        return String::new();
    };
    nearest(got, expected.split('`').skip(1).step_by(2))
}

/// `" (did you mean `x`?)"` for the candidate nearest `got` (Jaro–Winkler similarity above
/// 0.75), else `""`.
pub fn nearest<'a>(got: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    let best = candidates
        .into_iter()
        .map(|cand| (strsim::jaro_winkler(got, cand), cand))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    match best {
        Some((score, cand)) if score > 0.75 => format!(" (did you mean `{cand}`?)"),
        _ => String::new(),
    }
}

/// A TOML error as one line: `line L, column C: message (did you mean ...)`, the place
/// computed from the error's span in `text`.
pub fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let message = e.message();
    let place = e.span().map(|sp| {
        let (line, col) = line_col(text, sp.start);
        format!("line {line}, column {col}: ")
    });
    format!(
        "{}{message}{}",
        place.unwrap_or_default(),
        did_you_mean(message)
    )
}

/// The 1-based line and column (in characters) of byte `offset` of `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        assert_eq!(line_col("a\nbc\n", 3), (2, 2));
        assert_eq!(line_col("é\nxé=", 6), (2, 3));
    }

    #[test]
    fn suggests_the_nearest_key() {
        let m = "unknown field `mas_kg`, expected one of `mass_kg`, `pitch_inertia_kg_m2`";
        assert_eq!(did_you_mean(m), " (did you mean `mass_kg`?)");
        assert_eq!(did_you_mean("unknown field `zzzz`, expected `mass_kg`"), "");
        let v = "unknown variant `skyhok`, expected one of `passive`, `skyhook`, `groundhook`";
        assert_eq!(did_you_mean(v), " (did you mean `skyhook`?)");
    }

    #[test]
    fn a_toml_error_names_line_and_column() {
        #[derive(serde::Deserialize, Debug)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct T {
            speed_kmh: f64,
        }
        let text = "\n\nspeed_kmm = 3.0\n";
        let e = toml::from_str::<T>(text).unwrap_err();
        let s = toml_error(text, &e);
        assert!(
            s.starts_with("line 3, column 1: unknown field `speed_kmm`"),
            "{s}"
        );
        assert!(s.ends_with("(did you mean `speed_kmh`?)"), "{s}");
    }
}
