//! The kernel's algebraic tail beyond the blocked kernel, `(−1)^j (c/j + d/j²)`, as a sum of
//! decaying exponentials: its convolution with the whole record becomes a few dozen first-order
//! recursions, forward for the causal lags and backward for the acausal ones, in memory of one
//! block plus the recursions' states at each block boundary.

/// Trapezoid step in the log of the decay rate; sets the relative error of the sums
/// (≈ 1.4e-6 on 1/j, 1.2e-5 on 1/j², see the tests).
const LOG_STEP: f64 = 0.6;
/// Relative size of what the node range leaves out at either end of [j_min, j_max].
const END_TOLERANCE: f64 = 1e-6;

/// `1/j ≈ Σ_k w_k e^{−s_k j}` and `1/j² ≈ Σ_k v_k e^{−s_k j}` for `j` in `[j_min, j_max]`.
///
/// From `1/j = ∫ s e^{−js} dτ` and `1/j² = ∫ s² e^{−js} dτ` over τ ∈ ℝ with `s = e^τ / j_min`,
/// by the trapezoid rule in τ (geometrically spaced decay rates `s_k`), which converges like
/// `e^{−π²/step}` for these integrands.
#[derive(Debug, Clone)]
pub(super) struct InverseLagSums {
    /// Decay rates `s_k`, per sample.
    pub decay: Vec<f64>,
    /// Weights of `1/j`.
    pub w: Vec<f64>,
    /// Weights of `1/j²`.
    pub v: Vec<f64>,
}

impl InverseLagSums {
    /// Nodes and weights for lags `j_min..=j_max` (about 40 terms for j_max/j_min ≈ 100).
    pub fn new(j_min: usize, j_max: usize) -> Self {
        let j_min = j_min.max(1) as f64;
        let x_max = (j_max as f64 / j_min).max(1.0);
        // Below τ_lo the integrand adds ≈ x e^{τ_lo} (relative) at x = x_max; above τ_hi,
        // e^{−e^{τ_hi}} (e^{τ_hi} + 1) at x = 1.
        let tau_lo = (END_TOLERANCE / x_max).ln() - 1.0;
        let l = (1.0 / END_TOLERANCE).ln();
        let tau_hi = (l + l.ln() + 1.0).ln();
        let count = ((tau_hi - tau_lo) / LOG_STEP).ceil() as usize + 1;
        let decay: Vec<f64> = (0..count)
            .map(|k| (tau_hi - k as f64 * LOG_STEP).exp() / j_min)
            .collect();
        let w = decay.iter().map(|s| LOG_STEP * s).collect();
        let v = decay.iter().map(|s| LOG_STEP * s * s).collect();
        InverseLagSums { decay, w, v }
    }

    /// `(Σ w e^{−s j}, Σ v e^{−s j})`, the approximations of `(1/j, 1/j²)`.
    #[cfg(test)]
    pub fn eval(&self, j: f64) -> (f64, f64) {
        self.decay
            .iter()
            .zip(self.w.iter().zip(&self.v))
            .fold((0.0, 0.0), |(a, b), (s, (w, v))| {
                let e = (-s * j).exp();
                (a + w * e, b + v * e)
            })
    }
}

/// The tail `(−1)^j (c/j + d/j²)` of one filter's kernel for causal lags `j > causal_lags` and
/// acausal lags `−j` with `j > acausal_lags`, applied to a record block by block.
///
/// With `u[m] = (−1)^m x[m]` the tail's output is `(−1)^n (Σ_{j>C} (c/j + d/j²) u[n−j] +
/// Σ_{j>A} (−c/j + d/j²) u[n+j])`; each exponential term of [`InverseLagSums`] turns a sum into
/// a recursion `S[n] = ρ S[n∓1] + g u[n∓(lags+1)]`.
pub(super) struct Tail {
    rho: Vec<Group>,
    causal_gain: Vec<Group>,
    acausal_gain: Vec<Group>,
    causal_lags: usize,
    acausal_lags: usize,
    causal_state: Vec<Group>,
    /// Acausal state just after the end of each block, one group list per block.
    acausal_starts: Vec<Vec<Group>>,
    /// One block's inputs and summed states.
    input: Vec<f64>,
    sum: Vec<f64>,
}

