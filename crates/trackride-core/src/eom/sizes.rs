//! The model's array sizes for each station count, as compile-time constants: the evaluation
//! and the integrators run on fixed-size stack arrays (unrolled, vectorised loops, no
//! allocation), so each station count has its own build, chosen once per call from the
//! vehicle's count.

/// `for_station_count!(n, |N, L, D, S, C| body)`: evaluates `body` with the constants of `n`
/// stations (both sides, 4..=24, even) in scope: `N` stations, `L` vector lanes (N rounded up
/// to whole 4-wide vectors), `D` = 3 + N degrees of freedom, `S` = 2 D first-order states of
/// the vehicle, `C` = S + N with one controller state a station (a variable damper's lag).
/// Any other `n` is a programming error (validated vehicles have 2..=12 per side).
macro_rules! for_station_count {
    ($n:expr, |$N:ident, $L:ident, $D:ident, $S:ident, $C:ident| $body:expr) => {
        match $n {
            4 => $crate::eom::sizes::arm!(4, 4, $N, $L, $D, $S, $C, $body),
            6 => $crate::eom::sizes::arm!(6, 8, $N, $L, $D, $S, $C, $body),
            8 => $crate::eom::sizes::arm!(8, 8, $N, $L, $D, $S, $C, $body),
            10 => $crate::eom::sizes::arm!(10, 12, $N, $L, $D, $S, $C, $body),
            12 => $crate::eom::sizes::arm!(12, 12, $N, $L, $D, $S, $C, $body),
            14 => $crate::eom::sizes::arm!(14, 16, $N, $L, $D, $S, $C, $body),
            16 => $crate::eom::sizes::arm!(16, 16, $N, $L, $D, $S, $C, $body),
            18 => $crate::eom::sizes::arm!(18, 20, $N, $L, $D, $S, $C, $body),
            20 => $crate::eom::sizes::arm!(20, 20, $N, $L, $D, $S, $C, $body),
            22 => $crate::eom::sizes::arm!(22, 24, $N, $L, $D, $S, $C, $body),
            24 => $crate::eom::sizes::arm!(24, 24, $N, $L, $D, $S, $C, $body),
            n => unreachable!("{n} stations: a vehicle has 2 to 12 per side"),
        }
    };
}

/// One arm of `for_station_count!`.
macro_rules! arm {
    ($n:literal, $lanes:literal, $N:ident, $L:ident, $D:ident, $S:ident, $C:ident, $body:expr) => {{
        #[allow(non_upper_case_globals, dead_code)]
        const $N: usize = $n;
        #[allow(non_upper_case_globals, dead_code)]
        const $L: usize = $lanes;
        #[allow(non_upper_case_globals, dead_code)]
        const $D: usize = 3 + $n;
        #[allow(non_upper_case_globals, dead_code)]
        const $S: usize = 2 * (3 + $n);
        #[allow(non_upper_case_globals, dead_code)]
        const $C: usize = 2 * (3 + $n) + $n;
        $body
    }};
}

pub(crate) use arm;
pub(crate) use for_station_count;

/// Most vector lanes of any build: the most stations, in whole vectors of the widest build
/// (8 lanes). Per-lane arrays the kernels read (e.g. `Actuation`'s) hold this many.
pub const MAX_LANES: usize = crate::vehicle::MAX_STATIONS.next_multiple_of(8);

#[cfg(test)]
mod tests {
    #[test]
    fn every_station_count_has_whole_vectors_and_matching_state_sizes() {
        for n in (4..=24).step_by(2) {
            let (nn, l, d, s, c) = for_station_count!(n, |N, L, D, S, C| (N, L, D, S, C));
            assert_eq!(nn, n);
            assert!(l >= n && l % 4 == 0 && l - n < 4 && l <= super::MAX_LANES);
            assert_eq!((d, s, c), (3 + n, 2 * (3 + n), 2 * (3 + n) + n));
        }
    }
}
