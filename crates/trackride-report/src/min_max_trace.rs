//! A record reduced as it is read, in bounded memory: the samples fall into at most
//! `2 × MAX_BUCKETS` consecutive buckets (pairs merge and the bucket length doubles when they
//! would exceed it), each keeping its smallest and largest sample with their positions. Drawn
//! in order, the extremes give the same picture as the full record at chart resolution (a
//! chart is about a thousand pixels wide), whatever the record's length.

/// Buckets kept before pairs merge; at least this many remain after a merge.
const MAX_BUCKETS: usize = 1024;

#[derive(Clone, Copy, Debug, PartialEq)]
struct Bucket {
    min: (f64, f64),
    max: (f64, f64),
}

impl Bucket {
    fn new(x: f64, v: f64) -> Bucket {
        Bucket {
            min: (x, v),
            max: (x, v),
        }
    }
    fn add(&mut self, x: f64, v: f64) {
        if v < self.min.1 {
            self.min = (x, v);
        }
        if v > self.max.1 {
            self.max = (x, v);
        }
    }
    fn merge(a: Bucket, b: Bucket) -> Bucket {
        Bucket {
            min: if b.min.1 < a.min.1 { b.min } else { a.min },
            max: if b.max.1 > a.max.1 { b.max } else { a.max },
        }
    }
}

/// A record of (x, value) pairs, x increasing, reduced to bucket extremes.
#[derive(Clone, Debug, Default)]
pub struct MinMaxTrace {
    done: Vec<Bucket>,
    current: Option<Bucket>,
    in_current: usize,
    bucket_len: usize,
}

impl MinMaxTrace {
    pub fn new() -> MinMaxTrace {
        MinMaxTrace {
            bucket_len: 1,
            ..MinMaxTrace::default()
        }
    }

    /// Adds a sample; a non-finite value is skipped.
    pub fn push(&mut self, x: f64, v: f64) {
        if !(x.is_finite() && v.is_finite()) {
            return;
        }
        match &mut self.current {
            Some(b) => b.add(x, v),
            None => self.current = Some(Bucket::new(x, v)),
        }
        self.in_current += 1;
        if self.in_current >= self.bucket_len.max(1) {
            self.done.extend(self.current.take());
            self.in_current = 0;
            if self.done.len() >= 2 * MAX_BUCKETS {
                self.done = self
                    .done
                    .chunks(2)
                    .map(|p| p.iter().copied().reduce(Bucket::merge).expect("a chunk"))
                    .collect();
                self.bucket_len = self.bucket_len.max(1) * 2;
            }
        }
    }

    /// The extremes of every bucket in x order: the points to draw.
    pub fn points(&self) -> (Vec<f64>, Vec<f64>) {
        let mut x = Vec::with_capacity(2 * (self.done.len() + 1));
        let mut y = Vec::with_capacity(x.capacity());
        for b in self.done.iter().chain(self.current.iter()) {
            let (first, second) = if b.min.0 <= b.max.0 {
                (b.min, b.max)
            } else {
                (b.max, b.min)
            };
            x.push(first.0);
            y.push(first.1);
            if second != first {
                x.push(second.0);
                y.push(second.1);
            }
        }
        (x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_record_is_kept_whole() {
        let mut t = MinMaxTrace::new();
        for i in 0..100 {
            t.push(i as f64, (i as f64).sin());
        }
        let (x, y) = t.points();
        assert_eq!(x.len(), 100);
        assert_eq!(y[7], 7f64.sin());
    }

    #[test]
    fn a_long_record_keeps_its_extremes_in_bounded_memory() {
        let mut t = MinMaxTrace::new();
        let n = 1_000_000;
        for i in 0..n {
            let x = i as f64 * 1e-3;
            // a spike of 9 at one sample, otherwise within ±1
            let v = if i == 654_321 { 9.0 } else { (x * 7.0).sin() };
            t.push(x, v);
        }
        let (x, y) = t.points();
        assert!(x.len() <= 4 * MAX_BUCKETS + 2, "{}", x.len());
        assert!(x.len() >= 2 * MAX_BUCKETS, "{}", x.len());
        assert!(x.windows(2).all(|w| w[0] <= w[1]), "x stays in order");
        let peak = y.iter().copied().fold(f64::MIN, f64::max);
        assert_eq!(peak, 9.0, "the one-sample spike survives");
        let at = x[y.iter().position(|&v| v == 9.0).unwrap()];
        assert!((at - 654.321).abs() < 1e-9);
        let low = y.iter().copied().fold(f64::MAX, f64::min);
        assert!(low < -0.9999);
    }

    #[test]
    fn non_finite_samples_are_skipped() {
        let mut t = MinMaxTrace::new();
        t.push(0.0, 1.0);
        t.push(1.0, f64::NAN);
        t.push(2.0, 3.0);
        assert_eq!(t.points(), (vec![0.0, 2.0], vec![1.0, 3.0]));
    }
}
