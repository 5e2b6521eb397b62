//! Fast text of an f64 to 7 significant digits (what `%.7g` gives), for bulk CSV output.
//!
//! 7 digits bound the error by half a unit in the 7th digit: at most 5e-7 of the value (5e-8
//! at the top of a decade), finer than the 1e-3 tolerance of the integration and about the
//! precision of an f32. The text is plain decimal for decimal exponents in [-5, 7) with
//! trailing zeros and a bare '.' removed (`0.002`, `-123456.7`, `1`, `0`), scientific
//! `d.dddddde-7` outside (`1.5e8`), or `NaN`, `inf`, `-inf`; Rust, Python, pandas, MATLAB and
//! Excel read all of them.
//!
//! One multiplication by a table of powers of ten scales a value to an integer in
//! [10^6, 10^7), rounded half to even (within about 1e-9 of a half unit the table's own
//! rounding may decide the other way); integer multiply-shift steps give its digits; the text
//! is assembled in two 8-byte words and stored whole: no branch per digit, no variable-length
//! copy. `write_list` runs these steps without branches over 32 values at a time, which the
//! compiler turns into AVX-512 or AVX2 code chosen at run time (the text is the same): about
//! 5 ns a number with AVX-512 on a 2.1 GHz Xeon, against 40 for the shortest round-trip text.

/// Bytes stored for each text, whatever its length: the two words of a `Text`.
const WIDTH: usize = 16;
/// The longest text (`-1.234567e-308`): with a separator it still fits in `WIDTH`.
const LONGEST: usize = 14;
const _: () = assert!(LONGEST < WIDTH);

/// Decimal exponent of the first entry of `POW10`.
const POW10_MIN: i32 = -307;
/// Decimal exponent of the last entry of `POW10` (10^309 overflows an f64).
const POW10_MAX: i32 = 308;
/// The table length is a power of two so that a masked index needs no bounds check.
const POW10_LEN: usize = 1024;

/// `POW10[k - POW10_MIN]` is the f64 nearest to 10^k, computed at compile time with a 128-bit
/// mantissa (relative error below 2^-115 before the final rounding to 53 bits).
static POW10: [f64; POW10_LEN] = pow10_table();

const fn pow10_table() -> [f64; POW10_LEN] {
    let mut t = [0.0; POW10_LEN];
    let zero = (-POW10_MIN) as usize;
    // 10^k = m * 2^x with m normalised to [2^127, 2^128)
    let (mut m, mut x) = (1u128 << 127, -127i32);
    let mut k = 0;
    while k <= POW10_MAX as usize {
        t[zero + k] = round_to_f64(m, x);
        // times 10 = times 5 (after dropping 3 bits to make room), times 2
        m = (m >> 3) * 5;
        x += 4;
        let s = m.leading_zeros();
        m <<= s;
        x -= s as i32;
        k += 1;
    }
    let (mut m, mut x) = (1u128 << 127, -127i32);
    let mut k = 1;
    while k <= zero {
        // divided by 10 = divided by 5, halved; the remainder refills the bits shifted in
        let (q, r) = (m / 5, m % 5);
        let s = q.leading_zeros();
        m = (q << s) + ((r << s) / 5);
        x -= 1 + s as i32;
        t[zero - k] = round_to_f64(m, x);
        k += 1;
    }
    t
}

/// The f64 nearest to `m * 2^x`, `m` in [2^127, 2^128), for a normal result.
const fn round_to_f64(m: u128, x: i32) -> f64 {
    let mut mant = (m >> 75) as u64;
    let rest = m & ((1 << 75) - 1);
    let half = 1u128 << 74;
    let mut exp = x + 75 + 52;
    if rest > half || (rest == half && mant & 1 == 1) {
        mant += 1;
        if mant == 1 << 53 {
            mant >>= 1;
            exp += 1;
        }
    }
    f64::from_bits(((exp + 1023) as u64) << 52 | (mant & ((1 << 52) - 1)))
}

/// Bytes `write_list` needs in `out` for `n` values.
pub const fn list_bytes(n: usize) -> usize {
    n * (LONGEST + 1) + CHUNK_ROOM
}