/// Terms updated together: their states stay in registers while a group runs over a whole
/// block, and being independent they do not wait on each other. The term count is padded with
/// idle terms (ρ = 0, gain 0).
const GROUP: usize = 8;
type Group = [f64; GROUP];

/// `(−1)^m`.
fn alternating(m: usize) -> f64 {
    if m.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// Runs one group of recursions `s ← ρ s + g u` over `input` (backward when `reverse`), adding
/// the sum of the states after each step to `sum`.
fn run(
    state: &mut Group,
    rho: &Group,
    gain: &Group,
    input: &[f64],
    sum: &mut [f64],
    reverse: bool,
) {
    let mut s = *state;
    let mut step = |u: f64, acc: &mut f64| {
        for k in 0..GROUP {
            s[k] = rho[k] * s[k] + gain[k] * u;
        }
        *acc += ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
    };
    if reverse {
        for (&u, acc) in input.iter().zip(sum.iter_mut()).rev() {
            step(u, acc);
        }
    } else {
        for (&u, acc) in input.iter().zip(sum.iter_mut()) {
            step(u, acc);
        }
    }
    *state = s;
}

/// `u[m] = (−1)^m map(x[m])` for m = `first`, `first + 1`, … into `input`, zero outside the
/// record (`first` may be negative).
fn fill_input(input: &mut [f64], x: &[f64], map: &impl Fn(f64) -> f64, first: i64) {
    for (q, u) in input.iter_mut().enumerate() {
        let m = first + q as i64;
        *u = match usize::try_from(m)
            .ok()
            .and_then(|m| x.get(m).map(|&v| (m, v)))
        {
            Some((m, v)) => alternating(m) * map(v),
            None => 0.0,
        };
    }
}

impl Tail {
    /// The recursions for a record of `n` samples filtered in blocks of `block_len` outputs;
    /// runs the backward pass over `map(x)` that gives each block its acausal starting state.
    pub fn new(
        c: f64,
        d: f64,
        causal_lags: usize,
        acausal_lags: usize,
        block_len: usize,
        x: &[f64],
        map: &impl Fn(f64) -> f64,
    ) -> Self {
        let n = x.len();
        let sums = InverseLagSums::new(causal_lags.min(acausal_lags) + 1, n.max(2));
        let groups = |values: Vec<f64>| -> Vec<Group> {
            values
                .chunks(GROUP)
                .map(|c| {
                    let mut g = [0.0; GROUP];
                    g[..c.len()].copy_from_slice(c);
                    g
                })
                .collect()
        };
        let rho = groups(sums.decay.iter().map(|s| (-s).exp()).collect());
        let gain = |sign: f64, lags: usize| {
            groups(
                sums.decay
                    .iter()
                    .zip(sums.w.iter().zip(&sums.v))
                    .map(|(s, (w, v))| (sign * c * w + d * v) * (-s * (lags + 1) as f64).exp())
                    .collect(),
            )
        };
        let zero = vec![[0.0; GROUP]; rho.len()];
        let blocks = n.div_ceil(block_len);
        let mut tail = Tail {
            causal_gain: gain(1.0, causal_lags),
            acausal_gain: gain(-1.0, acausal_lags),
            rho,
            causal_lags,
            acausal_lags,
            causal_state: zero.clone(),
            acausal_starts: vec![zero; blocks],
            input: vec![0.0; block_len],
            sum: vec![0.0; block_len],
        };
        // Backward from Q[n] = 0, block by block: block b starts from Q[(b + 1) block_len], the
        // state after running over block b + 1.
        for b in (1..blocks).rev() {
            let start = b * block_len;
            let len = block_len.min(n - start);
            let mut state = tail.acausal_starts[b].clone();
            tail.acausal_block(x, map, start, len, &mut state);
            tail.acausal_starts[b - 1] = state;
        }
        tail
    }

    /// Runs the acausal recursions backward over outputs `start..start + len` from `state`,
    /// leaving the summed states in `self.sum[..len]`.
    fn acausal_block(
        &mut self,
        x: &[f64],
        map: &impl Fn(f64) -> f64,
        start: usize,
        len: usize,
        state: &mut [Group],
    ) {
        let (input, sum) = (&mut self.input[..len], &mut self.sum[..len]);
        fill_input(input, x, map, (start + self.acausal_lags + 1) as i64);
        sum.fill(0.0);
        for ((s, r), g) in state.iter_mut().zip(&self.rho).zip(&self.acausal_gain) {
            run(s, r, g, input, sum, true);
        }
    }

    /// Adds the tail to `out`, the outputs `start..start + out.len()` of block `block`; blocks
    /// must come in order (the causal recursion carries over).
    pub fn add(
        &mut self,
        x: &[f64],
        map: &impl Fn(f64) -> f64,
        block: usize,
        start: usize,
        out: &mut [f64],
    ) {
        let len = out.len();
        let mut state = std::mem::take(&mut self.acausal_starts[block]);
        self.acausal_block(x, map, start, len, &mut state);
        let (input, sum) = (&mut self.input[..len], &mut self.sum[..len]);
        fill_input(input, x, map, start as i64 - self.causal_lags as i64 - 1);
        for ((s, r), g) in self
            .causal_state
            .iter_mut()
            .zip(&self.rho)
            .zip(&self.causal_gain)
        {
            run(s, r, g, input, sum, false);
        }
        for (q, (y, t)) in out.iter_mut().zip(sum.iter()).enumerate() {
            *y += alternating(start + q) * t;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sums hold 1/j to 2e-6 and 1/j² to 2e-5 (relative) over every lag they are built for.
    #[test]
    fn sums_match_inverse_powers_over_the_range() {
        for (j_min, j_max) in [
            (4097usize, 10_000usize),
            (4097, 500_000),
            (9000, 50_000_000),
        ] {
            let sums = InverseLagSums::new(j_min, j_max);
            let (mut e1, mut e2) = (0.0f64, 0.0f64);
            let steps = 20_000;
            for i in 0..=steps {
                let j = (j_min as f64
                    * ((j_max as f64 / j_min as f64).ln() * i as f64 / steps as f64).exp())
                .round();
                let (a, b) = sums.eval(j);
                e1 = e1.max((a * j - 1.0).abs());
                e2 = e2.max((b * j * j - 1.0).abs());
            }
            assert!(e1 < 2e-6 && e2 < 2e-5, "[{j_min}, {j_max}]: {e1:e} {e2:e}");
            assert!(sums.decay.len() < 60);
        }
    }

    /// The recursions give the direct sums `Σ_{j>C} (c/j + d/j²) u[n−j] + Σ_{j>A} (−c/j + d/j²)
    /// u[n+j]` times `(−1)^n`, across block boundaries.
    #[test]
    fn recursions_equal_direct_tail_sums() {
        let n = 3000;
        let x: Vec<f64> = (0..n)
            .map(|i| ((i * 7919 + 13) % 1009) as f64 / 500.0 - 1.0)
            .collect();
        let (c, d, causal, acausal, block) = (0.7, -0.3, 40, 25, 700);
        let map = |v: f64| 2.0 * v;
        let mut tail = Tail::new(c, d, causal, acausal, block, &x, &map);
        let mut y = vec![0.0; n];
        for (b, start) in (0..n).step_by(block).enumerate() {
            let end = (start + block).min(n);
            tail.add(&x, &map, b, start, &mut y[start..end]);
        }
        let u = |m: usize| alternating(m) * map(x[m]);
        for i in (0..n).step_by(97).chain([n - 1]) {
            let (mut direct, mut size) = (0.0, 0.0);
            for j in causal + 1..=i {
                let jf = j as f64;
                direct += (c / jf + d / (jf * jf)) * u(i - j);
                size += (c.abs() / jf + d.abs() / (jf * jf)) * u(i - j).abs();
            }
            for j in acausal + 1..n - i {
                let jf = j as f64;
                direct += (-c / jf + d / (jf * jf)) * u(i + j);
                size += (c.abs() / jf + d.abs() / (jf * jf)) * u(i + j).abs();
            }
            direct *= alternating(i);
            // Each term is within the sums' relative error (2e-5) of its exact value.
            assert!(
                (y[i] - direct).abs() <= 2e-5 * size + 1e-14,
                "n = {i}: {} vs {direct} (size {size})",
                y[i]
            );
        }
    }
}
