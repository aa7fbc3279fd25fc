//! Numbers and strings as C's library has them, because POV-Ray's language hands them to it:
//! `str()` is `printf("%*.*f")`, `#write` prints floats with `"%g"`, `val()` is `atof`, and
//! `strcmp()` returns C's byte difference. Scenes compare and print these, so they must agree to
//! the character.

/// POV-Ray's `str(value, width, precision)`: at least `|width|` characters (zero-padded when
/// `width` is negative, as `%0*.*f`; C pads infinities and NaN with spaces all the same),
/// `precision` decimals (a negative precision: six).
pub fn format_number(x: f64, width: i64, prec: i64) -> String {
    // Bounded so a scene cannot ask for a gigabyte of padding.
    let width = width.clamp(-1000, 1000);
    let prec = prec.min(50);
    let body = format!("{:.*}", if prec >= 0 { prec as usize } else { 6 }, x);
    let w = width.unsigned_abs() as usize;
    if body.len() >= w {
        return body;
    }
    if width < 0 && x.is_finite() {
        let (sign, digits) = body
            .strip_prefix('-')
            .map_or(("", body.as_str()), |d| ("-", d));
        format!("{sign}{}{digits}", "0".repeat(w - body.len()))
    } else {
        format!("{}{body}", " ".repeat(w - body.len()))
    }
}

/// C's `"%g"`: six significant digits, in fixed notation when the exponent is from -4 to 5 and
/// in exponent notation (`1e+10`, two exponent digits at least) otherwise, with trailing zeros
/// and a trailing point removed.
pub fn format_g(x: f64) -> String {
    const PRECISION: i32 = 6;
    if x.is_nan() {
        return if x.is_sign_negative() { "-nan" } else { "nan" }.into();
    }
    if x.is_infinite() {
        return if x < 0.0 { "-inf" } else { "inf" }.into();
    }
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.into();
    }
    // The exponent after rounding to six digits (999999.5 is 1e+06).
    let sci = format!("{:.*e}", (PRECISION - 1) as usize, x);
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-4..PRECISION).contains(&exp) {
        let decimals = (PRECISION - 1 - exp) as usize;
        trim_fraction(&format!("{x:.decimals$}")).to_string()
    } else {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim_fraction(mantissa), exp.abs())
    }
}

/// `1.500000` → `1.5`, `2.000` → `2`; a number without a point as it is.
fn trim_fraction(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// C's `atof`: the number a string starts with (after white space), 0 if none. Reads what
/// `strtod` reads: decimal with an optional exponent, hexadecimal (`0x1A`, `0x1p3`), `inf`,
/// `infinity` and `nan` in any case.
pub fn atof(s: &str) -> f64 {
    let s = s.trim_start_matches([' ', '\t', '\n', '\r', '\x0b', '\x0c']);
    let (negative, body) = match s.as_bytes().first() {
        Some(b'-') => (true, &s[1..]),
        Some(b'+') => (false, &s[1..]),
        _ => (false, s),
    };
    let value = unsigned_prefix(body);
    if negative { -value } else { value }
}

fn unsigned_prefix(s: &str) -> f64 {
    let lower = s.get(..8).unwrap_or(s).to_ascii_lowercase();
    if lower.starts_with("infinity") || lower.starts_with("inf") {
        return f64::INFINITY;
    }
    if lower.starts_with("nan") {
        return f64::NAN;
    }
    let b = s.as_bytes();
    if (lower.starts_with("0x"))
        && b.get(2)
            .is_some_and(|c| c.is_ascii_hexdigit() || *c == b'.')
    {
        return hex_prefix(&b[2..]);
    }
    let digits = |mut i: usize| {
        while b.get(i).is_some_and(u8::is_ascii_digit) {
            i += 1;
        }
        i
    };
    let int_end = digits(0);
    let mut end = int_end;
    if b.get(end) == Some(&b'.') {
        let frac_end = digits(end + 1);
        if int_end > 0 || frac_end > end + 1 {
            end = frac_end;
        }
    }
    if end == 0 {
        return 0.0;
    }
    if matches!(b.get(end), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(b.get(end + 1), Some(b'+' | b'-')));
        let exp_end = digits(end + 1 + sign);
        if exp_end > end + 1 + sign {
            end = exp_end;
        }
    }
    s[..end].parse().unwrap_or(0.0)
}