/// Writes the text of each of `values` (module doc), each followed by `separator`, at the start
/// of `out` and returns the length written. `out` must hold `list_bytes(values.len())` bytes.
/// Uses the CPU's widest vectors (AVX-512, AVX2) when it has them; the text is the same.
pub fn write_list(values: &[f64], separator: u8, out: &mut [u8]) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
            && std::arch::is_x86_feature_detected!("avx512cd")
        {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { write_list_avx512(values, separator, out) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: as above.
            return unsafe { write_list_avx2(values, separator, out) };
        }
    }
    write_list_lanes(values, separator, out)
}

/// `write_list` compiled for 4-wide vectors of u64.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn write_list_avx2(values: &[f64], separator: u8, out: &mut [u8]) -> usize {
    write_list_lanes(values, separator, out)
}

/// `write_list` compiled for 8-wide vectors of u64.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512cd")]
unsafe fn write_list_avx512(values: &[f64], separator: u8, out: &mut [u8]) -> usize {
    write_list_lanes(values, separator, out)
}

/// Values encoded at a time: the compiler turns the per-lane loops into vector code.
const LANES: usize = 32;

/// `write_list` over chunks of `LANES` values.
#[inline(always)]
fn write_list_lanes(values: &[f64], separator: u8, out: &mut [u8]) -> usize {
    let mut pos = 0;
    let mut chunks = values.chunks_exact(LANES);
    for chunk in &mut chunks {
        let chunk: &[f64; LANES] = chunk.try_into().expect("chunks_exact gives LANES values");
        pos = write_lanes(chunk, LANES, separator, out, pos);
    }
    let rest = chunks.remainder();
    if !rest.is_empty() {
        let mut padded = [0.0; LANES];
        padded[..rest.len()].copy_from_slice(rest);
        pos = write_lanes(&padded, rest.len(), separator, out, pos);
    }
    pos
}

/// Encodes `x` (all lanes, branch-free: vector code), then stores the first `n` texts and
/// separators from `out[pos]` and returns the position after them.
#[inline(always)]
fn write_lanes(x: &[f64; LANES], n: usize, separator: u8, out: &mut [u8], pos: usize) -> usize {
    // in short passes, each a loop the compiler turns into straight-line vector code with the
    // lanes' vectors interleaved
    let mut digits = [0u64; LANES];
    let mut e = [0i64; LANES];
    let mut any_rare = false;
    let mut any_scientific = false;
    for k in 0..LANES {
        let bits = x[k].to_bits();
        let rare = is_rare(x[k]);
        any_rare |= rare;
        (digits[k], e[k]) = digits7(f64::from_bits(bits & !(1 << 63)));
        // (zeros and rare values have their own text, whatever their `e`)
        any_scientific |= !(PLAIN.contains(&e[k]) | (bits << 1 == 0) | rare);
    }
    let mut ascii = [0u64; LANES];
    let mut significant = [0u64; LANES];
    for k in 0..LANES {
        (ascii[k], significant[k]) = ascii_digits(digits[k]);
    }
    let mut lo = [0u64; LANES];
    let mut hi = [0u64; LANES];
    let mut len = [0u64; LANES];
    // (a time series seldom needs the scientific form: a third less work without it)
    if any_scientific {
        for k in 0..LANES {
            let t = finish(x[k], layout::<true>(ascii[k], significant[k], e[k]));
            (lo[k], hi[k], len[k]) = (t.lo, t.hi, t.len);
        }
    } else {
        for k in 0..LANES {
            let t = finish(x[k], layout::<false>(ascii[k], significant[k], e[k]));
            (lo[k], hi[k], len[k]) = (t.lo, t.hi, t.len);
        }
    }
    if any_rare {
        for k in 0..LANES {
            if is_rare(x[k]) {
                let t = rare(x[k]);
                (lo[k], hi[k], len[k]) = (t.lo, t.hi, t.len);
            }
        }
    }
    // one bounds check for the chunk; the masked offsets (a no-op: the texts take at most
    // LANES * (LONGEST + 1) < CHUNK_TEXT bytes) need none
    let room: &mut [u8; CHUNK_ROOM] = (&mut out[pos..pos + CHUNK_ROOM])
        .try_into()
        .expect("a slice of CHUNK_ROOM bytes");
    let mut p = 0;
    for k in 0..n {
        p &= CHUNK_TEXT - 1;
        room[p..p + 8].copy_from_slice(&lo[k].to_le_bytes());
        room[p + 8..p + 16].copy_from_slice(&hi[k].to_le_bytes());
        let l = len[k] as usize & (WIDTH - 1);
        room[p + l] = separator;
        p += l + 1;
    }
    pos + p
}

