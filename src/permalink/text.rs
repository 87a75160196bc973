//! The permalink's text: percent-decoding and encoding of query components, numbers as the page
//! types and writes them (a finite decimal; JavaScript's shortest round-trip form), lists of
//! numbers with the page's messages, and quoted text cut short.

/// Longest list of steps in a link (the experiment's [`STEPS_MAX`](crate::experiment::STEPS_MAX)).
pub const STEPS_MAX: usize = crate::experiment::STEPS_MAX;
/// Longest parameter value read as a list, in UTF-16 units: [`STEPS_MAX`] shortest round-trip
/// doubles of ≤ 25 characters (`-0.0000012345678901234567`) with `, ` between them, as the
/// page writes them; longer text is refused unread.
pub const PARAM_LENGTH_MAX: usize = STEPS_MAX * 27;
/// Characters of a value quoted in a message before it is cut (`…`).
const CLIP: usize = 24;

/// Percent-decoding of a query component as a browser's `URLSearchParams` does it: `+` is a
/// space, a `%` not followed by two hex digits stays as it is, and bytes that are not UTF-8
/// become U+FFFD.
pub fn decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let escaped = (bytes[i] == b'%')
            .then(|| text.get(i + 1..i + 3))
            .flatten()
            .and_then(|hex| u8::from_str_radix(hex, 16).ok());
        match (bytes[i], escaped) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 2;
            }
            (b'+', _) => out.push(b' '),
            (b, _) => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// JavaScript's `encodeURIComponent`: every byte but `A–Z a–z 0–9 - _ . ! ~ * ' ( )` as `%XX`.
pub fn encode_component(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.!~*'()".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// `v` as JavaScript's `String(v)` writes it: the shortest digits that read back as `v`, in
/// decimal from 1e-6 to below 1e21 and in exponent form (`1e-7`, `1.5e+21`) beyond.
pub fn js_number(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "Infinity".into()
        } else {
            "-Infinity".into()
        };
    }
    // Rust's `{:e}` has the shortest round-trip digits: "-1.2345e-6".
    let sci = format!("{:e}", v.abs());
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let k = digits.len() as i32;
    // v = 0.d1d2…dk × 10^n
    let n = exponent.parse::<i32>().unwrap_or(0) + 1;
    let sign = if v < 0.0 { "-" } else { "" };
    let body = if k <= n && n <= 21 {
        format!("{digits}{}", "0".repeat((n - k) as usize))
    } else if 0 < n && n <= 21 {
        format!("{}.{}", &digits[..n as usize], &digits[n as usize..])
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let e = if e < 0 {
            format!("e-{}", -e)
        } else {
            format!("e+{e}")
        };
        match digits.split_at(1) {
            (first, "") => format!("{first}{e}"),
            (first, rest) => format!("{first}.{rest}{e}"),
        }
    };
    format!("{sign}{body}")
}

