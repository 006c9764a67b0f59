//! The first critical speed of a ring: the smallest `wbar^2 > 0` where the discriminant of the
//! cubic (Eq. 10) vanishes (`docs/MATH.md` section 3.2).

use crate::cubic::{cubic_discriminant, raw};

/// Ratio of the geometric scan of the discriminant's sign in `wbar^2`. Fine enough that a
/// window of positive discriminant narrower than 5% of its `wbar^2` is the only thing it can
/// step over; the bisection then pins the zero to rounding.
const SCAN_RATIO: f64 = 1.05;

/// Where the scan starts, relative to `alpha^2`. Below it the discriminant is
/// `H2^2 (H1^2 - 4 H2)` to a relative `1e-6 alpha^4`, and `H1^2 - 4 H2 < 0` for every valid
/// ring (`H1 ~ 2`, `H2 ~ (1 + kbar)/alpha^2`), so no zero can lie there.
const SCAN_START: f64 = 1e-6;

fn negative(alpha2: f64, kbar: f64, wbar2: f64) -> bool {
    let r = raw(alpha2, kbar, wbar2);
    cubic_discriminant(r.h1, r.h2, r.h3) < 0.0
}

/// Rings the per-thread memo of [`first_critical_wbar2`] holds before it starts afresh.
const MEMO_CAPACITY: usize = 4096;

thread_local! {
    /// Memo of the rings seen on this thread, keyed by the bits of `(alpha^2, kbar)`: a sweep
    /// over speed or load meets the same ring in every case, and the scan costs about 300
    /// discriminant evaluations (8% of a half-ring collocation case of `ringstiff sweep`). Its
    /// first form, 64 direct-mapped slots, missed whenever two rings of a sweep shared a slot:
    /// on a 100-speed by 50-foundation grid the scan still took 5.8% of the time, and with the
    /// map it does not appear (`perf record ringstiff sweep --threads 1 --method colloc-ring
    /// --half-ring --tol 1e-8 --grid rpm=100:2800:100 --grid
    /// foundation-lb-in3=log:2.7:270:50 --out s.jsonl`).
    static MEMO: std::cell::RefCell<std::collections::HashMap<(u64, u64), Option<f64>>> =
        std::cell::RefCell::new(std::collections::HashMap::new());
}

/// The smallest zero of the discriminant in `(0, 1)` for the ring `(alpha2, kbar)`, or `None`
/// if it stays negative up to the membrane speed. Brackets the first sign change on a geometric
/// grid from `1e-6 alpha^2` (ratio 1.05), then bisects to a relative width of `4 eps`. The
/// answer is a pure function of the two groups, memoised per thread.
pub(crate) fn first_critical_wbar2(alpha2: f64, kbar: f64) -> Option<f64> {
    let key = (alpha2.to_bits(), kbar.to_bits());
    if let Some(answer) = MEMO.with(|m| m.borrow().get(&key).copied()) {
        return answer;
    }
    let answer = scan(alpha2, kbar);
    MEMO.with(|m| {
        let mut m = m.borrow_mut();
        if m.len() >= MEMO_CAPACITY {
            m.clear();
        }
        m.insert(key, answer);
    });
    answer
}

/// [`first_critical_wbar2`] without the memo.
fn scan(alpha2: f64, kbar: f64) -> Option<f64> {
    let upto = 1.0 - f64::EPSILON;
    let mut lo = (SCAN_START * alpha2).min(0.5);
    if !negative(alpha2, kbar, lo) {
        return Some(lo);
    }
    let mut hi;
    loop {
        hi = (lo * SCAN_RATIO).min(upto);
        if !negative(alpha2, kbar, hi) {
            break;
        }
        if hi >= upto {
            return None;
        }
        lo = hi;
    }
    while hi - lo > 4.0 * f64::EPSILON * hi {
        let mid = 0.5 * (lo + hi);
        if negative(alpha2, kbar, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_memo_returns_what_the_scan_finds() {
        // The paper's model (docs/MATH.md section 8) and a thick, stiff ring, interleaved so
        // that the memo is read back for both.
        let rings = [
            (3.121e-5, 4.146e-2),
            (1e-3, 50.0),
            (3.121e-5, 4.146e-2),
            (1e-3, 50.0),
        ];
        for (alpha2, kbar) in rings {
            assert_eq!(first_critical_wbar2(alpha2, kbar), scan(alpha2, kbar));
        }
        // Keys differing in the last bit are different rings.
        let a = 3.121e-5f64;
        let next = f64::from_bits(a.to_bits() + 1);
        assert_eq!(first_critical_wbar2(next, 4.146e-2), scan(next, 4.146e-2));
    }
}