/// A power of two above the longest text of a chunk, LANES * (LONGEST + 1) bytes.
const CHUNK_TEXT: usize = (LANES * (LONGEST + 1)).next_power_of_two();
/// The room a chunk's stores may touch.
const CHUNK_ROOM: usize = CHUNK_TEXT + WIDTH;

/// Up to 16 bytes of text: `lo` holds the first 8 (first character in the lowest byte), `hi`
/// the rest.
struct Text {
    lo: u64,
    hi: u64,
    len: u64,
}

/// The values `write_lanes` leaves to `rare`: subnormals and normals below 2^-960 (about 1e-289,
/// where the scale 10^(6-e) would overflow the table), infinities and NaN.
#[inline(always)]
fn is_rare(x: f64) -> bool {
    let bits = x.to_bits();
    let biased = (bits >> 52) & 0x7ff;
    (bits << 1 != 0) & ((biased < 63) | (biased == 0x7ff))
}

/// `t`, the text of |x|, with the sign of `x`, or "0" for a zero of either sign.
#[inline(always)]
fn finish(x: f64, t: Text) -> Text {
    let bits = x.to_bits();
    let zero = bits << 1 == 0;
    let t = Text {
        lo: if zero { u64::from(b'0') } else { t.lo },
        hi: if zero { 0 } else { t.hi },
        len: if zero { 1 } else { t.len },
    };
    signed(t, bits >> 63)
}

/// Prefixes '-' if `negative` (0 or 1).
#[inline(always)]
fn signed(t: Text, negative: u64) -> Text {
    let s = 8 * negative;
    Text {
        lo: (t.lo << s) | (negative * u64::from(b'-')),
        // the byte shifted out of `lo` (no shift by 64 when s is 0)
        hi: t.hi << s | (t.lo >> 1) >> (63 - s),
        len: t.len + negative,
    }
}

/// The text of an `is_rare` value, kept out of line.
#[cold]
#[inline(never)]
fn rare(x: f64) -> Text {
    let word = |s: &[u8; 8]| u64::from_le_bytes(*s);
    if x.is_nan() {
        Text {
            lo: word(b"NaN\0\0\0\0\0"),
            hi: 0,
            len: 3,
        }
    } else if x.is_infinite() {
        let t = Text {
            lo: word(b"inf\0\0\0\0\0"),
            hi: 0,
            len: 3,
        };
        signed(t, x.is_sign_negative() as u64)
    } else {
        // scale into the range of the table first; the extra rounding (2^-53) is far below
        // the half unit of the 7th digit
        let (digits, e) = digits7(x.abs() * 1e200);
        let (ascii, significant) = ascii_digits(digits);
        signed(
            layout::<true>(ascii, significant, e - 200),
            x.is_sign_negative() as u64,
        )
    }
}

/// `abs` (positive, normal, in [2^-960, 2^1024)) as `digits` in [10^6, 10^7) and decimal
/// exponent `e`: abs ≈ digits * 10^(e-6), rounded half to even. Garbage for other values.
#[inline(always)]
fn digits7(abs: f64) -> (u64, i64) {
    let be = (abs.to_bits() >> 52) as i64 - 1023;
    // the decimal exponent is e0 or e0 + 1: scaled for e0 + 1, then times 10 if that is less
    // than 10^6
    let e0 = log10_pow2(be);
    let scaled = abs * pow10(5 - e0);
    let up = scaled >= 1e6;
    let scaled = if up { scaled } else { scaled * 10.0 };
    // within a few units of 2^-53 of the exact product, so only values within ~1e-9 of a
    // half unit may round the other way; adding 2^52 rounds to an integer, left in the low
    // bits of the sum
    let rounded = (scaled + 4_503_599_627_370_496.0).to_bits() & 0xffff_ffff;
    // rounding may carry into the next decade (9.9999996 -> 10)
    let carry = rounded >= 10_000_000;
    (
        if carry { 1_000_000 } else { rounded },
        e0 + up as i64 + carry as i64,
    )
}