/// A finite decimal number as the page reads one (`[+-]digits[.digits][e[+-]digits]`, a
/// typographic minus as a minus, blanks around it ignored), or `None`: unlike Rust's `parse`,
/// no `inf`, `NaN` or hexadecimal.
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim().replace('\u{2212}', "-");
    let b = t.as_bytes();
    let mut i = 0;
    if matches!(b.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    let int = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
    i += int;
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        i += 1;
        frac = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
        i += frac;
    }
    if int == 0 && frac == 0 {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        let exp = b[i..].iter().take_while(|c| c.is_ascii_digit()).count();
        if exp == 0 {
            return None;
        }
        i += exp;
    }
    if i != b.len() {
        return None;
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// A list of numbers as the page reads one (`0.25, 0.5,1`): `count` numbers exactly, or (no
/// count) 1 to [`STEPS_MAX`]; else the reason, as the page says it (`expected 2 numbers, got 3`,
/// `“x” is not a number`).
pub fn parse_list(text: &str, count: Option<usize>) -> Result<Vec<f64>, String> {
    let length = text.encode_utf16().count();
    if length > PARAM_LENGTH_MAX {
        return Err(format!("too long ({length} characters)"));
    }
    let parts: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if parts.is_empty() {
        return Err("enter at least one number".into());
    }
    match count {
        None if parts.len() > STEPS_MAX => {
            return Err(format!("at most {STEPS_MAX} steps, got {}", parts.len()))
        }
        Some(n) if parts.len() != n => {
            return Err(format!("expected {n} numbers, got {}", parts.len()))
        }
        _ => {}
    }
    parts
        .iter()
        .map(|p| {
            parse_number(p).ok_or_else(|| {
                let hint = if p.contains(|c: char| c == ';' || c.is_whitespace()) {
                    ": separate the numbers with commas"
                } else {
                    ""
                };
                format!("“{}” is not a number{hint}", clip(p))
            })
        })
        .collect()
}

/// `text` cut after [`CLIP`] characters (`…`), for quoting in a message.
pub fn clip(text: &str) -> String {
    if text.chars().count() > CLIP {
        format!("{}…", text.chars().take(CLIP).collect::<String>())
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_written_as_javascript_writes_them_and_read_back_exactly() {
        for (v, text) in [
            (9.0, "9"),
            (-0.5, "-0.5"),
            (0.12345678901234568, "0.12345678901234568"),
            (1.2345678901234567e-6, "0.0000012345678901234567"),
            (1e-7, "1e-7"),
            (-2.5e-8, "-2.5e-8"),
            (1e21, "1e+21"),
            (1.5e300, "1.5e+300"),
            (123456789012345680000.0, "123456789012345680000"),
            (std::f64::consts::PI, "3.141592653589793"),
            (0.0, "0"),
            (-0.0, "0"),
        ] {
            assert_eq!(js_number(v), text, "{v:e}");
            assert_eq!(parse_number(text), Some(if v == 0.0 { 0.0 } else { v }));
        }
    }

    #[test]
    fn the_page_grammar_of_numbers_refuses_what_rust_would_take() {
        for bad in [
            "inf", "NaN", "0x10", "1e", "", "-", ".", "1e400", "1_0", "+-1",
        ] {
            assert_eq!(parse_number(bad), None, "{bad:?}");
        }
        for (good, v) in [
            (" 5. ", 5.0),
            (".5", 0.5),
            ("+1E+2", 100.0),
            ("\u{2212}2", -2.0),
        ] {
            assert_eq!(parse_number(good), Some(v), "{good:?}");
        }
    }

    #[test]
    fn lists_say_what_is_wrong_as_the_page_does() {
        assert_eq!(parse_list("0.25, 0.5,1", None), Ok(vec![0.25, 0.5, 1.0]));
        assert_eq!(
            parse_list("1,2,3", Some(2)),
            Err("expected 2 numbers, got 3".into())
        );
        assert_eq!(
            parse_list("0.5; 1", None),
            Err("“0.5; 1” is not a number: separate the numbers with commas".into())
        );
        assert_eq!(
            parse_list(" , ", None),
            Err("enter at least one number".into())
        );
        let many = vec!["0.1"; 21].join(",");
        assert_eq!(
            parse_list(&many, None),
            Err("at most 20 steps, got 21".into())
        );
        let long = "1".repeat(PARAM_LENGTH_MAX + 1);
        assert_eq!(
            parse_list(&long, None),
            Err("too long (541 characters)".into())
        );
        assert_eq!(
            parse_list("2;alert(1)", Some(2)),
            Err("expected 2 numbers, got 1".into())
        );
    }

    #[test]
    fn components_round_trip_through_encoding() {
        let label = "PD, Kv = 9 & 8.5 · ü/ok?";
        let encoded = encode_component(label);
        assert_eq!(
            encoded,
            "PD%2C%20Kv%20%3D%209%20%26%208.5%20%C2%B7%20%C3%BC%2Fok%3F"
        );
        assert_eq!(decode(&encoded), label);
        assert_eq!(decode("a+b%2Cc"), "a b,c");
        assert_eq!(
            decode("1%ZZ%4"),
            "1%ZZ%4",
            "a broken escape stays, as in URLSearchParams"
        );
        assert_eq!(decode("%FF"), "\u{FFFD}");
        assert_eq!(
            clip("abcdefghijklmnopqrstuvwxyz"),
            "abcdefghijklmnopqrstuvwx…"
        );
    }
}
