//! A chain of motions laid end to end in time (design §12, §13): through
//! mode's segments and tube mode's lines and corners are both one. A link
//! knows when it starts and evaluates itself at a time from its own start;
//! [`at`] picks the link that holds `t` and ends the chain exactly at its
//! last way point, at rest. No allocation: the links live in the caller's
//! storage.

/// One motion of a chain: its start (from the chain's start) and its state
/// at a time from that start.
pub(crate) trait Link {
    /// When the link starts, from the chain's start.
    fn start(&self) -> f64;
    /// Every axis's state at `t` from the link's start into the caller's
    /// arrays (each as long as it is, up to the axis count).
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]);
}

/// The chain's state at `t` into the caller's arrays: `t` clamped to
/// `[0, duration]`; at a link's start, the link that starts there (so a
/// zero-length link is skipped); at `duration` exactly `end` (the last way
/// point) at rest, since the per-axis profiles end at `v = 0` only to
/// round-off.
#[allow(clippy::too_many_arguments)]
pub(crate) fn at<L: Link>(
    links: &[L],
    duration: f64,
    end: &[f64],
    dim: usize,
    t: f64,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
    j: &mut [f64],
) {
    let t = if t > duration {
        duration
    } else if t > 0.0 {
        t
    } else {
        0.0
    };
    let i = links
        .partition_point(|link| link.start() <= t)
        .saturating_sub(1);
    if let Some(link) = links.get(i) {
        link.eval(t - link.start(), p, v, a, j);
    }
    if t >= duration {
        for (x, e) in p.iter_mut().zip(end) {
            *x = *e;
        }
        for x in [v, a, j].into_iter().flat_map(|s| s.iter_mut().take(dim)) {
            *x = 0.0;
        }
    }
}