/// floor(be * log10 2) = floor(be * 78913 / 2^18) for |be| < 1650 (checked by a test),
/// computed on be + 2^18 >= 0: a 32 x 32-bit product and a logical shift, which vector units
/// have (AVX2 lacks the 64-bit arithmetic shift).
#[inline(always)]
fn log10_pow2(be: i64) -> i64 {
    ((((be + (1 << 18)) as u64 & 0xffff_ffff) * 78913) >> 18) as i64 - 78913
}

/// The table entry for 10^k, `k` in `POW10_MIN..=POW10_MAX` (any entry for other `k`).
#[inline(always)]
fn pow10(k: i64) -> f64 {
    POW10[(k - POW10_MIN as i64) as usize & (POW10_LEN - 1)]
}

/// d / 1000 = (d * DIV_1000) >> 40 for d < 2^24; a 32 x 32-bit product, which vector units
/// do in one step (a 64-bit product takes three).
const DIV_1000: u64 = 1_099_511_628;
/// 2^28 / 10^3 and 2^28 / 10^2, rounded up: times a 4-digit (3-digit) number, the first digit
/// above bit 28 and the rest as a binary fraction exact enough for the other 3 (2) digits.
const SCALE_4: u64 = 268_436;
const SCALE_3: u64 = 2_684_355;
const FRACTION_28: u64 = (1 << 28) - 1;

/// The 7 ASCII digits of `digits` in [10^6, 10^7), most significant in the lowest byte, and
/// how many there are up to the last that is not 0. The first 4 and the last 3 digits come
/// from repeated multiplication of a 28-bit binary fraction by 10: 32-bit products, shifts
/// and masks only, which vectorise.
#[inline(always)]
fn ascii_digits(digits: u64) -> (u64, u64) {
    // (a no-op mask that tells the compiler the products are 32 x 32-bit)
    let digits = digits & 0xffff_ffff;
    let high = (digits * DIV_1000) >> 40;
    let mut y = high * SCALE_4;
    let mut z = (digits - high * 1000) * SCALE_3;
    let mut values = y >> 28 | (z >> 28) << 32;
    for j in 1..4 {
        y = (y & FRACTION_28) * 10;
        values |= (y >> 28) << (8 * j);
    }
    for j in 5..7 {
        z = (z & FRACTION_28) * 10;
        values |= (z >> 28) << (8 * j);
    }
    // the first digit is not 0 and byte 7 is: count the trailing 0 digits from the top
    let significant = 8 - u64::from(values.leading_zeros() / 8);
    (values | 0x0030_3030_3030_3030, significant)
}

/// The decimal exponents written in plain decimal.
const PLAIN: std::ops::Range<i64> = -5..7;

/// The text of `digits * 10^(e-6)` from its `ascii_digits`: plain for `e` in `PLAIN`,
/// scientific outside (if `SCIENTIFIC`: without it, `e` must be in `PLAIN`). The forms are
/// all computed and one is chosen without a branch (a column often straddles 1).
#[inline(always)]
fn layout<const SCIENTIFIC: bool>(ascii: u64, significant: u64, e: i64) -> Text {
    // 123.4567: a '.' after e + 1 digits, left out when no digit follows it
    let int = e.clamp(0, 6) as u64 + 1;
    let whole = Text {
        lo: dot_after(ascii, int),
        hi: 0,
        len: if significant > int {
            significant + 1
        } else {
            int
        },
    };
    // 0.001234567: "0." and -e-1 zeros, then the digits
    let lead = (1 - e).clamp(2, 6) as u64;
    let fraction = Text {
        lo: u64::from_le_bytes(*b"0.000000") & low_bytes(lead) | ascii << (8 * lead),
        hi: ascii >> (64 - 8 * lead),
        len: lead + significant,
    };
    let plain = if e >= 0 { whole } else { fraction };
    if !SCIENTIFIC {
        return plain;
    }
    // 1.234567e-89
    let mantissa_len = if significant > 1 { significant + 1 } else { 1 };
    let mantissa = dot_after(ascii, 1) & low_bytes(mantissa_len);
    let (exp, exp_len) = exponent(e);
    let scientific = Text {
        // no shift by 64 when the mantissa takes all 8 bytes
        lo: mantissa | (exp << (8 * mantissa_len - 8)) << 8,
        hi: exp >> (64 - 8 * mantissa_len),
        len: mantissa_len + exp_len,
    };
    let p = PLAIN.contains(&e);
    Text {
        lo: if p { plain.lo } else { scientific.lo },
        hi: if p { plain.hi } else { scientific.hi },
        len: if p { plain.len } else { scientific.len },
    }
}