/// `1A.8p3` after `0x`: hexadecimal digits, a fraction, a binary exponent.
fn hex_prefix(b: &[u8]) -> f64 {
    let mut value = 0.0f64;
    let mut i = 0;
    while let Some(d) = b.get(i).and_then(|c| (*c as char).to_digit(16)) {
        value = value * 16.0 + f64::from(d);
        i += 1;
    }
    if b.get(i) == Some(&b'.') {
        i += 1;
        let mut scale = 1.0 / 16.0;
        while let Some(d) = b.get(i).and_then(|c| (*c as char).to_digit(16)) {
            value += f64::from(d) * scale;
            scale /= 16.0;
            i += 1;
        }
    }
    if matches!(b.get(i), Some(b'p' | b'P')) {
        let (negative, start) = match b.get(i + 1) {
            Some(b'-') => (true, i + 2),
            Some(b'+') => (false, i + 2),
            _ => (false, i + 1),
        };
        let mut exp: i32 = 0;
        let mut j = start;
        while let Some(d) = b.get(j).filter(|c| c.is_ascii_digit()) {
            exp = exp.saturating_mul(10).saturating_add(i32::from(d - b'0'));
            j += 1;
        }
        if j > start {
            value *= 2f64.powi(if negative { -exp } else { exp });
        }
    }
    value
}

/// C's `strcmp`: the difference of the first bytes that differ (the shorter string's end
/// counting as a zero byte), 0 for equal strings.
pub fn strcmp(a: &str, b: &str) -> i32 {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    for i in 0..=a.len().max(b.len()) {
        let (x, y) = (
            a.get(i).copied().unwrap_or(0),
            b.get(i).copied().unwrap_or(0),
        );
        if x != y {
            return i32::from(x) - i32::from(y);
        }
    }
    0
}

/// POV-Ray's `datetime(days, format)`: the time `days` after 2000-01-01 00:00:00 UTC, formatted
/// as C's `strftime` formats it in UTC (the conversions POV-Ray's manual points to; one Prism
/// does not know is kept as it stands).
pub fn datetime(days: f64, format: &str) -> String {
    const WEEKDAYS: [&str; 7] = [
        "Sunday",
        "Monday",
        "Tuesday",
        "Wednesday",
        "Thursday",
        "Friday",
        "Saturday",
    ];
    const MONTHS: [&str; 12] = [
        "January",
        "February",
        "March",
        "April",
        "May",
        "June",
        "July",
        "August",
        "September",
        "October",
        "November",
        "December",
    ];
    // Seconds since 2000-01-01, bounded to years C's tm can hold.
    let secs = (days * 86400.0).trunc().clamp(-6.0e16, 6.0e16) as i64;
    let day = secs.div_euclid(86400);
    let sod = secs.rem_euclid(86400);
    let (h, mi, sec) = (sod / 3600, sod / 60 % 60, sod % 60);
    // 2000-01-01 is day 10957 after 1970-01-01.
    let (y, m, d) = civil_from_days(day + 10957);
    let weekday = (day + 6).rem_euclid(7) as usize; // 2000-01-01 was a Saturday.
    let yday = day - days_from_civil(y, 1, 1) + 10957 + 1;
    let mut out = String::new();
    let mut chars = format.chars();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let Some(k) = chars.next() else {
            out.push('%');
            break;
        };
        let piece = match k {
            'Y' => y.to_string(),
            'y' => format!("{:02}", y.rem_euclid(100)),
            'C' => format!("{:02}", y.div_euclid(100)),
            'm' => format!("{m:02}"),
            'd' => format!("{d:02}"),
            'e' => format!("{d:2}"),
            'j' => format!("{yday:03}"),
            'H' => format!("{h:02}"),
            'I' => format!("{:02}", (h + 11) % 12 + 1),
            'M' => format!("{mi:02}"),
            'S' => format!("{sec:02}"),
            'p' => if h < 12 { "AM" } else { "PM" }.to_string(),
            'A' => WEEKDAYS[weekday].to_string(),
            'a' => WEEKDAYS[weekday][..3].to_string(),
            'B' => MONTHS[(m - 1) as usize].to_string(),
            'b' | 'h' => MONTHS[(m - 1) as usize][..3].to_string(),
            'u' => (if weekday == 0 { 7 } else { weekday }).to_string(),
            'w' => weekday.to_string(),
            'F' => format!("{y}-{m:02}-{d:02}"),
            'T' => format!("{h:02}:{mi:02}:{sec:02}"),
            'R' => format!("{h:02}:{mi:02}"),
            'D' => format!("{m:02}/{d:02}/{:02}", y.rem_euclid(100)),
            'Z' => "UTC".to_string(),
            'z' => "+0000".to_string(),
            'n' => "\n".to_string(),
            't' => "\t".to_string(),
            '%' => "%".to_string(),
            other => format!("%{other}"),
        };
        out.push_str(&piece);
    }
    out
}