/// Bytes 0..n (n in 1..=8) of a u64 set.
#[inline(always)]
fn low_bytes(n: u64) -> u64 {
    u64::MAX >> (64 - 8 * n)
}

/// The 7 digits of `ascii` with a '.' inserted after the first `n` (1..=7): 8 bytes.
#[inline(always)]
fn dot_after(ascii: u64, n: u64) -> u64 {
    let head = low_bytes(n);
    ascii & head | u64::from(b'.') << (8 * n) | (ascii & !head) << 8
}

/// `e-89`, `e308`: the exponent's text (up to 5 bytes) and length.
#[inline(always)]
fn exponent(e: i64) -> (u64, u64) {
    let a = e.unsigned_abs() & 0x3ff;
    // a / 10 and a / 100 by multiplication, exact for a < 1029 and a < 1100
    let tens = (a * 205) >> 11;
    let hundreds = (a * 41) >> 12;
    let three = 0x30_3030 | hundreds | (tens - 10 * hundreds) << 8 | (a - 10 * tens) << 16;
    let n = 1 + (a >= 10) as u64 + (a >= 100) as u64;
    let digits = three >> (8 * (3 - n));
    let sign = (e < 0) as u64;
    let head = u64::from(b'e') | (sign * (u64::from(b'-') << 8));
    (head | digits << (8 * (1 + sign)), 1 + sign + n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text of one value, by the steps of `write_lanes` one at a time.
    fn shown(x: f64) -> String {
        let t = if is_rare(x) {
            rare(x)
        } else {
            let (digits, e) = digits7(x.abs());
            let (ascii, significant) = ascii_digits(digits);
            finish(x, layout::<true>(ascii, significant, e))
        };
        let n = t.len as usize;
        assert!(n <= LONGEST, "{x:e}: {n} bytes");
        let bytes = [t.lo.to_le_bytes(), t.hi.to_le_bytes()].concat();
        String::from_utf8(bytes[..n].to_vec()).unwrap()
    }

    /// The 7-digit mantissa and the exponent of Rust's correctly rounded `{:.6e}` text.
    fn reference(x: f64) -> (String, i32) {
        let s = format!("{:.6e}", x.abs());
        let (m, e) = s.split_once('e').unwrap();
        (m.replace('.', ""), e.parse().unwrap())
    }

    /// The text's digits padded to 7 and its decimal exponent, read from the text itself.
    fn digits_of(t: &str) -> (String, i32) {
        let t = t.trim_start_matches('-');
        let (m, exp) = match t.split_once('e') {
            Some((m, e)) => (m, e.parse::<i32>().unwrap()),
            None => (t, 0),
        };
        let (int, frac) = m.split_once('.').unwrap_or((m, ""));
        let all = format!("{int}{frac}");
        let lead = all.len() - all.trim_start_matches('0').len();
        let digits = all.trim_start_matches('0');
        let e = exp + int.len() as i32 - 1 - lead as i32;
        (format!("{digits:0<7}"), e)
    }

    /// x lies within 1e-7 of a half unit of its 7th digit, where the table's rounding may
    /// decide the other way than exact arithmetic.
    fn near_half(x: f64) -> bool {
        let s = format!("{:.15e}", x.abs());
        let m = s.split_once('e').unwrap().0.replace('.', "");
        m[7..].starts_with("4999999") || m[7..].starts_with("5000000")
    }

    fn check(x: f64) {
        let t = shown(x);
        let back: f64 = t
            .parse()
            .unwrap_or_else(|_| panic!("{x:e} -> {t:?} does not parse"));
        assert!(
            (back - x).abs() <= 5e-7 * x.abs(),
            "{x:e} -> {t}: error {:e}",
            (back - x) / x
        );
        assert_eq!(
            back.is_sign_negative(),
            x.is_sign_negative(),
            "{x:e} -> {t}"
        );
        let (digits, e) = digits_of(&t);
        assert!(!digits.is_empty() && digits.len() == 7, "{x:e} -> {t}");
        // no trailing zeros after a '.', no bare '.'
        let tidy = |m: &str| !(m.ends_with('.') || (m.contains('.') && m.ends_with('0')));
        // plain for decimal exponents in [-5, 7)
        let form_ok = match t.split_once('e') {
            None => (-5..7).contains(&e) && tidy(&t),
            Some((m, exp)) => !(-5..7).contains(&e) && tidy(m) && !exp.starts_with('+'),
        };
        assert!(
            form_ok,
            "{x:e} -> {t}: plain in [-5, 7), trailing zeros removed"
        );
        if (digits.clone(), e) != reference(x) {
            assert!(near_half(x), "{x:e} -> {t}, expected {:?}", reference(x));
        }
    }

    /// xorshift64*: a fixed, dependency-free pseudo-random sequence.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }
        /// Uniform in [0, 1).
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn random_values_read_back_to_7_digits() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut half_cases = 0;
        for i in 0..1_000_000 {
            let magnitude = match i % 4 {
                // 1e-30..1e30, log-uniform
                0 => 10f64.powf(rng.unit() * 60.0 - 30.0),
                // the decades of the time series, densely: 1e-6..1e8
                1 | 2 => 10f64.powf(rng.unit() * 14.0 - 6.0),
                // any bit pattern: the whole range, subnormals included
                _ => f64::from_bits(rng.next() & !(1 << 63)),
            };
            if !magnitude.is_finite() {
                continue;
            }
            let x = if rng.next() & 1 == 1 {
                -magnitude
            } else {
                magnitude
            };
            half_cases += near_half(x) as u32;
            check(x);
        }
        assert!(
            half_cases < 100,
            "{half_cases} round-half cases: the test draws too few digits"
        );
    }

    #[test]
    fn decimal_numbers_of_7_digits_print_as_written() {
        let mut rng = Rng(7);
        for _ in 0..200_000 {
            let digits = 1_000_000 + rng.next() % 9_000_000;
            let e = (rng.next() % 40) as i32 - 20;
            let s = format!("{digits}e{}", e - 6);
            let x: f64 = s.parse().unwrap();
            let (d, ee) = digits_of(&shown(x));
            assert_eq!((d, ee), (digits.to_string(), e), "{s}");
        }
    }

    #[test]
    fn edge_cases() {
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "-0"),
            (1.0, "1"),
            (-1.0, "-1"),
            (0.002, "0.002"),
            (-123456.7, "-123456.7"),
            (1234567.0, "1234567"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.3333333"),
            (2.0 / 3.0, "0.6666667"),
            (100.0, "100"),
            (1.5e8, "1.5e8"),
            (-2.5e-7, "-2.5e-7"),
            (1.234_567_89e-89, "1.234568e-89"),
            (1e100, "1e100"),
            // rounding across a decade
            (9.999_999_6, "10"),
            (-9.999_999_6, "-10"),
            // 9.99999949999999948...: the scaled product rounds to a tie, then up
            (9.999_999_5, "10"),
            (9.999_999_49, "9.999999"),
            (0.999_999_96, "1"),
            (99_999_996.0, "1e8"),
            // around the plain/scientific switch
            (1e-5, "0.00001"),
            (1.234_567e-5, "0.00001234567"),
            (9.9999e-6, "9.9999e-6"),
            (9.999_999_6e-6, "0.00001"),
            (1e7, "1e7"),
            (9_999_999.4, "9999999"),
            (9_999_999.5, "1e7"),
            (-9_999_999.6, "-1e7"),
            // the ends of the range
            (f64::MAX, "1.797693e308"),
            (f64::MIN, "-1.797693e308"),
            (f64::MIN_POSITIVE, "2.225074e-308"),
            (-f64::MIN_POSITIVE, "-2.225074e-308"),
            (1e-289, "1e-289"),
            (1.1e-290, "1.1e-290"),
            (f64::MIN_POSITIVE / 3.0, "7.416913e-309"),
            (f64::from_bits(1), "4.940656e-324"),
            (-f64::from_bits(3), "-1.482197e-323"),
            (f64::NAN, "NaN"),
            (-f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for &(x, want) in cases {
            assert_eq!(shown(x), want, "{x:e}");
        }
        assert_eq!(shown(-1.234_567e-308).len(), LONGEST, "the longest text");
        for s in ["NaN", "inf", "-inf"] {
            assert!(s.parse::<f64>().is_ok());
        }
    }

    /// The values of `random_values_read_back_to_7_digits` and the edge cases, mixed.
    fn mixed_values(n: usize) -> Vec<f64> {
        let mut rng = Rng(3);
        let edges = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::from_bits(1),
            -1e-300,
            9.999_999_6,
            1e-5,
            -9.9999e-6,
        ];
        (0..n)
            .map(|i| match i % 5 {
                0 => edges[(rng.next() % edges.len() as u64) as usize],
                1 => f64::from_bits(rng.next()),
                _ => (rng.unit() - 0.5) * 10f64.powf(rng.unit() * 16.0 - 7.0),
            })
            .collect()
    }

    #[test]
    fn lists_are_the_single_texts_in_every_build() {
        // lengths around the chunk size, to cover full and partial chunks
        for n in [0, 1, 7, LANES - 1, LANES, LANES + 1, 3 * LANES + 5, 2000] {
            let values = mixed_values(n);
            let mut want = Vec::new();
            for &x in &values {
                want.extend_from_slice(shown(x).as_bytes());
                want.push(b';');
            }
            let mut out = vec![0xaa; list_bytes(n)];
            let check = |name: &str, len: usize, out: &[u8]| {
                assert_eq!(len, want.len(), "{name}, {n} values");
                assert_eq!(
                    String::from_utf8_lossy(&out[..len]),
                    String::from_utf8_lossy(&want),
                    "{name}"
                );
            };
            let len = write_list_lanes(&values, b';', &mut out);
            check("portable", len, &out);
            let len = write_list(&values, b';', &mut out);
            check("detected", len, &out);
            #[cfg(target_arch = "x86_64")]
            {
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU has AVX2.
                    let len = unsafe { write_list_avx2(&values, b';', &mut out) };
                    check("avx2", len, &out);
                }
                if std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512vl")
                    && std::arch::is_x86_feature_detected!("avx512cd")
                {
                    // SAFETY: the CPU has the AVX-512 subsets.
                    let len = unsafe { write_list_avx512(&values, b';', &mut out) };
                    check("avx512", len, &out);
                }
            }
        }
    }

    #[test]
    fn every_power_of_ten_is_the_nearest_f64() {
        for k in POW10_MIN..=POW10_MAX {
            let want: f64 = format!("1e{k}").parse().unwrap();
            assert_eq!(pow10(k as i64).to_bits(), want.to_bits(), "10^{k}");
        }
    }

    #[test]
    fn binary_to_decimal_exponent_is_exact() {
        for be in -1100..=1100i64 {
            let exact = (be as f64 * std::f64::consts::LOG10_2).floor() as i64;
            assert_eq!(log10_pow2(be), exact, "2^{be}");
        }
    }

    #[test]
    fn ascii_digits_are_the_decimal_digits() {
        for d in 1_000_000..10_000_000u64 {
            let (ascii, significant) = ascii_digits(d);
            let b = ascii.to_le_bytes();
            let mut rest = d;
            for i in (0..7).rev() {
                assert_eq!(u64::from(b[i] - b'0'), rest % 10, "digit {i} of {d}");
                rest /= 10;
            }
            assert_eq!(b[7], 0);
            let zeros = d.to_string().len() - d.to_string().trim_end_matches('0').len();
            assert_eq!(significant as usize, 7 - zeros, "{d}");
        }
    }

    #[test]
    fn exponent_digits_by_multiplication_are_exact() {
        for a in 0..1029u64 {
            assert_eq!((a * 205) >> 11, a / 10, "{a}");
            assert_eq!((a * 41) >> 12, a / 100, "{a}");
        }
    }
}