/// The proleptic Gregorian date of a day counted from 1970-01-01 (day 0).
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    // Years of 400 are 146097 days; count from 0000-03-01 so the leap day ends a year.
    let z = z + 719468;
    let era = z.div_euclid(146097);
    let doe = z.rem_euclid(146097);
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

/// The inverse of `civil_from_days`.
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y.rem_euclid(400);
    let mp = if m > 2 { m - 3 } else { m + 9 };
    let doy = (153 * mp + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146097 + doe - 719468
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn str_pads_and_rounds_like_pov_ray() {
        assert_eq!(format_number(1.0, -3, 0), "001");
        assert_eq!(format_number(1.23456, 0, 2), "1.23");
        assert_eq!(format_number(2.5, 6, 1), "   2.5");
        assert_eq!(format_number(0.25, 0, -1), "0.250000");
        assert_eq!(format_number(-4.0, -4, 0), "-004");
        // Recorded from POV-Ray 3.7: str(1e300 * 1e300, -8, 2) and its negative.
        assert_eq!(format_number(f64::INFINITY, -8, 2), "     inf");
        assert_eq!(format_number(f64::NEG_INFINITY, -8, 2), "    -inf");
    }

    #[test]
    fn g_format_is_cs() {
        // What POV-Ray 3.7's #write printed for each (tests/lang/11_file_io.pov and by hand).
        let cases = [
            (1.5, "1.5"),
            (std::f64::consts::PI, "3.14159"),
            (-0.25, "-0.25"),
            (1e10, "1e+10"),
            (1e-5, "1e-05"),
            (1.0 / 3.0, "0.333333"),
            (123456789.0, "1.23457e+08"),
            (123456.0, "123456"),
            (1234567.0, "1.23457e+06"),
            (0.000123456789, "0.000123457"),
            (0.0001, "0.0001"),
            (1e100, "1e+100"),
            (1e-300, "1e-300"),
            (-0.0, "-0"),
            (999999.5, "1e+06"),
            (0.30000000000000004, "0.3"),
        ];
        for (x, want) in cases {
            assert_eq!(format_g(x), want, "{x:e}");
        }
    }

    #[test]
    fn atof_reads_what_strtod_reads() {
        // POV-Ray 3.7's val() of each.
        assert_eq!(atof("0x10"), 16.0);
        assert_eq!(atof("  -1.5e2x"), -150.0);
        assert_eq!(atof("0x1p3"), 8.0);
        assert_eq!(atof("inf"), f64::INFINITY);
        assert!(atof("nan").is_nan());
        assert_eq!(atof(".5"), 0.5);
        assert_eq!(atof("1e"), 1.0);
        assert_eq!(atof("12.5abc"), 12.5);
        assert_eq!(atof("x"), 0.0);
        assert_eq!(atof("-"), 0.0);
        assert_eq!(atof("."), 0.0);
    }

    #[test]
    fn strcmp_is_the_byte_difference() {
        // POV-Ray 3.7's strcmp() of each.
        assert_eq!(strcmp("abc", "abz"), -23);
        assert_eq!(strcmp("", "a"), -97);
        assert_eq!(strcmp("a", ""), 97);
        assert_eq!(strcmp("A", "a"), -32);
        assert_eq!(strcmp("same", "same"), 0);
    }

    #[test]
    fn datetime_counts_days_from_2000() {
        // POV-Ray 3.7's datetime() of each (tests/lang/01_strings.pov).
        assert_eq!(datetime(0.0, "%Y-%m-%d %H:%M:%SZ"), "2000-01-01 00:00:00Z");
        assert_eq!(datetime(366.0, "%Y-%m-%d"), "2001-01-01");
        assert_eq!(datetime(1.25, "%H:%M"), "06:00");
        assert_eq!(datetime(-1.0, "%Y-%m-%d %A"), "1999-12-31 Friday");
        // 2024-02-29 is 8825 days after 2000-01-01, a Thursday, day 60 of its year.
        assert_eq!(datetime(8825.0, "%F %a %j %b"), "2024-02-29 Thu 060 Feb");
        for day in [-800_000i64, -1, 0, 59, 60, 10957, 2_000_000] {
            let (y, m, d) = civil_from_days(day);
            assert_eq!(days_from_civil(y, m, d), day);
        }
    }
}
